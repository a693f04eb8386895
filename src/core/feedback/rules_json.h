#pragma once
// Rule sets as JSON ("geste-feedback-rules", version 1; docs/feedback.md has the format with
// an example): one file per rule set, in a project or as a named preset. Reading checks
// every key and says where a bad one is ("rules[1].when[0].test: expected one of above,
// below, ..., found \"over\""); unknown keys are refused too, since a misspelt "hold_s" that
// was silently ignored would make a rule fire at once.

#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/feedback/rules.h"

namespace geste::feedback {

std::string ruleSetToJson(const RuleSet& rules);  // pretty-printed, ends with a newline
// `source` names the text in errors (a file path, "preset archery-smooth-draw").
Result<RuleSet> ruleSetFromJson(std::string_view text, const std::string& source = "rules");

Result<RuleSet> readRuleSetFile(const std::string& path);
Status writeRuleSetFile(const std::string& path, const RuleSet& rules);  // atomically

// The presets that ship with Geste (docs/feedback.md describes each).
const std::vector<std::string>& builtinPresetNames();
Result<RuleSet> builtinPreset(const std::string& name);

// A user's presets: DIR/NAME.json. The name must be a plain file name ([A-Za-z0-9._-]).
Status savePreset(const std::string& directory, const RuleSet& rules);
Result<RuleSet> loadPreset(const std::string& directory, const std::string& name);
std::vector<std::string> listPresets(const std::string& directory);  // sorted names

}  // namespace geste::feedback
