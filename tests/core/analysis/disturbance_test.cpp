// Magnetic disturbance flags: the report's case (norm up to 2× near metal) on the simulator's
// `disturbed` scenario with measured precision and recall against TruthSample::disturbed, no
// false flags on undisturbed scenarios (motion included), and synthetic cases for each flag.

#include "core/analysis/disturbance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis_test_support.h"

namespace geste::analysis {
namespace {

attitude::AttitudeReferences referencesOf(const sim::Truth& truth) {
  return attitude::AttitudeReferences::fromSite(truth.gravity_mps2, truth.inclination_deg,
                                                truth.polarity);
}

TEST(Disturbance, DisturbedScenarioIsFlaggedWithHighRecallAndPrecision) {
  // Three windows (peak |H| 1.5×, 2× across a turn, 2×) with 1 s raised-cosine ramps. Samples
  // deep in a ramp differ from the clean field by less than the noise-proof thresholds, so
  // the recall over the whole windows is bounded (measured 0.918–0.943 over these seeds); every
  // sample whose true field norm is off by more than 10 % must be flagged.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    auto s = testing::simulateCalibrated(testing::scenario(sim::Scenario::kDisturbed, seed));
    ASSERT_TRUE(s);
    const sim::Truth& truth = s->sim.truth;
    auto d = flagDisturbances(s->series.acc_sensor_mps2, s->series.field_sensor_unit,
                              s->series.time, referencesOf(truth));
    ASSERT_TRUE(d.ok()) << d.error().toString();
    std::size_t tp = 0, fp = 0, fn = 0, strong = 0, strong_hit = 0;
    for (std::size_t i = 0; i < d->flags.size(); ++i) {
      const bool is = truth.series[i].disturbed, flagged = d->disturbed(i);
      tp += is && flagged;
      fp += !is && flagged;
      fn += is && !flagged;
      const double true_ratio = truth.series[i].field_sensor.norm() / truth.field_reference_earth.norm();
      if (std::abs(true_ratio - 1.0) > 0.10) {
        ++strong;
        strong_hit += flagged;
      }
    }
    const double recall = static_cast<double>(tp) / static_cast<double>(tp + fn);
    const double precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
    EXPECT_GT(recall, 0.90) << "seed " << seed;
    EXPECT_GT(precision, 0.99) << "seed " << seed;
    EXPECT_EQ(strong_hit, strong) << "seed " << seed;
    EXPECT_NEAR(d->fraction_flagged,
                static_cast<double>(tp + fp) / static_cast<double>(d->flags.size()), 1e-15);
    // One interval per window, inside it, with the window's peak ratio.
    ASSERT_EQ(d->intervals.size(), truth.disturbances.size()) << "seed " << seed;
    for (std::size_t w = 0; w < truth.disturbances.size(); ++w) {
      const sim::DisturbanceWindow& window = truth.disturbances[w];
      const DisturbanceInterval& interval = d->intervals[w];
      EXPECT_GT(interval.start_s, window.start_s);
      EXPECT_LT(interval.start_s, window.start_s + 0.5);
      EXPECT_LT(interval.end_s, window.end_s);
      EXPECT_GT(interval.end_s, window.end_s - 0.5);
      EXPECT_NEAR(interval.max_norm_ratio, window.peak_ratio, 0.02);
      EXPECT_GT(interval.max_abs_dip_error_deg, 3.0);  // the windows also turn the field
    }
  }
}

TEST(Disturbance, NoFalseFlagsWithoutMetalEvenInMotion) {
  // Pushes tilt the measured G by up to 14°: the dip is not judged while the sensor
  // accelerates, so motion is not mistaken for metal. (With a 0.5 s steadiness window the
  // archer's smooth 2 s draw still gave a few 25 ms runs of false dip flags near its
  // acceleration peak; the 1 s default gives none.)
  for (sim::Scenario scenario : {sim::Scenario::kStatic, sim::Scenario::kDynamicZ,
                                 sim::Scenario::kDynamicX, sim::Scenario::kLifting,
                                 sim::Scenario::kArchery, sim::Scenario::kCalibration}) {
    for (std::uint64_t seed = 11; seed <= 13; ++seed) {
      auto s = testing::simulateCalibrated(testing::scenario(scenario, seed));
      ASSERT_TRUE(s);
      auto d = flagDisturbances(s->series.acc_sensor_mps2, s->series.field_sensor_unit,
                                s->series.time, referencesOf(s->sim.truth));
      ASSERT_TRUE(d.ok());
      EXPECT_EQ(d->flagged_samples, 0u) << sim::scenarioName(scenario) << " seed " << seed;
      EXPECT_TRUE(d->intervals.empty());
    }
  }
}

struct Synthetic {
  std::vector<Vec3> acc, field;
  TimeBase time;
};

// The medallion in Paris, flat and still (G = Gt, H = Ht), with a field and an acceleration
// modified on [from, to).
Synthetic flatSensor(std::size_t n, std::size_t from, std::size_t to, const Vec3& field_inside,
                     const Vec3& acc_inside, const attitude::AttitudeReferences& refs) {
  Synthetic s;
  s.time = TimeBase::uniform(200.0, 0.0, n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool inside = i >= from && i < to;
    s.acc.push_back(inside ? acc_inside : refs.gravity_earth_mps2);
    s.field.push_back(inside ? field_inside : refs.field_earth_unit);
  }
  return s;
}

TEST(Disturbance, EachFlagForItsReason) {
  const auto refs = attitude::AttitudeReferences::reportDefaults();
  EXPECT_NEAR(refs.dipAngleDeg(), 26.0, 1e-12);
  DisturbanceOptions sharp;
  sharp.smoothing_s = 0.0;
  sharp.steady_window_s = 0.0;
  sharp.min_interval_s = 0.0;
  // Twice the norm, same direction: the norm flag only.
  auto s = flatSensor(400, 100, 200, 2.0 * refs.field_earth_unit, refs.gravity_earth_mps2, refs);
  auto d = flagDisturbances(s.acc, s.field, s.time, refs, sharp);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->flags[150], kNormFlag);
  EXPECT_NEAR(d->norm_ratio[150], 2.0, 1e-12);
  EXPECT_NEAR(d->dip_error_deg[150], 0.0, 1e-9);
  EXPECT_EQ(d->flags[50], 0);
  EXPECT_EQ(d->flagged_samples, 100u);
  ASSERT_EQ(d->intervals.size(), 1u);
  EXPECT_EQ(d->intervals[0].begin, 100u);
  EXPECT_EQ(d->intervals[0].end, 200u);
  // The field turned 10° towards the vertical, same norm: the dip flag only.
  const Vec3 axis = refs.gravity_earth_mps2.cross(refs.field_earth_unit).normalized();
  const Vec3 turned = Eigen::AngleAxisd(-10.0 * kRadPerDeg, axis) * refs.field_earth_unit;
  s = flatSensor(400, 100, 200, turned, refs.gravity_earth_mps2, refs);
  d = flagDisturbances(s.acc, s.field, s.time, refs, sharp);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->flags[150], kDipFlag);
  EXPECT_NEAR(std::abs(d->dip_error_deg[150]), 10.0, 1e-9);
  // The same turned field while the sensor accelerates (|G| = 1.1 g): the dip is not judged.
  s = flatSensor(400, 100, 200, turned, 1.1 * refs.gravity_earth_mps2, refs);
  d = flagDisturbances(s.acc, s.field, s.time, refs, sharp);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->flags[150], kDipUnjudged);
  EXPECT_TRUE(std::isnan(d->dip_error_deg[150]));
  EXPECT_FALSE(d->disturbed(150));
  // A non-finite field is flagged rather than trusted.
  s.field[30] = Vec3::Constant(std::nan(""));
  d = flagDisturbances(s.acc, s.field, s.time, refs, sharp);
  ASSERT_TRUE(d.ok());
  EXPECT_TRUE(d->disturbed(30));
}

