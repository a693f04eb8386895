#include "core/io/time_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace geste::io {
namespace {

// A time printed as a logger would: `decimals` digits after the point, then read back.
double printed(double t, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, t);
  return std::stod(buf);
}

TEST(TimeTracker, PrintedUniformTimesAreUniformAtTheNominalRate) {
  std::mt19937 prng(42);
  const double rates[] = {100.0, 200.0, 250.0, 1000.0, 2048.0, 3000.0, 12345.0};
  for (int trial = 0; trial < 40; ++trial) {
    const double rate = rates[prng() % std::size(rates)];
    // 1e-4 .. 1e-7 s resolution, but at least a tenth of the step (a coarser print leaves the
    // rate undetermined: 12345 Hz and 12346 Hz then fit equally well).
    const int needed = static_cast<int>(std::ceil(-std::log10(0.1 / rate)));
    const int decimals = std::max(needed, 4 + static_cast<int>(prng() % 4));
    const double t0 = (prng() % 2) ? 0.0 : 12.5;
    TimeTracker tracker;
    const std::size_t n = 2000 + prng() % 20000;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = printed(t0 + static_cast<double>(i) / rate, decimals);
      ASSERT_EQ(tracker.add(t, std::pow(10.0, -decimals)), TimeTracker::Verdict::kOk);
    }
    ASSERT_TRUE(tracker.uniform()) << "rate " << rate << " decimals " << decimals;
    const auto base = tracker.finish({});
    ASSERT_TRUE(base.has_value());
    ASSERT_TRUE(base->rateHz().has_value());
    EXPECT_DOUBLE_EQ(*base->rateHz(), rate) << "decimals " << decimals;
    EXPECT_EQ(base->size(), n);
    EXPECT_EQ(base->startS(), printed(t0, decimals));
  }
}

TEST(TimeTracker, ASlowDriftIsIrregularEvenWhenEveryStepLooksRight) {
  // Each step differs from the previous one by 1e-9 s, far below the print resolution, but
  // after 10 000 rows the times are 0.05 s away from any uniform grid.
  TimeTracker tracker;
  double t = 0.0;
  for (int i = 0; i < 10000; ++i) {
    ASSERT_EQ(tracker.add(printed(t, 6), 1e-6), TimeTracker::Verdict::kOk);
    t += 0.005 + 1e-9 * i;
  }
  EXPECT_FALSE(tracker.uniform());
  ASSERT_TRUE(tracker.irregularFrom().has_value());
  const auto base = tracker.finish({});
  ASSERT_TRUE(base.has_value());
  EXPECT_FALSE(base->rateHz().has_value());
  EXPECT_EQ(base->size(), 10000u);
}

TEST(TimeTracker, IrregularTimesAreKeptExactly) {
  const std::vector<double> times = {0.0, 0.010, 0.023, 0.029, 0.041, 0.050};
  TimeTracker tracker;
  for (double t : times) ASSERT_EQ(tracker.add(t, 1e-3), TimeTracker::Verdict::kOk);
  const auto base = tracker.finish({});
  ASSERT_TRUE(base.has_value());
  ASSERT_FALSE(base->isUniform());
  EXPECT_EQ(base->explicitTimesS(), times);
  EXPECT_EQ(*tracker.irregularFrom(), 3u);
}

TEST(TimeTracker, GoingBackwardsIsRefused) {
  TimeTracker tracker;
  EXPECT_EQ(tracker.add(0.0, 1e-3), TimeTracker::Verdict::kOk);
  EXPECT_EQ(tracker.add(0.01, 1e-3), TimeTracker::Verdict::kOk);
  EXPECT_EQ(tracker.add(0.005, 1e-3), TimeTracker::Verdict::kNotIncreasing);
}

TEST(TimeTracker, ACoarseClockWithRepeatsFitsItsRate) {
  // A 1 kHz recording stamped in whole seconds: 1000 rows share each stamp.
  TimeTracker tracker;
  for (int i = 0; i < 5000; ++i) {
    ASSERT_EQ(tracker.add(std::floor(i / 1000.0), 1.0), TimeTracker::Verdict::kOk);
  }
  EXPECT_TRUE(tracker.uniform());
  const auto base = tracker.finish({1000.0});
  ASSERT_TRUE(base.has_value());
  EXPECT_DOUBLE_EQ(*base->rateHz(), 1000.0);
}

TEST(TimeTracker, PreferredRatesAreUsedOnlyWhenTheyFit) {
  TimeTracker tracker;
  for (int i = 0; i < 1000; ++i) tracker.add(printed(i / 200.0, 6), 1e-6);
  EXPECT_TRUE(tracker.fits(1.0 / 200.0));
  EXPECT_FALSE(tracker.fits(1.0 / 201.0));
  const auto base = tracker.finish({201.0, 200.0});
  ASSERT_TRUE(base.has_value());
  EXPECT_DOUBLE_EQ(*base->rateHz(), 200.0);
}

TEST(TimeTracker, AConstantColumnIsNoTimeBase) {
  TimeTracker tracker;
  for (int i = 0; i < 100; ++i) tracker.add(5.0, 1e-3);
  EXPECT_FALSE(tracker.finish({}).has_value());
}

TEST(TimeTracker, RepeatsThatNoGridExplainsAreRefused) {
  TimeTracker tracker;
  EXPECT_EQ(tracker.add(0.0, 1e-6), TimeTracker::Verdict::kOk);
  EXPECT_EQ(tracker.add(0.01, 1e-6), TimeTracker::Verdict::kOk);
  EXPECT_EQ(tracker.add(0.01, 1e-6), TimeTracker::Verdict::kNotIncreasing);
}

}  // namespace
}  // namespace geste::io
