// The engine: the same decisions whatever the cutting of the stream (seeded random block
// sizes against the whole session), an injected jerk decided on its own sample, and the
// semantics of every test, hysteresis, hold, cooldown and sonification on hand-made streams
// whose decisions are counted by hand.

#include "core/feedback/engine.h"

#include <gtest/gtest.h>

#include <random>

#include "core/dsp/butterworth.h"
#include "core/feedback/rules_json.h"
#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "feedback_test_helpers.h"

namespace geste::feedback {
namespace {

using testing::run;
using testing::scenario;
using testing::simulatedStream;
using testing::Stream;

// A still sensor (gravity along z, the field of the seed), with one raw channel "trigger"
// whose values the test writes.
Stream stillStream(std::size_t n, double rate_hz = 200.0) {
  Stream s;
  s.rate_hz = rate_hz;
  const auto refs = attitude::AttitudeReferences::reportDefaults();
  for (std::size_t i = 0; i < n; ++i) {
    s.time_s.push_back(static_cast<double>(i) / rate_hz);
    s.acc.push_back(refs.gravity_earth_mps2);
    s.field.push_back(refs.field_earth_unit);
  }
  s.channel_names = {"trigger"};
  s.channels.assign(1, std::vector<double>(n, 0.0));
  return s;
}

Rule channelRule(ClauseTest test, double threshold, double hysteresis = 0.0) {
  Rule r;
  r.name = "r";
  Clause c;
  c.quantity = QuantityId::kChannel;
  c.channel = "trigger";
  c.test = test;
  c.threshold = threshold;
  c.hysteresis = hysteresis;
  r.when.push_back(c);
  Action a;
  a.kind = ActionKind::kMarker;
  r.actions.push_back(a);
  return r;
}

std::vector<std::uint64_t> samplesOf(const std::vector<Decision>& d) {
  std::vector<std::uint64_t> out;
  for (const Decision& x : d) out.push_back(x.sample);
  return out;
}

RuleSet withRule(Rule r) {
  RuleSet rs;
  rs.rules.push_back(std::move(r));
  return rs;
}

TEST(Engine, AboveWithHysteresisFiresOncePerExcursion) {
  Stream s = stillStream(20);
  // 0 0 5 5 4 5 0 0 6 ...: above 4.5 with hysteresis 1 is on from sample 2 to 5 (4 ≥ 3.5),
  // off at 6, on again at 8.
  const std::vector<double> x = {0, 0, 5, 5, 4, 5, 0, 0, 6, 6, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3};
  s.channels[0] = x;
  auto d = run(withRule(channelRule(ClauseTest::kAbove, 4.5, 1.0)), s);
  EXPECT_EQ(samplesOf(d), (std::vector<std::uint64_t>{2, 8}));
  // Without hysteresis the dip to 4 ends the first excursion: a third firing at sample 5.
  d = run(withRule(channelRule(ClauseTest::kAbove, 4.5, 0.0)), s);
  EXPECT_EQ(samplesOf(d), (std::vector<std::uint64_t>{2, 5, 8}));
}

TEST(Engine, BandsAndEdges) {
  Stream s = stillStream(12);
  s.channels[0] = {0, 1, 2, 3, 2, 1, 0, 1, 2, 3, 4, 0};
  Rule inside = channelRule(ClauseTest::kInside, 0);
  inside.when[0].low = 1.5;
  inside.when[0].high = 2.5;
  EXPECT_EQ(samplesOf(run(withRule(inside), s)), (std::vector<std::uint64_t>{2, 4, 8}));
  Rule outside = channelRule(ClauseTest::kOutside, 0);
  outside.when[0].low = 0.5;
  outside.when[0].high = 2.5;
  EXPECT_EQ(samplesOf(run(withRule(outside), s)), (std::vector<std::uint64_t>{0, 3, 6, 9}));
  EXPECT_EQ(samplesOf(run(withRule(channelRule(ClauseTest::kRising, 1.5)), s)),
            (std::vector<std::uint64_t>{2, 8}));
  EXPECT_EQ(samplesOf(run(withRule(channelRule(ClauseTest::kFalling, 1.5)), s)),
            (std::vector<std::uint64_t>{5, 11}));
  // A rising edge needs to have been below first: a stream starting above does not fire.
  s.channels[0] = {5, 5, 5, 0, 5};
  s.time_s.resize(5);
  s.acc.resize(5);
  s.field.resize(5);
  EXPECT_EQ(samplesOf(run(withRule(channelRule(ClauseTest::kRising, 1.5)), s)),
            (std::vector<std::uint64_t>{4}));
}

TEST(Engine, HoldTimeAndCooldown) {
  Stream s = stillStream(400);  // 2 s at 200 Hz
  for (std::size_t i = 20; i < 400; ++i) s.channels[0][i] = (i < 150 || i >= 160) ? 1.0 : 0.0;
  Rule r = channelRule(ClauseTest::kAbove, 0.5);
  r.hold_s = 0.5;  // 100 samples
  // True from 20 to 149 (held at 120), false 150..159, true from 160 (held at 260).
  EXPECT_EQ(samplesOf(run(withRule(r), s)), (std::vector<std::uint64_t>{120, 260}));
  r.hold_s = 0.0;
  r.cooldown_s = 0.75;  // 150 samples: the second onset at 160 is 140 samples after 20
  EXPECT_EQ(samplesOf(run(withRule(r), s)), (std::vector<std::uint64_t>{20}));
  r.cooldown_s = 0.7;  // exactly 140 samples: allowed
  EXPECT_EQ(samplesOf(run(withRule(r), s)), (std::vector<std::uint64_t>{20, 160}));
}

TEST(Engine, AllClausesMustHoldAndNaNIsFalse) {
  Stream s = stillStream(10);
  s.channels[0] = {0, 1, 1, 1, 0, 1, 1, 1, 1, 1};
  Rule r = channelRule(ClauseTest::kAbove, 0.5);
  Clause still;
  still.quantity = QuantityId::kStill;
  still.test = ClauseTest::kAbove;
  still.threshold = 0.5;
  r.when.push_back(still);
  // The still window (0.25 s = 50 samples) is not full in 10 samples: never still.
  EXPECT_TRUE(run(withRule(r), s).empty());
  // Earth-frame acceleration is NaN before the first still period: a rule on it stays off.
  Rule earth = channelRule(ClauseTest::kAbove, 0.5);
  earth.when[0].quantity = QuantityId::kAccEarthZ;
  earth.when[0].threshold = -100.0;
  EXPECT_TRUE(run(withRule(earth), s).empty());
}

TEST(Engine, SonifyUpdatesAtItsIntervalAndStops) {
  Stream s = stillStream(100);
  for (std::size_t i = 10; i < 60; ++i) s.channels[0][i] = static_cast<double>(i - 10) / 50.0;
  Rule r = channelRule(ClauseTest::kAbove, 0.0);
  r.actions[0].kind = ActionKind::kSonify;
  r.actions[0].sonify.quantity = QuantityId::kChannel;
  r.actions[0].sonify.channel = "trigger";
  r.actions[0].sonify.min_value = 0.0;
  r.actions[0].sonify.max_value = 1.0;
  r.actions[0].sonify.min_hz = 200.0;
  r.actions[0].sonify.max_hz = 800.0;
  r.actions[0].sonify.update_interval_s = 0.05;  // 10 samples
  auto d = run(withRule(r), s);
  // On at 11 (0.02 > 0), updates at 21, 31, 41, 51, stop at 60.
  ASSERT_EQ(samplesOf(d), (std::vector<std::uint64_t>{11, 21, 31, 41, 51, 60}));
  EXPECT_FALSE(d[4].stop);
  EXPECT_TRUE(d[5].stop);
  EXPECT_NEAR(d[0].pitch_hz, 200.0 * std::pow(4.0, 0.02), 1e-9);
  EXPECT_NEAR(d[4].pitch_hz, 200.0 * std::pow(4.0, 0.82), 1e-9);
}

TEST(Engine, LatencyHooksUseTheBlocksArrival) {
  Stream s = stillStream(30);
  s.channels[0][7] = 1.0;
  s.channels[0][25] = 1.0;
  StreamSetup setup;
  setup.channel_names = {"trigger"};
  auto engine = FeedbackEngine::create(withRule(channelRule(ClauseTest::kAbove, 0.5)), setup);
  ASSERT_TRUE(engine.ok());
  std::int64_t fake = 1000;
  engine->setClock([&fake] { return fake += 250; });  // each reading is 250 ns later
  std::vector<Decision> out;
  for (std::size_t begin = 0; begin < 30; begin += 10) {
    std::vector<std::span<const double>> ch = {
        std::span<const double>(s.channels[0]).subspan(begin, 10)};
    LiveBlock b;
    b.time_s = std::span<const double>(s.time_s).subspan(begin, 10);
    b.acc_sensor_mps2 = std::span<const Vec3>(s.acc).subspan(begin, 10);
    b.field_sensor_unit = std::span<const Vec3>(s.field).subspan(begin, 10);
    b.channels = ch;
    b.arrival_ns = fake;
    ASSERT_TRUE(engine->process(b, &out).ok());
  }
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].latency_ns, 250);  // the first clock reading after the arrival
  EXPECT_EQ(out[1].latency_ns, 250);
  EXPECT_EQ(engine->decisionLatency().count(), 2u);
  EXPECT_EQ(engine->blockLatency().count(), 3u);
}

