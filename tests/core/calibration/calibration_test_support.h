#pragma once
// Shared pieces of the calibration tests: simulated tumbles and synthetic ratio samples.

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/calibration/calibrate.h"
#include "core/common/math_types.h"
#include "core/model/sensor_model.h"
#include "core/sim/simulator.h"

namespace geste::calib::testing {

// Simulated calibration sessions for the calibration tests: the simulator's `calibration`
// tumble with the report's noise (0.7 / 1 mV, 16-bit ADC, tremor), in memory.
//
// The sensor's 200 Hz analog bandwidth is switched off by default: it only low-passes the
// signal (the noise is added after it), and a slow tumble with 8-12 Hz tremor loses nothing
// through a 200 Hz filter (−0.01 dB at 12 Hz), while simulating it costs 20 internal steps per
// sample. `bandwidth = true` keeps it (one test checks that it changes nothing).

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

// Synthetic ratio samples for the unit tests: directions drawn uniformly on the sphere (or a
// chosen subset), mapped through a known model, with white Gaussian noise on each channel.

inline Vec3 randomUnit(std::mt19937& prng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v;
  do {
    v = Vec3(n(prng), n(prng), n(prng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

// The medallion's accelerometer, roughly: S ≈ 140, b = 1/O ≈ 0.5.
inline LinearModel accelLikeModel() {
  LinearModel m;
  m.K = Vec3(140.3, 139.4, 134.8).asDiagonal();
  m.b = Vec3(1.0 / 2.046, 1.0 / 2.005, 1.0 / 1.940);
  return m;
}

// r = K⁻¹ (R u) + b + noise for `count` uniform directions u.
inline std::vector<Vec3> sphereSamples(const LinearModel& model, double reference_norm,
                                       std::size_t count, double sigma, std::mt19937& prng) {
  std::normal_distribution<double> noise(0.0, sigma);
  const Mat3 inverse = model.K.inverse();
  std::vector<Vec3> out(count);
  for (Vec3& r : out) {
    r = inverse * (reference_norm * randomUnit(prng)) + model.b;
    for (int k = 0; k < 3; ++k) r[k] += noise(prng);
  }
  return out;
}

}  // namespace geste::calib::testing
