// The latency histogram: quantiles of known distributions within the bins' ±4.5 %.

#include "core/feedback/latency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace geste::feedback {
namespace {

TEST(LatencyHistogram, QuantilesOfKnownDistributions) {
  std::mt19937 prng(42);
  std::lognormal_distribution<double> dist(std::log(20000.0), 0.8);  // ~20 µs
  LatencyHistogram h;
  std::vector<double> all;
  for (int i = 0; i < 200000; ++i) {
    const auto ns = static_cast<std::int64_t>(dist(prng));
    h.add(ns);
    all.push_back(static_cast<double>(ns));
  }
  std::sort(all.begin(), all.end());
  for (double p : {0.5, 0.9, 0.99, 0.999}) {
    const double exact = all[static_cast<std::size_t>(p * all.size()) - 1];
    EXPECT_NEAR(h.quantileNs(p), exact, 0.05 * exact) << "p = " << p;
  }
  EXPECT_EQ(h.count(), 200000u);
  EXPECT_EQ(h.minNs(), all.front());
  EXPECT_EQ(h.maxNs(), all.back());
}

TEST(LatencyHistogram, EmptyTinyHugeAndMerge) {
  LatencyHistogram h;
  EXPECT_EQ(h.quantileNs(0.99), 0.0);
  h.add(-5);
  h.add(10);
  EXPECT_LE(h.quantileNs(0.5), 64.0);
  LatencyHistogram g;
  g.add(std::int64_t{500'000'000'000});  // 500 s: the overflow bin
  h.merge(g);
  EXPECT_EQ(h.count(), 3u);
  EXPECT_EQ(h.maxNs(), 5e11);
  EXPECT_EQ(h.quantileNs(1.0), 5e11);
}

}  // namespace
}  // namespace geste::feedback
