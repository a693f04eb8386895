#include "core/model/calibration.h"

namespace geste {

std::string_view toString(SensorKind kind) {
  return kind == SensorKind::kAccelerometer ? "accelerometer" : "magnetometer";
}

std::string_view toString(CalibrationMethod method) {
  switch (method) {
    case CalibrationMethod::kExtremum: return "extremum";
    case CalibrationMethod::kEllipsoid: return "ellipsoid";
    case CalibrationMethod::kFull: return "full";
    case CalibrationMethod::kTruth: return "truth";
  }
  return "";
}

std::optional<CalibrationMethod> parseCalibrationMethod(std::string_view word) {
  for (CalibrationMethod m : {CalibrationMethod::kExtremum, CalibrationMethod::kEllipsoid,
                              CalibrationMethod::kFull, CalibrationMethod::kTruth}) {
    if (word == toString(m)) return m;
  }
  return std::nullopt;
}

std::string methodWord(const SensorCalibration& sensor) {
  return sensor.method ? std::string(toString(*sensor.method)) : sensor.other_method;
}

}  // namespace geste