// A jerk injected into a simulated still stream at a random sample: a rule on the jerk and a
// rule on | |A| − g | decide on that very sample (the causal front end adds no delay to a
// step: the first low-passed sample after it already moves by b0 × the step).
TEST(Engine, InjectedJerkIsDecidedOnItsSample) {
  auto sim = simulatedStream(scenario(sim::Scenario::kStatic, 3));
  ASSERT_TRUE(sim);
  std::mt19937 prng(42);
  // The front end's causal low-pass (order 2, 20 Hz at 200 Hz) moves by b0 × the step on the
  // step's own sample, so its jerk there is b0 · |step| · rate; half of it is the threshold
  // (noise alone stays below ≈ 5 m/s³).
  dsp::ButterworthSpec spec;
  spec.order = 2;
  spec.cutoff_hz = 20.0;
  spec.sample_rate_hz = 200.0;
  const double b0 = dsp::designButterworth(spec)->sections[0].b0;
  constexpr double kStep_mps2 = 6.0;
  RuleSet rs;
  Rule jerk;
  jerk.name = "jerk";
  Clause c;
  c.quantity = QuantityId::kJerk;
  c.test = ClauseTest::kRising;
  c.threshold = 0.5 * b0 * kStep_mps2 * 200.0;
  jerk.when.push_back(c);
  jerk.actions.push_back(Action{});
  rs.rules.push_back(jerk);
  Rule shock = jerk;
  shock.name = "shock";
  shock.when[0].quantity = QuantityId::kAccDeviation;
  rs.rules.push_back(shock);
  for (int trial = 0; trial < 20; ++trial) {
    Stream s = sim->second;
    // Inside a hold (the static scenario's holds are 5 s, then 2 s turns).
    const std::size_t hold = std::uniform_int_distribution<std::size_t>(0, 7)(prng);
    const std::size_t k = hold * 1400 + std::uniform_int_distribution<std::size_t>(200, 900)(prng);
    const Vec3 step = Vec3::Random().normalized() * kStep_mps2;  // for 0.3 s
    for (std::size_t i = k; i < k + 60; ++i) s.acc[i] += step;
    // | |A| − g | on the step's sample, half of it as the shock rule's threshold.
    const double g = s.acc[k - 1].norm();
    rs.rules[1].when[0].threshold = 0.5 * std::abs(s.acc[k].norm() - g);
    std::uniform_int_distribution<std::size_t> size(1, 64);
    const auto d = run(rs, s, [&] { return size(prng); });
    std::vector<std::uint64_t> jerks, shocks;
    for (const Decision& x : d) (x.rule == 0 ? jerks : shocks).push_back(x.sample);
    ASSERT_FALSE(jerks.empty()) << "trial " << trial;
    ASSERT_FALSE(shocks.empty()) << "trial " << trial;
    EXPECT_EQ(jerks.front(), k) << "trial " << trial;
    EXPECT_EQ(shocks.front(), k) << "trial " << trial;
  }
}

