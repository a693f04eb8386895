#pragma once
// The verdict of a calibration: good / usable / refuse, each "not good" with a reason that
// says what was seen and what to do. The thresholds are QualityOptions (docs/calibration.md
// gives the figures they were set from).
//
// Near metal (the report measured the field norm up to 2× beside a weight-training bench) the
// magnetometer is refused, from either of two signs that do not depend on each other:
//   - the field norm is unstable: many field samples off the unit norm under the robust fit;
//   - the field changes while the accelerometer shows the sensor still (a still sensor in the
//     earth's field sees a constant field; nothing else can change it). This one holds even
//     when the fit itself is meaningless (a few poses, no coverage).

#include <span>

#include "core/calibration/calibration_report.h"

namespace geste::calib {

// RMS and largest |(|A| − R) / R| over the used samples [%].
struct NormStats {
  double rms_percent = 0.0;
  double max_abs_percent = 0.0;
};
NormStats normStats(std::span<const Vec3> ratios, SampleMask use, const LinearModel& model,
                    double reference_norm);

// Fills report.verdict and report.reasons from the sensor's own figures.
void judgeSensor(SensorReport& report, const QualityOptions& options);

// The two-sensor checks (dip angle, field change while still). `acc` / `mag` are the ratios;
// a model absent (sensor not calibrated) skips what needs it. The accelerometer model may be a
// preliminary one when only the magnetometer is calibrated.
CrossChecks crossChecks(std::span<const Vec3> acc, const LinearModel* acc_model,
                        std::span<const std::uint8_t> acc_use, std::span<const Vec3> mag,
                        const SensorReport* mag_report, double rate_hz,
                        const CalibrationOptions& options);

// Adds the cross-check reasons to the magnetometer's verdict, then sets the overall verdict
// and reasons of the report.
void judgeReport(CalibrationReport& report, const CalibrationOptions& options);

}  // namespace geste::calib
