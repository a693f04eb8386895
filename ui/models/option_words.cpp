#include "ui/models/option_words.h"

namespace geste::app {

QString WorkbenchWords::name(Option option) {
  switch (option) {
    case Option::kRateHz: return tr("the sample rate (File > Import…)");
    case Option::kColumns: return tr("the column roles (File > Import…)");
    case Option::kSite: return tr("the site fields of the Processing panel");
    case Option::kGravity: return tr("the gravity field of the Processing panel");
    case Option::kInclination: return tr("the inclination field of the Processing panel");
    case Option::kCalibration: return tr("the calibration of the Processing panel");
    case Option::kLowpass: return tr("the results' low-pass cut-off of the Processing panel");
    case Option::kPrefilter: return tr("the readings' low-pass cut-off of the Processing panel");
    case Option::kStaticUntil:
      return tr("the end of the still interval (“From the start until”, Processing panel)");
    case Option::kSensors: return tr("the sensors to calibrate (Calibration, Compute…)");
    case Option::kGyrUnit: return tr("the gyroscope's unit (File > Import…)");
    case Option::kAcceleration: return tr("the earth-frame acceleration columns (File > Export)");
    case Option::kGyroBias: return tr("the gyroscope bias columns (File > Export)");
    case Option::kMass: return tr("the lifted mass");
    case Option::kSkipBadRows: return tr("“Skip damaged rows” (File > Open)");
  }
  return {};
}

QString WorkbenchWords::withValue(Option option, const QString& value) {
  switch (option) {
    case Option::kRateHz: return tr("the sample rate of %1 (File > Import…)").arg(value);
    case Option::kStaticUntil: return tr("the still interval ending at %1").arg(value);
    case Option::kSensors:
      // The core's only value is the CLI's word "both"; other values are shown as they are.
      return value == QLatin1String("both") ? tr("both sensors") : tr("%1 sensors").arg(value);
    default: return tr("%1 (%2)").arg(name(option), value);
  }
}

QString WorkbenchWords::words(const OptionMention& mention) {
  if (mention.value.empty()) return name(mention.option);
  return withValue(mention.option, QString::fromUtf8(mention.value.data(),
                                                     static_cast<qsizetype>(mention.value.size())));
}

QString WorkbenchWords::render(std::string_view core_text) {
  return QString::fromStdString(renderOptions(
      core_text, [](const OptionMention& m) { return words(m).toStdString(); }));
}

QString WorkbenchWords::render(const Error& error) {
  return QString::fromStdString(
      error.toString([](const OptionMention& m) { return words(m).toStdString(); }));
}

QString WorkbenchWords::message(const Error& error) { return render(error.message); }

std::optional<Option> WorkbenchWords::settingOf(const Error& error) {
  if (error.fixed_by) return error.fixed_by;
  const std::vector<Option> named = error.options();
  if (named.empty()) return std::nullopt;
  return named.front();
}

}  // namespace geste::app
