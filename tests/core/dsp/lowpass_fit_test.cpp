// fitLowpass: which zero-phase low-passes fit a series. The pad lengths and step-response
// settling times against scipy (tests/data/dsp/lowpass_settle.json, make_settle_golden.py), the
// hard limit against filtfilt itself (the longest series it refuses, the shortest it takes, at
// every order), the lowest cut-off that fits on seeded random lengths, and the words.

#include "core/dsp/lowpass_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"
#include "dsp_test_support.h"

namespace geste::dsp {
namespace {

Sos lowPass(int order, double cutoff_hz, double rate_hz) {
  ButterworthSpec spec;
  spec.order = order;
  spec.cutoff_hz = cutoff_hz;
  spec.sample_rate_hz = rate_hz;
  return *designButterworth(spec);
}

TEST(LowpassFit, PadAndSettlingTimesAreScipys) {
  const nlohmann::json golden = testing::loadGolden("lowpass_settle.json");
  ASSERT_EQ(golden["tolerance"].get<double>(), kSettleTolerance);
  int scaled = 0;
  for (const auto& c : golden["cases"]) {
    const double rate = c["rate_hz"].get<double>();
    const double cutoff = c["cutoff_hz"].get<double>();
    const int order = c["order"].get<int>();
    SCOPED_TRACE(::testing::Message() << "order " << order << ", " << cutoff << " Hz at " << rate);
    auto fit = fitLowpass(100000, rate, cutoff, order);
    ASSERT_TRUE(fit.ok());
    EXPECT_EQ(fit->pad_samples, c["padlen"].get<std::size_t>());
    const double want_s = c["settle_samples"].get<double>() / rate;
    if (cutoff < 1e-3 * rate) {
      // Scaled from the design at 1e-3 of the rate: within 1 % of scipy's simulation.
      EXPECT_NEAR(fit->settle_s, want_s, 0.01 * want_s);
      ++scaled;
    } else {
      EXPECT_DOUBLE_EQ(fit->settle_s, want_s);  // the same sample
    }
  }
  EXPECT_EQ(scaled, 20);
}

TEST(LowpassFit, TheHardLimitIsWhereFiltfiltRefuses) {
  const double rate = 200.0;
  for (int order = 1; order <= 10; ++order) {
    const Sos sos = lowPass(order, 2.0, rate);
    std::size_t refused = 0;  // the longest series filtfilt refuses
    for (std::size_t n = 1; n < 60; ++n) {
      if (!filtfilt(sos, std::vector<double>(n, 1.0)).ok()) refused = n;
    }
    SCOPED_TRACE(order);
    const LowpassFit at = *fitLowpass(refused, rate, 2.0, order);
    const LowpassFit above = *fitLowpass(refused + 1, rate, 2.0, order);
    EXPECT_EQ(at.pad_samples, refused);
    EXPECT_FALSE(at.padFits());
    EXPECT_FALSE(at.runs());
    EXPECT_TRUE(above.padFits());
    EXPECT_TRUE(above.runs());
    // The highest order that fits `refused` samples is one filtfilt takes; the next is not.
    const std::vector<double> x(refused, 1.0);
    if (at.max_order > 0) {
      EXPECT_TRUE(filtfilt(lowPass(at.max_order, 2.0, rate), x).ok());
    }
    if (at.max_order < 10) {
      EXPECT_FALSE(filtfilt(lowPass(at.max_order + 1, 2.0, rate), x).ok());
    }
    EXPECT_LT(at.max_order, order);
    EXPECT_GE(above.max_order, order);
  }
  // Nyquist: at or above it the filter cannot be designed; the pad is still known.
  const LowpassFit high = *fitLowpass(1000, 200.0, 100.0, 5);
  EXPECT_FALSE(high.belowNyquist());
  EXPECT_FALSE(high.runs());
  EXPECT_EQ(high.pad_samples, 18u);
  EXPECT_EQ(high.settle_s, 0.0);
}

TEST(LowpassFit, TheLowestCutoffThatFitsSettlesAndALowerOneDoesNot) {
  std::mt19937 prng(42);
  std::uniform_int_distribution<int> orders(1, 10);
  std::uniform_real_distribution<double> log_length(std::log(40.0), std::log(4e6));
  const double rates[] = {100.0, 200.0, 1000.0};
  for (int trial = 0; trial < 40; ++trial) {
    const int order = orders(prng);
    const double rate = rates[trial % 3];
    const auto n = static_cast<std::size_t>(std::exp(log_length(prng)));
    const LowpassFit fit = *fitLowpass(n, rate, 0.01, order);
    SCOPED_TRACE(::testing::Message() << n << " samples at " << rate << " Hz, order " << order);
    if (fit.min_cutoff_hz == 0.0) {  // nothing below Nyquist settles in so few samples
      EXPECT_GT(2.0 * lowpassSettleSeconds(rate, 0.45 * rate, order), fit.duration_s);
      continue;
    }
    EXPECT_LT(fit.min_cutoff_hz, fit.nyquist_hz);
    EXPECT_LE(2.0 * lowpassSettleSeconds(rate, fit.min_cutoff_hz, order), fit.duration_s);
    EXPECT_GT(2.0 * lowpassSettleSeconds(rate, 0.97 * fit.min_cutoff_hz, order), fit.duration_s);
    const LowpassFit at = *fitLowpass(n, rate, fit.min_cutoff_hz, order);
    EXPECT_EQ(at.settles(), at.padFits());
  }
}

TEST(LowpassFit, TheWordsSayWhatWouldFit) {
  // The brief's case: 15 s at 200 Hz is too short for 0.1 Hz at order 5 (it settles in 22 s).
  const LowpassFit slow = *fitLowpass(3000, 200.0, 0.1, 5);
  EXPECT_TRUE(slow.runs());
  EXPECT_FALSE(slow.settles());
  EXPECT_NEAR(slow.settle_s, 22.1, 0.1);
  const std::string words = describeLowpassFit(slow);
  EXPECT_EQ(words.rfind("the session (15 s) is too short for a 0.1 Hz low-pass of order 5: "
                        "one pass takes 22.1 s to settle",
                        0),
            0u)
      << words;
  const auto at = words.find("the lowest cut-off that fits is ");
  ASSERT_NE(at, std::string::npos) << words;
  const double offered = std::stod(words.substr(at + 32));
  EXPECT_GE(offered, slow.min_cutoff_hz);
  EXPECT_TRUE(fitLowpass(3000, 200.0, offered, 5)->settles());
  EXPECT_EQ(words.find("padlen"), std::string::npos);

  // Shorter than the pad: the order that would run.
  const std::string pad = describeLowpassFit(*fitLowpass(16, 200.0, 2.0, 5), "a stretch");
  EXPECT_EQ(pad,
            "a stretch has 16 samples (0.075 s at 200 Hz): a zero-phase low-pass of order 5 needs "
            "more than 18, the samples it adds at each end before filtering; record for longer, "
            "or lower the order to 4 (it needs more than 15)");
  EXPECT_NE(describeLowpassFit(*fitLowpass(5, 200.0, 2.0, 5)).find("even order 1"),
            std::string::npos);
  EXPECT_NE(describeLowpassFit(*fitLowpass(100, 200.0, 100.0, 5)).find("Nyquist"),
            std::string::npos);
  EXPECT_EQ(describeLowpassFit(*fitLowpass(3000, 200.0, 2.0, 5)), "");
}

TEST(LowpassFit, NonsenseIsRefused) {
  EXPECT_EQ(fitLowpass(100, 0.0, 2.0, 5).error().kind, ErrorKind::kUsage);
  EXPECT_FALSE(fitLowpass(100, 200.0, std::nan(""), 5).ok());
  EXPECT_FALSE(fitLowpass(100, 200.0, -1.0, 5).ok());
  EXPECT_FALSE(fitLowpass(100, 200.0, 2.0, 0).ok());
  EXPECT_FALSE(fitLowpass(100, 200.0, 2.0, 11).ok());
  const LowpassFit empty = *fitLowpass(0, 200.0, 2.0, 5);
  EXPECT_FALSE(empty.runs());
  EXPECT_EQ(empty.max_order, 0);
  EXPECT_EQ(empty.min_cutoff_hz, 0.0);
}

}  // namespace
}  // namespace geste::dsp
