#pragma once
// What one run of the pipeline is asked to do: the calibration and the sensor profile, the
// mode (static inclinometer or dynamic with one free axis), the Earth references, the filters,
// the kinematics and the thresholds of every flag. The CLI (`geste attitude`, `geste dynamic`)
// and the workbench fill the same struct, so both compute the same numbers.
//
// Every field has its unit and its default; the defaults are docs/cli.md's: TRIAD, the report's
// 9.81 m/s² and 64° unless a site is given, zero-phase Butterworth order 5, no filter unless a
// cut-off is set.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/analysis/calibrated_series.h"
#include "core/analysis/kinematics.h"
#include "core/analysis/static_periods.h"
#include "core/attitude/confidence.h"
#include "core/attitude/dynamic_mode.h"
#include "core/attitude/static_attitude.h"
#include "core/common/progress.h"
#include "core/earth/site.h"
#include "core/fusion/gyro_calibration.h"
#include "core/fusion/imu_from_session.h"
#include "core/fusion/orientation_filter.h"
#include "core/model/calibration.h"
#include "core/model/sensor_profile.h"

namespace geste::pipeline {

enum class Mode : std::uint8_t {
  kStatic,   // inclinometer: only gravity acts, the attitude of every sample (docs/method.md §5)
  kDynamic,  // one free rotation axis, the earth-frame motion acceleration (§6)
  kFusion,   // free 3-D motion: gyroscope + accelerometer (+ field) fusion (docs/fusion.md)
};
std::string_view modeName(Mode mode);  // "static" | "dynamic" | "fusion"

// The Butterworth filters of a run. Both are off by default (cut-off 0).
struct FilterOptions {
  // --lowpass: the *outputs* are filtered — the angle series in static mode (roll and yaw
  // unwrapped before, wrapped back to (−180, 180] after), the earth-frame acceleration and
  // the force in dynamic mode (velocity and position integrate the unfiltered acceleration:
  // see dynamic_process.cpp) — as the report's figures are [Hz]; 0 = off.
  double lowpass_hz = 0.0;
  // --prefilter: the calibrated accelerometer and field channels are filtered *before* the
  // attitude is computed [Hz]; 0 = off.
  double prefilter_hz = 0.0;
  int order = 5;           // Butterworth order of both filters, 1..10
  // Forward-backward (zero phase, squared magnitude: the report's way) or causal (forward
  // only, primed on the first sample, what a live display would show).
  bool zero_phase = true;
  // Static mode's --lowpass and the samples whose angles mean nothing (moving: not
  // quasi-static, so TRIAD's gravity is wrong; no attitude: interpolated). false: each
  // reliable stretch between them is filtered on its own and they keep their unfiltered angles
  // (docs/pipeline.md, "The low-pass and unreliable samples"), so a release shock's angles
  // are neither smeared over the half-second around it nor smoothed into something that looks
  // measured. true: one pass over every sample, through them (--lowpass-across-unreliable).
  // The dynamic mode's low-pass ignores it: its earth-frame acceleration is meant to move.
  bool across_unreliable = false;

  bool isValid(std::string* why) const;
};

struct DynamicOptions {
  attitude::FreeAxis axis = attitude::FreeAxis::kZ;  // the one sensor axis the motion turns about
  // The static interval [first sample, static_until_s] that gives M and H0 [s, session time];
  // nullopt = the first still period lasting at least min_static_s, found automatically.
  std::optional<double> static_until_s;
  double min_static_s = 0.5;  // shortest automatic static interval [s]
  // Plane projection of H below this fraction of |H0|: θ is undefined (attitude::DynamicSetup).
  double min_field_projection = 0.05;
  // The constraint check: the field component along the free axis must stay at its static
  // value. Its deviation, averaged over constraint_window_s (a moving mean: the per-sample
  // noise σ_H ≈ 0.0012 averages down to ≈ 2e-4 over 0.25 s at 200 Hz), beyond
  // constraint_threshold marks the sample "unconstrained" [field unit]. 0.03 is a turn of
  // ≈ 2° about another axis for a plane field of 0.9, or a field disturbance of 3 %.
  double constraint_threshold = 0.03;
  double constraint_window_s = 0.25;  // [s]
  // Zero-velocity updates at the still periods (analysis::integrateKinematics).
  bool zero_velocity_updates = true;
  // Velocity and position (and force, power with a mass) are integrated.
  bool kinematics = true;