TEST(Disturbance, StandardPolarityUsesItsOwnDip) {
  // A +B sensor reports (cos I, 0, −sin I): the dip to gravity is 90° + 64° = 154°, and the
  // same undisturbed field is not flagged; the medallion's −B reference would flag it.
  const auto plus_b = attitude::AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kPlusB);
  EXPECT_NEAR(plus_b.dipAngleDeg(), 154.0, 1e-12);
  const auto s = flatSensor(200, 0, 0, Vec3::Zero(), Vec3::Zero(), plus_b);
  auto d = flagDisturbances(s.acc, s.field, s.time, plus_b);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->flagged_samples, 0u);
  d = flagDisturbances(s.acc, s.field, s.time, attitude::AttitudeReferences::reportDefaults());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->flagged_samples, 200u);
}

TEST(Disturbance, IntervalsMergeShortGapsAndDropBlips) {
  const auto refs = attitude::AttitudeReferences::reportDefaults();
  Synthetic s = flatSensor(1000, 0, 0, Vec3::Zero(), Vec3::Zero(), refs);
  auto disturb = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) s.field[i] = 1.5 * refs.field_earth_unit;
  };
  disturb(100, 200);  // 0.5–1.0 s
  disturb(240, 300);  // after a 0.2 s gap: merged with the first (merge_gap_s 0.5)
  disturb(500, 510);  // a 50 ms blip: below min_interval_s (0.2)
  disturb(700, 800);  // 1 s after the last: its own interval
  DisturbanceOptions options;
  options.smoothing_s = 0.0;
  auto d = flagDisturbances(s.acc, s.field, s.time, refs, options);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d->intervals.size(), 2u);
  EXPECT_EQ(d->intervals[0].begin, 100u);
  EXPECT_EQ(d->intervals[0].end, 300u);
  EXPECT_EQ(d->intervals[1].begin, 700u);
  EXPECT_DOUBLE_EQ(d->intervals[1].end_s, 799.0 / 200.0);
  EXPECT_EQ(d->flagged_samples, 270u);  // the per-sample flags keep the gap and the blip
  EXPECT_FALSE(d->disturbed(220));
  EXPECT_TRUE(d->disturbed(505));
}

