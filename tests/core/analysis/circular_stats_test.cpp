// Circular statistics of angle series: seeded property loops over random means near ±180°, near
// 0° and anywhere, σ from 1e-3° to 30°, against an independent long-double computation (the
// samples unwrapped about the generating mean, so that their deviations are plain differences),
// the degenerate cases (empty, one sample, spreads that cancel), and the workbench's case of a
// still sensor upside down, whose roll alternates between +180° and −180°.

#include "core/analysis/circular_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace geste::analysis {
namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

// (−180, 180] in long double, by its own rule (not the code under test's).
long double wrapLd(long double a) {
  a = std::fmod(a, 360.0L);
  if (a > 180.0L) a -= 360.0L;
  if (a <= -180.0L) a += 360.0L;
  return a;
}

double angleBetween(double a, double b) {
  return static_cast<double>(wrapLd(static_cast<long double>(a) - b));
}

struct Oracle {
  long double mean = 0, std = 0, offset_mean = 0, min_offset = 0, max_offset = 0;
};

// The generating mean `reference` lies within 150° of every sample (σ ≤ 30°, |z| < 5): each
// sample lifted to reference + wrap(x − reference) puts them all on one straight stretch of
// the line, where the circular mean (long-double atan2 of the mean sine and cosine, lifted
// next to the reference) and plain differences from it need no wrapping at all.
Oracle oracle(const std::vector<double>& x, long double reference) {
  std::vector<long double> y(x.size());
  long double s = 0, c = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    y[i] = reference + wrapLd(static_cast<long double>(x[i]) - reference);
    s += std::sin(y[i] * kPi / 180.0L);
    c += std::cos(y[i] * kPi / 180.0L);
  }
  const long double mean = std::atan2(s, c) * 180.0L / kPi;
  const long double lifted = reference + wrapLd(mean - reference);
  Oracle o;
  o.mean = mean;
  o.min_offset = std::numeric_limits<long double>::infinity();
  o.max_offset = -o.min_offset;
  long double sum = 0, sum_sq = 0;
  for (const long double v : y) {
    const long double d = v - lifted;
    sum += d;
    sum_sq += d * d;
    o.min_offset = std::min(o.min_offset, d);
    o.max_offset = std::max(o.max_offset, d);
  }
  const long double n = static_cast<long double>(x.size());
  o.offset_mean = sum / n;
  o.std = std::sqrt(sum_sq / n);
  return o;
}