  bool isValid(std::string* why) const;
};

// How the gyroscope is calibrated before the fusion.
enum class GyroCalibrationMode : std::uint8_t {
  kNone,   // the rates as read, the benchmark's way (VQF and Mahony estimate the bias anyway)
  kBias,   // bias at rest: the mean rate over the still periods
  kFull,   // bias, plus scale and misalignment from the poses (≥ 6 still periods)
};
std::string_view gyroCalibrationModeName(GyroCalibrationMode mode);  // "none" | "bias" | "full"

// Fusion mode (Mode::kFusion): the session needs gx gy gz next to ax ay az (hx hy hz for 9D).
struct FusionModeOptions {
  fusion::FusionOptions filter;  // VQF (default), vqf-offline, Madgwick, Mahony; 9D or 6D
  // Units of the gyro (and, without a calibration, accelerometer and field) channels when the
  // session does not give them; the time base's jitter tolerance before resampling.
  fusion::ImuUnitOptions units;
  GyroCalibrationMode gyro_calibration = GyroCalibrationMode::kNone;
  // A gyro calibration from elsewhere (e.g. a calibration session): used instead of
  // gyro_calibration's estimate when set.
  std::optional<fusion::GyroCalibration> gyro_calibration_values;
  // Velocity and position in the earth frame (ZUPT at the still periods when
  // zero_velocity_updates); the earth-frame acceleration is always computed.
  bool kinematics = false;
  bool zero_velocity_updates = true;
  // Still periods for the zero-velocity updates: VQF's rest criteria held this long [s] (the
  // filter's own rest_min_s, 1.5 s, is for the bias and would miss the short stops of a
  // movement).
  double zupt_min_still_s = 0.3;

  bool isValid(std::string* why) const;
};

// Which optional curves to keep (a 1-hour 1 kHz session costs 29 MB per curve): the workbench
// keeps everything, the CLI only what it writes.
struct ResultContents {
  bool quaternions = true;      // q_w..q_z of every sample's attitude
  bool calibrated = true;       // calibrated acc and field (sensor frame) and their norms
  bool quality = true;          // |G|, |H| and dip errors (static mode; flags are always kept)
  bool static_periods = true;   // static mode: detect the still periods too (dynamic always)
};

struct ProcessingOptions {
  // The session's calibration. nullopt = none: only allowed for a non-ratiometric profile
  // (generic), whose readings are then used as they are.
  std::optional<Calibration> calibration;
  SensorProfile profile = SensorProfile::medallion();
  analysis::ApplyCalibrationOptions apply;  // vcc channel or constant, lowest usable vcc

  Mode mode = Mode::kStatic;
  // Static mode's per-sample solver; in dynamic mode, the solver of the static interval's M.
  attitude::StaticMethod method = attitude::StaticMethod::kTriad;
  attitude::ObservationNoise noise;  // Wahba's weights
  DynamicOptions dynamic;
  FusionModeOptions fusion;  // Mode::kFusion

  // --site / --gravity / --inclination, resolved by earth::resolveEarthReferences (the
  // magnetic model is loaded only when a site is given).
  earth::EarthReferenceOptions earth;
  // kTrue needs a site (the declination comes from the magnetic model).
  earth::NorthReference north = earth::NorthReference::kMagnetic;

  FilterOptions filter;
  // Mass moved [kg] (--mass): force F = m·a and power P = F·v in dynamic mode.
  std::optional<double> mass_kg;
  // Integration rule, high-pass, force convention (mass and gravity are set from the fields
  // above, whatever this holds).
  analysis::KinematicsOptions kinematics;
  analysis::StaticPeriodOptions static_periods;  // still periods (ZUPT, automatic interval)
  attitude::ConfidenceOptions confidence;        // moving / disturbed flags
  ResultContents contents;

  // Fraction done (0..1); returning false cancels: process() then fails with kCancelled.
  ProgressCallback progress;
  // Threads for the per-sample steps [count]: 0 = one per core, 1 = the calling thread only.
  // The results do not depend on it (each thread computes whole blocks of samples).
  int threads = 0;

  // Every sub-option valid, a calibration for a ratiometric profile, a site for true north.
  bool isValid(std::string* why) const;
};

}  // namespace geste::pipeline