TEST(Disturbance, Errors) {
  const auto refs = attitude::AttitudeReferences::reportDefaults();
  const Synthetic s = flatSensor(100, 0, 0, Vec3::Zero(), Vec3::Zero(), refs);
  const std::vector<Vec3> shorter(50, refs.field_earth_unit);
  EXPECT_EQ(flagDisturbances(s.acc, shorter, s.time, refs).error().kind, ErrorKind::kProcessing);
  DisturbanceOptions bad;
  bad.norm_threshold_pct = 0.0;
  EXPECT_EQ(flagDisturbances(s.acc, s.field, s.time, refs, bad).error().kind, ErrorKind::kUsage);
  bad = {};
  bad.merge_gap_s = -1.0;
  EXPECT_FALSE(bad.isValid(nullptr));
  attitude::AttitudeReferences parallel = refs;
  parallel.field_earth_unit = Vec3(0, 0, 1);  // along gravity: no dip to speak of
  EXPECT_FALSE(flagDisturbances(s.acc, s.field, s.time, parallel).ok());
  auto cancelled = flagDisturbances(s.acc, s.field, s.time, refs, {}, [](double) { return false; });
  EXPECT_EQ(cancelled.error().kind, ErrorKind::kCancelled);
  auto empty = flagDisturbances({}, {}, TimeBase::uniform(200.0, 0.0, 0), refs);
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->fraction_flagged, 0.0);
}

}  // namespace
}  // namespace geste::analysis
