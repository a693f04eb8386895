#include "core/feedback/rules.h"

#include <array>
#include <cmath>

namespace geste::feedback {
namespace {

bool fail(std::string* why, std::string text) {
  if (why) *why = std::move(text);
  return false;
}
bool finite(double x) { return std::isfinite(x); }

constexpr std::array<std::string_view, 7> kTests = {"above",  "below",   "inside",   "outside",
                                                    "rising", "falling", "increases"};
constexpr std::array<std::string_view, 4> kActions = {"tone", "sonify", "flash", "marker"};

bool isColor(const std::string& c) {
  if (c.size() != 7 || c[0] != '#') return false;
  for (std::size_t i = 1; i < 7; ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(c[i]))) return false;
  }
  return true;
}

}  // namespace

std::string_view testName(ClauseTest t) { return kTests[static_cast<std::size_t>(t)]; }

std::optional<ClauseTest> testFromName(std::string_view name) {
  for (std::size_t i = 0; i < kTests.size(); ++i) {
    if (kTests[i] == name) return static_cast<ClauseTest>(i);
  }
  return std::nullopt;
}

std::string_view actionKindName(ActionKind k) { return kActions[static_cast<std::size_t>(k)]; }

bool Clause::isValid(std::string* why) const {
  if (quantity == QuantityId::kChannel && channel.empty()) {
    return fail(why, "a channel clause needs the channel's name");
  }
  if (!finite(threshold) || !finite(low) || !finite(high)) {
    return fail(why, "thresholds must be finite numbers");
  }
  if (!(hysteresis >= 0.0) || !finite(hysteresis)) {
    return fail(why, "hysteresis must be a finite number >= 0");
  }
  if ((test == ClauseTest::kInside || test == ClauseTest::kOutside) && !(low <= high)) {
    return fail(why, "a band needs low <= high");
  }
  if (test == ClauseTest::kOutside && 2.0 * hysteresis > high - low) {
    return fail(why, "an 'outside' band's hysteresis must be at most half its width");
  }
  return true;
}

bool Rule::isValid(std::string* why) const {
  if (when.empty()) return fail(why, "rule '" + name + "': at least one clause in 'when'");
  if (actions.empty()) return fail(why, "rule '" + name + "': at least one action");
  if (!(hold_s >= 0.0) || !finite(hold_s) || !(cooldown_s >= 0.0) || !finite(cooldown_s)) {
    return fail(why, "rule '" + name + "': hold_s and cooldown_s must be finite and >= 0");
  }
  for (const Clause& c : when) {
    std::string w;
    if (!c.isValid(&w)) return fail(why, "rule '" + name + "': " + w);
  }
  for (const Action& a : actions) {
    switch (a.kind) {
      case ActionKind::kTone:
        if (!(a.tone.frequency_hz >= 20.0 && a.tone.frequency_hz <= 20000.0) ||
            !(a.tone.duration_s > 0.0 && a.tone.duration_s <= 10.0) ||
            !(a.tone.volume >= 0.0 && a.tone.volume <= 1.0)) {
          return fail(why, "rule '" + name + "': a tone needs 20..20000 Hz, 0..10 s and a "
                           "volume in 0..1");
        }
        break;
      case ActionKind::kSonify: {
        const SonifyAction& s = a.sonify;
        if (s.quantity == QuantityId::kChannel && s.channel.empty()) {
          return fail(why, "rule '" + name + "': sonify of a channel needs its name");
        }
        if (!(s.min_hz >= 20.0 && s.max_hz <= 20000.0 && s.min_hz < s.max_hz) ||
            !(s.min_value < s.max_value) || !finite(s.min_value) || !finite(s.max_value) ||
            !(s.volume >= 0.0 && s.volume <= 1.0) ||
            !(s.update_interval_s > 0.0 && s.update_interval_s <= 1.0)) {
          return fail(why, "rule '" + name + "': sonify needs 20 <= min_hz < max_hz <= 20000, "
                           "min_value < max_value, a volume in 0..1, an update interval in "
                           "(0, 1] s");
        }
        break;
      }
      case ActionKind::kFlash:
        if (!isColor(a.flash.color) || !(a.flash.duration_s > 0.0 && a.flash.duration_s <= 10.0)) {
          return fail(why, "rule '" + name + "': a flash needs a colour #rrggbb and 0..10 s");
        }
        break;
      case ActionKind::kMarker: break;
    }
  }
  return true;
}

bool RuleSet::isValid(std::string* why) const {
  if (!front_end.isValid(why)) return false;
  for (const Rule& r : rules) {
    if (!r.isValid(why)) return false;
  }
  return true;
}

}  // namespace geste::feedback
