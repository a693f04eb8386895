// Static periods: synthetic holds with known edges, and the simulator's `static`, `lifting` and
// `disturbed` scenarios against their truth (Truth::holds), with the report's noise.

#include "core/analysis/static_periods.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis_test_support.h"

namespace geste::analysis {
namespace {

constexpr double kRate = 200.0;
constexpr double kAccSigma = 0.02;     // the report's ≈ 0.0196 m/s² per axis
constexpr double kFieldSigma = 0.0012;

struct Synthetic {
  std::vector<Vec3> acc, field;
  TimeBase time;
};

// Noise around a base signal given per sample by `acc_at` / `field_at`.
template <typename A, typename F>
Synthetic makeSynthetic(std::size_t n, A acc_at, F field_at, std::uint32_t seed = 42) {
  std::mt19937 prng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Synthetic s;
  s.time = TimeBase::uniform(kRate, 0.0, n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / kRate;
    s.acc.push_back(acc_at(t) + kAccSigma * Vec3(noise(prng), noise(prng), noise(prng)));
    s.field.push_back(field_at(t) + kFieldSigma * Vec3(noise(prng), noise(prng), noise(prng)));
  }
  return s;
}

const Vec3 kGravity(0.3, -0.2, 9.8);
const Vec3 kField(-0.4, 0.1, 0.9);

Vec3 pushAt(double t) {
  if (t < 2.0 || t >= 3.0) return kGravity;
  return kGravity + Vec3(0.8 * std::sin(2.0 * kPi * (t - 2.0)), 0, 0);
}

TEST(StaticPeriods, SharpStartsAndStopsAreFoundToTheSample) {
  // Still 0–2 s, a push along x 2–3 s (a = 0.8 sin(2π(t − 2)) m/s²: acceleration then
  // braking, so the velocity returns to 0), still 3–6 s.
  auto s = makeSynthetic(1200, pushAt, [](double) { return kField; });
  auto periods = detectStaticPeriods(s.acc, s.field, s.time);
  ASSERT_TRUE(periods.ok()) << periods.error().toString();
  ASSERT_EQ(periods->size(), 2u);
  const StaticPeriod& a = (*periods)[0];
  const StaticPeriod& b = (*periods)[1];
  EXPECT_EQ(a.samples.begin, 0u);
  // The push starts at sample 400 and ends at 600: a period ends at 400 (exclusive) and the
  // next starts at 600, to the few samples the sine needs to rise out of the noise.
  EXPECT_NEAR(static_cast<double>(a.samples.end), 400.0, 4.0);
  EXPECT_NEAR(static_cast<double>(b.samples.begin), 600.0, 4.0);
  EXPECT_EQ(b.samples.end, 1200u);
  EXPECT_DOUBLE_EQ(a.start_s, 0.0);
  EXPECT_DOUBLE_EQ(b.end_s, 1199.0 / kRate);
  EXPECT_DOUBLE_EQ(b.duration_s, b.end_s - b.start_s);
  // Means: the constants, to a few standard errors; per-axis deviations: the noise.
  const double se = kAccSigma / std::sqrt(400.0);
  EXPECT_LT((a.mean_acc_sensor_mps2 - kGravity).cwiseAbs().maxCoeff(), 4.0 * se);
  EXPECT_LT((b.mean_field_sensor_unit - kField).cwiseAbs().maxCoeff(), 4.0 * kFieldSigma / 20.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.std_acc_sensor_mps2[k], kAccSigma, 0.15 * kAccSigma);
    EXPECT_NEAR(b.std_field_sensor_unit[k], kFieldSigma, 0.15 * kFieldSigma);
  }
}

TEST(StaticPeriods, LongNoiseIsOnePeriod) {
  // Ten minutes of still noise (120 000 samples): no edge may be placed inside it by noise.
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    auto s = makeSynthetic(120000, [](double) { return kGravity; }, [](double) { return kField; },
                           seed);
    auto periods = detectStaticPeriods(s.acc, s.field, s.time);
    ASSERT_TRUE(periods.ok());
    ASSERT_EQ(periods->size(), 1u) << "seed " << seed;
    EXPECT_EQ((*periods)[0].samples.begin, 0u);
    EXPECT_EQ((*periods)[0].samples.end, 120000u);
  }
}

TEST(StaticPeriods, SteadyTurnIsNeverStill) {
  // Turning about the vertical at 20°/s: gravity does not change, only the field turns.
  auto s = makeSynthetic(2000, [](double) { return Vec3(0, 0, 9.81); }, [](double t) {
    const double a = 20.0 * kRadPerDeg * t;
    return Vec3(0.44 * std::cos(a), 0.44 * std::sin(a), 0.9);
  });
  auto periods = detectStaticPeriods(s.acc, s.field, s.time);
  ASSERT_TRUE(periods.ok());
  EXPECT_TRUE(periods->empty());
  // Judged on the accelerometer alone, the same recording is one still period.
  StaticPeriodOptions acc_only;
  acc_only.use_field = false;
  periods = detectStaticPeriods(s.acc, {}, s.time, acc_only);
  ASSERT_TRUE(periods.ok());
  EXPECT_EQ(periods->size(), 1u);
}

