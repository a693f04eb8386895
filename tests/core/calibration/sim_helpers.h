#pragma once
// Simulated calibration sessions for the calibration tests: the simulator's `calibration`
// tumble with the seed's noise (0.7 / 1 mV, 16-bit ADC, tremor), in memory.
//
// The sensor's 200 Hz analog bandwidth is switched off by default: it only low-passes the
// signal (the noise is added after it), and a slow tumble with 8-12 Hz tremor loses nothing
// through a 200 Hz filter (−0.01 dB at 12 Hz), while simulating it costs 20 internal steps per
// sample. `bandwidth = true` keeps it (one test checks that it changes nothing).

#include <cmath>
#include <cstdint>
#include <random>

#include "core/calibration/calibrate.h"
#include "core/sim/simulator.h"

namespace geste::calib::testing {

struct SimSpec {
  std::uint64_t seed = 1;
  std::uint64_t device_seed = 7;
  double duration_s = 75.0;
  bool full_model = false;
  bool hemisphere = false;
  bool bandwidth = false;
  sim::Scenario scenario = sim::Scenario::kCalibration;
};

inline sim::ScenarioOptions simOptions(const SimSpec& spec) {
  sim::ScenarioOptions o;
  o.scenario = spec.scenario;
  o.seed = spec.seed;
  o.device_seed = spec.device_seed;
  if (spec.scenario == sim::Scenario::kCalibration) o.duration_s = spec.duration_s;
  o.chain.bandwidth = spec.bandwidth;
  o.device.full_model = spec.full_model;
  o.calibration.hemisphere = spec.hemisphere;
  o.record_truth_samples = false;
  return o;
}

// A device drawn around the report's means with a wide spread (±8 % on S, ±4 % on O), so that
// the tests run over genuinely different parameter sets, not one lucky device.
inline void randomiseDevice(sim::DeviceOptions& d, std::mt19937& prng) {
  std::uniform_real_distribution<double> s(-0.08, 0.08), o(-0.04, 0.04);
  for (int k = 0; k < 3; ++k) {
    d.accel_S_centre[k] *= 1.0 + s(prng);
    d.accel_O_centre[k] *= 1.0 + o(prng);
    d.field_S_centre[k] *= 1.0 + s(prng);
    d.field_O_centre[k] *= 1.0 + o(prng);
  }
}

inline double relErr(double estimate, double truth) { return std::abs(estimate / truth - 1.0); }

}  // namespace geste::calib::testing
