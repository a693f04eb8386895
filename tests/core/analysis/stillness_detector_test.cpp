// StillnessDetector (pass 1 of detectStaticPeriods, one sample at a time) against a direct
// two-pass computation of each centred window's deviations on random still / moving data, and
// its delay: a verdict comes half a window after its sample, the last ones at finish().

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/analysis/static_periods.h"

namespace geste::analysis {
namespace {

// The three deviations of the window [lo, hi), computed directly (two passes, long double).
struct Deviations {
  double acc_var = 0.0, norm_var = 0.0, field_var = 0.0;
};

Deviations direct(const std::vector<Vec3>& acc, const std::vector<Vec3>& field, std::size_t lo,
                  std::size_t hi) {
  auto var = [&](auto feature) {
    long double mean = 0.0L;
    for (std::size_t j = lo; j < hi; ++j) mean += feature(j);
    mean /= static_cast<long double>(hi - lo);
    long double s = 0.0L;
    for (std::size_t j = lo; j < hi; ++j) s += (feature(j) - mean) * (feature(j) - mean);
    return static_cast<double>(s / static_cast<long double>(hi - lo));
  };
  Deviations d;
  for (int k = 0; k < 3; ++k) {
    d.acc_var += var([&](std::size_t j) { return static_cast<long double>(acc[j][k]); });
    d.field_var += var([&](std::size_t j) { return static_cast<long double>(field[j][k]); });
  }
  d.norm_var = var([&](std::size_t j) { return static_cast<long double>(acc[j].norm()); });
  return d;
}

TEST(StillnessDetector, VerdictsEqualTheCentredWindowComputedDirectly) {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  StaticPeriodOptions o;
  const std::size_t half = 12;
  for (int trial = 0; trial < 5; ++trial) {
    // Still stretches (noise only) and moving ones (a ramp and a wobble), random lengths.
    std::vector<Vec3> acc, field;
    bool moving = false;
    while (acc.size() < 2000) {
      const std::size_t len = 20 + prng() % 200;
      for (std::size_t j = 0; j < len; ++j) {
        const double t = static_cast<double>(acc.size()) * 0.005;
        Vec3 a(0.02 * noise(prng), 0.02 * noise(prng), 9.81 + 0.02 * noise(prng));
        Vec3 h(0.4 + 0.0012 * noise(prng), 0.0012 * noise(prng), -0.9 + 0.0012 * noise(prng));
        if (moving) {
          a += Vec3(std::sin(7 * t), 0.5 * std::cos(5 * t), 0.3 * std::sin(3 * t));
          h += Vec3(0.05 * std::sin(2 * t), 0.05 * std::cos(2 * t), 0.0);
        }
        acc.push_back(a);
        field.push_back(h);
      }
      moving = !moving;
    }
    StillnessDetector detector(o, half);
    std::vector<unsigned char> verdicts;
    for (std::size_t i = 0; i < acc.size(); ++i) {
      detector.push(acc[i], field[i], verdicts);
      ASSERT_EQ(verdicts.size(), i >= half ? i - half + 1 : 0u);
    }
    detector.finish(verdicts);
    ASSERT_EQ(verdicts.size(), acc.size());
    std::size_t still = 0, checked = 0;
    const double acc_limit = o.acc_threshold_mps2 * o.acc_threshold_mps2;
    const double norm_limit = o.acc_norm_threshold_mps2 * o.acc_norm_threshold_mps2;
    const double field_limit = o.field_threshold * o.field_threshold;
    for (std::size_t i = 0; i < acc.size(); ++i) {
      const std::size_t lo = i >= half ? i - half : 0;
      const std::size_t hi = std::min(acc.size(), i + half + 1);
      const Deviations d = direct(acc, field, lo, hi);
      // Running sums and two passes may round differently right at a threshold.
      const double margin = 1e-9;
      if (std::abs(d.acc_var - acc_limit) < margin * acc_limit ||
          std::abs(d.norm_var - norm_limit) < margin * norm_limit ||
          std::abs(d.field_var - field_limit) < margin * field_limit) {
        continue;
      }
      const bool expected = d.acc_var <= acc_limit && d.norm_var <= norm_limit &&
                            d.field_var <= field_limit;
      ASSERT_EQ(verdicts[i] != 0, expected) << "trial " << trial << " sample " << i;
      still += expected ? 1 : 0;
      ++checked;
    }
    EXPECT_GT(checked, acc.size() - 5);
    EXPECT_GT(still, acc.size() / 5);             // both kinds occur
    EXPECT_LT(still, acc.size() - acc.size() / 5);
  }
}

TEST(StillnessDetector, HalfWindowIsTheBatchsRule) {
  EXPECT_EQ(StillnessDetector::halfWindow(0.25, 1.0 / 200.0), 25u);
  EXPECT_EQ(StillnessDetector::halfWindow(0.25, 1.0 / 10.0), 1u);
  EXPECT_EQ(StillnessDetector::halfWindow(0.25, 1.0), 0u);  // the batch refuses this rate
}

TEST(StillnessDetector, AShortSeriesIsDecidedAtFinish) {
  StaticPeriodOptions o;
  StillnessDetector detector(o, 25);
  std::vector<unsigned char> verdicts;
  for (int i = 0; i < 10; ++i) detector.push(Vec3(0, 0, 9.81), Vec3(0.4, 0, -0.9), verdicts);
  EXPECT_TRUE(verdicts.empty());
  detector.finish(verdicts);
  ASSERT_EQ(verdicts.size(), 10u);
  for (unsigned char v : verdicts) EXPECT_EQ(v, 1);  // constant: still
}

}  // namespace
}  // namespace geste::analysis
