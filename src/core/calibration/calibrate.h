#pragma once
// The one entry point of the calibration module: a calibration session in, a calibration and
// its report out. Per sensor:
//   1. the linear ellipsoid start on every sample (the report's plain regression: "before");
//   2. a robust Ceres refinement, then `rounds` × (select the usable samples under the current
//      fit → refit on them): quasi-static samples for the accelerometer, undisturbed ones for
//      the field (sample_selection.h);
//   3. the method on the selected samples: extremum (low-passed extremes), ellipsoid (the
//      robust axis-aligned fit with its covariance) or full (symmetric 3×3 K + b);
//   4. residuals, coverage, condition number; then the two-sensor checks and the verdict.
// No Qt, no files: the CLI and the workbench both call this.

#include <span>

#include "core/calibration/calibration_options.h"
#include "core/calibration/calibration_report.h"
#include "core/calibration/ratio_data.h"
#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::calib {

// Calibrates the sensors `options.sensors` names. Errors: invalid options (kUsage), a session
// without the channels (kInput), a fit that cannot be made at all (kProcessing: the sensor was
// not turned), cancelled. A calibration that can be made but should not be trusted is not an
// error: it comes back with the verdict "refuse" and its reasons.
Result<CalibrationReport> calibrateSession(const Session& session,
                                           const CalibrationOptions& options);

// The same from ratios already extracted (tests, the simulator's truth, the workbench).
// `series.accelerometer` may be present when only the magnetometer is asked for: it then
// serves the still-sensor check.
Result<CalibrationReport> calibrateRatios(const RatioSeries& series,
                                          const CalibrationOptions& options);

// One sensor, steps 1–4 without the two-sensor checks. `progress` covers this sensor.
Result<SensorReport> calibrateSensor(std::span<const Vec3> ratios, double rate_hz,
                                     SensorKind kind, const CalibrationOptions& options,
                                     const ProgressCallback& progress = {});

}  // namespace geste::calib
