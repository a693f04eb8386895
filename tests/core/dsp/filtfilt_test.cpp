#include "core/dsp/filtfilt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/dsp/butterworth.h"
#include "dsp_test_support.h"

namespace geste::dsp {
namespace {

using testing::doubles;
using testing::loadGolden;
using testing::maxAbsDiff;
using testing::rangeOf;
using testing::sosFromJson;

constexpr double kPi = 3.14159265358979323846;

Sos lowPass(int order, double cutoff_hz, double fs_hz) {
  return testing::design(FilterType::kLowPass, order, cutoff_hz, 0.0, fs_hz);
}

std::vector<double> randomWalk(std::mt19937& prng, std::size_t n, double offset) {
  std::normal_distribution<double> normal(0.0, 0.1);
  std::vector<double> v(n);
  double level = offset;
  for (double& x : v) x = (level += normal(prng));
  return v;
}

// Amplitude and phase of the f-Hz component of y over whole periods starting at `first`
// (projection on sin and cos; robust where a sampled peak would miss the crest).
std::pair<double, double> amplitudeAndPhase(const std::vector<double>& y, double f, double fs,
                                            std::size_t first, std::size_t last) {
  const auto periods = static_cast<std::size_t>(std::floor((last - first) * f / fs));
  const auto count = static_cast<std::size_t>(std::llround(periods * fs / f));
  double s = 0.0;
  double c = 0.0;
  for (std::size_t i = first; i < first + count; ++i) {
    s += y[i] * std::sin(2 * kPi * f * i / fs);
    c += y[i] * std::cos(2 * kPi * f * i / fs);
  }
  return {std::hypot(s, c) * 2.0 / count, std::atan2(c, s)};
}

PadType padTypeFromJson(const nlohmann::json& j) {
  const std::string t = j.get<std::string>();
  if (t == "even") return PadType::kEven;
  if (t == "constant") return PadType::kConstant;
  if (t == "none") return PadType::kNone;
  return PadType::kOdd;
}

TEST(Filtfilt, MatchesScipySosfiltfiltToOneBillionthOfTheRange) {
  const auto golden = loadGolden("sosfiltfilt.json");
  ASSERT_GE(golden["filtfilt"].size(), 30u);
  double worst = 0.0;
  for (const auto& c : golden["filtfilt"]) {
    const Sos sos = sosFromJson(c["sos"]);
    FiltfiltOptions options;
    options.pad_type = padTypeFromJson(c["padtype"]);
    if (!c["padlen"].is_null()) options.pad_length = c["padlen"].get<std::size_t>();
    const std::vector<double> x = doubles(c["x"]);
    Result<std::vector<double>> y = filtfilt(sos, x, options);
    ASSERT_TRUE(y.ok()) << y.error().message;
    const double error = maxAbsDiff(*y, doubles(c["y"])) / rangeOf(x);
    EXPECT_LE(error, 1e-9) << c["type"] << " order " << c["order"] << " n " << x.size()
                           << " pad " << c["padtype"];
    worst = std::max(worst, error);
  }
  RecordProperty("worst_error_over_range", std::to_string(worst));
  std::printf("worst |geste - scipy| / range: %.3g\n", worst);
}

TEST(Filtfilt, DefaultPadLengthIsScipys) {
  const auto golden = loadGolden("sosfiltfilt.json");
  for (const auto& c : golden["filtfilt"]) {
    EXPECT_EQ(defaultPadLength(sosFromJson(c["sos"])), c["default_padlen"].get<std::size_t>());
  }
  // Odd orders carry a pole and a zero at the origin, which the rule discounts.
  EXPECT_EQ(defaultPadLength(lowPass(5, 2.0, 100.0)), 18u);
  EXPECT_EQ(defaultPadLength(lowPass(4, 2.0, 100.0)), 15u);
  EXPECT_EQ(defaultPadLength(lowPass(1, 2.0, 100.0)), 6u);
  FiltfiltOptions none;
  none.pad_type = PadType::kNone;
  none.pad_length = 40;
  EXPECT_EQ(padLength(lowPass(5, 2.0, 100.0), none), 0u);
}

TEST(Filtfilt, TooShortASignalIsRefusedWithAnActionableMessage) {
  const Sos sos = lowPass(5, 2.0, 100.0);  // pad length 18
  const std::vector<double> x(18, 1.0);
  Result<std::vector<double>> y = filtfilt(sos, x);
  ASSERT_FALSE(y.ok());
  EXPECT_EQ(y.error().kind, ErrorKind::kInput);
  const std::string& m = y.error().message;
  EXPECT_NE(m.find("18 samples is too short"), std::string::npos) << m;
  EXPECT_NE(m.find("longer than the 18 samples the filter adds at each end"), std::string::npos)
      << m;
  EXPECT_EQ(m.find("padlen"), std::string::npos) << m;  // plain words, not scipy's
  EXPECT_NE(m.find("lower filter order"), std::string::npos) << m;
  const std::vector<double> x19(19, 1.0);
  EXPECT_TRUE(filtfilt(sos, x19).ok());  // one more sample is enough, as in scipy
  FiltfiltOptions none;
  none.pad_type = PadType::kNone;
  EXPECT_TRUE(filtfilt(sos, x, none).ok());
  EXPECT_FALSE(filtfilt(sos, std::vector<double>{}, none).ok());
}

TEST(Filtfilt, ManyChannelsAtOnceEqualOneByOneBitForBit) {
  std::mt19937 prng(42);
  for (int channels : {1, 2, 5, 6, 8, 9, 13, 17}) {
    const Sos sos = lowPass(1 + channels % 10, 4.0, 100.0);
    std::vector<std::vector<double>> x;
    for (int c = 0; c < channels; ++c) x.push_back(randomWalk(prng, 700, c));
    std::vector<std::vector<double>> y(channels, std::vector<double>(700));
    std::vector<std::span<const double>> in(x.begin(), x.end());
    std::vector<std::span<double>> out(y.begin(), y.end());
    ASSERT_TRUE(filtfiltChannels(sos, in, out).ok());
    for (int c = 0; c < channels; ++c) {
      Result<std::vector<double>> alone = filtfilt(sos, x[c]);
      ASSERT_TRUE(alone.ok());
      EXPECT_EQ(y[c], *alone) << channels << " channels, channel " << c;
    }
  }
}

TEST(Filtfilt, InPlaceEqualsOutOfPlace) {
  std::mt19937 prng(42);
  const Sos sos = lowPass(7, 10.0, 100.0);
  for (PadType pad : {PadType::kOdd, PadType::kEven, PadType::kConstant, PadType::kNone}) {
    std::vector<double> x = randomWalk(prng, 1000, 1.0);
    FiltfiltOptions options;
    options.pad_type = pad;
    Result<std::vector<double>> expected = filtfilt(sos, x, options);
    ASSERT_TRUE(expected.ok());
    const std::span<const double> in[1] = {x};
    const std::span<double> out[1] = {x};
    ASSERT_TRUE(filtfiltChannels(sos, in, out, options).ok());
    EXPECT_EQ(x, *expected);
  }
}

TEST(Filtfilt, HasZeroPhaseAndSquaredGainOnASine) {
  // A sine inside the pass band comes out in phase (no delay), scaled by |H|².
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> freq(0.2, 6.0);
  const double fs = 100.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Sos sos = lowPass(5, 2.0, fs);
    const double f = freq(prng);
    const std::size_t n = 20000;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(2 * kPi * f * i / fs);
    Result<std::vector<double>> y = filtfilt(sos, x);
    ASSERT_TRUE(y.ok());
    // The middle, away from the ends.
    const auto [gain, phase] = amplitudeAndPhase(*y, f, fs, 5000, n - 5000);
    const double expected_gain = std::norm(frequencyResponse(sos, f, fs));
    EXPECT_NEAR(phase, 0.0, 2e-3) << "f " << f;
    EXPECT_NEAR(gain, expected_gain, 2e-3) << "f " << f;
  }
}

TEST(Filtfilt, CutoffIsAtMinusSixDecibels) {
  const double fs = 1000.0;
  const double fc = 20.0;
  const Sos sos = lowPass(5, fc, fs);
  std::vector<double> x(20000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * kPi * fc * i / fs);
  Result<std::vector<double>> y = filtfilt(sos, x);
  ASSERT_TRUE(y.ok());
  const auto [gain, phase] = amplitudeAndPhase(*y, fc, fs, 5000, 15000);
  EXPECT_NEAR(20.0 * std::log10(gain), -6.0206, 1e-3);
  EXPECT_NEAR(phase, 0.0, 1e-3);
}

TEST(Filtfilt, ConstantsAndLinearTrendsPassALowPassUnchanged) {
  // A low-pass with unit DC gain maps a line onto itself delayed by its group delay; the
  // backward pass undoes the delay. Near the ends the start-up transient of the short pad
  // (18 samples for a filter that settles in ~1000) remains, so only the middle is exact.
  const Sos sos = lowPass(5, 2.0, 100.0);
  std::vector<double> line(4000);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = 2.5 + 0.01 * i;
  Result<std::vector<double>> y = filtfilt(sos, line);
  ASSERT_TRUE(y.ok());
  for (std::size_t i = 1500; i < 2500; ++i) EXPECT_NEAR((*y)[i], line[i], 1e-9) << i;
  // A constant is exact everywhere: the steady-state start leaves nothing to settle.
  const std::vector<double> constant(100, -3.25);
  for (PadType pad : {PadType::kOdd, PadType::kEven, PadType::kConstant}) {
    FiltfiltOptions options;
    options.pad_type = pad;
    Result<std::vector<double>> yc = filtfilt(sos, constant, options);
    ASSERT_TRUE(yc.ok());
    EXPECT_LT(maxAbsDiff(*yc, constant), 1e-12);
  }
}

TEST(Filtfilt, ReportsProgressAndCanBeCancelled) {
  std::mt19937 prng(42);
  const Sos sos = lowPass(5, 2.0, 1000.0);
  std::vector<double> a = randomWalk(prng, 300000, 0.0);
  std::vector<double> b = randomWalk(prng, 300000, 0.0);
  const std::span<const double> in[2] = {a, b};
  const std::span<double> out[2] = {a, b};
  std::vector<double> fractions;
  ASSERT_TRUE(filtfiltChannels(sos, in, out, {}, [&](double f) {
                fractions.push_back(f);
                return true;
              }).ok());
  ASSERT_GE(fractions.size(), 4u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  Status cancelled = filtfiltChannels(sos, in, out, {}, [](double f) { return f < 0.3; });
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error().kind, ErrorKind::kCancelled);
}

}  // namespace
}  // namespace geste::dsp
