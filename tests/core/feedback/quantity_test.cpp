// The live front end against the simulator's truth: still/moving, the earth-frame
// acceleration of a guided bar, the archery phases and the draw's smoothness, the lifting
// phases, rep count and velocity loss — and the two preset rules the field studies need: the
// beep before the release of a draw that was not smooth, and the end-of-set tone at 20 % loss.

#include "core/feedback/quantity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/feedback/rules_json.h"
#include "feedback_test_helpers.h"

namespace geste::feedback {
namespace {

using testing::run;
using testing::scenario;
using testing::simulatedStream;

struct Trace {
  std::vector<QuantityValues> values;
};

Trace trace(const FrontEndOptions& options, const testing::Stream& s) {
  auto fe = LiveFrontEnd::create(options, StreamSetup{});
  EXPECT_TRUE(fe.ok());
  Trace t;
  for (std::size_t i = 0; i < s.time_s.size(); ++i) {
    fe->step(s.time_s[i], s.acc[i], s.field[i]);
    t.values.push_back(fe->values());
  }
  return t;
}

// The first sample at or after t_s where the quantity equals `value`.
double firstTimeAt(const Trace& t, const testing::Stream& s, QuantityId id, double value,
                   double from_s) {
  for (std::size_t i = 0; i < s.time_s.size(); ++i) {
    if (s.time_s[i] >= from_s && t.values[i][id] == value) return s.time_s[i];
  }
  return std::nan("");
}

TEST(LiveFrontEnd, ArcheryPhasesFollowTheShot) {
  for (int jerks : {0, 3}) {
    SCOPED_TRACE("jerks " + std::to_string(jerks));
    auto options = scenario(sim::Scenario::kArchery, 5);
    options.archery.draw_jerks = jerks;
    auto s = simulatedStream(options);
    ASSERT_TRUE(s);
    const sim::ShotTruth& shot = s->first.truth.shots[0];
    FrontEndOptions fe;
    fe.protocol = LiveProtocol::kArchery;
    const Trace t = trace(fe, s->second);
    auto at = [&](const char* phase) {
      return firstTimeAt(t, s->second, QuantityId::kPhase, *phaseCode(fe.protocol, phase), 0.0);
    };
    // A minimum-jerk start is seen moving once the trailing window's deviation passes the
    // threshold (≈ 0.1 s); a still is confirmed after the window (0.25 s) and the
    // confirmation (0.3 s), so set and anchor come at most 0.6 s after the hand stops.
    EXPECT_NEAR(at("raise"), shot.raise_start_s + 0.07, 0.07);
    EXPECT_GT(at("set"), shot.raise_start_s + 2.5);
    EXPECT_NEAR(at("draw"), shot.draw_start_s + 0.05, 0.05);
    // The last entry into the anchor before the release (a pause in the draw may enter it
    // and leave it again).
    const double anchor_code = *phaseCode(fe.protocol, "anchor");
    std::size_t anchor_sample = 0;
    for (std::size_t i = 1; i < t.values.size() && s->second.time_s[i] < shot.release_s; ++i) {
      if (t.values[i][QuantityId::kPhase] == anchor_code &&
          t.values[i - 1][QuantityId::kPhase] != anchor_code) {
        anchor_sample = i;
      }
    }
    const double anchor_s = s->second.time_s[anchor_sample];
    const double settled = jerks == 0 ? shot.pull_end_s : shot.last_jerk_end_s;
    EXPECT_GT(anchor_s, settled);
    EXPECT_LT(anchor_s, settled + 0.6);
    EXPECT_NEAR(at("release"), shot.release_s, 0.0051);
    EXPECT_NEAR(at("follow-through"), shot.release_s + 0.1, 0.011);
    // The end of the draw judged live: ≈ 2 m/s³ smooth, hundreds with stick-slip.
    const double rms = t.values[anchor_sample][QuantityId::kDrawJerkRms];
    if (jerks == 0) {
      EXPECT_LT(rms, 8.0);
    } else {
      EXPECT_GT(rms, 50.0);
    }
  }
}

TEST(LiveFrontEnd, GuidedBarEarthAccelerationAndVelocityMatchTruth) {
  auto options = scenario(sim::Scenario::kLifting, 4);
  options.record_truth_samples = true;
  auto s = simulatedStream(options);
  ASSERT_TRUE(s);
  FrontEndOptions fe;
  fe.protocol = LiveProtocol::kLifting;
  const Trace t = trace(fe, s->second);
  double err2 = 0.0, count = 0.0, peak_err = 0.0;
  for (std::size_t i = 700; i < s->second.time_s.size(); ++i) {
    const auto& truth = s->first.truth.series[i];
    err2 += std::pow(t.values[i][QuantityId::kAccEarthZ] - truth.acc_earth_mps2.z(), 2);
    const double e = std::abs(t.values[i][QuantityId::kVelEarthZ] - truth.vel_earth_mps.z());
    peak_err = std::max(peak_err, e);
    count += 1.0;
  }
  EXPECT_LT(std::sqrt(err2 / count), 0.05);  // noise ≈ 0.02 m/s² per axis
  // The live velocity is reset only while still (3 s reps): within 2 cm/s of the truth
  // (measured 1.7 cm/s).
  EXPECT_LT(peak_err, 0.02);
  EXPECT_EQ(t.values.back()[QuantityId::kRepCount], 5.0);
}

TEST(LiveFrontEnd, StillMatchesTheTruthsHolds) {
  auto s = simulatedStream(scenario(sim::Scenario::kStatic, 2));
  ASSERT_TRUE(s);
  const Trace t = trace(FrontEndOptions{}, s->second);
  for (const sim::HoldTruth& h : s->first.truth.holds) {
    // Still from the window's length after the hold starts to its end.
    for (double x = h.start_s + 0.3; x < h.end_s - 0.02; x += 0.05) {
      const auto i = static_cast<std::size_t>(std::lround(x * 200));
      EXPECT_EQ(t.values[i][QuantityId::kStill], 1.0) << "t = " << x;
    }
  }
  for (std::size_t k = 0; k + 1 < s->first.truth.holds.size(); ++k) {
    const double mid = 0.5 * (s->first.truth.holds[k].end_s + s->first.truth.holds[k + 1].start_s);
    const auto i = static_cast<std::size_t>(std::lround(mid * 200));
    EXPECT_EQ(t.values[i][QuantityId::kStill], 0.0) << "turn " << k;
  }
}

TEST(LiveFrontEnd, ThePresetBeepsBeforeTheReleaseOnlyWhenTheDrawWasNotSmooth) {
  auto rules = builtinPreset("archery-smooth-draw");
  ASSERT_TRUE(rules.ok()) << rules.error().toString();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (int jerks : {0, 2, 3}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " jerks " + std::to_string(jerks));
      auto options = scenario(sim::Scenario::kArchery, seed);
      options.archery.draw_jerks = jerks;
      auto s = simulatedStream(options);
      ASSERT_TRUE(s);
      const sim::ShotTruth& shot = s->first.truth.shots[0];
      const auto d = run(*rules, s->second);
      std::vector<const Decision*> tones;
      const Decision* release = nullptr;
      for (const Decision& x : d) {
        if (x.rule == 0 && x.kind == ActionKind::kTone) tones.push_back(&x);
        if (x.rule == 1) release = &x;
      }
      ASSERT_NE(release, nullptr);
      EXPECT_NEAR(release->time_s, shot.release_s, 0.006);
      if (jerks == 0) {
        EXPECT_TRUE(tones.empty());
      } else {
        ASSERT_EQ(tones.size(), 1u);
        // Once the hand settles after a jerk (between two jerks, or in the holding), early
        // enough to let down: more than 2 s before the release.
        EXPECT_GT(tones[0]->time_s, shot.pull_end_s + 0.5);
        EXPECT_LT(tones[0]->time_s, shot.release_s - 2.0);
      }
    }
  }
}