// Every preset and a rule set with every test, on the archery, lifting and static samples:
// random cuttings give the whole session's decisions (sample, rule, action, value, pitch).
TEST(Engine, LiveAndOfflineGiveTheSameDecisions) {
  std::mt19937 prng(42);
  std::vector<RuleSet> sets;
  for (const std::string& name : builtinPresetNames()) sets.push_back(*builtinPreset(name));
  auto every = ruleSetFromJson(R"({"format": "geste-feedback-rules", "version": 1,
    "front_end": {"protocol": "archery"},
    "rules": [
      {"name": "a", "when": [{"quantity": "acc_norm_mps2", "test": "above", "threshold": 10.2, "hysteresis": 0.1}],
       "actions": [{"type": "marker"}]},
      {"name": "b", "when": [{"quantity": "pitch_deg", "test": "below", "threshold": -20}], "hold_s": 0.3,
       "actions": [{"type": "tone"}]},
      {"name": "c", "when": [{"quantity": "acc_earth_x_mps2", "test": "outside", "low": -0.3, "high": 0.3}],
       "cooldown_s": 0.5, "actions": [{"type": "flash"}]},
      {"name": "d", "when": [{"quantity": "jerk_mps3", "test": "falling", "threshold": 5}],
       "actions": [{"type": "marker"}]},
      {"name": "e", "when": [{"quantity": "still_s", "test": "inside", "low": 0.5, "high": 1.5}],
       "actions": [{"type": "sonify", "quantity": "still_s", "min_value": 0, "max_value": 2}]}
    ]})");
  ASSERT_TRUE(every.ok()) << every.error().toString();
  sets.push_back(*every);
  std::vector<Stream> streams;
  for (auto which : {sim::Scenario::kArchery, sim::Scenario::kLifting, sim::Scenario::kStatic}) {
    auto options = scenario(which, 21);
    if (which == sim::Scenario::kArchery) options.archery.draw_jerks = 3;
    if (which == sim::Scenario::kLifting) options.lifting.velocity_loss_pct = 30;
    auto s = simulatedStream(options);
    ASSERT_TRUE(s);
    streams.push_back(std::move(s->second));
  }
  std::size_t total = 0;
  for (const RuleSet& rs : sets) {
    for (const Stream& s : streams) {
      const auto whole = run(rs, s);
      total += whole.size();
      for (int cut = 0; cut < 4; ++cut) {
        const std::size_t max = cut == 0 ? 1 : (cut == 1 ? 7 : (cut == 2 ? 100 : 2000));
        std::uniform_int_distribution<std::size_t> size(1, max);
        const auto live = run(rs, s, [&] { return size(prng); });
        ASSERT_EQ(live.size(), whole.size()) << rs.name << " cut " << cut;
        for (std::size_t i = 0; i < live.size(); ++i) {
          EXPECT_TRUE(live[i].sameDecision(whole[i])) << rs.name << " decision " << i;
        }
      }
    }
  }
  EXPECT_GT(total, 20u);  // the rules do fire on these sessions
}

