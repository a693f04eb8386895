#include "core/dsp/detrend.h"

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

TEST(Detrend, MatchesScipySignalDetrend) {
  const auto golden = loadGolden("smoothing.json");
  ASSERT_EQ(golden["detrend"].size(), 5u);
  for (const auto& c : golden["detrend"]) {
    const std::vector<double> x = doubles(c["x"]);
    const double scale = std::max(1.0, maxAbs(x));
    EXPECT_LE(maxAbsDiff(detrend(x, DetrendType::kLinear), doubles(c["linear"])), 1e-12 * scale)
        << x.size();
    EXPECT_LE(maxAbsDiff(detrend(x, DetrendType::kConstant), doubles(c["constant"])),
              1e-12 * scale)
        << x.size();
  }
}

TEST(Detrend, RemovesAnyLineExactlyOnLongRecordings) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int trial = 0; trial < 10; ++trial) {
    const double a = u(prng);
    const double b = u(prng) * 1e-4;
    std::vector<double> x(1'000'000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = a + b * i;
    EXPECT_LT(maxAbs(detrend(x)), 1e-9 * (std::abs(a) + std::abs(b) * x.size()));
  }
  EXPECT_TRUE(detrend(std::vector<double>{}).empty());
}

TEST(Derivative, MatchesNumpyGradientUniformAndIrregular) {
  const auto golden = loadGolden("smoothing.json");
  ASSERT_EQ(golden["gradient"].size(), 3u);
  for (const auto& c : golden["gradient"]) {
    const std::vector<double> x = doubles(c["x"]);
    Result<std::vector<double>> uniform = derivative(x, c["sample_rate_hz"].get<double>());
    Result<std::vector<double>> irregular = derivative(x, doubles(c["times_s"]));
    ASSERT_TRUE(uniform.ok() && irregular.ok());
    const std::vector<double> eu = doubles(c["uniform"]);
    const std::vector<double> ei = doubles(c["nonuniform"]);
    EXPECT_LE(maxAbsDiff(*uniform, eu), 1e-12 * maxAbs(eu)) << x.size();
    EXPECT_LE(maxAbsDiff(*irregular, ei), 1e-12 * maxAbs(ei)) << x.size();
  }
}

TEST(Derivative, IsExactForQuadraticsInsideEvenOnIrregularTimes) {
  // The three-point formula on uneven steps is second-order: exact on a parabola.
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> step(0.5e-3, 1.5e-3);
  std::vector<double> t(1000);
  std::vector<double> x(t.size());
  double time = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = (time += step(prng));
    x[i] = 3.0 * t[i] * t[i] - 2.0 * t[i] + 1.0;
  }
  Result<std::vector<double>> d = derivative(x, t);
  ASSERT_TRUE(d.ok());
  for (std::size_t i = 1; i + 1 < t.size(); ++i) EXPECT_NEAR((*d)[i], 6.0 * t[i] - 2.0, 1e-7);
}

TEST(Derivative, RefusesTooFewSamplesBadRatesAndNonIncreasingTimes) {
  const std::vector<double> one{1.0};
  EXPECT_NE(derivative(one, 100.0).error().message.find("at least 2 samples, found 1"),
            std::string::npos);
  const std::vector<double> x{1.0, 2.0, 3.0};
  EXPECT_NE(derivative(x, 0.0).error().message.find("positive sample rate, found 0 Hz"),
            std::string::npos);
  const std::vector<double> t{0.0, 0.1, 0.1};
  Result<std::vector<double>> bad = derivative(x, t);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("at sample 2"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(derivative(x, std::vector<double>{0.0, 1.0}).ok());
}

}  // namespace
}  // namespace geste::dsp
