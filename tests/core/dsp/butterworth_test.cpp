#include "core/dsp/butterworth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/dsp/sos.h"
#include "dsp_test_support.h"

namespace geste::dsp {
namespace {

using testing::loadGolden;
using testing::sosFromJson;
using testing::specFromJson;

constexpr double kHalfPowerDb = -3.0102999566398120;  // 10·log10(1/2)

double gainDb(const Sos& sos, double f_hz, double fs_hz) {
  return 20.0 * std::log10(std::abs(frequencyResponse(sos, f_hz, fs_hz)));
}

// A random valid spec of `type`: order 1..10, rate 10 Hz..10 kHz, edges in (0.1 %, 95 %) of
// Nyquist.
ButterworthSpec randomSpec(std::mt19937& prng, FilterType type) {
  std::uniform_int_distribution<int> order(1, 10);
  std::uniform_real_distribution<double> log_rate(1.0, 4.0);
  std::uniform_real_distribution<double> fraction(0.001, 0.95);
  ButterworthSpec s;
  s.type = type;
  s.order = order(prng);
  s.sample_rate_hz = std::pow(10.0, log_rate(prng));
  const double nyquist = s.sample_rate_hz / 2.0;
  double f1 = fraction(prng) * nyquist;
  double f2 = fraction(prng) * nyquist;
  if (f1 > f2) std::swap(f1, f2);
  if (f2 - f1 < 0.01 * nyquist) f2 = std::min(f1 + 0.01 * nyquist, 0.96 * nyquist);
  s.cutoff_hz = f1;
  s.low_hz = f1;
  s.high_hz = f2;
  return s;
}

TEST(Butterworth, CoefficientsMatchScipyButterSos) {
  const auto golden = loadGolden("butter_sos.json");
  ASSERT_EQ(golden["designs"].size(), 180u);
  double worst = 0.0;
  for (const auto& c : golden["designs"]) {
    const Sos expected = sosFromJson(c["sos"]);
    Result<Sos> got = designButterworth(specFromJson(c));
    ASSERT_TRUE(got.ok()) << c["name"] << ": " << got.error().message;
    ASSERT_EQ(got->size(), expected.size()) << c["name"];
    for (std::size_t s = 0; s < expected.size(); ++s) {
      const SosSection& e = expected.sections[s];
      const SosSection& g = got->sections[s];
      // Numerators relative to the section's largest coefficient (the gain of a narrow
      // order-10 band-pass is ~1e-20), denominators absolutely (they are O(1)).
      const double scale = std::max({std::abs(e.b0), std::abs(e.b1), std::abs(e.b2)});
      const double tol = 1e-12;
      EXPECT_NEAR(g.b0, e.b0, tol * scale) << c["name"] << " section " << s;
      EXPECT_NEAR(g.b1, e.b1, tol * scale) << c["name"] << " section " << s;
      EXPECT_NEAR(g.b2, e.b2, tol * scale) << c["name"] << " section " << s;
      EXPECT_NEAR(g.a1, e.a1, tol) << c["name"] << " section " << s;
      EXPECT_NEAR(g.a2, e.a2, tol) << c["name"] << " section " << s;
      // Exact zeros stay exact zeros (the pad-length rule counts them).
      EXPECT_EQ(g.b2 == 0.0, e.b2 == 0.0) << c["name"] << " section " << s;
      EXPECT_EQ(g.a2 == 0.0, e.a2 == 0.0) << c["name"] << " section " << s;
      worst = std::max({worst, std::abs(g.b0 - e.b0) / scale, std::abs(g.b1 - e.b1) / scale,
                        std::abs(g.b2 - e.b2) / scale, std::abs(g.a1 - e.a1),
                        std::abs(g.a2 - e.a2)});
    }
  }
  std::printf("worst coefficient difference to scipy: %.3g\n", worst);
}

TEST(Butterworth, SosfiltZiMatchesScipy) {
  const auto golden = loadGolden("butter_sos.json");
  ASSERT_FALSE(golden["sosfilt_zi"].empty());
  for (const auto& z : golden["sosfilt_zi"]) {
    const auto& design = *std::find_if(golden["designs"].begin(), golden["designs"].end(),
                                       [&](const auto& d) { return d["name"] == z["name"]; });
    const SosState zi = sosfiltZi(sosFromJson(design["sos"]));
    ASSERT_EQ(zi.size(), z["zi"].size());
    for (std::size_t s = 0; s < zi.size(); ++s) {
      for (int k = 0; k < 2; ++k) {
        const double e = z["zi"][s][k].get<double>();
        EXPECT_NEAR(zi[s][k], e, 1e-9 * std::max(1.0, std::abs(e))) << z["name"];
      }
    }
  }
}

TEST(Butterworth, LowPassHasUnitDcGainAndHalfPowerAtTheCutoff) {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 300; ++trial) {
    const ButterworthSpec spec = randomSpec(prng, FilterType::kLowPass);
    Result<Sos> sos = designButterworth(spec);
    ASSERT_TRUE(sos.ok());
    EXPECT_NEAR(std::abs(frequencyResponse(*sos, 0.0, spec.sample_rate_hz)), 1.0, 1e-9);
    EXPECT_NEAR(gainDb(*sos, spec.cutoff_hz, spec.sample_rate_hz), kHalfPowerDb, 1e-6)
        << "order " << spec.order << " fc " << spec.cutoff_hz << " fs " << spec.sample_rate_hz;
    EXPECT_LT(std::abs(frequencyResponse(*sos, spec.sample_rate_hz / 2.0,
                                         spec.sample_rate_hz)), 1e-6);
  }
}

TEST(Butterworth, HighPassBlocksDcAndHasHalfPowerAtTheCutoff) {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 300; ++trial) {
    const ButterworthSpec spec = randomSpec(prng, FilterType::kHighPass);
    Result<Sos> sos = designButterworth(spec);
    ASSERT_TRUE(sos.ok());
    EXPECT_LT(std::abs(frequencyResponse(*sos, 0.0, spec.sample_rate_hz)), 1e-9);
    EXPECT_NEAR(std::abs(frequencyResponse(*sos, spec.sample_rate_hz / 2.0,
                                           spec.sample_rate_hz)), 1.0, 1e-9);
    EXPECT_NEAR(gainDb(*sos, spec.cutoff_hz, spec.sample_rate_hz), kHalfPowerDb, 1e-6);
  }
}

