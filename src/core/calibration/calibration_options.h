#pragma once
// What a calibration run is asked to do (docs/calibration.md explains every choice): the
// method, the sensors, the reference norms, how quasi-static samples are chosen and outliers
// rejected, the robust loss, the extremum method's low-pass and the thresholds of the verdict.
// Every field has its unit and a default; the defaults are the report's setup (9.81 m/s², unit
// field, Butterworth order 5 at 2 Hz) plus the thresholds measured on simulated tumbles.

#include <optional>
#include <string>
#include <string_view>

#include "core/common/math_types.h"
#include "core/common/progress.h"
#include "core/model/calibration.h"
#include "core/model/sensor_profile.h"

namespace geste::calib {

// The fit of a run, one of the methods a calibration file records (core/model/calibration.h):
//   kExtremum   Eq. 4–5: extreme voltages per channel (report §4.a)
//   kEllipsoid  Eq. 6–7: axis-aligned ellipsoid, linear start + robust Ceres refinement
//   kFull       3×3 K + bias (scale, cross-axis, soft iron), robust Ceres fit
// (kTruth is the simulator's, not a fit: isValid refuses it.)
using Method = CalibrationMethod;
// The model's toString(Method), toString(SensorKind), ... named from here too
// (calib::toString(method)), beside this module's own overloads.
using geste::toString;
// A fit's name: "extremum" | "ellipsoid" | "full"; nullopt otherwise (also for "truth").
std::optional<Method> parseMethod(std::string_view text);

// Which sensors to calibrate (--sensor accel|mag|both).
struct SensorSelection {
  bool accelerometer = true;
  bool magnetometer = true;
  // "accel" | "mag" | "both"; nullopt otherwise.
  static std::optional<SensorSelection> parse(std::string_view text);
};

// Quasi-static selection (accelerometer) and field outlier rejection (magnetometer). Both work
// on the norm of the vector under a preliminary fit, which is blind to rotation: turning the
// sensor is what a calibration is made of, so only changes of |A| or |H| mark a sample.
struct SelectionOptions {
  // Sliding window of the local-variance test (std of the norm inside it) [s].
  double window_s = 0.5;
  // A window is "moving" when its std of |A| exceeds this many times the session's median
  // window std (the session's own noise + tremor level) ...
  double motion_std_factor = 4.0;
  // ... clamped to [min, max] × the reference norm, so a session shaken all along is still
  // caught and a noise-free one does not reject its own rounding [-].
  double motion_std_min_fraction = 0.002;
  double motion_std_max_fraction = 0.02;
  // | |A| − g | / g of the low-passed norm above this: a sustained parasitic acceleration [-].
  double accel_norm_tolerance = 0.02;
  // | |H| − 1 | of the low-passed norm above this: a magnetic disturbance (metal nearby) [-].
  double field_norm_tolerance = 0.04;
  // Low-pass of the norm for the two deviation tests (zero-phase Butterworth order 2) [Hz].
  double norm_lowpass_hz = 2.0;
  // Every rejected stretch is widened by this on both sides (the filter's and the window's
  // reach, and the hand's settling) [s].
  double guard_s = 0.25;
  // Select → refit rounds after the preliminary fit (the second round selects with a better
  // calibration) [-].
  int rounds = 2;

  bool isValid(std::string* why) const;
};

enum class LossKind { kNone, kHuber, kCauchy };
std::string_view toString(LossKind loss);

struct RobustOptions {
  // Cauchy is redescending: a sample 30σ off (a magnetic disturbance, a bump) weighs ~1/100 of
  // an inlier, where Huber would still give it a constant pull.
  LossKind loss = LossKind::kCauchy;
  // Scale of the loss in robust residual sigmas (1.4826 × MAD of the linear start). At 3σ the
  // Cauchy loss keeps ≈ 97 % of the least-squares efficiency on clean Gaussian data [-].
  double scale_sigmas = 3.0;
  int max_iterations = 100;  // Ceres Levenberg-Marquardt iterations [-]
  // Samples beyond this many sigmas are left out of the covariance (it is computed without the
  // loss, on the inliers, so that σ means what it says for Gaussian noise) [-].
  double covariance_inlier_sigmas = 5.0;

