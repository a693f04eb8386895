#pragma once
// The simulator's ground truth on disk (docs/simulator.md lists every key and column):
// - truth JSON: the session's parameters, the true calibration, phases, holds, disturbance
//   windows, free axis, mass, reps;
// - truth CSV: one row per output sample (attitude, angular velocity, earth-frame motion,
//   specific force and field in the sensor frame, disturbance, phase);
// - the true calibration alone, as a geste-calibration JSON file (docs/cli.md), so
//   `geste attitude --calibration` can run on simulated sessions with the exact parameters.
// All three are written atomically.

#include <string>

#include "core/common/result.h"
#include "core/sim/simulator.h"

namespace geste::sim {

std::string truthJsonText(const SimulatedSession& simulated);
Status writeTruthJson(const std::string& path, const SimulatedSession& simulated);

// Needs the per-sample truth (ScenarioOptions::record_truth_samples).
Status writeTruthCsv(const std::string& path, const SimulatedSession& simulated);
// The CSV header row, without the line end.
std::string truthCsvHeader();

std::string trueCalibrationJsonText(const Truth& truth);
Status writeTrueCalibration(const std::string& path, const Truth& truth);

}  // namespace geste::sim
