// The simulator's random streams: reproducible, independent, and with the right moments.

#include "core/sim/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace geste::sim {
namespace {

TEST(Rng, SameSeedAndStreamGiveTheSameNumbers) {
  Rng a(7, RngStream::kNoise), b(7, RngStream::kNoise);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.normal(), b.normal());
}

TEST(Rng, StreamsAndSeedsDiffer) {
  Rng a(7, RngStream::kNoise), b(7, RngStream::kDevice), c(8, RngStream::kNoise);
  int same_ab = 0, same_ac = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform01();
    same_ab += x == b.uniform01();
    same_ac += x == c.uniform01();
  }
  EXPECT_EQ(same_ab, 0);
  EXPECT_EQ(same_ac, 0);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(42, RngStream::kScenario);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, sn4 = 0;
  double lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform01();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    su += u;
    const double x = r.normal();
    sn += x;
    sn2 += x * x;
    sn4 += x * x * x * x;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
  EXPECT_NEAR(sn4 / n, 3.0, 0.06);  // Gaussian kurtosis
}

}  // namespace
}  // namespace geste::sim