TEST(StaticPeriods, MinimumDurationDropsShortHolds) {
  // A 0.4 s still moment inside a vibration: kept only when the minimum allows it.
  auto s = makeSynthetic(1000, [](double t) {
    const bool still = t >= 2.0 && t < 2.4;
    return Vec3(kGravity + (still ? Vec3::Zero() : Vec3(0.5 * std::sin(2 * kPi * 3 * t), 0, 0)));
  }, [](double) { return kField; });
  StaticPeriodOptions options;
  auto periods = detectStaticPeriods(s.acc, s.field, s.time, options);
  ASSERT_TRUE(periods.ok());
  EXPECT_TRUE(periods->empty());
  options.min_duration_s = 0.2;
  periods = detectStaticPeriods(s.acc, s.field, s.time, options);
  ASSERT_TRUE(periods.ok());
  ASSERT_EQ(periods->size(), 1u);
  EXPECT_NEAR((*periods)[0].start_s, 2.0, 0.05);
  EXPECT_NEAR((*periods)[0].end_s, 2.4, 0.05);
}

TEST(StaticPeriods, StaticScenarioHoldsAreFoundWithoutFalsePeriods) {
  // Every hold of the `static` scenario (8 poses, 5 s holds, 2 s minimum-jerk turns) gives
  // exactly one period, in order. A turn from rest is slow at first (minimum jerk: angle ∝ t³):
  // a yaw turn moves the measured field by only cos 64° ≈ 0.44 of its angle, so it is seen
  // once it reaches ≈ 2σ of the field noise per sample, ≈ 0.3° — 0.1–0.15 s into the turn.
  // So the edges are asserted where the physics puts them: at most 0.2 s into a turn, with the
  // sensor turned by less than 1° from the hold's attitude at the detected edge, and never
  // more than 0.05 s short of the hold.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    auto s = testing::simulateCalibrated(testing::scenario(sim::Scenario::kStatic, seed));
    ASSERT_TRUE(s);
    auto periods = detectStaticPeriods(s->series.acc_sensor_mps2, s->series.field_sensor_unit,
                                       s->series.time);
    ASSERT_TRUE(periods.ok());
    const auto& holds = s->sim.truth.holds;
    ASSERT_EQ(periods->size(), holds.size()) << "seed " << seed;
    for (std::size_t i = 0; i < holds.size(); ++i) {
      const StaticPeriod& p = (*periods)[i];
      const double hold_last_s = holds[i].end_s - 1.0 / kRate;  // last sample inside the hold
      EXPECT_GT(p.start_s, holds[i].start_s - 0.2) << "seed " << seed << " hold " << i;
      EXPECT_LT(p.start_s, holds[i].start_s + 0.05) << "seed " << seed << " hold " << i;
      EXPECT_LT(p.end_s, hold_last_s + 0.2) << "seed " << seed << " hold " << i;
      EXPECT_GT(p.end_s, hold_last_s - 0.05) << "seed " << seed << " hold " << i;
      for (std::size_t edge : {p.samples.begin, p.samples.end - 1}) {
        const double turned_deg =
            s->sim.truth.series[edge].q_sensor_to_earth.angularDistance(holds[i].q_sensor_to_earth) *
            kDegPerRad;
        EXPECT_LT(turned_deg, 1.0) << "seed " << seed << " hold " << i;
      }
      // The mean vectors are the hold's true specific force and field (bandwidth settled).
      const auto& truth = s->sim.truth.series[(p.samples.begin + p.samples.end) / 2];
      EXPECT_LT((p.mean_acc_sensor_mps2 - truth.specific_force_sensor_mps2).norm(), 0.02);
      EXPECT_LT((p.mean_field_sensor_unit - truth.field_sensor).norm(), 2e-3);
    }
  }
}

TEST(StaticPeriods, LiftingPausesAreFoundWithinTwentyMilliseconds) {
  // A bar starting to move is seen at once (the acceleration jumps with the jerk), so the
  // pauses between reps are found to the sample or so.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    auto s = testing::simulateCalibrated(testing::scenario(sim::Scenario::kLifting, seed));
    ASSERT_TRUE(s);
    auto periods = detectStaticPeriods(s->series.acc_sensor_mps2, s->series.field_sensor_unit,
                                       s->series.time);
    ASSERT_TRUE(periods.ok());
    const auto& holds = s->sim.truth.holds;
    ASSERT_EQ(periods->size(), holds.size()) << "seed " << seed;
    for (std::size_t i = 0; i < holds.size(); ++i) {
      EXPECT_NEAR((*periods)[i].start_s, holds[i].start_s, 0.02) << "seed " << seed;
      EXPECT_NEAR((*periods)[i].end_s, holds[i].end_s - 1.0 / kRate, 0.02) << "seed " << seed;
    }
  }
}

