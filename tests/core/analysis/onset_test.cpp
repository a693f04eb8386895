// Onset / reaction time on synthetic steps with known onsets (seeded noise, random delays and
// step sizes), trigger-channel edges, and what is not an onset.

#include "core/analysis/onset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace geste::analysis {
namespace {

constexpr double kRate = 200.0;

TEST(Onset, StepsAreFoundWithinOneSample) {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> delay_samples(10, 120);
  std::uniform_real_distribution<double> size(0.5, 3.0);
  const TimeBase time = TimeBase::uniform(kRate, 0.0, 800);
  const double trigger_s = 1.0;  // sample 200
  for (int trial = 0; trial < 100; ++trial) {
    const double sigma = 0.05;
    const double step = (trial % 2 == 0 ? 1.0 : -1.0) * size(prng);  // 10σ–60σ, up or down
    const std::size_t onset = 200 + static_cast<std::size_t>(delay_samples(prng));
    std::vector<double> x(800);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 9.81 + sigma * noise(prng) + (i >= onset ? step : 0.0);
    auto found = detectOnset(x, time, trigger_s);
    ASSERT_TRUE(found.ok());
    ASSERT_TRUE(found->has_value()) << "trial " << trial;
    const Onset& o = **found;
    EXPECT_NEAR(static_cast<double>(o.sample), static_cast<double>(onset), 1.0) << "trial " << trial;
    EXPECT_NEAR(o.reaction_time_s, (static_cast<double>(onset) - 200.0) / kRate, 1.0 / kRate + 1e-9);
    EXPECT_DOUBLE_EQ(o.time_s, time.at(o.sample));
    EXPECT_NEAR(o.baseline_mean, 9.81, 4 * sigma / std::sqrt(100.0));
    EXPECT_NEAR(o.baseline_sigma, sigma, 0.2 * sigma);
    EXPECT_DOUBLE_EQ(o.threshold, 3.0 * o.baseline_sigma);
  }
}

TEST(Onset, DirectionSelectsTheSignOfTheChange) {
  const TimeBase time = TimeBase::uniform(kRate, 0.0, 400);
  std::vector<double> x(400, 0.0);
  for (std::size_t i = 0; i < 400; ++i) x[i] = 0.01 * ((i * 7919) % 13 - 6.0);  // bounded noise
  for (std::size_t i = 250; i < 300; ++i) x[i] -= 1.0;  // a dip first
  for (std::size_t i = 320; i < 400; ++i) x[i] += 1.0;  // then a rise
  OnsetOptions options;
  options.direction = OnsetDirection::kAbove;
  auto above = detectOnset(x, time, 1.0, options);
  options.direction = OnsetDirection::kBelow;
  auto below = detectOnset(x, time, 1.0, options);
  auto either = detectOnset(x, time, 1.0);
  ASSERT_TRUE(above.ok() && below.ok() && either.ok());
  EXPECT_EQ((*above)->sample, 320u);
  EXPECT_EQ((*below)->sample, 250u);
  EXPECT_EQ((*either)->sample, 250u);
}

TEST(Onset, ASpikeIsNotAnOnsetAndNothingIsNullopt) {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.02);
  const TimeBase time = TimeBase::uniform(kRate, 0.0, 600);
  std::vector<double> x(600);
  for (double& v : x) v = noise(prng);
  x[300] = 5.0;  // one sample (5 ms), shorter than min_duration_s (20 ms = 4 samples)
  x[301] = 5.0;
  auto found = detectOnset(x, time, 1.0);
  ASSERT_TRUE(found.ok());
  EXPECT_FALSE(found->has_value());
  OnsetOptions one_sample;
  one_sample.min_duration_s = 0.0;
  one_sample.k_sigma = 6.0;
  found = detectOnset(x, time, 1.0, one_sample);
  ASSERT_TRUE(found.ok() && found->has_value());
  EXPECT_EQ((*found)->sample, 300u);
  // max_delay_s: a motion starting after the window is not this trigger's response.
  for (std::size_t i = 500; i < 600; ++i) x[i] += 1.0;
  OnsetOptions soon;
  soon.max_delay_s = 1.0;  // the search stops at 2.0 s, sample 400
  found = detectOnset(x, time, 1.0, soon);
  ASSERT_TRUE(found.ok());
  EXPECT_FALSE(found->has_value());
  soon.max_delay_s = 1.6;
  found = detectOnset(x, time, 1.0, soon);
  ASSERT_TRUE(found.ok() && found->has_value());
  EXPECT_EQ((*found)->sample, 500u);
}