TEST(LiveFrontEnd, VelocityLossPresetTonesOnTheFirstRepPastTwentyPercent) {
  auto rules = builtinPreset("lifting-velocity-loss");
  ASSERT_TRUE(rules.ok()) << rules.error().toString();
  auto options = scenario(sim::Scenario::kLifting, 6);
  options.lifting.reps = 8;
  options.lifting.velocity_loss_pct = 35.0;
  auto s = simulatedStream(options);
  ASSERT_TRUE(s);
  const auto& reps = s->first.truth.reps;
  // Truth: rep k's mean velocity is lift / T_k; the first rep more than 20 % below rep 1.
  std::size_t expected = reps.size();
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const double loss = 1.0 - (reps[0].up_end_s - reps[0].up_start_s) /
                                  (reps[k].up_end_s - reps[k].up_start_s);
    if (loss > 0.20) {
      expected = k;
      break;
    }
  }
  ASSERT_LT(expected, reps.size());
  const auto d = run(*rules, s->second);
  std::size_t markers = 0;
  const Decision* stop = nullptr;
  for (const Decision& x : d) {
    if (x.rule == 0) ++markers;
    if (x.rule == 2 && x.kind == ActionKind::kTone && !stop) stop = &x;
  }
  EXPECT_EQ(markers, reps.size());
  ASSERT_NE(stop, nullptr);
  // At the end of that rep's concentric phase (the top turnaround).
  EXPECT_GT(stop->time_s, reps[expected].up_end_s - 0.1);
  EXPECT_LT(stop->time_s, reps[expected].down_end_s);
}

TEST(LiveFrontEnd, NamesRoundTrip) {
  for (std::string_view n : quantityNames()) {
    ASSERT_TRUE(quantityFromName(n));
    EXPECT_EQ(quantityName(*quantityFromName(n)), n);
  }
  EXPECT_EQ(*phaseCode(LiveProtocol::kArchery, "anchor"), 4);
  EXPECT_EQ(phaseName(LiveProtocol::kLifting, 2), "eccentric");
  EXPECT_FALSE(quantityFromName("speed"));
}

}  // namespace
}  // namespace geste::feedback
