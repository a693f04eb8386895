#include "core/calibration/cramer_rao.h"

#include <gtest/gtest.h>

#include <random>

#include "core/calibration/robust_fit.h"
#include "calibration_test_support.h"

namespace geste::calib {
namespace {

using testing::accelLikeModel;
using testing::sphereSamples;

// n samples at each of the six ±axis points of an axis-aligned ellipsoid. There the gradient
// of g = |S∘(r − b)| − R is ∓S_j e_j in b and (R / S_j) e_j in S, with |∇_r g| = S_j, so the
// Fisher information is diagonal: 2n/σ² for each b_j and 2n R²/(σ² S_j⁴) for each S_j, i.e.
//     σ(b_j) = σ / √(2n),   σ(S_j) = σ S_j² / (R √(2n)).
TEST(CramerRao, ClosedFormAtTheSixAxisPoints) {
  const LinearModel m = accelLikeModel();
  const double R = 9.81;
  const double sigma = 1.4e-4;
  const int n = 250;
  std::vector<Vec3> points;
  for (int j = 0; j < 3; ++j) {
    for (double s : {1.0, -1.0}) {
      const Vec3 r = m.b + Vec3::Unit(j) * (s * R / m.K(j, j));
      for (int i = 0; i < n; ++i) points.push_back(r);
    }
  }
  const auto crb = cramerRaoBound(points, m, ModelForm::kAxisAligned, sigma);
  ASSERT_TRUE(crb.has_value());
  for (int j = 0; j < 3; ++j) {
    const double s = m.K(j, j);
    EXPECT_NEAR(std::sqrt((*crb)(j, j)), sigma / std::sqrt(2.0 * n), 1e-12 * sigma);
    EXPECT_NEAR(std::sqrt((*crb)(3 + j, 3 + j)) / (sigma * s * s / (R * std::sqrt(2.0 * n))), 1.0,
                1e-9);
    for (int k = 0; k < 6; ++k) {
      if (k != j) {
        EXPECT_NEAR((*crb)(j, k), 0.0, 1e-18);
      }
    }
  }
  // σ_O = σ_b / b² (O = 1/b).
  const Eq3Sigma eq3 = eq3Sigma(*crb, m.b);
  EXPECT_NEAR(eq3.O[0], sigma / std::sqrt(2.0 * n) / (m.b[0] * m.b[0]), 1e-12);
  EXPECT_NEAR(eq3.S[1], std::sqrt((*crb)(4, 4)), 1e-15);
}

// The bound scales as σ and as 1/√N, and the symmetric form (more parameters) can only be
// looser on the parameters both forms share.
TEST(CramerRao, ScalingAndNesting) {
  std::mt19937 prng(42);
  const LinearModel m = accelLikeModel();
  const auto points = sphereSamples(m, 9.81, 2000, 0.0, prng);
  const auto a = cramerRaoBound(points, m, ModelForm::kAxisAligned, 1e-4);
  const auto b = cramerRaoBound(points, m, ModelForm::kAxisAligned, 2e-4);
  std::vector<Vec3> doubled = points;
  doubled.insert(doubled.end(), points.begin(), points.end());
  const auto c = cramerRaoBound(doubled, m, ModelForm::kAxisAligned, 1e-4);
  const auto full = cramerRaoBound(points, m, ModelForm::kSymmetric, 1e-4);
  ASSERT_TRUE(a && b && c && full);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR((*b)(k, k) / (*a)(k, k), 4.0, 1e-9);
    EXPECT_NEAR((*c)(k, k) / (*a)(k, k), 0.5, 1e-9);
  }
  for (int k = 0; k < 3; ++k) EXPECT_GE((*full)(k, k), (*a)(k, k) * (1.0 - 1e-9));
}

// Points in a plane cannot determine the third axis: no bound.
TEST(CramerRao, SingularWhenThePointsDoNotDetermineTheModel) {
  const LinearModel m = accelLikeModel();
  std::vector<Vec3> ring;
  for (int i = 0; i < 100; ++i) {
    const double a = 0.0628 * i;
    ring.push_back(m.b + Vec3(9.81 * std::cos(a) / m.K(0, 0), 9.81 * std::sin(a) / m.K(1, 1), 0));
  }
  EXPECT_FALSE(cramerRaoBound(ring, m, ModelForm::kAxisAligned, 1e-4).has_value());
}

// The robust fit is efficient: over independent noise draws its spread is within a few per
// cent of the bound (Cauchy at 3σ keeps ~97 % efficiency), and never below it.
TEST(CramerRao, TheFitReachesTheBound) {
  std::mt19937 prng(42);
  const LinearModel truth = accelLikeModel();
  const double sigma = 1.4e-4;
  std::mt19937 layout(7);
  const auto clean = sphereSamples(truth, 9.81, 2000, 0.0, layout);  // one fixed set of points
  const auto crb = cramerRaoBound(clean, truth, ModelForm::kAxisAligned, sigma);
  ASSERT_TRUE(crb.has_value());
  constexpr int kRuns = 80;
  std::normal_distribution<double> noise(0.0, sigma);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(6), sum2 = Eigen::VectorXd::Zero(6);
  for (int run = 0; run < kRuns; ++run) {
    std::vector<Vec3> r = clean;
    for (Vec3& v : r) v += Vec3(noise(prng), noise(prng), noise(prng));
    auto start = fitAxisAlignedLinear(r, {}, 9.81);
    ASSERT_TRUE(start.ok());
    auto fit = refineFit(r, {}, *start, 9.81, ModelForm::kAxisAligned, {});
    ASSERT_TRUE(fit.ok());
    Eigen::VectorXd p(6);
    p << fit->model.b - truth.b, fit->model.K.diagonal() - truth.K.diagonal();
    sum += p;
    sum2 += p.cwiseAbs2();
  }
  for (int k = 0; k < 6; ++k) {
    const double rms = std::sqrt(sum2[k] / kRuns);  // about the truth: bias included
    const double efficiency = rms / std::sqrt((*crb)(k, k));
    EXPECT_GT(efficiency, 0.75) << k;  // 80 runs: ±8 % sampling error on the RMS
    EXPECT_LT(efficiency, 1.3) << k;
  }
}

TEST(CramerRao, RatioNoiseSigma) {
  EXPECT_DOUBLE_EQ(ratioNoiseSigma(0.7e-3, 0.0, 5.0, 0.5), 0.7e-3 / 5.0);
  const double lsb = 20.0 / 65536.0;
  const double s = ratioNoiseSigma(0.7e-3, lsb, 5.0, 0.5);
  EXPECT_NEAR(s, std::sqrt(0.49e-6 + lsb * lsb / 12.0 * 1.25) / 5.0, 1e-15);
}

}  // namespace
}  // namespace geste::calib
