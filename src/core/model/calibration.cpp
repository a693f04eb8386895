#include "core/model/calibration.h"

#include "core/common/enum_words.h"

namespace geste {

std::string_view toString(SensorKind kind) {
  return kind == SensorKind::kAccelerometer ? "accelerometer" : "magnetometer";
}

namespace {
constexpr EnumWord<CalibrationMethod> kMethodWords[] = {
    {CalibrationMethod::kExtremum, "extremum"},
    {CalibrationMethod::kEllipsoid, "ellipsoid"},
    {CalibrationMethod::kFull, "full"},
    {CalibrationMethod::kTruth, "truth"}};
}  // namespace

std::string_view toString(CalibrationMethod method) { return wordOf(kMethodWords, method); }

std::optional<CalibrationMethod> parseCalibrationMethod(std::string_view word) {
  return valueOf(kMethodWords, word);
}

std::string methodWord(const SensorCalibration& sensor) {
  return sensor.method ? std::string(toString(*sensor.method)) : sensor.other_method;
}

}  // namespace geste