TEST(Onset, TriggerChannelEdgeThenReaction) {
  // A TTL start signal logged at 0 / 5 V rising at sample 333; the athlete moves 62 samples
  // (310 ms) later.
  std::vector<double> ttl(1000, 0.02), x(1000, 0.0);
  for (std::size_t i = 333; i < 380; ++i) ttl[i] = 4.98;
  std::mt19937 prng(7);
  std::normal_distribution<double> noise(0.0, 0.03);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = noise(prng) + (i >= 395 ? 0.8 : 0.0);
  const auto edge = findTriggerEdge(ttl, 2.5);
  ASSERT_TRUE(edge.has_value());
  EXPECT_EQ(*edge, 333u);
  EXPECT_EQ(findTriggerEdge(ttl, 2.5, EdgeDirection::kFalling).value(), 380u);
  EXPECT_EQ(findTriggerEdge(ttl, 2.5, EdgeDirection::kRising, 334), std::nullopt);
  EXPECT_EQ(findTriggerEdge(ttl, 9.0), std::nullopt);
  const TimeBase time = TimeBase::uniform(kRate, 10.0, 1000);  // a session starting at 10 s
  auto found = detectOnset(x, time, time.at(*edge));
  ASSERT_TRUE(found.ok() && found->has_value());
  EXPECT_NEAR(static_cast<double>((*found)->sample), 395.0, 1.0);
  EXPECT_NEAR((*found)->reaction_time_s, 62.0 / kRate, 1.0 / kRate + 1e-9);
}

TEST(Onset, IrregularTimesUseTheirOwnClock) {
  std::vector<double> times, x;
  double t = 0.0;
  for (int i = 0; i < 300; ++i) {
    times.push_back(t);
    x.push_back(t >= 1.3 ? 1.0 : 0.001 * (i % 3));
    t += (i % 2 == 0) ? 0.004 : 0.006;  // a mean of 5 ms
  }
  const TimeBase time = TimeBase::explicitTimes(times);
  auto found = detectOnset(x, time, 1.0);
  ASSERT_TRUE(found.ok() && found->has_value());
  EXPECT_GE((*found)->time_s, 1.3);
  EXPECT_LT((*found)->time_s, 1.3 + 0.0061);
}

TEST(Onset, Errors) {
  const TimeBase time = TimeBase::uniform(kRate, 0.0, 100);
  const std::vector<double> x(100, 1.0);
  EXPECT_EQ(detectOnset(x, time, -1.0).error().kind, ErrorKind::kInput);  // before the start
  EXPECT_FALSE(detectOnset(x, time, 2.0).ok());                         // after the end
  EXPECT_FALSE(detectOnset(x, time, 0.0).ok());                         // no baseline
  const std::vector<double> shorter(50, 1.0);
  EXPECT_EQ(detectOnset(shorter, time, 0.3).error().kind, ErrorKind::kProcessing);
  OnsetOptions bad;
  bad.baseline_s = 0.0;
  EXPECT_EQ(detectOnset(x, time, 0.3, bad).error().kind, ErrorKind::kUsage);
  bad = {};
  bad.max_delay_s = -1.0;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_NE(why.find("max_delay_s"), std::string::npos);
}

}  // namespace
}  // namespace geste::analysis