TEST(CircularStats, MatchesAnUnwrappedLongDoubleComputation) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> sizes(2, 2000);
  for (int trial = 0; trial < 300; ++trial) {
    // A third near ±180° (the seam), a third near 0°, a third anywhere.
    double mean0 = 0.0;
    switch (trial % 3) {
      case 0: mean0 = 180.0 + (unit(prng) - 0.5); break;
      case 1: mean0 = unit(prng) - 0.5; break;
      default: mean0 = 360.0 * unit(prng) - 180.0; break;
    }
    const double sigma = std::pow(10.0, -3.0 + std::log10(30.0e3) * unit(prng));  // 1e-3..30°
    const std::size_t n = static_cast<std::size_t>(sizes(prng));
    std::vector<double> x(n);
    for (double& v : x) {
      double z = normal(prng);
      while (std::abs(z) >= 5.0) z = normal(prng);  // keeps the oracle's premise (< 150°)
      v = static_cast<double>(wrapLd(mean0 + sigma * z));
    }
    const CircularStats s = circularStats(x);
    const Oracle o = oracle(x, mean0);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " mean " << mean0 << " sigma "
                                      << sigma << " n " << n);
    ASSERT_EQ(s.count, n);
    ASSERT_TRUE(s.mean_defined);
    EXPECT_GT(s.mean_deg, -180.0);
    EXPECT_LE(s.mean_deg, 180.0);
    // Absolute tolerances scale with the spread: the sums carry ~1e-16 per sample.
    const double tol = 1e-9 + 1e-12 * sigma;
    EXPECT_NEAR(angleBetween(s.mean_deg, static_cast<double>(o.mean)), 0.0, tol);
    EXPECT_NEAR(s.std_deg, static_cast<double>(o.std), tol + 1e-12 * static_cast<double>(o.std));
    EXPECT_NEAR(s.offset_mean_deg, static_cast<double>(o.offset_mean), tol);
    EXPECT_NEAR(s.min_offset_deg, static_cast<double>(o.min_offset), tol);
    EXPECT_NEAR(s.max_offset_deg, static_cast<double>(o.max_offset), tol);
    EXPECT_NEAR(angleBetween(s.min_deg, s.mean_deg + s.min_offset_deg), 0.0, 1e-9);
    EXPECT_NEAR(angleBetween(s.max_deg, s.mean_deg + s.max_offset_deg), 0.0, 1e-9);
    // The circular mean zeroes Σ sin d, so |Σ d| = |Σ (d − sin d)| ≤ Σ |d|³ / 6 (radians).
    double cube = 0.0;
    for (const double v : x) {
      const double d = angleBetween(v, s.mean_deg) * (static_cast<double>(kPi) / 180.0);
      cube += std::abs(d * d * d) / 6.0;
    }
    const double bound_deg = cube / static_cast<double>(n) * (180.0 / static_cast<double>(kPi));
    EXPECT_LE(std::abs(s.offset_mean_deg), bound_deg + tol);
    // The generating mean is where the sample mean should be (5 standard errors).
    EXPECT_LT(std::abs(angleBetween(s.mean_deg, mean0)), 5.0 * sigma / std::sqrt(n) + 1e-9);
    if (n >= 200) {
      EXPECT_NEAR(s.std_deg, sigma, 0.25 * sigma);
    }
  }
}

TEST(CircularStats, AnglesNeedNotBeWrapped) {
  std::mt19937 prng(42);
  std::normal_distribution<double> normal(0.0, 2.0);
  std::uniform_int_distribution<int> turns(-5, 5);
  std::vector<double> wrapped(500), unwrapped(500);
  for (std::size_t i = 0; i < wrapped.size(); ++i) {
    wrapped[i] = static_cast<double>(wrapLd(179.0 + normal(prng)));
    unwrapped[i] = wrapped[i] + 360.0 * turns(prng);
  }
  const CircularStats a = circularStats(wrapped);
  const CircularStats b = circularStats(unwrapped);
  ASSERT_TRUE(a.mean_defined && b.mean_defined);
  EXPECT_NEAR(angleBetween(a.mean_deg, b.mean_deg), 0.0, 1e-9);
  EXPECT_NEAR(a.std_deg, b.std_deg, 1e-9);
  EXPECT_NEAR(a.min_offset_deg, b.min_offset_deg, 1e-9);
  EXPECT_NEAR(a.max_offset_deg, b.max_offset_deg, 1e-9);
}

// The workbench's case: a still sensor upside down, roll 180° with the noise of a 2 Hz
// low-passed TRIAD (σ 0.016°), so the samples alternate between ≈ 179.98° and ≈ −179.98°.
// Linear statistics give a mean near 0° and σ near 180°; the circular ones the truth.
TEST(CircularStats, StillSensorUpsideDownIsAt180WithItsNoise) {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.016);
  std::vector<double> roll(2000);
  for (double& r : roll) r = static_cast<double>(wrapLd(180.0 + noise(prng)));
  double sum = 0.0, sum_sq = 0.0;
  for (const double r : roll) sum += r;
  const double linear_mean = sum / roll.size();
  for (const double r : roll) sum_sq += (r - linear_mean) * (r - linear_mean);
  EXPECT_GT(std::sqrt(sum_sq / roll.size()), 170.0);  // what the linear σ says

  const CircularStats s = circularStats(roll);
  ASSERT_TRUE(s.mean_defined);
  EXPECT_NEAR(angleBetween(s.mean_deg, 180.0), 0.0, 0.002);
  EXPECT_NEAR(s.std_deg, 0.016, 0.001);
  EXPECT_GT(s.resultant_length, 0.9999);
  // The arc of the samples crosses the seam: it starts below 180° and ends above −180°.
  EXPECT_GT(s.min_deg, 179.9);
  EXPECT_LT(s.max_deg, -179.9);
  EXPECT_LT(s.min_offset_deg, 0.0);
  EXPECT_GT(s.max_offset_deg, 0.0);
  EXPECT_LT(s.max_offset_deg - s.min_offset_deg, 0.2);
}

