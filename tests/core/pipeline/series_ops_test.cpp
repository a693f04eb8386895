// Angle unwrapping and wrapping against numpy (golden file), gap filling, and the low-pass of
// several curves (zero-phase against scipy's sosfiltfilt; causal primed on the first sample).

#include "core/pipeline/series_ops.h"

#include "core/attitude/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

namespace geste::pipeline {
namespace {

nlohmann::json golden() {
  std::ifstream in(std::string(GESTE_TEST_DATA_DIR) + "/pipeline/unwrap_golden.json");
  EXPECT_TRUE(in.good());
  return nlohmann::json::parse(in);
}

TEST(SeriesOps, UnwrapEqualsNumpyExactlyAndWrapGivesTheInputBack) {
  const nlohmann::json g = golden();
  ASSERT_EQ(g["cases"].size(), 4u);
  for (const auto& c : g["cases"]) {
    SCOPED_TRACE(c["name"].get<std::string>());
    std::vector<double> x = c["input"].get<std::vector<double>>();
    const auto unwrapped = c["unwrapped"].get<std::vector<double>>();
    const auto wrapped = c["wrapped"].get<std::vector<double>>();
    unwrapDeg(x);
    ASSERT_EQ(x.size(), unwrapped.size());
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(x[i], unwrapped[i]) << "sample " << i;
    wrapDeg(x);
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_GT(x[i], -180.0);
      EXPECT_LE(x[i], 180.0);
      EXPECT_NEAR(std::remainder(x[i] - wrapped[i], 360.0), 0.0, 1e-12) << "sample " << i;
    }
  }
}

// wrapDeg skips std::remainder; it must still give attitude::wrapDeg180's value, bit for bit
// (the bench and the tests compare angles to the last bit), at every edge: ±180, the multiples
// of 360 (signed zeros), halves of a turn, huge values, NaN.
TEST(SeriesOps, WrapGivesWrapDeg180sBitsEverywhere) {
  std::vector<double> x;
  for (double k = -40.0; k <= 40.0; k += 1.0) {
    for (double offset : {-180.0, 180.0, 0.0, -0.0, 1e-13, -1e-13, 179.99999999999997}) {
      x.push_back(360.0 * k + offset);
      x.push_back(std::nextafter(x.back(), 1e300));
      x.push_back(std::nextafter(x[x.size() - 2], -1e300));
    }
  }
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> small(-1e4, 1e4), large(-1e17, 1e17);
  for (int i = 0; i < 200000; ++i) x.push_back(i % 10 == 0 ? large(prng) : small(prng));
  for (double v : {0x1p50, -0x1p50, 0x1p55, 1e300, -1e300, 5e-324}) x.push_back(v);
  std::vector<double> y = x;
  wrapDeg(y);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double expected = attitude::wrapDeg180(x[i]);
    ASSERT_EQ(std::signbit(y[i]), std::signbit(expected)) << x[i];
    ASSERT_EQ(y[i], expected) << std::hexfloat << x[i];
  }
  std::vector<double> nan{std::numeric_limits<double>::quiet_NaN()};
  wrapDeg(nan);
  EXPECT_TRUE(std::isnan(nan[0]));
}

TEST(SeriesOps, UnwrappedStepsAreBelowHalfATurnAndEqualModulo360) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), step(-170.0, 170.0);
  std::vector<double> truth(5000), x(5000);
  truth[0] = angle(prng);
  for (std::size_t i = 1; i < truth.size(); ++i) truth[i] = truth[i - 1] + step(prng);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = attitude::wrapDeg180(truth[i]);
  unwrapDeg(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    // Steps under 180° are recovered: the unwrapped series is the truth shifted by whole turns.
    EXPECT_NEAR(x[i] - truth[i], x[0] - truth[0], 1e-9) << i;
    if (i > 0) {
      EXPECT_LT(std::abs(x[i] - x[i - 1]), 180.0);
    }
  }
  unwrapDeg(std::span<double>());  // empty: nothing to do, no crash
}

TEST(SeriesOps, LowpassOfTheUnwrappedSpinEqualsScipy) {
  const nlohmann::json g = golden();
  std::vector<double> x = g["cases"][0]["input"].get<std::vector<double>>();
  const auto expected = g["lowpass"]["filtered_unwrapped"].get<std::vector<double>>();
  unwrapDeg(x);
  const std::span<double> channels[] = {x};
  ASSERT_TRUE(lowpassChannels(channels, 200.0, 2.0, 5, true, "{lowpass_hz}").ok());
  double lo = 1e300, hi = -1e300;
  for (double v : expected) lo = std::min(lo, v), hi = std::max(hi, v);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], expected[i], 1e-9 * (hi - lo));
}

TEST(SeriesOps, ConstantCurvesPassBothFiltersUnchanged) {
  for (bool zero_phase : {true, false}) {
    std::vector<double> a(1000, 42.5), b(1000, -3.0);
    const std::span<double> channels[] = {a, b};
    ASSERT_TRUE(lowpassChannels(channels, 1000.0, 2.0, 5, zero_phase, "{lowpass_hz}").ok());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_NEAR(a[i], 42.5, 1e-9) << zero_phase << " " << i;
      ASSERT_NEAR(b[i], -3.0, 1e-9) << zero_phase << " " << i;
    }
  }
}

