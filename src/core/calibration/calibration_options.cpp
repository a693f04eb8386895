#include "core/calibration/calibration_options.h"

#include <cmath>

#include "core/dsp/butterworth.h"
#include "core/common/validity.h"

namespace geste::calib {

std::optional<Method> parseMethod(std::string_view text) {
  const auto m = parseCalibrationMethod(text);
  if (m == Method::kTruth) return std::nullopt;
  return m;
}

std::string_view toString(LossKind loss) {
  switch (loss) {
    case LossKind::kNone: return "none";
    case LossKind::kHuber: return "huber";
    case LossKind::kCauchy: return "cauchy";
  }
  return "?";
}

std::optional<SensorSelection> SensorSelection::parse(std::string_view text) {
  if (text == "accel") return SensorSelection{true, false};
  if (text == "mag") return SensorSelection{false, true};
  if (text == "both") return SensorSelection{true, true};
  return std::nullopt;
}

bool SelectionOptions::isValid(std::string* why) const {
  if (!isPositiveFinite(window_s)) return fail(why, "selection window must be positive");
  if (!isPositiveFinite(motion_std_factor)) return fail(why, "motion std factor must be positive");
  if (!isPositiveFinite(motion_std_min_fraction) || !isPositiveFinite(motion_std_max_fraction) ||
      motion_std_min_fraction > motion_std_max_fraction) {
    return fail(why, "motion std bounds must be positive, min <= max");
  }
  if (!isPositiveFinite(accel_norm_tolerance) || !isPositiveFinite(field_norm_tolerance)) {
    return fail(why, "norm tolerances must be positive");
  }
  if (!isPositiveFinite(norm_lowpass_hz)) return fail(why, "norm low-pass must be positive");
  if (!isNonNegativeFinite(guard_s)) return fail(why, "guard time must be non-negative");
  if (rounds < 0 || rounds > 10) return fail(why, "selection rounds must be in [0, 10]");
  return true;
}

bool RobustOptions::isValid(std::string* why) const {
  if (!isPositiveFinite(scale_sigmas)) return fail(why, "robust loss scale must be positive");
  if (max_iterations < 1 || max_iterations > 10000) {
    return fail(why, "max iterations must be in [1, 10000]");
  }
  if (!isPositiveFinite(covariance_inlier_sigmas)) {
    return fail(why, "covariance inlier bound must be positive");
  }
  return true;
}

bool ExtremumOptions::isValid(std::string* why) const {
  if (order < dsp::kMinButterworthOrder || order > dsp::kMaxButterworthOrder) {
    return fail(why, "extremum low-pass order must be in [1, 10]");
  }
  if (!isPositiveFinite(cutoff_hz)) return fail(why, "extremum low-pass cut-off must be positive");
  return true;
}

bool QualityOptions::isValid(std::string* why) const {
  if (icosahedron_subdivisions < 0 || icosahedron_subdivisions > 4) {
    return fail(why, "icosahedron subdivisions must be in [0, 4]");
  }
  if (!isNonNegativeFinite(min_cell_time_s)) return fail(why, "minimum cell time must be non-negative");
  if (!isFraction(good_coverage) || !isFraction(usable_coverage) || usable_coverage > good_coverage) {
    return fail(why, "coverage thresholds must be fractions, usable <= good");
  }
  if (!isPositiveFinite(good_residual_percent) || good_residual_percent > usable_residual_percent) {
    return fail(why, "residual thresholds must be positive, good <= usable");
  }
  if (!isPositiveFinite(good_condition) || good_condition > usable_condition) {
    return fail(why, "condition thresholds must be positive, good <= usable");
  }
  if (!isFraction(good_rejected_fraction) || !isFraction(usable_rejected_fraction) ||
      good_rejected_fraction > usable_rejected_fraction) {
    return fail(why, "rejected-fraction thresholds must be fractions, good <= usable");
  }
  if (!isFraction(metal_rejected_fraction) || !isPositiveFinite(metal_still_change)) {
    return fail(why, "metal thresholds must be positive fractions");
  }
  if (!isPositiveFinite(still_std_fraction) || !isPositiveFinite(still_min_s)) {
    return fail(why, "still thresholds must be positive");
  }
  if (!isPositiveFinite(dip_tolerance_deg)) return fail(why, "dip tolerance must be positive");
  if (min_samples < 10) return fail(why, "at least 10 samples must be required");
  return true;
}

bool CalibrationOptions::isValid(std::string* why) const {
  if (method == Method::kTruth) {
    return fail(why, "\"truth\" is the simulator's method, not a fit (choose extremum, "
                     "ellipsoid or full)");
  }
  if (!sensors.accelerometer && !sensors.magnetometer) {
    return fail(why, "no sensor to calibrate (choose accel, mag or both)");
  }
  if (!isPositiveFinite(gravity_mps2)) return fail(why, "gravity must be a positive number of m/s²");
  if (!isPositiveFinite(field_norm)) return fail(why, "field norm must be positive");
  if (!std::isfinite(inclination_deg) || std::abs(inclination_deg) > 90.0) {
    return fail(why, "inclination must be in [-90, 90] degrees");
  }
  if (nominal_field_S && (!nominal_field_S->allFinite() || (nominal_field_S->array() <= 0).any())) {
    return fail(why, "nominal field sensitivity must be positive");
  }
  if (!isPositiveFinite(profile.nominal_vcc_V)) return fail(why, "nominal vcc must be positive");
  return selection.isValid(why) && robust.isValid(why) && extremum.isValid(why) &&
         quality.isValid(why);
}

}  // namespace geste::calib
