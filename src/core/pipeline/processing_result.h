#pragma once
// What one run of the pipeline gives: every curve as its own std::vector<double> (one value
// per sample of `time`), so the workbench plots a curve and the CSV export writes it without
// a copy. A curve the run did not compute is empty (check with empty(), never by mode).
// Units are in the names; frames are the sensor's (suffix-free acc_*/field_*: sensor frame)
// or the earth's NWU (x north, y west, z up) for the dynamic outputs.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/kinematics.h"
#include "core/analysis/static_periods.h"
#include "core/attitude/references.h"
#include "core/common/math_types.h"
#include "core/earth/site.h"
#include "core/fusion/gyro_calibration.h"
#include "core/model/session.h"
#include "core/pipeline/processing_options.h"

namespace geste::pipeline {

// The still stretch that gave the dynamic mode its M and H0.
struct StaticInterval {
  analysis::SampleRange samples;
  double start_s = 0.0;
  double end_s = 0.0;  // time of its last sample [s]
  bool automatic = true;  // found as the first still period (false: --static-until)
  Vec3 mean_acc_sensor_mps2 = Vec3::Zero();  // G0
  Vec3 mean_field_sensor_unit = Vec3::Zero();  // H0
  // Std of the acceleration vector over the interval [m/s²]: noise alone when still.
  double acc_std_mps2 = 0.0;
  Mat3 sensor_to_earth = Mat3::Identity();  // M
};

// Per-sample flag bits (ProcessingResult::flags).
enum SampleFlag : std::uint8_t {
  kFlagMoving = 1 << 0,         // |G| off g: an acceleration (static mode's confidence)
  kFlagDisturbed = 1 << 1,      // field norm or dip off: metal, soft iron (static mode; fusion:
                                // VQF's magnetic disturbance detection)
  kFlagNoAttitude = 1 << 2,     // no attitude could be computed here: the value is
                                // interpolated (static) or θ held (dynamic)
  kFlagUnconstrained = 1 << 3,  // dynamic: the field along the free axis moved (constraint)
  kFlagRest = 1 << 4,           // fusion: the filter detected rest (VQF's rest detection)
  kFlagUnfiltered = 1 << 5,     // static mode with --lowpass: this sample's angles were not
                                // low-passed (it is unreliable, or its reliable stretch is too
                                // short for the filter); never set with across_unreliable
};

// The static mode's unreliable samples: their angles mean nothing (|G| off g, so gravity is
// not what TRIAD takes it for; or no attitude, so the angles are interpolated). The low-pass
// filters around them (FilterOptions::across_unreliable) and the charts draw them as such.
inline constexpr std::uint8_t kUnreliableFlags = kFlagMoving | kFlagNoAttitude;

// The static mode's flags of one sample, from its confidence and the solver's status.
inline std::uint8_t staticSampleFlags(const attitude::SampleQuality& quality,
                                      attitude::PairStatus status) {
  std::uint8_t f = 0;
  if (quality.moving) f |= kFlagMoving;
  if (quality.disturbed) f |= kFlagDisturbed;
  if (status != attitude::PairStatus::kOk) f |= kFlagNoAttitude;
  return f;
}

struct ProcessingSummary {
  std::size_t samples = 0;
  std::size_t moving = 0;          // samples with kFlagMoving
  std::size_t disturbed = 0;       // kFlagDisturbed
  std::size_t no_attitude = 0;     // kFlagNoAttitude
  std::size_t unconstrained = 0;   // kFlagUnconstrained
  std::size_t unreliable = 0;      // static mode: kUnreliableFlags (moving or no attitude)
  std::size_t unfiltered = 0;      // kFlagUnfiltered
  // Static mode's low-pass: the reliable stretches filtered each on its own, and those left
  // unfiltered because they are too short for the filter (not longer than its pad).
  std::size_t lowpass_stretches = 0;
  std::size_t short_stretches = 0;
  // Dynamic mode's constraint check, over every sample [field unit].
  double static_axial_field = 0.0;       // H0·axis
  double rms_axial_deviation = 0.0;
  double max_abs_axial_deviation = 0.0;
  double max_abs_smoothed_axial_deviation = 0.0;  // of the moving mean the flag uses
  double max_residual_drift_mps2 = 0.0;  // ZUPT: the largest closed segment's |drift|
};

struct ProcessingResult {
  Mode mode = Mode::kStatic;
  TimeBase time;              // the session's (fusion: made uniform first, see process.h)
  double sample_rate_hz = 0;  // the filters' and integrals' rate (1 / mean step if irregular)

