#include "core/calibration/robust_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "calibration_test_support.h"

namespace geste::calib {
namespace {

using testing::accelLikeModel;
using testing::randomUnit;
using testing::sphereSamples;

// For a sphere the normalised residual is the exact distance to the surface (ratio units).
TEST(RobustFit, NormalisedResidualIsTheDistanceForASphere) {
  LinearModel sphere;
  sphere.K = Mat3::Identity() * 20.0;  // radius R / 20 in ratio units
  sphere.b = Vec3(0.5, 0.4, 0.6);
  std::mt19937 prng(42);
  for (int i = 0; i < 50; ++i) {
    const Vec3 u = randomUnit(prng);
    const double offset = std::uniform_real_distribution<double>(-0.01, 0.01)(prng);
    const Vec3 r = sphere.b + u * (1.0 / 20.0 + offset);
    EXPECT_NEAR(normalisedResidual(sphere, r, 1.0), offset, 1e-15);
  }
}

// On an elongated ellipsoid the normalised residual of a point displaced along the normal by
// d is d to first order, whatever the axis: the algebraic residual would scale with S².
TEST(RobustFit, NormalisedResidualIsFirstOrderDistanceOnAnEllipsoid) {
  LinearModel m;
  m.K = Vec3(100.0, 150.0, 60.0).asDiagonal();
  m.b = Vec3(0.5, 0.5, 0.5);
  std::mt19937 prng(42);
  for (int i = 0; i < 50; ++i) {
    const Vec3 u = randomUnit(prng);
    const Vec3 on = m.K.inverse() * u * 9.81 + m.b;  // on the surface
    const Vec3 normal = (m.K.transpose() * m.K * (on - m.b)).normalized();
    const double d = 1e-5;
    EXPECT_NEAR(normalisedResidual(m, on + d * normal, 9.81), d, 1e-8);
  }
}

// The analytic derivatives the Ceres cost uses, against central differences of the residual.
TEST(RobustFit, JacobianMatchesFiniteDifferences) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (ModelForm form : {ModelForm::kAxisAligned, ModelForm::kSymmetric}) {
    const int nk = form == ModelForm::kAxisAligned ? 3 : 6;
    for (int trial = 0; trial < 20; ++trial) {
      double b[3] = {0.49 + 0.01 * jitter(prng), 0.5, 0.52};
      double k[6] = {140.0, 139.0, 134.0, 0, 0, 0};
      if (form == ModelForm::kSymmetric) {
        const double sym[6] = {140.0, 1.2 + 50 * jitter(prng), -0.7, 139.0, 0.4, 134.0};
        std::copy(sym, sym + 6, k);
      }
      const Vec3 r = Vec3(b[0], b[1], b[2]) +
                     (9.81 / 137.0) * (1.0 + jitter(prng)) * randomUnit(prng);
      double jb[3], jk[6];
      const double e = residualWithJacobian(b, k, form, r, 9.81, jb, jk);
      EXPECT_DOUBLE_EQ(e, residualWithJacobian(b, k, form, r, 9.81, nullptr, nullptr));
      auto numeric = [&](double* p, int i, double h) {
        const double keep = p[i];
        p[i] = keep + h;
        const double plus = residualWithJacobian(b, k, form, r, 9.81, nullptr, nullptr);
        p[i] = keep - h;
        const double minus = residualWithJacobian(b, k, form, r, 9.81, nullptr, nullptr);
        p[i] = keep;
        return (plus - minus) / (2.0 * h);
      };
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(jb[i], numeric(b, i, 1e-7), 1e-6 * std::abs(jb[i]) + 1e-9) << i;
      }
      for (int i = 0; i < nk; ++i) {
        EXPECT_NEAR(jk[i], numeric(k, i, 1e-4), 1e-5 * std::abs(jk[i]) + 1e-12) << i;
      }
    }
  }
}

TEST(RobustFit, RecoversAxisAlignedModelWithNoise) {
  std::mt19937 prng(42);
  const LinearModel truth = accelLikeModel();
  const double sigma = 1.4e-4;
  for (int trial = 0; trial < 5; ++trial) {
    const auto r = sphereSamples(truth, 9.81, 5000, sigma, prng);
    auto start = fitAxisAlignedLinear(r, {}, 9.81);
    ASSERT_TRUE(start.ok());
    auto fit = refineFit(r, {}, *start, 9.81, ModelForm::kAxisAligned, {});
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(fit->model.K(k, k) / truth.K(k, k), 1.0, 5e-4);
      EXPECT_NEAR(fit->model.b[k], truth.b[k], 2e-5);
    }
    EXPECT_NEAR(fit->residual_sigma_ratio / sigma, 1.0, 0.05);
    EXPECT_LT(fit->condition_number, 5.0);
    ASSERT_EQ(fit->covariance.rows(), 6);
    EXPECT_EQ(fit->used, r.size());
  }
}

