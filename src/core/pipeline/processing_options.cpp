#include "core/pipeline/processing_options.h"

#include <cmath>

#include "core/dsp/butterworth.h"
#include "core/common/validity.h"

namespace geste::pipeline {
namespace {

bool prefixed(std::string* why, const char* prefix, bool ok, const std::string& reason) {
  if (ok) return true;
  return fail(why, std::string(prefix) + reason);
}

}  // namespace

std::string_view modeName(Mode mode) {
  switch (mode) {
    case Mode::kStatic: return "static";
    case Mode::kDynamic: return "dynamic";
    case Mode::kFusion: return "fusion";
  }
  return "static";
}

std::string_view gyroCalibrationModeName(GyroCalibrationMode mode) {
  switch (mode) {
    case GyroCalibrationMode::kNone: return "none";
    case GyroCalibrationMode::kBias: return "bias";
    case GyroCalibrationMode::kFull: return "full";
  }
  return "bias";
}

bool FusionModeOptions::isValid(std::string* why) const {
  std::string reason;
  if (!filter.isValid(&reason)) return fail(why, "fusion: " + reason);
  if (!units.isValid(&reason)) return fail(why, "fusion: " + reason);
  if (gyro_calibration_values && !gyro_calibration_values->isValid(&reason)) {
    return fail(why, "fusion: " + reason);
  }
  if (!(std::isfinite(zupt_min_still_s) && zupt_min_still_s > 0.0)) {
    return fail(why, "fusion: the shortest still period for the ZUPT must be > 0 s");
  }
  return true;
}

bool FilterOptions::isValid(std::string* why) const {
  if (!std::isfinite(lowpass_hz) || lowpass_hz < 0.0) {
    return fail(why, "the low-pass cut-off must be a finite number >= 0 Hz (0 = off)");
  }
  if (!std::isfinite(prefilter_hz) || prefilter_hz < 0.0) {
    return fail(why, "the prefilter cut-off must be a finite number >= 0 Hz (0 = off)");
  }
  if (order < dsp::kMinButterworthOrder || order > dsp::kMaxButterworthOrder) {
    return fail(why, "the Butterworth order must be 1..10, found " + std::to_string(order));
  }
  return true;
}

bool DynamicOptions::isValid(std::string* why) const {
  if (static_until_s && !std::isfinite(*static_until_s)) {
    return fail(why, "the end of the static interval must be a finite time [s]");
  }
  if (!std::isfinite(min_static_s) || min_static_s <= 0.0) {
    return fail(why, "the shortest static interval must be a finite duration > 0 s");
  }
  if (!(min_field_projection > 0.0 && min_field_projection < 1.0)) {
    return fail(why, "the smallest field projection must be in (0, 1)");
  }
  if (!(constraint_threshold > 0.0)) {  // +inf allowed: check off
    return fail(why, "the constraint threshold must be > 0 (field unit)");
  }
  if (!std::isfinite(constraint_window_s) || constraint_window_s < 0.0) {
    return fail(why, "the constraint window must be a finite duration >= 0 s");
  }
  return true;
}

bool ProcessingOptions::isValid(std::string* why) const {
  std::string reason;
  if (profile.ratiometric && !calibration) {
    return fail(why, "the " + profile.name +
                         " profile's channels are voltages: a calibration is needed "
                         "({calibration CALIBRATION.json}, made by geste calibrate)");
  }
  if (!prefixed(why, "", apply.isValid(&reason), reason)) return false;
  if (!prefixed(why, "", noise.isValid(&reason), reason)) return false;
  if (!prefixed(why, "dynamic mode: ", dynamic.isValid(&reason), reason)) return false;
  if (!prefixed(why, "", fusion.isValid(&reason), reason)) return false;
  if (!prefixed(why, "", earth.isValid(&reason), reason)) return false;
  if (north == earth::NorthReference::kTrue && !earth.site) {
    return fail(why, "yaw from true north needs the site ({site LAT,LON[,ALT_M[,DATE]]}) "
                     "for the declination");
  }
  if (!prefixed(why, "", filter.isValid(&reason), reason)) return false;
  if (threads < 0) return fail(why, "threads must be 0 (one per core) or a positive count");
  if (mass_kg && (!std::isfinite(*mass_kg) || *mass_kg <= 0.0)) {
    return fail(why, "the mass must be a finite number > 0 kg");
  }
  if (!prefixed(why, "", kinematics.isValid(&reason), reason)) return false;
  if (!prefixed(why, "still periods: ", static_periods.isValid(&reason), reason)) return false;
  if (!prefixed(why, "", confidence.isValid(&reason), reason)) return false;
  return true;
}

}  // namespace geste::pipeline