TEST(StaticPeriods, DisturbedHoldsNeedTheAccelerometerAlone) {
  // Near metal the field changes while the sensor is still: with the field, the ramps of the
  // disturbance split the holds. On the accelerometer alone they are not split — but then a
  // turn about the vertical is invisible: the disturbed scenario's first turn, (0,0,0) to
  // (0,0,90), is pure yaw, so holds 1 and 2 come out as one period, the others one each.
  // The edges are looser than with the field: these turns last 3 s (a slower start) and
  // gravity alone sees them with ≈ 2e-3 rad of noise per sample.
  auto s = testing::simulateCalibrated(testing::scenario(sim::Scenario::kDisturbed, 3));
  ASSERT_TRUE(s);
  const auto& holds = s->sim.truth.holds;
  ASSERT_EQ(holds.size(), 5u);
  auto with_field = detectStaticPeriods(s->series.acc_sensor_mps2, s->series.field_sensor_unit,
                                        s->series.time);
  ASSERT_TRUE(with_field.ok());
  EXPECT_GT(with_field->size(), holds.size());
  StaticPeriodOptions acc_only;
  acc_only.use_field = false;
  auto periods = detectStaticPeriods(s->series.acc_sensor_mps2, {}, s->series.time, acc_only);
  ASSERT_TRUE(periods.ok());
  ASSERT_EQ(periods->size(), 4u);
  EXPECT_NEAR((*periods)[0].start_s, holds[0].start_s, 0.35);
  EXPECT_NEAR((*periods)[0].end_s, holds[1].end_s, 0.35);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_NEAR((*periods)[i].start_s, holds[i + 1].start_s, 0.35);
    EXPECT_NEAR((*periods)[i].end_s, holds[i + 1].end_s, 0.35);
    EXPECT_EQ((*periods)[i].mean_field_sensor_unit, Vec3::Zero());  // not computed
  }
}

TEST(StaticPeriods, WithoutEdgeRefinementTheCoresAreShorter) {
  auto s = makeSynthetic(1200, pushAt, [](double) { return kField; });
  StaticPeriodOptions raw;
  raw.refine_edges = false;
  auto cores = detectStaticPeriods(s.acc, s.field, s.time, raw);
  auto refined = detectStaticPeriods(s.acc, s.field, s.time);
  ASSERT_TRUE(cores.ok() && refined.ok());
  ASSERT_EQ(cores->size(), 2u);
  ASSERT_EQ(refined->size(), 2u);
  // The window straddling the step stops the core about half a window (25 samples) early.
  EXPECT_LT((*cores)[0].samples.end + 15, (*refined)[0].samples.end);
  EXPECT_GT((*cores)[1].samples.begin, (*refined)[1].samples.begin + 15);
}

TEST(StaticPeriods, RangesAndFirstLasting) {
  std::vector<StaticPeriod> periods(3);
  periods[0].samples = {0, 50};
  periods[0].duration_s = 0.3;
  periods[1].samples = {80, 300};
  periods[1].duration_s = 1.1;
  periods[2].samples = {400, 900};
  periods[2].duration_s = 2.5;
  const auto ranges = sampleRanges(periods);
  ASSERT_EQ(ranges.size(), 3u);
  EXPECT_EQ(ranges[1].begin, 80u);
  EXPECT_EQ(ranges[1].end, 300u);
  EXPECT_EQ(ranges[2].size(), 500u);
  EXPECT_EQ(firstPeriodLasting(periods, 0.5), &periods[1]);
  EXPECT_EQ(firstPeriodLasting(periods, 2.0), &periods[2]);
  EXPECT_EQ(firstPeriodLasting(periods, 3.0), nullptr);
}

TEST(StaticPeriods, ErrorsAndCancellation) {
  auto s = makeSynthetic(400, [](double) { return kGravity; }, [](double) { return kField; });
  std::vector<Vec3> short_field(s.field.begin(), s.field.begin() + 10);
  EXPECT_EQ(detectStaticPeriods(s.acc, short_field, s.time).error().kind, ErrorKind::kProcessing);
  const std::vector<Vec3> two(2, kGravity);
  EXPECT_FALSE(detectStaticPeriods(two, two, TimeBase::uniform(kRate, 0, 2)).ok());
  StaticPeriodOptions bad;
  bad.acc_threshold_mps2 = -1.0;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_NE(why.find("threshold"), std::string::npos);
  EXPECT_EQ(detectStaticPeriods(s.acc, s.field, s.time, bad).error().kind, ErrorKind::kUsage);
  StaticPeriodOptions tiny;
  tiny.window_s = 0.004;  // under one sample each side at 200 Hz
  EXPECT_EQ(detectStaticPeriods(s.acc, s.field, s.time, tiny).error().kind, ErrorKind::kInput);
  StaticPeriodOptions off;
  off.field_threshold = std::numeric_limits<double>::infinity();  // +inf switches one off
  EXPECT_TRUE(off.isValid(nullptr));
  auto cancelled = detectStaticPeriods(s.acc, s.field, s.time, {}, [](double f) { return f < 0.5; });
  EXPECT_EQ(cancelled.error().kind, ErrorKind::kCancelled);
}

}  // namespace
}  // namespace geste::analysis