TEST(SeriesOps, CausalFilterDelaysAStepWhereZeroPhaseDoesNot) {
  std::vector<double> causal(2000, 0.0);
  for (std::size_t i = 1000; i < causal.size(); ++i) causal[i] = 1.0;
  std::vector<double> zero = causal;
  const std::span<double> c1[] = {causal};
  const std::span<double> c2[] = {zero};
  ASSERT_TRUE(lowpassChannels(c1, 1000.0, 5.0, 4, false, "x").ok());
  ASSERT_TRUE(lowpassChannels(c2, 1000.0, 5.0, 4, true, "x").ok());
  // Zero phase: the step's half-way point stays at the step; causal: it comes later.
  EXPECT_NEAR(zero[1000], 0.5, 0.02);
  EXPECT_LT(causal[1000], 0.05);
  EXPECT_LT(causal[999], 1e-12);  // causal: nothing before the step
}

TEST(SeriesOps, FilterErrorsNameTheOption) {
  std::vector<double> shortie(10, 1.0), ok(1000, 1.0);
  const std::span<double> s[] = {shortie};
  Status st = lowpassChannels(s, 200.0, 2.0, 5, true, "{lowpass_hz}");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("{lowpass_hz}: "), std::string::npos) << st.error().message;
  const std::span<double> o[] = {ok};
  st = lowpassChannels(o, 200.0, 150.0, 5, true, "{prefilter_hz}");  // above Nyquist
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message.rfind("{prefilter_hz}: ", 0), 0u) << st.error().message;
  st = lowpassChannels(o, 200.0, 2.0, 5, true, "x", [](double) { return false; });
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().kind, ErrorKind::kCancelled);
}

TEST(SeriesOps, FillGapsInterpolatesLinearlyAndHoldsTheEnds) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v = {nan, nan, 1.0, nan, nan, 4.0, 5.0, nan};
  EXPECT_EQ(fillGaps(v, false), 5u);
  const std::vector<double> expected = {1.0, 1.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.0};
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_DOUBLE_EQ(v[i], expected[i]) << i;
  std::vector<double> none = {1.0, 2.0};
  EXPECT_EQ(fillGaps(none, false), 0u);
  std::vector<double> all = {nan, nan, nan};
  EXPECT_EQ(fillGaps(all, false), 3u);
  EXPECT_TRUE(std::isnan(all[1]));
}

TEST(SeriesOps, CircularGapsTakeTheShortWayRound) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v = {170.0, nan, nan, nan, -170.0};
  EXPECT_EQ(fillGaps(v, true), 3u);
  EXPECT_DOUBLE_EQ(v[1], 175.0);
  EXPECT_DOUBLE_EQ(v[2], 180.0);  // through the seam, wrapped to (−180, 180]
  EXPECT_DOUBLE_EQ(v[3], -175.0);
  std::vector<double> linear = {170.0, nan, -170.0};
  fillGaps(linear, false);
  EXPECT_DOUBLE_EQ(linear[1], 0.0);  // the same gap, not circular: through 0
}

// The odd extension about a fitted end point: a straight line runs on exactly; a noisy one
// runs on about the fitted line (not about its last, noisy sample); a window of 1 is scipy's
// odd extension about the end sample.
TEST(SeriesOps, OddExtensionAboutAFitContinuesTheLine) {
  std::vector<double> line(50);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = 3.0 - 0.25 * static_cast<double>(i);
  const std::vector<double> after = oddExtensionAboutFit(line, 20, 10, false);
  const std::vector<double> before = oddExtensionAboutFit(line, 20, 10, true);
  ASSERT_EQ(after.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_NEAR(after[k], 3.0 - 0.25 * static_cast<double>(50 + k), 1e-12);
    EXPECT_NEAR(before[k], 3.0 - 0.25 * (static_cast<double>(k) - 20.0), 1e-12);
  }
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<double> noisy(line);
  for (double& v : noisy) v += noise(prng);
  noisy.back() += 1.0;  // one bad last sample
  const std::vector<double> fitted = oddExtensionAboutFit(noisy, 10, 40, false);
  const std::vector<double> scipy_odd = oddExtensionAboutFit(noisy, 10, 1, false);
  for (std::size_t k = 0; k < 10; ++k) {
    const double want = 3.0 - 0.25 * static_cast<double>(50 + k);
    EXPECT_NEAR(fitted[k], want, 0.5) << k;
    EXPECT_DOUBLE_EQ(scipy_odd[k], 2.0 * noisy.back() - noisy[48 - k]);
  }
  EXPECT_GT(std::abs(scipy_odd[0] - (3.0 - 0.25 * 50.0)), 1.5);  // the bad sample, doubled
}

TEST(SeriesOps, DescribesTheFilterAsTheFilterCommandDoes) {
  EXPECT_EQ(describeLowpass(2.0, 5, true), "butterworth lowpass order 5, 2 Hz, zero-phase");
  EXPECT_NE(describeLowpass(2.0, 5, false).find("causal"), std::string::npos);
}

}  // namespace
}  // namespace geste::pipeline
