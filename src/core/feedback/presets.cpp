// The presets that ship with Geste, as the JSON a user would write (so every preset goes
// through the same reader as a user's file, and a test reads each one back).

#include <map>

#include "core/feedback/rules_json.h"

namespace geste::feedback {
namespace {

const std::map<std::string, std::string>& presets() {
  static const std::map<std::string, std::string> list = {
      {"archery-smooth-draw", R"({
  "format": "geste-feedback-rules", "version": 1,
  "name": "archery-smooth-draw",
  "description": "A low beep during the holding when the end of the draw was not smooth: let down and draw again. A marker at each release.",
  "front_end": {"protocol": "archery", "smoothness_window_s": 1.0, "still_confirm_s": 0.3},
  "rules": [
    {"name": "draw not smooth",
     "when": [{"quantity": "phase", "equals": "anchor"},
              {"quantity": "draw_jerk_rms_mps3", "test": "above", "threshold": 15}],
     "cooldown_s": 2,
     "actions": [{"type": "tone", "frequency_hz": 330, "duration_s": 0.4, "volume": 0.9},
                 {"type": "flash", "color": "#ff9500", "duration_s": 0.4},
                 {"type": "marker", "label": "draw not smooth"}]},
    {"name": "release",
     "when": [{"quantity": "phase", "equals": "release"}],
     "actions": [{"type": "marker", "label": "release"}]}
  ]
})"},
      {"lifting-velocity-loss", R"({
  "format": "geste-feedback-rules", "version": 1,
  "name": "lifting-velocity-loss",
  "description": "A click at each rep; a long tone when a rep's mean velocity has dropped 20 % below the set's best: end the set.",
  "front_end": {"protocol": "lifting"},
  "rules": [
    {"name": "rep",
     "when": [{"quantity": "rep_count", "test": "increases"}],
     "actions": [{"type": "marker", "label": "rep"}]},
    {"name": "next rep",
     "when": [{"quantity": "rep_count", "test": "above", "threshold": 0.5},
              {"quantity": "phase", "equals": "concentric"}],
     "actions": [{"type": "tone", "frequency_hz": 1000, "duration_s": 0.05, "volume": 0.6}]},
    {"name": "velocity loss 20 %",
     "when": [{"quantity": "rep_velocity_loss_pct", "test": "above", "threshold": 20}],
     "actions": [{"type": "tone", "frequency_hz": 660, "duration_s": 0.8, "volume": 1.0},
                 {"type": "flash", "color": "#ff3b30", "duration_s": 0.8},
                 {"type": "marker", "label": "velocity loss 20 %"}]}
  ]
})"},
      {"lifting-velocity-sonify", R"({
  "format": "geste-feedback-rules", "version": 1,
  "name": "lifting-velocity-sonify",
  "description": "While the bar goes up, a tone whose pitch follows its velocity (0 to 1 m/s: 300 to 1200 Hz).",
  "front_end": {"protocol": "lifting"},
  "rules": [
    {"name": "concentric pitch",
     "when": [{"quantity": "phase", "equals": "concentric"}],
     "actions": [{"type": "sonify", "quantity": "vel_earth_z_mps", "min_value": 0, "max_value": 1,
                  "min_hz": 300, "max_hz": 1200, "volume": 0.6, "update_interval_s": 0.02}]}
  ]
})"},
      {"holds-minimum", R"({
  "format": "geste-feedback-rules", "version": 1,
  "name": "holds-minimum",
  "description": "A beep and a green flash once a hold has lasted 2 s (the minimum of a strength element), a marker at its start.",
  "front_end": {"protocol": "none"},
  "rules": [
    {"name": "hold counted",
     "when": [{"quantity": "still", "equals": 1}],
     "hold_s": 2.0,
     "actions": [{"type": "tone", "frequency_hz": 880, "duration_s": 0.2, "volume": 0.8},
                 {"type": "flash", "color": "#34c759", "duration_s": 0.3},
                 {"type": "marker", "label": "hold 2 s"}]}
  ]
})"},
      {"jerk-alarm", R"({
  "format": "geste-feedback-rules", "version": 1,
  "name": "jerk-alarm",
  "description": "A short high beep on any jerk above 50 m/s³ (a knock, a stumble), at most once a second.",
  "front_end": {"protocol": "none"},
  "rules": [
    {"name": "jerk",
     "when": [{"quantity": "jerk_mps3", "test": "rising", "threshold": 50, "hysteresis": 10}],
     "cooldown_s": 1.0,
     "actions": [{"type": "tone", "frequency_hz": 1500, "duration_s": 0.08, "volume": 0.8},
                 {"type": "marker", "label": "jerk"}]}
  ]
})"},
  };
  return list;
}

}  // namespace

const std::vector<std::string>& builtinPresetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, text] : presets()) out.push_back(name);
    return out;
  }();
  return names;
}

Result<RuleSet> builtinPreset(const std::string& name) {
  const auto it = presets().find(name);
  if (it == presets().end()) {
    std::string list;
    for (const std::string& n : builtinPresetNames()) list += (list.empty() ? "" : ", ") + n;
    return Error::usage("no preset named " + quoteFound(name) + " (built in: " + list + ")");
  }
  return ruleSetFromJson(it->second, "preset " + name);
}

}  // namespace geste::feedback
