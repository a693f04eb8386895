#pragma once
// Core texts that name an option a user sets (Error::message, the `why` of an isValid, a
// session's or a run's warnings) name it by its options-struct field in braces, so that each
// door says it in its own words: the CLI its flag (src/cli/option_flags.h: "--rate"), the
// workbench its widget (ui/models/option_words.h: "the sample rate (File > Import…)").
//
//   {rate_hz}          the option alone
//   {rate_hz HZ}       the option and what a command line types after it: the CLI writes
//                      "--rate HZ", the other doors only their words for the option
//   {rate_hz=100 Hz}   the option and the value it was given: the CLI writes "--rate 100 Hz",
//                      the other doors their words with the value
//
// A text is written so that it reads as one sentence whichever words replace a placeholder
// (a noun phrase: "give the sample rate with {rate_hz HZ}"). The core writing a door's words
// (the CLI's flags) was rejected: the workbench then told its users to type --rate. A brace
// that does not open a known option's field is text like any other, so a quoted file line
// holding "{x}" stays as it is.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace geste {

enum class Option : std::uint8_t {
  kRateHz,          // io::ReadOptions::rate_hz
  kColumns,         // io::ReadOptions::columns
  kSite,            // earth::EarthReferenceOptions::site
  kGravity,         // earth::EarthReferenceOptions::gravity_mps2
  kInclination,     // earth::EarthReferenceOptions::inclination_deg
  kCalibration,     // pipeline::ProcessingOptions::calibration
  kLowpass,         // pipeline::FilterOptions::lowpass_hz
  kPrefilter,       // pipeline::FilterOptions::prefilter_hz
  kStaticUntil,     // pipeline::DynamicOptions::static_until_s
  kSensors,         // calib::CalibrationOptions::sensors
  kGyrUnit,         // fusion::ImuFromSessionOptions::gyr_unit
  kAcceleration,    // pipeline::ExportOptions::acceleration
  kGyroBias,        // pipeline::ExportOptions::gyro_bias
  kMass,            // protocols::LiftingOptions::mass_kg
  kSkipBadRows,     // io::ReadOptions::skip_bad_rows
};
inline constexpr Option kAllOptions[] = {
    Option::kRateHz,      Option::kColumns, Option::kSite,      Option::kGravity,
    Option::kInclination, Option::kCalibration, Option::kLowpass, Option::kPrefilter,
    Option::kStaticUntil, Option::kSensors, Option::kGyrUnit, Option::kAcceleration,
    Option::kGyroBias, Option::kMass, Option::kSkipBadRows};

// The field's name as a placeholder writes it: "rate_hz", "columns", "site", "gravity_mps2",
// "inclination_deg", "calibration", "lowpass_hz", "prefilter_hz", "static_until_s", "sensors",
// "gyr_unit", "acceleration", "gyro_bias", "mass_kg", "skip_bad_rows".
std::string_view optionKey(Option option);
std::optional<Option> optionFromKey(std::string_view key);

// One placeholder of a text, as a door's words see it.
struct OptionMention {
  Option option = Option::kRateHz;
  std::string_view syntax;  // "HZ" of {rate_hz HZ}; empty otherwise
  std::string_view value;   // "100 Hz" of {rate_hz=100 Hz}; empty otherwise
};

// A door's words for one placeholder.
using OptionWords = std::function<std::string(const OptionMention& mention)>;

// `text` with every placeholder replaced by words(mention); the rest as it is.
std::string renderOptions(std::string_view text, const OptionWords& words);

// Words that belong to no door ("the sample rate", "the end of the static interval (0.5 s)"):
// what Error::toString() without a door, a log or a test shows.
std::string neutralOptionWords(const OptionMention& mention);
std::string renderNeutral(std::string_view text);

// The options a text names, each once, in the order of their first placeholder.
std::vector<Option> optionsNamed(std::string_view text);

}  // namespace geste
