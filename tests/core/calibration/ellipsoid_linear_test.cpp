#include "core/calibration/ellipsoid_linear.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "calibration_test_support.h"

namespace geste::calib {
namespace {

using testing::accelLikeModel;
using testing::sphereSamples;

// Noise-free points on a random axis-aligned ellipsoid give its parameters back to rounding.
TEST(EllipsoidLinear, AxisAlignedExactOnNoiseFreePoints) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> s(5.0, 200.0), b(0.2, 0.8);
  for (int trial = 0; trial < 20; ++trial) {
    LinearModel truth;
    truth.K = Vec3(s(prng), s(prng), s(prng)).asDiagonal();
    truth.b = Vec3(b(prng), b(prng), b(prng));
    const double R = trial % 2 ? 9.81 : 1.0;
    const auto r = sphereSamples(truth, R, 200, 0.0, prng);
    auto fit = fitAxisAlignedLinear(r, {}, R);
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    EXPECT_TRUE(fit->isDiagonal());
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(fit->K(k, k) / truth.K(k, k), 1.0, 1e-9);
      EXPECT_NEAR(fit->b[k], truth.b[k], 1e-11);
    }
  }
}

// A general ellipsoid (symmetric K with cross terms) comes back as its symmetric square root.
TEST(EllipsoidLinear, GeneralExactOnNoiseFreePoints) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> off(-0.03, 0.03);
  for (int trial = 0; trial < 20; ++trial) {
    LinearModel truth = accelLikeModel();
    Mat3 e;
    e << 1.0, off(prng), off(prng), 0, 1.0, off(prng), 0, 0, 1.0;
    e.triangularView<Eigen::StrictlyLower>() = e.transpose().triangularView<Eigen::StrictlyLower>();
    truth.K = e * truth.K * e;  // symmetric, positive definite
    const auto r = sphereSamples(truth, 9.81, 300, 0.0, prng);
    auto fit = fitGeneralLinear(r, {}, 9.81);
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    EXPECT_LT((fit->K - truth.K).norm() / truth.K.norm(), 1e-9);
    EXPECT_LT((fit->b - truth.b).norm(), 1e-11);
  }
}

TEST(EllipsoidLinear, MaskSelectsSamples) {
  std::mt19937 prng(42);
  const LinearModel truth = accelLikeModel();
  auto r = sphereSamples(truth, 9.81, 400, 0.0, prng);
  std::vector<std::uint8_t> use(r.size(), 1);
  for (std::size_t i = 0; i < r.size(); i += 4) {
    r[i] += Vec3(0.05, -0.03, 0.02);  // far outliers, masked out
    use[i] = 0;
  }
  auto fit = fitAxisAlignedLinear(r, use, 9.81);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->K(0, 0), truth.K(0, 0), 1e-7);
  auto unmasked = fitAxisAlignedLinear(r, {}, 9.81);
  ASSERT_TRUE(unmasked.ok());
  EXPECT_GT(std::abs(unmasked->K(0, 0) - truth.K(0, 0)), 1.0);
}

TEST(EllipsoidLinear, RefusesSamplesThatAreNotAnEllipsoid) {
  std::mt19937 prng(42);
  // All in one plane (the sensor turned about one axis only).
  std::vector<Vec3> plane;
  for (int i = 0; i < 100; ++i) {
    const double a = 0.07 * i;
    plane.push_back(Vec3(0.5 + 0.07 * std::cos(a), 0.5 + 0.07 * std::sin(a), 0.5));
  }
  EXPECT_FALSE(fitAxisAlignedLinear(plane, {}, 9.81).ok());
  EXPECT_FALSE(fitGeneralLinear(plane, {}, 9.81).ok());
  // Too few samples, a constant signal, a wrong-size mask.
  EXPECT_FALSE(fitAxisAlignedLinear(std::vector<Vec3>(5, Vec3::Ones()), {}, 1.0).ok());
  EXPECT_FALSE(fitAxisAlignedLinear(std::vector<Vec3>(50, Vec3::Ones()), {}, 1.0).ok());
  const auto r = sphereSamples(accelLikeModel(), 9.81, 50, 0.0, prng);
  const std::vector<std::uint8_t> short_mask(10, 1);
  EXPECT_FALSE(fitAxisAlignedLinear(r, short_mask, 9.81).ok());
}

TEST(EllipsoidLinear, SymmetricSqrt) {
  Mat3 a;
  a << 4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2;
  const auto s = symmetricSqrt(a);
  ASSERT_TRUE(s.has_value());
  EXPECT_LT((*s * *s - a).norm(), 1e-12);
  EXPECT_LT((*s - s->transpose()).norm(), 1e-15);
  Mat3 indefinite = Mat3::Identity();
  indefinite(2, 2) = -1.0;
  EXPECT_FALSE(symmetricSqrt(indefinite).has_value());
}

}  // namespace
}  // namespace geste::calib
