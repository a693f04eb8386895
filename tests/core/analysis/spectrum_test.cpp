// Welch's PSD and the autocorrelation against scipy/numpy (tests/data/analysis/welch.json, made
// by make_golden.py), and against what a sine and white noise must give.

#include "core/analysis/spectrum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "core/common/math_types.h"

namespace geste::analysis {
namespace {

nlohmann::json golden() {
  std::ifstream in(std::string(GESTE_TEST_DATA_DIR) + "/analysis/welch.json");
  EXPECT_TRUE(in.good()) << "tests/data/analysis/welch.json missing";
  return nlohmann::json::parse(in);
}

TEST(Spectrum, WelchMatchesScipy) {
  const auto data = golden();
  ASSERT_GE(data["welch"].size(), 7u);
  for (const auto& c : data["welch"]) {
    const auto x = c["x"].get<std::vector<double>>();
    const auto f = c["f"].get<std::vector<double>>();
    const auto psd = c["psd"].get<std::vector<double>>();
    WelchOptions options;
    options.segment_samples = c["nperseg"].get<std::size_t>();
    if (!c["noverlap"].is_null()) options.overlap_samples = c["noverlap"].get<std::size_t>();
    options.detrend_constant = c["detrend"].get<bool>();
    auto out = welchPsd(x, c["fs"].get<double>(), options);
    ASSERT_TRUE(out.ok()) << c["name"];
    ASSERT_EQ(out->psd.size(), psd.size()) << c["name"];
    // Tolerance: 1e-10 of the spectrum's peak (the FFTs differ by rounding; observed ~1e-15).
    const double peak = *std::max_element(psd.begin(), psd.end());
    for (std::size_t k = 0; k < psd.size(); ++k) {
      EXPECT_NEAR(out->frequency_hz[k], f[k], 1e-12 * f.back()) << c["name"] << " bin " << k;
      EXPECT_NEAR(out->psd[k], psd[k], 1e-10 * peak) << c["name"] << " bin " << k;
    }
  }
}

TEST(Spectrum, SinePowerLandsInItsBin) {
  // A 5 Hz sine of amplitude 2 (power A²/2 = 2) at 100 Hz with 200-sample segments: 5 Hz is
  // bin 10 exactly. The Hann window spreads it over bins 9–11 and its density integrates to
  // the sine's power.
  std::vector<double> x(2000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 * std::sin(2 * kPi * 5.0 * i / 100.0) + 7.0;
  WelchOptions options;
  options.segment_samples = 200;
  auto out = welchPsd(x, 100.0, options);
  ASSERT_TRUE(out.ok());
  const auto peak = std::max_element(out->psd.begin(), out->psd.end()) - out->psd.begin();
  EXPECT_EQ(peak, 10);
  EXPECT_EQ(out->segments, 19u);  // (2000 − 100) / 100
  double power = 0.0;
  for (double p : out->psd) power += p * 0.5;  // bin width 100 / 200 Hz
  EXPECT_NEAR(power, 2.0, 1e-9);
  EXPECT_LT(out->psd[0], 1e-20);  // the offset (7) is removed segment by segment
}

TEST(Spectrum, WhiteNoiseDensityIsTwoSigmaSquaredOverFs) {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<double> x(200000);
  for (double& v : x) v = noise(prng);
  auto out = welchPsd(x, 250.0, {});
  ASSERT_TRUE(out.ok());
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < out->psd.size(); ++k) mean += out->psd[k];
  mean /= static_cast<double>(out->psd.size() - 2);
  EXPECT_NEAR(mean, 2.0 * 0.25 / 250.0, 0.02 * 2.0 * 0.25 / 250.0);
}

TEST(Spectrum, WelchRefusesWhatItCannotDo) {
  const std::vector<double> one = {1.0};
  EXPECT_FALSE(welchPsd(one, 100.0).ok());
  const std::vector<double> x(300, 1.0);
  EXPECT_FALSE(welchPsd(x, 0.0).ok());
  WelchOptions bad;
  bad.segment_samples = 64;
  bad.overlap_samples = 64;
  EXPECT_EQ(welchPsd(x, 100.0, bad).error().kind, ErrorKind::kUsage);
  // An explicit overlap that no longer fits once the segment is cut to a short signal.
  WelchOptions cut;
  cut.segment_samples = 512;
  cut.overlap_samples = 400;
  EXPECT_EQ(welchPsd(x, 100.0, cut).error().kind, ErrorKind::kUsage);
  std::vector<double> nan = x;
  nan[7] = std::nan("");
  EXPECT_FALSE(welchPsd(nan, 100.0).ok());
}

TEST(Spectrum, AutocorrelationMatchesNumpy) {
  const auto data = golden();
  for (const auto& c : data["autocorrelation"]) {
    const auto x = c["x"].get<std::vector<double>>();
    const auto r = c["r"].get<std::vector<double>>();
    const auto out = autocorrelation(x, c["max_lag"].get<std::size_t>());
    ASSERT_EQ(out.size(), r.size());
    for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(out[k], r[k], 1e-12) << c["name"] << k;
  }
}

TEST(Spectrum, AutocorrelationMatchesTheDirectSum) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t n : {2u, 3u, 17u, 64u, 100u, 257u}) {
    std::vector<double> x(n);
    for (double& v : x) v = u(prng) + 0.5;
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(n);
    double r0 = 0.0;
    for (double v : x) r0 += (v - mean) * (v - mean);
    const auto out = autocorrelation(x, n + 10);  // cut to n − 1
    ASSERT_EQ(out.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      double s = 0.0;
      for (std::size_t i = 0; i + k < n; ++i) s += (x[i] - mean) * (x[i + k] - mean);
      EXPECT_NEAR(out[k], s / r0, 1e-12) << "n " << n << " lag " << k;
    }
  }
  const std::vector<double> constant(50, 0.1);
  const auto flat = autocorrelation(constant, 5);
  EXPECT_EQ(flat, (std::vector<double>{1, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(autocorrelation({}, 5).empty());
}

TEST(Spectrum, ParabolicPeakOffsetIsExactOnAParabola) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-0.49, 0.49);
  for (int trial = 0; trial < 100; ++trial) {
    const double vertex = u(prng);
    auto y = [vertex](double x) { return 3.0 - 2.0 * (x - vertex) * (x - vertex); };
    EXPECT_NEAR(parabolicPeakOffset(y(-1), y(0), y(1)), vertex, 1e-12);
  }
  EXPECT_EQ(parabolicPeakOffset(1.0, 1.0, 1.0), 0.0);   // flat: no curvature
  EXPECT_EQ(parabolicPeakOffset(1.0, 0.0, 1.0), 0.0);   // a valley, not a peak
}

}  // namespace
}  // namespace geste::analysis