// Gross outliers (a tenth of the samples 30σ off) move the robust fit by less than its σ,
// and the plain least-squares fit by many σ.
TEST(RobustFit, CauchyLossIgnoresOutliers) {
  std::mt19937 prng(42);
  const LinearModel truth = accelLikeModel();
  auto r = sphereSamples(truth, 9.81, 4000, 1.4e-4, prng);
  for (std::size_t i = 0; i < r.size(); i += 10) r[i] *= 1.01;  // 5e-3: 35σ, outward
  auto start = fitAxisAlignedLinear(r, {}, 9.81);
  ASSERT_TRUE(start.ok());
  auto robust = refineFit(r, {}, *start, 9.81, ModelForm::kAxisAligned, {});
  RobustOptions plain_options;
  plain_options.loss = LossKind::kNone;
  auto plain = refineFit(r, {}, *start, 9.81, ModelForm::kAxisAligned, plain_options);
  ASSERT_TRUE(robust.ok() && plain.ok());
  const Eigen::VectorXd sd = robust->covariance.diagonal().cwiseSqrt();
  double robust_worst = 0.0, plain_worst = 0.0;
  for (int k = 0; k < 3; ++k) {
    robust_worst = std::max(robust_worst, std::abs(robust->model.b[k] - truth.b[k]) / sd[k]);
    plain_worst = std::max(plain_worst, std::abs(plain->model.b[k] - truth.b[k]) / sd[k]);
  }
  EXPECT_LT(robust_worst, 4.0);
  EXPECT_GT(plain_worst, 20.0);
  EXPECT_LT(robust->inliers, robust->used);  // the outliers are out of the covariance
}

// σ from the covariance matches the spread of the estimates over independent noise draws.
TEST(RobustFit, CovarianceMatchesMonteCarloSpread) {
  std::mt19937 prng(42);
  const LinearModel truth = accelLikeModel();
  constexpr int kRuns = 60;
  std::vector<Eigen::VectorXd> estimates;
  Eigen::VectorXd predicted = Eigen::VectorXd::Zero(6);
  for (int run = 0; run < kRuns; ++run) {
    const auto r = sphereSamples(truth, 9.81, 1500, 1.4e-4, prng);
    auto start = fitAxisAlignedLinear(r, {}, 9.81);
    ASSERT_TRUE(start.ok());
    auto fit = refineFit(r, {}, *start, 9.81, ModelForm::kAxisAligned, {});
    ASSERT_TRUE(fit.ok());
    Eigen::VectorXd p(6);
    p << fit->model.b, fit->model.K.diagonal();
    estimates.push_back(p);
    predicted += fit->covariance.diagonal().cwiseSqrt() / kRuns;
  }
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(6);
  for (const auto& e : estimates) mean += e / kRuns;
  Eigen::VectorXd spread = Eigen::VectorXd::Zero(6);
  for (const auto& e : estimates) spread += (e - mean).cwiseAbs2() / (kRuns - 1);
  spread = spread.cwiseSqrt();
  // 60 runs: the sample σ is known to ±9 % (1σ); allow ±30 %.
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(spread[k] / predicted[k], 1.0, 0.3) << k;
}

TEST(RobustFit, SymmetricFormRecoversCrossTerms) {
  std::mt19937 prng(42);
  LinearModel truth = accelLikeModel();
  truth.K(0, 1) = truth.K(1, 0) = 1.5;
  truth.K(0, 2) = truth.K(2, 0) = -0.8;
  truth.K(1, 2) = truth.K(2, 1) = 0.6;
  const auto r = sphereSamples(truth, 9.81, 6000, 1.4e-4, prng);
  auto start = fitGeneralLinear(r, {}, 9.81);
  ASSERT_TRUE(start.ok());
  auto fit = refineFit(r, {}, *start, 9.81, ModelForm::kSymmetric, {});
  ASSERT_TRUE(fit.ok());
  EXPECT_LT((fit->model.K - truth.K).norm() / truth.K.norm(), 5e-4);
  EXPECT_EQ(fit->covariance.rows(), 9);
  EXPECT_EQ(parameterNames(ModelForm::kSymmetric).size(), 9u);
  EXPECT_EQ(parameterNames(ModelForm::kAxisAligned)[3], "S_x");
}

// Half a sphere: the fit still runs, but the condition number says that z's offset and scale
// trade off.
TEST(RobustFit, HalfSphereIsIllConditioned) {
  std::mt19937 prng(42);
  const LinearModel truth = accelLikeModel();
  auto full = sphereSamples(truth, 9.81, 4000, 1.4e-4, prng);
  std::vector<Vec3> half;
  for (const Vec3& r : full) {
    if (r.z() > truth.b.z() + 0.02) half.push_back(r);  // a cap: +z up only, ~35 % of the sphere
  }
  auto start = fitAxisAlignedLinear(full, {}, 9.81);
  ASSERT_TRUE(start.ok());
  auto cap = refineFit(half, {}, *start, 9.81, ModelForm::kAxisAligned, {});
  auto sphere = refineFit(full, {}, *start, 9.81, ModelForm::kAxisAligned, {});
  ASSERT_TRUE(cap.ok() && sphere.ok());
  EXPECT_GT(cap->condition_number, 10.0 * sphere->condition_number);
}

TEST(RobustFit, Errors) {
  const std::vector<Vec3> few(8, Vec3(0.5, 0.5, 0.5));
  EXPECT_FALSE(refineFit(few, {}, accelLikeModel(), 9.81, ModelForm::kAxisAligned, {}).ok());
  const std::vector<std::uint8_t> wrong(3, 1);
  std::mt19937 prng(42);
  const auto r = sphereSamples(accelLikeModel(), 9.81, 100, 0.0, prng);
  EXPECT_FALSE(refineFit(r, wrong, accelLikeModel(), 9.81, ModelForm::kAxisAligned, {}).ok());
}

}  // namespace
}  // namespace geste::calib
