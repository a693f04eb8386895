#include "core/dsp/smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dsp_test_support.h"

namespace geste::dsp {
namespace {

using testing::doubles;
using testing::loadGolden;
using testing::maxAbs;
using testing::maxAbsDiff;

TEST(Smoothing, MovingAverageAndMedianMatchPandasCentredRolling) {
  const auto golden = loadGolden("smoothing.json");
  const std::vector<double> x = doubles(golden["x"]);
  ASSERT_EQ(golden["rolling"].size(), 6u);
  for (const auto& c : golden["rolling"]) {
    const auto window = c["window"].get<std::size_t>();
    Result<std::vector<double>> mean = movingAverage(x, {window});
    Result<std::vector<double>> median = runningMedian(x, {window});
    ASSERT_TRUE(mean.ok() && median.ok());
    const std::vector<double> mean_expected = doubles(c["mean"]);
    const std::vector<double> median_expected = doubles(c["median"]);
    EXPECT_LE(maxAbsDiff(*mean, mean_expected), 1e-12 * maxAbs(mean_expected)) << window;
    EXPECT_LE(maxAbsDiff(*median, median_expected), 1e-12 * maxAbs(median_expected)) << window;
  }
}

TEST(Smoothing, MedianRejectsAnOutlierThatTheMeanSmears) {
  std::vector<double> x(21, 1.0);
  x[10] = 100.0;
  Result<std::vector<double>> median = runningMedian(x, {5});
  Result<std::vector<double>> mean = movingAverage(x, {5});
  ASSERT_TRUE(median.ok() && mean.ok());
  EXPECT_EQ(*median, std::vector<double>(21, 1.0));
  EXPECT_NEAR((*mean)[10], (4.0 + 100.0) / 5.0, 1e-12);
  EXPECT_NEAR((*mean)[8], (4.0 + 100.0) / 5.0, 1e-12);
  EXPECT_EQ((*mean)[7], 1.0);
}

TEST(Smoothing, RunningMedianEqualsABruteForceMedianOnRandomData) {
  std::mt19937 prng(42);
  std::uniform_int_distribution<int> coarse(-5, 5);  // many ties
  for (std::size_t window : {1u, 3u, 7u, 31u}) {
    std::vector<double> x(500);
    for (double& v : x) v = coarse(prng) * 0.5;
    Result<std::vector<double>> got = runningMedian(x, {window});
    ASSERT_TRUE(got.ok());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::size_t lo = i >= window / 2 ? i - window / 2 : 0;
      const std::size_t hi = std::min(x.size(), i + window / 2 + 1);
      std::vector<double> w(x.begin() + lo, x.begin() + hi);
      std::sort(w.begin(), w.end());
      const double expected =
          w.size() % 2 == 1 ? w[w.size() / 2] : 0.5 * (w[w.size() / 2 - 1] + w[w.size() / 2]);
      ASSERT_EQ((*got)[i], expected) << "window " << window << " sample " << i;
    }
  }
}

TEST(Smoothing, MovingAverageDoesNotDriftOverMillionsOfSamples) {
  // A plain running sum of 2e6 values near 1e3 with a tiny signal loses the signal; the
  // compensated sum keeps each window's mean to ~1e-12.
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  std::vector<double> x(2'000'000);
  for (double& v : x) v = 1000.0 + u(prng);
  Result<std::vector<double>> mean = movingAverage(x, {101});
  ASSERT_TRUE(mean.ok());
  for (std::size_t i : {std::size_t{1'000'000}, std::size_t{1'999'000}}) {
    double exact = 0.0;
    for (std::size_t k = i - 50; k <= i + 50; ++k) exact += x[k] - 1000.0;
    EXPECT_NEAR((*mean)[i] - 1000.0, exact / 101.0, 1e-12) << i;
  }
}

TEST(Smoothing, EvenWindowsAndNonFiniteSamplesAreRefused) {
  const std::vector<double> x{1.0, 2.0, 3.0};
  Result<std::vector<double>> even = movingAverage(x, {4});
  ASSERT_FALSE(even.ok());
  EXPECT_NE(even.error().message.find("odd number of samples"), std::string::npos);
  EXPECT_FALSE(runningMedian(x, {0}).ok());
  const std::vector<double> bad{1.0, std::nan(""), 3.0};
  Result<std::vector<double>> nan_median = runningMedian(bad, {3});
  ASSERT_FALSE(nan_median.ok());
  EXPECT_NE(nan_median.error().message.find("sample 1 is not a finite number"),
            std::string::npos);
  EXPECT_FALSE(movingAverage(bad, {3}).ok());
  EXPECT_TRUE(movingAverage(std::vector<double>{}, {3})->empty());
}

TEST(Smoothing, OddWindowFromSeconds) {
  EXPECT_EQ(oddWindowSamples(0.1, 100.0), 11u);   // 10 samples -> nearest odd above
  EXPECT_EQ(oddWindowSamples(0.05, 100.0), 5u);
  EXPECT_EQ(oddWindowSamples(0.0, 100.0), 1u);
  EXPECT_EQ(oddWindowSamples(1.0, 1000.0), 1001u);
}

}  // namespace
}  // namespace geste::dsp
