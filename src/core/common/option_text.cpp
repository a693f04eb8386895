#include "core/common/option_text.h"

#include <algorithm>

#include "core/common/enum_words.h"

namespace geste {
namespace {

constexpr EnumWord<Option> kOptionKeys[] = {
    {Option::kRateHz, "rate_hz"},          {Option::kColumns, "columns"},
    {Option::kSite, "site"},               {Option::kGravity, "gravity_mps2"},
    {Option::kInclination, "inclination_deg"}, {Option::kCalibration, "calibration"},
    {Option::kLowpass, "lowpass_hz"},      {Option::kPrefilter, "prefilter_hz"},
    {Option::kStaticUntil, "static_until_s"}, {Option::kSensors, "sensors"},
    {Option::kGyrUnit, "gyr_unit"},        {Option::kAcceleration, "acceleration"},
    {Option::kGyroBias, "gyro_bias"},      {Option::kMass, "mass_kg"},
    {Option::kSkipBadRows, "skip_bad_rows"}};

// The placeholder starting at text[open] ('{'): its mention and its length, or nullopt when
// the brace opens no known option's field.
std::optional<std::pair<OptionMention, std::size_t>> placeholderAt(std::string_view text,
                                                                   std::size_t open) {
  const std::size_t close = text.find('}', open + 1);
  if (close == std::string_view::npos) return std::nullopt;
  const std::string_view inside = text.substr(open + 1, close - open - 1);
  const std::size_t end_of_key = inside.find_first_of(" =");
  const auto option = optionFromKey(inside.substr(0, end_of_key));
  if (!option) return std::nullopt;
  OptionMention mention;
  mention.option = *option;
  if (end_of_key != std::string_view::npos) {
    const std::string_view rest = inside.substr(end_of_key + 1);
    (inside[end_of_key] == '=' ? mention.value : mention.syntax) = rest;
  }
  return std::pair(mention, close - open + 1);
}

// Calls found(mention) for every placeholder and kept(piece) for the text between them.
template <typename Found, typename Kept>
void scan(std::string_view text, Found found, Kept kept) {
  std::size_t from = 0;
  std::size_t at = text.find('{');
  while (at != std::string_view::npos) {
    if (const auto p = placeholderAt(text, at)) {
      kept(text.substr(from, at - from));
      found(p->first);
      from = at + p->second;
      at = text.find('{', from);
    } else {
      at = text.find('{', at + 1);
    }
  }
  kept(text.substr(from));
}

}  // namespace

std::string_view optionKey(Option option) { return wordOf(kOptionKeys, option); }

std::optional<Option> optionFromKey(std::string_view key) { return valueOf(kOptionKeys, key); }

std::string renderOptions(std::string_view text, const OptionWords& words) {
  std::string out;
  out.reserve(text.size());
  scan(text, [&](const OptionMention& m) { out += words(m); },
       [&](std::string_view piece) { out += piece; });
  return out;
}

std::string neutralOptionWords(const OptionMention& mention) {
  std::string_view name;
  switch (mention.option) {
    case Option::kRateHz: name = "the sample rate"; break;
    case Option::kColumns: name = "the column roles"; break;
    case Option::kSite: name = "the site"; break;
    case Option::kGravity: name = "the gravity"; break;
    case Option::kInclination: name = "the magnetic inclination"; break;
    case Option::kCalibration: name = "the calibration"; break;
    case Option::kLowpass: name = "the low-pass cut-off"; break;
    case Option::kPrefilter: name = "the pre-filter cut-off"; break;
    case Option::kStaticUntil: name = "the end of the static interval"; break;
    case Option::kSensors:
      // "both sensors" reads where "the sensors to calibrate (both)" would not.
      if (!mention.value.empty()) return std::string(mention.value) + " sensors";
      name = "the sensors to calibrate";
      break;
    case Option::kGyrUnit: name = "the gyroscope's unit"; break;
    case Option::kAcceleration: name = "the earth-frame acceleration columns"; break;
    case Option::kGyroBias: name = "the gyroscope bias columns"; break;
    case Option::kMass: name = "the lifted mass"; break;
    case Option::kSkipBadRows: name = "the option to skip damaged rows"; break;
  }
  if (mention.value.empty()) return std::string(name);
  return std::string(name) + " (" + std::string(mention.value) + ")";
}

std::string renderNeutral(std::string_view text) { return renderOptions(text, neutralOptionWords); }

std::vector<Option> optionsNamed(std::string_view text) {
  std::vector<Option> out;
  scan(
      text,
      [&](const OptionMention& m) {
        if (std::find(out.begin(), out.end(), m.option) == out.end()) out.push_back(m.option);
      },
      [](std::string_view) {});
  return out;
}

}  // namespace geste
