#pragma once
// Feedback rules: when a live quantity meets a condition, do something the athlete hears or
// sees. A rule is a list of clauses that must all hold (each a quantity and a test), an
// optional hold time (the conjunction must have held this long: a debounce, or "held for
// 2 s"), a cooldown (no second firing sooner), and its actions:
// - tone: a beep of a pitch, length and volume (the workbench plays it through Qt
//   Multimedia; synthesizeTone() makes its PCM samples);
// - sonify: a continuous tone whose pitch follows a quantity while the rule holds;
// - flash: a coloured flash on screen;
// - marker: an event marker written into the recording.
// Rule sets are JSON (rules_json.h); docs/feedback.md has the format and the semantics.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/feedback/quantity.h"

namespace geste::feedback {

enum class ClauseTest : std::uint8_t {
  kAbove,    // x > threshold; off again at x ≤ threshold − hysteresis
  kBelow,    // x < threshold; off again at x ≥ threshold + hysteresis
  kInside,   // low ≤ x ≤ high; off again outside [low − hysteresis, high + hysteresis]
  kOutside,  // x < low or x > high; off again inside [low + hysteresis, high − hysteresis]
  kRising,   // the sample where x goes above threshold (re-armed at ≤ threshold − hysteresis)
  kFalling,  // the sample where x goes below threshold (re-armed at ≥ threshold + hysteresis)
  kIncreases,  // a sample where x exceeds the previous sample's x by more than hysteresis
               // (a counter: each rep, each shot)
};
std::string_view testName(ClauseTest t);  // "above", "below", ..., "falling", "increases"
std::optional<ClauseTest> testFromName(std::string_view name);

struct Clause {
  QuantityId quantity = QuantityId::kAccDeviation;
  std::string channel;      // the raw channel's name when quantity is kChannel
  ClauseTest test = ClauseTest::kAbove;
  double threshold = 0.0;   // above, below, rising, falling [the quantity's unit]
  double low = 0.0;         // inside, outside
  double high = 0.0;
  double hysteresis = 0.0;  // ≥ 0 [the quantity's unit]

  bool isValid(std::string* why) const;
};

struct ToneAction {
  double frequency_hz = 880.0;  // pitch [Hz], 20..20000
  double duration_s = 0.15;     // [s], up to 10
  double volume = 0.8;          // 0..1 of full scale
};

// Pitch = min_hz .. max_hz as the quantity goes from min_value to max_value (clamped),
// on a logarithmic (musical) scale: equal steps of the quantity are equal intervals.
struct SonifyAction {
  QuantityId quantity = QuantityId::kVelEarthZ;
  std::string channel;
  double min_value = 0.0;
  double max_value = 1.0;
  double min_hz = 220.0;
  double max_hz = 880.0;
  double volume = 0.6;             // 0..1
  double update_interval_s = 0.02;  // a pitch update at most this often [s]
};

struct FlashAction {
  std::string color = "#ff3b30";  // #rrggbb
  double duration_s = 0.2;        // [s]
};

struct MarkerAction {
  std::string label;  // written with the marker; the rule's name when empty
};

enum class ActionKind : std::uint8_t { kTone, kSonify, kFlash, kMarker };
std::string_view actionKindName(ActionKind k);  // "tone", "sonify", "flash", "marker"

struct Action {
  ActionKind kind = ActionKind::kTone;
  ToneAction tone;
  SonifyAction sonify;
  FlashAction flash;
  MarkerAction marker;
};

struct Rule {
  std::string name;
  bool enabled = true;
  std::vector<Clause> when;   // all must hold; at least one
  double hold_s = 0.0;        // the conjunction must hold this long first [s]
  double cooldown_s = 0.0;    // no second firing within this [s]
  std::vector<Action> actions;

  bool isValid(std::string* why) const;
};

struct RuleSet {
  std::string name;          // the preset's name ("archery-smooth-draw")
  std::string description;   // one sentence for the coach
  FrontEndOptions front_end;
  std::vector<Rule> rules;

  bool isValid(std::string* why) const;
};

}  // namespace geste::feedback
