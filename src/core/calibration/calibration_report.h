#pragma once
// What a calibration run returns: the calibration itself (what the file holds) and, per sensor,
// everything needed to judge it — uncertainties, residuals, coverage, counts — with a verdict
// and its reasons in words an operator can act on.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/alignment.h"
#include "core/calibration/calibration_options.h"
#include "core/calibration/coverage.h"
#include "core/calibration/cramer_rao.h"
#include "core/calibration/extremum.h"
#include "core/calibration/robust_fit.h"
#include "core/calibration/sample_selection.h"
#include "core/model/calibration.h"

namespace geste::calib {

enum class Verdict { kGood, kUsable, kRefuse };
std::string_view toString(Verdict verdict);  // "good" | "usable" | "refuse"
inline Verdict worst(Verdict a, Verdict b) { return a > b ? a : b; }

struct SampleCounts {
  std::size_t total = 0;
  std::size_t used = 0;
  std::size_t rejected_motion = 0;  // accelerometer: local variance (shaking, bumps)
  std::size_t rejected_norm = 0;    // accelerometer: parasitic acceleration; field: disturbed
  double rejectedFraction() const {
    return total == 0 ? 0.0 : 1.0 - static_cast<double>(used) / static_cast<double>(total);
  }
};

// RMS of (|A| − R) / R, in % of the reference norm.
struct NormResiduals {
  double before_percent = 0.0;  // the linear start on every sample (a plain Eq. 6–7 regression)
  double after_percent = 0.0;   // the final calibration on the used samples
  double all_samples_percent = 0.0;  // the final calibration on every sample
  double max_abs_percent = 0.0;  // largest |deviation| among the used samples
  double all_max_abs_percent = 0.0;  // largest |deviation| among every sample
};

// One reason a calibration is not good, as data: the door words it (the CLI prints `reasons`,
// the workbench translates these), so its numbers are not parsed back out of an English text.
enum class FindingKind : std::uint8_t {
  kFewSamples,             // count: samples used, limit: samples needed
  kCoverage,               // value, limit: % of the directions seen, needed (good or usable)
  kResidual,               // value, limit: % RMS of the norm after calibration, allowed
  kCondition,              // value, limit: condition number, allowed
  kSingular,               // the fit's parameters are not determined by the data
  kUnstableFieldNorm,      // value: % of the samples off the earth's field
  kRejected,               // value: % rejected; motion, acceleration: % of each (accelerometer)
  kFieldChangedWhileStill, // value: % change of |H|; from_s, to_s: the still stretch [s]
  kDipAngle,               // value: the gravity–field angle seen, limit: the site's [deg]
};
struct Finding {
  FindingKind kind = FindingKind::kFewSamples;
  Verdict level = Verdict::kUsable;  // what it makes of the verdict
  double value = 0.0;
  double limit = 0.0;
  double motion = 0.0;        // kRejected (accelerometer): % rejected as moving
  double acceleration = 0.0;  // kRejected (accelerometer): % rejected for |A| off g
  double from_s = 0.0;
  double to_s = 0.0;
  std::size_t count = 0;
};

struct SensorReport {
  SensorKind kind = SensorKind::kAccelerometer;
  Method method = Method::kEllipsoid;
  SensorCalibration calibration;  // model, eq3, reference_norm, method (extras: report_json.h)
  ModelForm form = ModelForm::kAxisAligned;
  // Covariance of the fitted parameters (parameter_names order); empty for the extremum method
  // (its error is a bias set by the tumble, not noise: no σ is claimed) or a singular fit.
  Eigen::MatrixXd covariance;
  std::vector<std::string> parameter_names;
  std::optional<Eq3Sigma> sigma_eq3;  // σ of O and S (axis-aligned fits)
  std::optional<Vec3> sigma_b;        // σ of b (full model)
  std::optional<Mat3> sigma_K;        // σ of each K entry (full model)
  double residual_sigma_ratio = 0.0;  // σ̂ of the normalised residual [V/Vcc]
  // Of the ellipsoid fit on the used samples (for the extremum method too: it says whether the
  // directions seen separate offset and scale).
  double condition_number = 0.0;
  SampleCounts counts;
  std::vector<SampleRun> rejected_runs;
  std::vector<std::uint8_t> use;  // per sample, 1 = used
  NormResiduals residuals;
  Coverage coverage;
  std::optional<ExtremumFit> extremum;
  Verdict verdict = Verdict::kGood;
  std::vector<std::string> reasons;  // why not good (empty when good), in English
  std::vector<Finding> findings;     // the same reasons as data, in the same order
};

// Checks that need both sensors.
struct CrossChecks {
  // Angle between gravity and field over the samples both sensors used [deg]: its median,
  // robust spread and the value the site gives (90° ∓ inclination, by polarity).
  std::optional<double> dip_angle_deg;
  std::optional<double> dip_spread_deg;
  double expected_dip_angle_deg = 0.0;
  // Largest relative change of |H| (low-passed) inside a stretch where the accelerometer is
  // still, and that stretch [s]; a still sensor cannot see its field change.
  std::optional<double> still_field_change;
  double still_change_start_s = 0.0;
  double still_change_end_s = 0.0;
  std::size_t still_runs = 0;
};

struct CalibrationReport {
  Calibration calibration;  // what the calibration file holds
  std::optional<SensorReport> accelerometer;
  std::optional<SensorReport> magnetometer;
  CrossChecks cross;
  std::optional<FrameAlignment> field_alignment;  // full model, both sensors
  Verdict verdict = Verdict::kGood;
  std::vector<std::string> reasons;  // every sensor's reasons, prefixed by the sensor
  std::size_t samples = 0;
  double rate_hz = 0.0;
  double start_s = 0.0;
  double duration_s = 0.0;
  bool vcc_measured = false;
  double vcc_mean_V = 0.0;
};

}  // namespace geste::calib
