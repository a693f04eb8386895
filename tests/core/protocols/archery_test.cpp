// Archery against the simulator's truth: release within one sample, the visible phase
// boundaries (raise, draw start, the end of the pull where the hand settles, follow-through)
// within 50 ms, smooth draws judged smooth and stick-slip draws judged not smooth, and the
// two-sensor clock alignment against the bow's known clock lead.

#include "core/protocols/archery.h"

#include <gtest/gtest.h>

#include <cmath>

#include "protocols_test_helpers.h"

namespace geste::protocols {
namespace {

using testing::loadSample;
using testing::scenario;
using testing::simulateSession;

constexpr double kBoundary_s = 0.050;

void expectShotMatchesTruth(const ArcheryShot& shot, const sim::ShotTruth& t) {
  EXPECT_NEAR(shot.release_s, t.release_s, 0.0051);  // the first sample after it
  EXPECT_NEAR(shot.raise_start_s, t.raise_start_s, kBoundary_s);
  EXPECT_NEAR(shot.draw_start_s, t.draw_start_s, kBoundary_s);
  // The creep at constant speed has no acceleration: the anchor the sensor sees is where the
  // last accelerated motion of the draw ends.
  EXPECT_NEAR(shot.anchor_s, t.smooth_draw ? t.pull_end_s : t.last_jerk_end_s, kBoundary_s);
  EXPECT_NEAR(shot.follow_through_end_s, t.follow_through_end_s, kBoundary_s);
  EXPECT_NEAR(shot.holding_s, shot.release_s - shot.anchor_s, 1e-12);
  EXPECT_EQ(shot.smooth, t.smooth_draw);
}

TEST(Archery, BundledDrawMatchesItsTruth) {
  auto sample = loadSample("archery-draw");
  ASSERT_TRUE(sample);
  auto r = analyzeArchery(sample->session);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_EQ(r->shots.size(), 1u);
  const auto& phases = sample->truth["phases"];
  auto phaseStart = [&](const std::string& label) {
    for (const auto& p : phases) {
      if (p["label"] == label) return p["start_s"].get<double>();
    }
    return std::nan("");
  };
  const ArcheryShot& shot = r->shots[0];
  EXPECT_NEAR(shot.release_s, phaseStart("release"), 0.0051);
  EXPECT_NEAR(shot.raise_start_s, phaseStart("raise"), kBoundary_s);
  EXPECT_NEAR(shot.draw_start_s, phaseStart("draw"), kBoundary_s);
  const double pull_end = phaseStart("draw") + sample->truth["parameters"]["draw_s"].get<double>();
  EXPECT_NEAR(shot.anchor_s, pull_end, kBoundary_s);
  double follow_end = 0.0;
  for (const auto& p : phases) {
    if (p["label"] == "follow-through") follow_end = p["end_s"].get<double>();
  }
  EXPECT_NEAR(shot.follow_through_end_s, follow_end, kBoundary_s);
  EXPECT_TRUE(shot.smooth) << shot.jerk_rms_mps3;
  EXPECT_GT(shot.release_peak_mps2, 30.0);
}

TEST(Archery, SmoothAndJerkyDrawsOverSeeds) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (int jerks : {0, 2, 3}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", jerks " + std::to_string(jerks));
      auto options = scenario(sim::Scenario::kArchery, seed);
      options.archery.draw_jerks = jerks;
      auto s = simulateSession(options);
      ASSERT_TRUE(s);
      auto r = analyzeArchery(s->session);
      ASSERT_TRUE(r.ok()) << r.error().toString();
      ASSERT_EQ(r->shots.size(), 1u);
      expectShotMatchesTruth(r->shots[0], s->sim.truth.shots[0]);
      // Measured: smooth ≈ 2.1 m/s³, 2–3 jerks of 4 mm ≈ 230 m/s³; the threshold is 15.
      if (jerks == 0) {
        EXPECT_LT(r->shots[0].jerk_rms_mps3, 5.0);
      } else {
        EXPECT_GT(r->shots[0].jerk_rms_mps3, 100.0);
      }
    }
  }
}

