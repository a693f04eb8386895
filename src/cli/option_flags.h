#pragma once
// The command line's words for the options that core texts name (core/common/option_text.h):
// its flags, in one table, so an error or a warning says "--rate" where the workbench says
// "the sample rate (File > Import…)". Every text the core hands over (errors, warnings, in
// text or in JSON) goes through cliText() on its way out.

#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/common/option_text.h"

namespace geste::cli {

// "--rate", "--columns", "--site", ... : the flag that sets the option.
std::string_view optionFlag(Option option);

// "--rate", "--rate HZ" ({rate_hz HZ}), "--rate 100 Hz" ({rate_hz=100 Hz}).
std::string flagWords(const OptionMention& mention);

// A core text, an error ("FILE:LINE:COLUMN: message") and a list of texts in the CLI's words.
std::string cliText(std::string_view core_text);
std::string cliText(const Error& error);
std::vector<std::string> cliTexts(const std::vector<std::string>& core_texts);

}  // namespace geste::cli