  // Attitude, sensor → earth, Z-Y-X (static and fusion modes) [deg]: roll and yaw in
  // (−180, 180], pitch in [−90, 90]. Filtered when FilterOptions::lowpass_hz is set (static),
  // each reliable stretch on its own: the samples flagged kFlagUnfiltered hold their
  // unfiltered angles.
  std::vector<double> roll_deg, pitch_deg, yaw_deg;
  // The same attitude as a unit quaternion (Hamilton, w ≥ 0): static mode, of the output
  // angles (so filtered with them); dynamic mode, C(t) = M·R(t)ᵀ; fusion mode, the filter's.
  std::vector<double> q_w, q_x, q_y, q_z;

  // Calibrated readings, sensor frame, after the prefilter when there is one.
  std::vector<double> acc_x_mps2, acc_y_mps2, acc_z_mps2, acc_norm_mps2;
  std::vector<double> field_x, field_y, field_z, field_norm;  // [field unit, |Ht| = 1]
  // Static mode's confidence numbers: |G| − |Gt| [m/s²], |H| − |Ht|, dip error [deg].
  std::vector<double> gravity_norm_error_mps2, field_norm_error, dip_error_deg;

  // Dynamic mode: θ about the free axis (unwrapped) [deg], at = C·Ac − Gt (NWU, filtered
  // when lowpass_hz is set) [m/s²], the constraint's H·axis − H0·axis [field unit].
  std::vector<double> theta_deg;
  std::vector<double> acc_earth_x_mps2, acc_earth_y_mps2, acc_earth_z_mps2;
  std::vector<double> axial_field_deviation;
  // Kinematics (dynamic, when asked): velocity [m/s], position [m] (NWU); with a mass,
  // force [N] and power [W].
  std::vector<double> vel_x_mps, vel_y_mps, vel_z_mps;
  std::vector<double> pos_x_m, pos_y_m, pos_z_m;
  std::vector<double> force_x_N, force_y_N, force_z_N, power_W;
  // Fusion mode: the calibrated angular rate, sensor frame [rad/s] (kept with the calibrated
  // readings), and the filter's running gyro bias estimate [rad/s] (after the calibration's).
  std::vector<double> gyr_x_rps, gyr_y_rps, gyr_z_rps;
  std::vector<double> gyro_bias_x_rps, gyro_bias_y_rps, gyro_bias_z_rps;
  // Fusion mode: the gyro calibration applied (estimated from the still periods, or given).
  std::optional<fusion::GyroCalibrationReport> gyro_calibration;

  std::vector<std::uint8_t> flags;  // SampleFlag bits, one per sample (always present)

  std::optional<StaticInterval> static_interval;       // dynamic mode
  std::vector<analysis::StaticPeriod> static_periods;  // when detected
  std::vector<analysis::ZuptSegment> zupt_segments;    // dynamic with ZUPT

  earth::EarthReferences references;           // what --site/--gravity/--inclination gave
  attitude::AttitudeReferences attitude_references;  // Gt and Ht (this sensor's polarity)
  ProcessingSummary summary;
  // Sentences for the user: calibration (no vcc channel, ...), unusable samples, an
  // unconstrained motion, a static interval that was not still, an irregular time base.
  std::vector<std::string> warnings;

  std::size_t size() const { return time.size(); }
};

}  // namespace geste::pipeline
