// Rule sets in JSON: every preset reads, writes and reads back to the same rules; errors name
// the key's path and what was found; user presets are saved and listed.

#include "core/feedback/rules_json.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>

namespace geste::feedback {
namespace {

std::string example() {
  return R"({
    "format": "geste-feedback-rules", "version": 1, "name": "test", "description": "d",
    "front_end": {"protocol": "archery", "still_window_s": 0.2},
    "rules": [
      {"name": "a", "enabled": false, "hold_s": 0.5, "cooldown_s": 1.5,
       "when": [{"quantity": "phase", "equals": "anchor"},
                {"quantity": "channel", "channel": "trigger", "test": "outside", "low": -1,
                 "high": 1, "hysteresis": 0.25}],
       "actions": [{"type": "tone", "frequency_hz": 440, "duration_s": 0.3, "volume": 0.5},
                   {"type": "sonify", "quantity": "jerk_mps3", "min_value": 0, "max_value": 100,
                    "min_hz": 100, "max_hz": 2000, "volume": 0.25, "update_interval_s": 0.05},
                   {"type": "flash", "color": "#00ff00", "duration_s": 1},
                   {"type": "marker", "label": "here"}]}
    ]})";
}

TEST(RulesJson, ReadsEveryFieldAndRoundTrips) {
  auto rs = ruleSetFromJson(example());
  ASSERT_TRUE(rs.ok()) << rs.error().toString();
  EXPECT_EQ(rs->front_end.protocol, LiveProtocol::kArchery);
  EXPECT_EQ(rs->front_end.still_window_s, 0.2);
  ASSERT_EQ(rs->rules.size(), 1u);
  const Rule& r = rs->rules[0];
  EXPECT_FALSE(r.enabled);
  EXPECT_EQ(r.hold_s, 0.5);
  EXPECT_EQ(r.cooldown_s, 1.5);
  ASSERT_EQ(r.when.size(), 2u);
  EXPECT_EQ(r.when[0].quantity, QuantityId::kPhase);
  EXPECT_EQ(r.when[0].test, ClauseTest::kInside);
  EXPECT_EQ(r.when[0].low, 4.0);
  EXPECT_EQ(r.when[1].channel, "trigger");
  EXPECT_EQ(r.when[1].hysteresis, 0.25);
  ASSERT_EQ(r.actions.size(), 4u);
  EXPECT_EQ(r.actions[0].tone.frequency_hz, 440.0);
  EXPECT_EQ(r.actions[1].sonify.quantity, QuantityId::kJerk);
  EXPECT_EQ(r.actions[1].sonify.update_interval_s, 0.05);
  EXPECT_EQ(r.actions[2].flash.color, "#00ff00");
  EXPECT_EQ(r.actions[3].marker.label, "here");
  const std::string text = ruleSetToJson(*rs);
  auto again = ruleSetFromJson(text);
  ASSERT_TRUE(again.ok()) << again.error().toString();
  EXPECT_EQ(ruleSetToJson(*again), text);
}

TEST(RulesJson, EveryPresetReadsAndRoundTrips) {
  ASSERT_GE(builtinPresetNames().size(), 5u);
  for (const std::string& name : builtinPresetNames()) {
    auto rs = builtinPreset(name);
    ASSERT_TRUE(rs.ok()) << rs.error().toString();
    EXPECT_EQ(rs->name, name);
    EXPECT_FALSE(rs->description.empty());
    std::string why;
    EXPECT_TRUE(rs->isValid(&why)) << why;
    auto again = ruleSetFromJson(ruleSetToJson(*rs));
    ASSERT_TRUE(again.ok()) << again.error().toString();
    EXPECT_EQ(ruleSetToJson(*again), ruleSetToJson(*rs));
  }
  EXPECT_FALSE(builtinPreset("no-such").ok());
}