TEST(CircularStats, EmptyHasNoMean) {
  const CircularStats s = circularStats({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_FALSE(s.mean_defined);
  EXPECT_EQ(s.resultant_length, 0.0);
  EXPECT_TRUE(std::isnan(s.mean_deg));
  EXPECT_TRUE(std::isnan(s.std_deg));
  EXPECT_TRUE(std::isnan(s.min_deg));
}

TEST(CircularStats, OneSampleIsItsOwnMean) {
  for (const double x : {179.5, -180.0, 180.0, 0.0, -37.25, 540.0}) {
    const double v[] = {x};
    const CircularStats s = circularStats(v);
    SCOPED_TRACE(x);
    ASSERT_TRUE(s.mean_defined);
    EXPECT_EQ(s.count, 1u);
    const double wrapped = static_cast<double>(wrapLd(x));
    EXPECT_EQ(s.mean_deg, wrapped);
    EXPECT_EQ(s.std_deg, 0.0);
    EXPECT_EQ(s.min_offset_deg, 0.0);
    EXPECT_EQ(s.max_offset_deg, 0.0);
    EXPECT_EQ(s.min_deg, wrapped);
    EXPECT_EQ(s.max_deg, wrapped);
    EXPECT_DOUBLE_EQ(s.resultant_length, 1.0);
  }
}

TEST(CircularStats, EvenSpreadsHaveNoMean) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> start(-180.0, 180.0);
  for (int k = 2; k <= 60; ++k) {
    for (const double first : {0.0, 90.0, start(prng), start(prng)}) {
      std::vector<double> x;
      for (int i = 0; i < k; ++i) x.push_back(first + 360.0 * i / k);
      const CircularStats s = circularStats(x);
      SCOPED_TRACE(::testing::Message() << k << " angles from " << first);
      EXPECT_EQ(s.count, static_cast<std::size_t>(k));
      EXPECT_FALSE(s.mean_defined);
      EXPECT_LT(s.resultant_length, kMinResultantLength);
      EXPECT_TRUE(std::isnan(s.mean_deg));
      EXPECT_TRUE(std::isnan(s.std_deg));
    }
  }
  // Two opposite angles cancel; the same two with a third do not.
  const double opposite[] = {10.0, -170.0};
  EXPECT_FALSE(circularStats(opposite).mean_defined);
  const double three[] = {10.0, -170.0, 10.0};
  const CircularStats s = circularStats(three);
  ASSERT_TRUE(s.mean_defined);
  EXPECT_NEAR(s.mean_deg, 10.0, 1e-12);
  EXPECT_NEAR(s.resultant_length, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(s.max_offset_deg, 180.0, 1e-12);  // the opposite sample is 180° away
}

TEST(CircularStats, ANonFiniteSampleLeavesTheMeanUndefined) {
  const double x[] = {1.0, std::nan(""), 2.0};
  const CircularStats s = circularStats(x);
  EXPECT_EQ(s.count, 3u);
  EXPECT_FALSE(s.mean_defined);
  EXPECT_TRUE(std::isnan(s.mean_deg));
  EXPECT_TRUE(std::isnan(s.resultant_length));
}

TEST(CircularStats, MeanFromSumsFoldsMinus180) {
  const CircularMean m = circularMeanFromSums(-0.0, -2.0, 2);
  ASSERT_TRUE(m.defined);
  EXPECT_EQ(m.mean_deg, 180.0);
  EXPECT_DOUBLE_EQ(m.resultant_length, 1.0);
  EXPECT_FALSE(circularMeanFromSums(0.0, 0.0, 0).defined);
}

}  // namespace
}  // namespace geste::analysis