TEST(Engine, OfflineRunOnTheBundledArcherySample) {
  auto session = io::readSession(std::string(GESTE_SOURCE_DATA_DIR) + "/archery-draw.txt");
  ASSERT_TRUE(session.ok()) << session.error().toString();
  auto cal = readCalibrationFile(std::string(GESTE_SOURCE_DATA_DIR) +
                                 "/calibration-tumble.truth-calibration.json");
  ASSERT_TRUE(cal.ok());
  auto rules = builtinPreset("archery-smooth-draw");
  ASSERT_TRUE(rules.ok());
  auto whole = runOnSession(*session, *cal, SensorProfile::medallion(), *rules);
  ASSERT_TRUE(whole.ok()) << whole.error().toString();
  // The bundled draw is smooth: no warning beep, one release marker within 10 ms of 12.0 s.
  ASSERT_EQ(whole->decisions.size(), 1u);
  EXPECT_EQ(whole->decisions[0].rule, 1u);
  EXPECT_NEAR(whole->decisions[0].time_s, 12.0, 0.01);
  OfflineOptions options;
  options.block_samples = 13;
  auto blocks = runOnSession(*session, *cal, SensorProfile::medallion(), *rules, options);
  ASSERT_TRUE(blocks.ok());
  ASSERT_EQ(blocks->decisions.size(), 1u);
  EXPECT_TRUE(blocks->decisions[0].sameDecision(whole->decisions[0]));
}

TEST(Engine, ARuleOnAMissingChannelIsRefusedAtCreation) {
  StreamSetup setup;
  setup.channel_names = {"ax"};
  auto e = FeedbackEngine::create(withRule(channelRule(ClauseTest::kAbove, 1.0)), setup);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("trigger"), std::string::npos);
}

}  // namespace
}  // namespace geste::feedback