  bool isValid(std::string* why) const;
};

// The extremum method's low-pass (report §4.a: "pour supprimer les micro-accélérations").
struct ExtremumOptions {
  int order = 5;                   // Butterworth order, 1..10
  double cutoff_hz = 2.0;          // zero-phase low-pass cut-off [Hz]
  bool filter_accelerometer = true;  // the report's method
  // The report does not filter the magnetometer; the same filter removes the noise that
  // otherwise pushes every maximum out by ~4σ (≈ 0.5 % of S): beyond the report, on by default.
  bool filter_magnetometer = true;

  bool isValid(std::string* why) const;
};

// Coverage and the verdict's thresholds.
struct QualityOptions {
  // Subdivisions of the icosahedron: 0 → 20 cells, 1 → 80 (≈ 26° across), 2 → 320 [-].
  int icosahedron_subdivisions = 1;
  // A cell counts as covered when it holds at least this long of used samples [s].
  double min_cell_time_s = 0.05;
  double good_coverage = 0.85;    // covered fraction for "good" [-]
  double usable_coverage = 0.60;  // below this: refuse [-]
  // Norm residual RMS after the fit, % of the reference norm.
  double good_residual_percent = 0.5;
  double usable_residual_percent = 2.0;
  // Condition number of the column-scaled Jacobian at the solution [-].
  double good_condition = 30.0;
  double usable_condition = 300.0;
  // Fraction of the samples rejected (motion, norm, disturbance) for "good" / refuse [-].
  double good_rejected_fraction = 0.05;
  double usable_rejected_fraction = 0.40;
  // Magnetometer samples rejected as disturbed above this fraction: refused, "metal nearby" [-].
  double metal_rejected_fraction = 0.15;
  // Relative change of the field while the accelerometer shows the sensor still, above which
  // the session is refused as disturbed (a still sensor cannot see its field change) [-].
  double metal_still_change = 0.08;
  // "Still": the RMS over the axes of the accelerometer's per-axis std in the selection window
  // below this fraction of g (hand tremor: ≈ 0.005), for at least still_min_s [-], [s].
  double still_std_fraction = 0.015;
  double still_min_s = 1.0;
  // Angle between gravity and field off the site's 90° − inclination by more than this:
  // usable only (wrong site, or metal) [deg].
  double dip_tolerance_deg = 2.0;
  std::size_t min_samples = 200;  // fewer used samples: refuse [-]

  bool isValid(std::string* why) const;
};

struct CalibrationOptions {
  Method method = Method::kEllipsoid;
  SensorSelection sensors;
  double gravity_mps2 = kSeedGravity_mps2;  // |A| the accelerometer fit aims at [m/s²]
  double field_norm = 1.0;                  // |H| the magnetometer fit aims at [field unit]
  // Magnetic inclination of the site [deg]: the expected angle between gravity and field
  // (dip check) and the field direction named in the guidance.
  double inclination_deg = kSeedInclination_deg;
  // How channels are read: ratiometric (Eq. 3, Vcc per sample or nominal) or physical, and the
  // field's polarity (for the guidance words).
  SensorProfile profile = SensorProfile::medallion();
  // Nominal sensitivity of the field channels [field unit per (V/Vcc)]: only the still-sensor
  // metal check uses it, and only when the field fit is degenerate (docs/calibration.md). The
  // default is the report's mean (docs/method.md §4); nullopt for a sensor without a known scale.
  std::optional<Vec3> nominal_field_S = Vec3(6.2254, 6.2128, 5.9850);
  SelectionOptions selection;
  RobustOptions robust;
  ExtremumOptions extremum;
  QualityOptions quality;
  ProgressCallback progress;  // fraction done; false cancels

  bool isValid(std::string* why) const;
};

}  // namespace geste::calib
