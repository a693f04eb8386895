#pragma once
// Gyroscope calibration from the recording itself:
// - bias at rest: the mean rate over the still periods (automatic; a constant bias over the
//   session, temperature ignored: no channel gives it);
// - scale factors and axis misalignment from a multi-pose sequence (the method of D. Tedaldi,
//   A. Pretto, E. Menegatti, "A robust and easy to implement method for IMU calibration without
//   external equipments", ICRA 2014 — imu_tk): between two still poses the calibrated rates,
//   integrated, must turn the gravity direction seen in the first pose into the one seen in the
//   next. The six parameters minimise those misfits (Ceres, Levenberg–Marquardt, analytic
//   derivatives by automatic differentiation); the accelerometer is taken as calibrated.
// Model (the simulator's, sim/gyroscope.h): ω_meas = M·ω_true + b with
//   M = [[1+sx, 0, 0], [mxy, 1+sy, 0], [mxz, myz, 1+sz]], so ω_true = M⁻¹·(ω_meas − b).

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/static_periods.h"
#include "core/common/result.h"
#include "core/fusion/quaternion.h"
#include "core/fusion/vqf.h"
#include "core/model/imu_series.h"

namespace geste::fusion {

struct GyroCalibration {
  Vec3d bias_rps{};            // b [rad/s]
  Vec3d scale_error{};         // sx, sy, sz [-]
  Vec3d misalignment_rad{};    // mxy, mxz, myz [rad]

  // M⁻¹·(raw − b) [rad/s].
  Vec3d apply(const Vec3d& raw_rps) const;
  bool isValid(std::string* why) const;
};

struct GyroCalibrationReport {
  GyroCalibration calibration;
  std::size_t still_periods = 0;     // used for the bias (and the poses)
  std::size_t still_samples = 0;
  double bias_sigma_rps = 0.0;       // σ of the bias mean (white noise over the samples) [rad/s]
  bool scale_estimated = false;      // scale and misalignment fitted (enough poses)
  double rms_gravity_misfit_rad = 0.0;  // after the fit, per transition
};

struct GyroCalibrationOptions {
  bool estimate_scale = true;  // fit scale and misalignment when there are enough poses
  std::size_t min_poses = 6;   // still periods needed for the fit (6 parameters, 2 per turn) [-]
  double min_still_s = 0.5;    // still periods shorter than this are not used [s]
  double edge_trim_s = 0.25;   // left out at each end of a period (bias mean, poses) [s]
  bool isValid(std::string* why) const;
};

// `still`: the recording's still periods (analysis::detectStaticPeriods). Errors: no still
// period long enough, sizes that differ, a fit that does not converge.
Result<GyroCalibrationReport> calibrateGyro(const ImuSeries& imu,
                                            std::span<const analysis::SampleRange> still,
                                            const GyroCalibrationOptions& options = {});

// The still periods of a recording, by VQF's rest criteria (so the fusion, its bias and its
// zero-velocity updates agree on what rest is): the gyro rate and the specific force each stay
// within their threshold of their own low-pass (time constant rest_filter_tau_s), and the
// low-passed rate under bias_clip_dps, for at least rest_min_s. Unlike the static mode's
// detector (analysis::detectStaticPeriods, whose thresholds suit the medallion's noise), the
// gyro sees every turn whatever the sensor's noise. Each run is returned whole (from the first
// sample meeting the criteria).
std::vector<analysis::SampleRange> detectStillPeriods(const ImuSeries& imu,
                                                      const VqfParams& params = {});

// The series with every rate sample calibrated.
ImuSeries applyGyroCalibration(const ImuSeries& imu, const GyroCalibration& calibration);

}  // namespace geste::fusion