TEST(RulesJson, ErrorsSayWhereAndWhat) {
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      {R"("test": "outside")", R"("test": "over")", "rules[0].when[1].test: expected one of"},
      {R"("hold_s": 0.5)", R"("hold_S": 0.5)", "rules[0]: unknown key \"hold_S\""},
      {R"("equals": "anchor")", R"("equals": "aim")", "rules[0].when[0].equals: expected a phase"},
      {R"("quantity": "jerk_mps3")", R"("quantity": "jerk")", "rules[0].actions[1].quantity"},
      {R"("frequency_hz": 440)", R"("frequency_hz": 44000)", "20..20000 Hz"},
      {R"("color": "#00ff00")", R"("color": "green")", "#rrggbb"},
      {R"("version": 1)", R"("version": 2)", "version: expected 1, found 2"},
      {R"("still_window_s": 0.2)", R"("still_window_s": -1)", "front_end"},
      {R"("low": -1)", R"("low": 5)", "low <= high"},
      {R"("type": "marker")", R"("type": "beep")", "actions[3].type: expected one of"},
  };
  for (const Case& c : cases) {
    std::string text = example();
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    auto rs = ruleSetFromJson(text, "rules.json");
    ASSERT_FALSE(rs.ok()) << c.to;
    EXPECT_NE(rs.error().message.find(c.expected), std::string::npos)
        << rs.error().message << "\nexpected: " << c.expected;
    EXPECT_EQ(rs.error().message.rfind("rules.json: ", 0), 0u) << rs.error().message;
  }
  EXPECT_FALSE(ruleSetFromJson("{not json").ok());
  EXPECT_FALSE(ruleSetFromJson("[]").ok());
}

// Random rule sets built in memory survive the text form unchanged.
TEST(RulesJson, RandomRuleSetsRoundTrip) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int trial = 0; trial < 100; ++trial) {
    RuleSet rs;
    rs.name = "random-" + std::to_string(trial);
    rs.front_end.protocol = static_cast<LiveProtocol>(trial % 3);
    rs.front_end.still_window_s = 0.1 + 0.01 * (trial % 20);
    const int rules = 1 + trial % 4;
    for (int r = 0; r < rules; ++r) {
      Rule rule;
      rule.name = "r" + std::to_string(r);
      rule.hold_s = (trial + r) % 3 * 0.25;
      Clause c;
      c.quantity = static_cast<QuantityId>((trial + r) % static_cast<int>(kQuantityCount));
      c.test = static_cast<ClauseTest>((trial * 3 + r) % 7);
      c.threshold = u(prng);
      c.low = std::min(c.threshold, u(prng));
      c.high = c.low + 10.0;
      c.hysteresis = (r % 2) * 0.5;
      rule.when.push_back(c);
      Action a;
      a.kind = static_cast<ActionKind>((trial + r) % 4);
      a.tone.frequency_hz = 100 + trial;
      a.sonify.max_value = 3.5;
      a.marker.label = "m" + std::to_string(trial);
      rule.actions.push_back(a);
      rs.rules.push_back(rule);
    }
    std::string why;
    ASSERT_TRUE(rs.isValid(&why)) << why;
    auto back = ruleSetFromJson(ruleSetToJson(rs));
    ASSERT_TRUE(back.ok()) << back.error().toString() << "\n" << ruleSetToJson(rs);
    ASSERT_EQ(back->rules.size(), rs.rules.size());
    for (std::size_t r = 0; r < rs.rules.size(); ++r) {
      const Clause& a = rs.rules[r].when[0];
      const Clause& b = back->rules[r].when[0];
      EXPECT_EQ(a.quantity, b.quantity);
      EXPECT_EQ(a.test == ClauseTest::kInside && a.low == a.high ? ClauseTest::kInside : a.test,
                b.test);
      if (a.test == ClauseTest::kInside || a.test == ClauseTest::kOutside) {
        EXPECT_EQ(a.low, b.low);
        EXPECT_EQ(a.high, b.high);
      } else {
        EXPECT_EQ(a.threshold, b.threshold);
      }
      EXPECT_EQ(a.hysteresis, b.hysteresis);
      EXPECT_EQ(rs.rules[r].actions[0].kind, back->rules[r].actions[0].kind);
    }
    EXPECT_EQ(ruleSetToJson(*back), ruleSetToJson(rs));
  }
}

TEST(RulesJson, UserPresetsAreSavedListedAndLoaded) {
  // One folder per process: ctest may run the suite's tests side by side.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("geste-presets-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  auto a = builtinPreset("holds-minimum");
  ASSERT_TRUE(a.ok());
  a->name = "my-holds";
  a->rules[0].hold_s = 3.0;
  ASSERT_TRUE(savePreset(dir.string(), *a).ok());
  auto b = builtinPreset("jerk-alarm");
  ASSERT_TRUE(savePreset(dir.string(), *b).ok());
  EXPECT_EQ(listPresets(dir.string()), (std::vector<std::string>{"jerk-alarm", "my-holds"}));
  auto back = loadPreset(dir.string(), "my-holds");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_EQ(back->rules[0].hold_s, 3.0);
  RuleSet bad = *a;
  bad.name = "../escape";
  EXPECT_FALSE(savePreset(dir.string(), bad).ok());
  EXPECT_FALSE(loadPreset(dir.string(), "../my-holds").ok());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace geste::feedback