TEST(Butterworth, BandFiltersHaveHalfPowerAtBothEdges) {
  std::mt19937 prng(42);
  for (FilterType type : {FilterType::kBandPass, FilterType::kBandStop}) {
    for (int trial = 0; trial < 200; ++trial) {
      const ButterworthSpec spec = randomSpec(prng, type);
      Result<Sos> sos = designButterworth(spec);
      ASSERT_TRUE(sos.ok());
      const double fs = spec.sample_rate_hz;
      EXPECT_NEAR(gainDb(*sos, spec.low_hz, fs), kHalfPowerDb, 1e-5) << toString(type);
      EXPECT_NEAR(gainDb(*sos, spec.high_hz, fs), kHalfPowerDb, 1e-5) << toString(type);
      // The centre of the pre-warped band is passed fully (band-pass) or blocked (band-stop).
      const auto warp = [&](double f) { return std::tan(3.14159265358979323846 * f / fs); };
      const double centre =
          std::atan(std::sqrt(warp(spec.low_hz) * warp(spec.high_hz))) * fs /
          3.14159265358979323846;
      const double at_centre = std::abs(frequencyResponse(*sos, centre, fs));
      if (type == FilterType::kBandPass) {
        EXPECT_NEAR(at_centre, 1.0, 1e-9);
      } else {
        EXPECT_LT(at_centre, 1e-6);
      }
    }
  }
}

TEST(Butterworth, LowPassMagnitudeIsMonotonic) {
  // Butterworth is maximally flat: no ripple, the gain only falls with frequency.
  std::mt19937 prng(42);
  for (int trial = 0; trial < 50; ++trial) {
    const ButterworthSpec spec = randomSpec(prng, FilterType::kLowPass);
    Result<Sos> sos = designButterworth(spec);
    ASSERT_TRUE(sos.ok());
    double previous = 2.0;
    for (int k = 0; k <= 500; ++k) {
      const double f = spec.sample_rate_hz / 2.0 * k / 500.0;
      const double g = std::abs(frequencyResponse(*sos, f, spec.sample_rate_hz));
      EXPECT_LE(g, previous + 1e-12);
      previous = g;
    }
  }
}

