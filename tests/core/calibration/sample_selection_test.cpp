#include "core/calibration/sample_selection.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "calibration_test_support.h"

namespace geste::calib {
namespace {

using testing::accelLikeModel;

constexpr double kRate = 200.0;

// A slow tumble (gravity turning at ~40°/s) with noise: what a good calibration looks like.
std::vector<Vec3> tumble(const LinearModel& m, double seconds, std::mt19937& prng,
                         std::vector<Vec3>* acc = nullptr, double norm = 9.81) {
  std::normal_distribution<double> noise(0.0, 1.4e-4);
  const Mat3 inverse = m.K.inverse();
  std::vector<Vec3> r;
  for (int i = 0; i < seconds * kRate; ++i) {
    const double t = i / kRate;
    const double th = 0.7 * t, ph = 0.23 * t;
    const Vec3 f = norm * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    if (acc) acc->push_back(f);
    r.push_back(inverse * f + m.b + Vec3(noise(prng), noise(prng), noise(prng)));
  }
  return r;
}

TEST(SampleSelection, CleanTumbleKeepsEverything) {
  std::mt19937 prng(42);
  const LinearModel m = accelLikeModel();
  const auto r = tumble(m, 30.0, prng);
  const Selection s = selectQuasiStatic(r, m, 9.81, kRate, {});
  EXPECT_EQ(s.used, r.size());
  EXPECT_EQ(s.rejected_motion + s.rejected_norm, 0u);
  EXPECT_TRUE(s.rejected_runs.empty());
  EXPECT_GT(s.motion_threshold, 0.0);
}

// Shaking (3 m/s² at 4 Hz for 1 s) and a sustained push (0.5 m/s² for 2 s) are both found,
// each with its guard, and nothing else is rejected.
TEST(SampleSelection, ParasiticAccelerationsAreRejected) {
  std::mt19937 prng(42);
  const LinearModel m = accelLikeModel();
  std::vector<Vec3> f;
  auto r = tumble(m, 30.0, prng, &f);
  const Mat3 inverse = m.K.inverse();
  auto inject = [&](double t0, double t1, auto acc) {
    for (int i = static_cast<int>(t0 * kRate); i < t1 * kRate; ++i) {
      r[i] += inverse * acc(i / kRate, f[i]);
    }
  };
  inject(8.0, 9.0, [](double t, const Vec3&) -> Vec3 {
    return Vec3(3.0 * std::sin(2 * kPi * 4 * t), 0, 2.0 * std::cos(2 * kPi * 4 * t));
  });
  // (-> Vec3: an Eigen expression of a temporary must not outlive the lambda)
  inject(20.0, 22.0, [](double, const Vec3& g) -> Vec3 { return 0.5 * g.normalized(); });
  const Selection s = selectQuasiStatic(r, m, 9.81, kRate, {});
  EXPECT_GT(s.rejected_motion, static_cast<std::size_t>(0.9 * kRate));
  EXPECT_GT(s.rejected_norm, static_cast<std::size_t>(0.8 * kRate));  // the push's edges are
                                                                      // caught as motion
  for (int i = 0; i < static_cast<int>(r.size()); ++i) {
    const double t = i / kRate;
    const bool shaken = t >= 8.0 && t < 9.0;
    const bool pushed = t >= 20.2 && t < 21.8;  // the low-passed norm needs a moment
    if (shaken || pushed) {
      EXPECT_EQ(s.use[i], 0) << t;
    }
    if (t < 7.0 || (t > 10.0 && t < 19.0) || t > 23.0) {
      EXPECT_EQ(s.use[i], 1) << t;
    }
  }
  EXPECT_EQ(s.rejected_runs.size(), 2u);
}

TEST(SampleSelection, DisturbedFieldIsRejected) {
  std::mt19937 prng(42);
  LinearModel m;
  m.K = Vec3(6.2, 6.2, 6.0).asDiagonal();
  m.b = Vec3(0.36, 0.6, 0.44);
  auto r = tumble(m, 20.0, prng, nullptr, 1.0);
  for (int i = 1000; i < 1600; ++i) r[i] = m.b + 1.5 * (r[i] - m.b);  // |H| × 1.5
  const Selection s = rejectFieldOutliers(r, m, 1.0, kRate, {});
  EXPECT_EQ(s.rejected_motion, 0u);
  EXPECT_GE(s.rejected_norm, 600u);
  // Plus, on each side, the guard (0.25 s) and the low-pass's reach on a 50 % step (< 0.2 s).
  EXPECT_LE(s.rejected_norm, 600u + 2 * (50u + 40u));
  EXPECT_EQ(s.use[1300], 0);
  EXPECT_EQ(s.use[500], 1);
}

TEST(SampleSelection, StillRuns) {
  const LinearModel m = accelLikeModel();
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 1.4e-4);
  std::vector<Vec3> r;
  const Mat3 inverse = m.K.inverse();
  for (int i = 0; i < 2000; ++i) {
    const double t = i / kRate;
    // still for 3 s, turning for 4 s, still for 3 s
    const double th = t < 3.0 ? 0.0 : t < 7.0 ? 0.5 * (t - 3.0) : 2.0;
    const Vec3 f = 9.81 * Vec3(std::sin(th), 0.0, std::cos(th));
    r.push_back(inverse * f + m.b + Vec3(noise(prng), noise(prng), noise(prng)));
  }
  const auto runs = stillRuns(r, m, 9.81, kRate, 0.5, 0.015, 1.0);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].begin, 0u);
  EXPECT_NEAR(runs[0].end / kRate, 3.0, 0.3);
  EXPECT_NEAR(runs[1].begin / kRate, 7.0, 0.3);
  EXPECT_EQ(runs[1].end, r.size());
}

TEST(SampleSelection, LowpassedLeavesShortSeriesAlone) {
  const std::vector<double> x = {1.0, 2.0, 3.0};
  EXPECT_EQ(lowpassed(x, 2.0, 200.0), x);
  EXPECT_EQ(lowpassed(x, 150.0, 200.0), x);  // cut-off above Nyquist: unfiltered
}

}  // namespace
}  // namespace geste::calib