TEST(Archery, TwoSensorsAlignedByTheReleaseShock) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (double lead : {0.37, 1.234}) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      auto wo = scenario(sim::Scenario::kArchery, seed);
      wo.archery.draw_jerks = seed == 2 ? 3 : 0;
      wo.record_truth_samples = true;
      auto bo = wo;
      bo.scenario = sim::Scenario::kArcheryBow;
      bo.device_seed = seed + 100;  // another medallion
      bo.archery.bow_clock_lead_s = lead;
      auto w = simulateSession(wo);
      auto b = simulateSession(bo);
      ASSERT_TRUE(w && b);
      auto r = analyzeArcheryPair(w->session, b->session);
      ASSERT_TRUE(r.ok()) << r.error().toString();
      EXPECT_NEAR(r->clock_offset_s, lead, 0.0025);  // half a sample at 200 Hz
      ASSERT_EQ(r->wrist.shots.size(), 1u);
      const ArcheryShot& shot = r->wrist.shots[0];
      // Against the truth's hand − bow earth-frame acceleration over the holding and the
      // judged end of the draw.
      double err2 = 0.0, ref2 = 0.0, count = 0.0;
      for (std::size_t i = 0; i < w->session.size(); ++i) {
        const double t = w->session.time.at(i);
        if (t < shot.anchor_s - 1.0 || t >= shot.release_s - 0.01) continue;
        const std::size_t j = static_cast<std::size_t>(std::lround((t + lead) * 200.0));
        const Vec3 truth = w->sim.truth.series[i].acc_earth_mps2 -
                           b->sim.truth.series[j].acc_earth_mps2;
        err2 += (r->differential_earth_mps2[i] - truth).squaredNorm();
        ref2 += truth.squaredNorm();
        count += 1.0;
      }
      // Measured: 0.078 m/s² rms against a truth of 0.265 (smooth), 0.38 against 2.0 (jerky):
      // the holding's attitude is applied to the end of the draw, when the wrist still turns
      // by a degree or two (no gyroscope to follow it).
      const double err = std::sqrt(err2 / count), ref = std::sqrt(ref2 / count);
      EXPECT_LT(err, 0.1 + 0.2 * ref);
      if (seed == 2) {
        EXPECT_GT(shot.differential_draw_rms_mps2, 2.0);
      } else {
        EXPECT_LT(shot.differential_draw_rms_mps2, 1.0);
      }
      EXPECT_LT(shot.differential_holding_rms_mps2, 0.15);
    }
  }
}

// The bundled pair: data/archery-draw.txt (wrist) and data/archery-bow.txt (another
// medallion, its own calibration, its recording started 0.37 s earlier).
TEST(Archery, BundledWristAndBowPairMatchesTruth) {
  auto wrist = loadSample("archery-draw");
  ASSERT_TRUE(wrist);
  auto bow_session = io::readSession(testing::sampleDataPath("archery-bow.txt"));
  ASSERT_TRUE(bow_session.ok()) << bow_session.error().toString();
  auto bow_calibration =
      readCalibrationFile(testing::sampleDataPath("archery-bow.truth-calibration.json"));
  ASSERT_TRUE(bow_calibration.ok());
  auto bow = prepareSession(*bow_session, *bow_calibration, SensorProfile::medallion());
  ASSERT_TRUE(bow.ok()) << bow.error().toString();
  const auto truth = testing::readJsonFile(testing::sampleDataPath("archery-bow.truth.json"));
  auto r = analyzeArcheryPair(wrist->session, *bow);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_NEAR(r->clock_offset_s, truth["clock_lead_s"].get<double>(), 0.0025);
  ASSERT_EQ(r->bow.shots.size(), 1u);
  EXPECT_NEAR(r->bow.shots[0].release_s, truth["shots"][0]["release_s"].get<double>(), 0.0051);
  ASSERT_EQ(r->wrist.shots.size(), 1u);
  EXPECT_LT(r->wrist.shots[0].differential_holding_rms_mps2, 0.15);
  EXPECT_LT(r->wrist.shots[0].differential_draw_rms_mps2, 1.0);
}

TEST(Archery, NoReleaseGivesNoShotAndAWarning) {
  auto s = simulateSession(scenario(sim::Scenario::kLifting, 1));
  ASSERT_TRUE(s);
  auto r = analyzeArchery(s->session);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->shots.empty());
  ASSERT_FALSE(r->warnings.empty());
}

}  // namespace
}  // namespace geste::protocols
