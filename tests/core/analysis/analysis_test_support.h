#pragma once
// Shared by the analysis tests: a simulator session converted with the device's true
// calibration (Truth::device), the way an analysis of a well-calibrated recording starts.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/analysis/calibrated_series.h"
#include "core/sim/device.h"
#include "core/sim/simulator.h"

namespace geste::analysis::testing {

struct Simulated {
  sim::SimulatedSession sim;
  Calibration calibration;  // the truth's, method "truth"
  CalibratedSeries series;
};

inline std::optional<Simulated> simulateCalibrated(const sim::ScenarioOptions& options) {
  auto simulated = sim::simulate(options);
  EXPECT_TRUE(simulated.ok()) << simulated.error().toString();
  if (!simulated.ok()) return std::nullopt;
  Simulated out{std::move(*simulated), {}, {}};
  out.calibration = sim::trueCalibration(out.sim.truth.device, out.sim.truth.gravity_mps2);
  auto series = applyCalibration(out.sim.session, out.calibration, SensorProfile::medallion());
  EXPECT_TRUE(series.ok()) << series.error().toString();
  if (!series.ok()) return std::nullopt;
  out.series = std::move(*series);
  return out;
}

inline sim::ScenarioOptions scenario(sim::Scenario which, std::uint64_t seed) {
  sim::ScenarioOptions options;
  options.scenario = which;
  options.seed = seed;
  return options;
}

}  // namespace geste::analysis::testing
