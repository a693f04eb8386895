#pragma once
// Shared by the pipeline tests: simulated sessions with their truth, the device's
// calibration, per-hold and RMS error statistics, synthetic generic-profile sessions.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/attitude/rotation.h"
#include "core/calibration/calibrate.h"
#include "core/common/math_types.h"
#include "core/model/session.h"
#include "core/pipeline/process.h"
#include "core/sim/device.h"
#include "core/sim/simulator.h"

namespace geste::pipeline::testing {

inline sim::SimulatedSession simulateScenario(sim::Scenario scenario, std::uint64_t seed,
                                              std::uint64_t device_seed,
                                              double rate_hz = 200.0) {
  sim::ScenarioOptions options;
  options.scenario = scenario;
  options.seed = seed;
  options.device_seed = device_seed;
  options.rate_hz = rate_hz;
  auto simulated = sim::simulate(options);
  EXPECT_TRUE(simulated.ok()) << simulated.error().toString();
  return std::move(*simulated);
}

// The device's calibration as the accuracy tests use it, as a user would make it: the
// calibration module's ellipsoid fit (its defaults: robust axis-aligned Eq. 3
// fit, quasi-static selection) on a simulated 75 s hand tumble of the same device (the same
// device seed), with the report's noise. Cached per device seed: the fit takes ~1 s.
inline Calibration deviceCalibration(std::uint64_t device_seed) {
  static std::map<std::uint64_t, Calibration> cache;
  if (auto it = cache.find(device_seed); it != cache.end()) return it->second;
  const sim::SimulatedSession tumble =
      simulateScenario(sim::Scenario::kCalibration, 11, device_seed);
  calib::CalibrationOptions options;  // method ellipsoid, both sensors, 9.81 m/s², 64°
  auto report = calib::calibrateSession(tumble.session, options);
  EXPECT_TRUE(report.ok()) << report.error().toString();
  EXPECT_EQ(report->verdict, calib::Verdict::kGood);
  return cache[device_seed] = report->calibration;
}

// The device's true calibration (what the simulator made the voltages with).
inline Calibration trueCalibration(std::uint64_t device_seed) {
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, 1, device_seed);
  return sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
}

inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  return m;
}

inline double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

// A generic-profile session (physical readings, +B field) from per-sample specific force
// [m/s²] and field [field unit], sensor frame, uniform at rate_hz from t = 0.
inline Session genericSession(const std::vector<Vec3>& acc, const std::vector<Vec3>& field,
                              double rate_hz) {
  Session s;
  s.source_path = "synthetic.csv";
  s.format = toString(SessionFormat::kSimulated);
  s.time = TimeBase::uniform(rate_hz, 0.0, acc.size());
  const char* names[] = {"ax", "ay", "az", "hx", "hy", "hz"};
  for (int k = 0; k < 6; ++k) {
    Channel c;
    c.name = names[k];
    c.unit = k < 3 ? "m/s^2" : "";
    c.values.resize(acc.size());
    for (std::size_t i = 0; i < acc.size(); ++i) c.values[i] = k < 3 ? acc[i][k] : field[i][k - 3];
    s.channels.push_back(std::move(c));
  }
  return s;
}

// Options for a generic session without calibration, the report's references.
inline ProcessingOptions genericOptions(Mode mode = Mode::kStatic) {
  ProcessingOptions o;
  o.profile = SensorProfile::generic();
  o.mode = mode;
  return o;
}

}  // namespace geste::pipeline::testing
