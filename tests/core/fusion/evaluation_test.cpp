#include "core/fusion/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace geste::fusion {
namespace {

constexpr double kDeg = M_PI / 180.0;

// An error about the earth's vertical is all heading; about a horizontal axis all inclination;
// a combination splits as the two angles of the swing–twist decomposition.
TEST(Evaluation, SplitsHeadingAndInclination) {
  std::mt19937 prng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Quaternion truth = normalized({n(prng), n(prng), n(prng), n(prng)});
    const double h = 0.3 * n(prng), tilt = 0.2 * n(prng), az = n(prng);
    // Error applied in the earth frame: estimate = E ⊗ truth, E = swing(tilt) ⊗ Rz(h).
    const Quaternion swing = fromAxisAngle({std::cos(az), std::sin(az), 0.0}, tilt);
    const Quaternion e = swing * fromAxisAngle({0, 0, 1}, h);
    const ErrorAngles a = errorAngles(e * truth, truth);
    EXPECT_NEAR(a.heading_rad, std::abs(h), 1e-9);
    EXPECT_NEAR(a.inclination_rad, std::abs(tilt), 1e-9);
    // Pure heading / pure tilt: the total is that angle.
    EXPECT_NEAR(errorAngles(fromAxisAngle({0, 0, 1}, h) * truth, truth).total_rad, std::abs(h),
                1e-9);
    EXPECT_NEAR(errorAngles(swing * truth, truth).total_rad, std::abs(tilt), 1e-9);
  }
}

TEST(Evaluation, RmseOverScoredSamplesWithAReference) {
  const double nan = std::nan("");
  std::vector<Quaternion> est = {fromAxisAngle({0, 0, 1}, 2 * kDeg),
                                 fromAxisAngle({0, 0, 1}, 4 * kDeg),
                                 fromAxisAngle({0, 0, 1}, 50 * kDeg),   // not scored
                                 fromAxisAngle({0, 0, 1}, 70 * kDeg)};  // no reference
  std::vector<std::array<double, 4>> ref = {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
                                            {nan, nan, nan, nan}};
  std::vector<std::uint8_t> scored = {1, 1, 0, 1};
  auto r = scoreOrientation(est, ref, scored);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->samples, 2u);
  EXPECT_NEAR(r->total_rmse_deg, std::sqrt((4.0 + 16.0) / 2.0), 1e-9);
  EXPECT_NEAR(r->heading_rmse_deg, r->total_rmse_deg, 1e-9);
  EXPECT_NEAR(r->inclination_rmse_deg, 0.0, 1e-9);
  scored = {0, 0, 0, 1};
  EXPECT_FALSE(scoreOrientation(est, ref, scored).ok());
  EXPECT_FALSE(scoreOrientation(est, ref, std::vector<std::uint8_t>{1}).ok());
}

}  // namespace
}  // namespace geste::fusion
