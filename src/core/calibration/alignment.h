#pragma once
// Aligning the magnetometer's frame on the accelerometer's, for the full model.
//
// A norm fit determines K only up to a rotation (|Q K d| = |K d| for every rotation Q): the
// full fit fixes it by taking K symmetric, the rotation "closest to none". Each sensor's frame
// is then turned by its own small unknown rotation (of the order of the misalignment, ~1°), so
// the angle between gravity and field would change with the attitude — a 0.3° error in the dip
// seen on simulated full-model devices. The two frames are tied together by the one thing a
// tumble does observe: the angle between gravity and field is constant. This finds the rotation
// R (and that angle) minimising Σ (â_i · R ĥ_i − cos δ)² over the samples both sensors use,
// with the same robust loss as the fits, and returns K_mag ← R K_mag. The common rotation of
// both frames relative to the box stays unobservable without an external reference (a jig);
// docs/calibration.md says what that means for attitude.

#include <span>

#include "core/calibration/calibration_options.h"
#include "core/common/result.h"
#include "core/model/sensor_model.h"

namespace geste::calib {

struct FrameAlignment {
  Mat3 rotation = Mat3::Identity();  // R: magnetometer frame → accelerometer frame
  double angle_deg = 0.0;            // |R| as one rotation angle [deg]
  double dip_angle_deg = 0.0;        // δ, the fitted angle between gravity and field [deg]
  double residual_rms = 0.0;         // RMS of â·Rĥ − cos δ over the used samples [-]
  std::size_t used = 0;
};

// `acc_use` and `mag_use` as the fits left them (empty = every sample). Errors (kProcessing)
// with fewer than 20 jointly used samples or a solver failure.
Result<FrameAlignment> alignFieldFrame(std::span<const Vec3> acc_ratios,
                                       const LinearModel& acc_model,
                                       std::span<const std::uint8_t> acc_use,
                                       std::span<const Vec3> mag_ratios,
                                       const LinearModel& mag_model,
                                       std::span<const std::uint8_t> mag_use,
                                       const RobustOptions& options);

}  // namespace geste::calib