TEST(Butterworth, EveryDesignIsStableWithTheExpectedSectionCount) {
  std::mt19937 prng(42);
  for (FilterType type : {FilterType::kLowPass, FilterType::kHighPass, FilterType::kBandPass,
                          FilterType::kBandStop}) {
    for (int trial = 0; trial < 200; ++trial) {
      const ButterworthSpec spec = randomSpec(prng, type);
      Result<Sos> sos = designButterworth(spec);
      ASSERT_TRUE(sos.ok());
      EXPECT_TRUE(isStable(*sos));
      const bool band = type == FilterType::kBandPass || type == FilterType::kBandStop;
      const std::size_t expected = band ? spec.order : (spec.order + 1) / 2;
      EXPECT_EQ(sos->size(), expected);
    }
  }
}

TEST(Butterworth, TheReportsFilterIsTheDefault) {
  ButterworthSpec spec;
  spec.sample_rate_hz = 1000.0;
  EXPECT_EQ(spec.type, FilterType::kLowPass);
  EXPECT_EQ(spec.order, 5);
  EXPECT_EQ(spec.cutoff_hz, 2.0);
  Result<Sos> sos = designButterworth(spec);
  ASSERT_TRUE(sos.ok());
  EXPECT_EQ(sos->size(), 3u);
}

TEST(Butterworth, InvalidSpecsAreRefusedWithAReason) {
  struct Case {
    ButterworthSpec spec;
    std::string words;  // what the message must say
  };
  const auto make = testing::butterworthSpec;
  const Case cases[] = {
      {make(FilterType::kLowPass, 0, 2, 0, 100), "order must be 1 to 10, found 0"},
      {make(FilterType::kLowPass, 11, 2, 0, 100), "order must be 1 to 10, found 11"},
      {make(FilterType::kLowPass, 5, 50, 0, 100), "must be below the Nyquist frequency, 50 Hz"},
      {make(FilterType::kHighPass, 5, 60, 0, 100), "cut-off 60 Hz must be below"},
      {make(FilterType::kLowPass, 5, 0, 0, 100), "above 0 Hz, found 0 Hz"},
      {make(FilterType::kLowPass, 5, -1, 0, 100), "above 0 Hz"},
      {make(FilterType::kLowPass, 5, std::nan(""), 0, 100), "above 0 Hz"},
      {make(FilterType::kLowPass, 5, 2, 0, 0), "sample rate must be a positive"},
      {make(FilterType::kBandPass, 3, 5, 5, 100), "low edge must be below its high edge"},
      {make(FilterType::kBandStop, 3, 8, 2, 100), "low edge must be below its high edge"},
      {make(FilterType::kBandPass, 3, 0, 5, 100), "low edge must be above 0 Hz"},
      {make(FilterType::kBandPass, 3, 5, 50, 100), "high edge 50 Hz must be below"},
  };
  for (const Case& c : cases) {
    std::string why;
    EXPECT_FALSE(c.spec.isValid(&why));
    EXPECT_NE(why.find(c.words), std::string::npos) << why;
    Result<Sos> sos = designButterworth(c.spec);
    ASSERT_FALSE(sos.ok());
    EXPECT_EQ(sos.error().kind, ErrorKind::kInput);
    EXPECT_EQ(sos.error().message, why);
  }
}

TEST(Butterworth, FilterTypeNamesRoundTrip) {
  for (FilterType t : {FilterType::kLowPass, FilterType::kHighPass, FilterType::kBandPass,
                       FilterType::kBandStop}) {
    EXPECT_EQ(parseFilterType(toString(t)), t);
  }
  EXPECT_FALSE(parseFilterType("low-pass").has_value());
}

TEST(Sos, StabilityTestRejectsPolesOnOrOutsideTheUnitCircle) {
  Sos sos{{SosSection{1, 0, 0, -1.8, 0.81}}};  // double pole at 0.9
  EXPECT_TRUE(isStable(sos));
  sos.sections[0].a2 = 1.0;  // poles on the circle
  EXPECT_FALSE(isStable(sos));
  sos.sections[0] = SosSection{1, 0, 0, -2.1, 1.1};  // real poles 1.0 and 1.1
  EXPECT_FALSE(isStable(sos));
  std::string why;
  EXPECT_FALSE(Sos{}.isValid(&why));
  EXPECT_FALSE((Sos{{SosSection{std::nan(""), 0, 0, 0, 0}}}).isValid(&why));
  EXPECT_NE(why.find("section 0"), std::string::npos);
}

}  // namespace
}  // namespace geste::dsp
