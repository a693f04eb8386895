#include "cli/option_flags.h"

namespace geste::cli {

std::string_view optionFlag(Option option) {
  switch (option) {
    case Option::kRateHz: return "--rate";
    case Option::kColumns: return "--columns";
    case Option::kSite: return "--site";
    case Option::kGravity: return "--gravity";
    case Option::kInclination: return "--inclination";
    case Option::kCalibration: return "--calibration";
    case Option::kLowpass: return "--lowpass";
    case Option::kPrefilter: return "--prefilter";
    case Option::kStaticUntil: return "--static-until";
    case Option::kSensors: return "--sensor";
    case Option::kGyrUnit: return "--gyr-unit";
    case Option::kAcceleration: return "--with-acceleration";
    case Option::kGyroBias: return "--with-bias";
    case Option::kMass: return "--mass";
    case Option::kSkipBadRows: return "--skip-bad-rows";
  }
  return "";
}

std::string flagWords(const OptionMention& mention) {
  std::string out(optionFlag(mention.option));
  const std::string_view argument = !mention.value.empty() ? mention.value : mention.syntax;
  if (!argument.empty()) out += ' ' + std::string(argument);
  return out;
}

std::string cliText(std::string_view core_text) { return renderOptions(core_text, flagWords); }

std::string cliText(const Error& error) { return error.toString(flagWords); }

std::vector<std::string> cliTexts(const std::vector<std::string>& core_texts) {
  std::vector<std::string> out;
  out.reserve(core_texts.size());
  for (const std::string& text : core_texts) out.push_back(cliText(text));
  return out;
}

}  // namespace geste::cli
