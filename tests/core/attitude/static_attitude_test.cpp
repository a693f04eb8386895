#include "core/attitude/static_attitude.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "attitude_test_support.h"

namespace geste::attitude {
namespace {

using testing::kSeedSigmaAcc_mps2;
using testing::kSeedSigmaField;
using testing::maxAbs;
using testing::randomRotation;
using testing::sensedAtRest;
using testing::sensedWithNoise;

const AttitudeReferences kMedallion = AttitudeReferences::reportDefaults();
const AttitudeReferences kPlusB = AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kPlusB);

double orthogonalityError(const Mat3& m) { return maxAbs(m.transpose() * m - Mat3::Identity()); }

// Wahba's loss for unit vectors, the quantity every optimal solver must minimise.
double wahbaLoss(const Mat3& c, const Vec3& g, const Vec3& h, const AttitudeReferences& r,
                 const ObservationNoise& noise) {
  const double wg = 1.0 / (noise.gravity_sigma_rad * noise.gravity_sigma_rad);
  const double wh = 1.0 / (noise.field_sigma_rad * noise.field_sigma_rad);
  return wg * (r.gravity_earth_mps2.normalized() - c * g.normalized()).squaredNorm() +
         wh * (r.field_earth_unit.normalized() - c * h.normalized()).squaredNorm();
}

// Independent oracle: Davenport's q-method (Shuster's notation, B_S = Σ w b rᵀ with b the
// sensor and r the earth vectors, K = [[S − σI, z], [zᵀ, σ]]); the eigenvector of the largest
// eigenvalue is q = (q_vec, q4) with A(q) = C ᵀ, i.e. the Hamilton quaternion (q4, q_vec) of C.
Mat3 davenportQMethod(const Vec3& g, const Vec3& h, const AttitudeReferences& r,
                      const ObservationNoise& noise) {
  const std::array<Vec3, 2> b = {g.normalized(), h.normalized()};
  const std::array<Vec3, 2> e = {r.gravity_earth_mps2.normalized(),
                                 r.field_earth_unit.normalized()};
  const std::array<double, 2> w = {1.0 / std::pow(noise.gravity_sigma_rad, 2),
                                   1.0 / std::pow(noise.field_sigma_rad, 2)};
  Mat3 bs = Mat3::Zero();
  Vec3 z = Vec3::Zero();
  for (int i = 0; i < 2; ++i) {
    bs += w[i] * b[i] * e[i].transpose();
    z += w[i] * b[i].cross(e[i]);
  }
  const double sigma = bs.trace();
  Eigen::Matrix4d k;
  k.topLeftCorner<3, 3>() = bs + bs.transpose() - sigma * Mat3::Identity();
  k.topRightCorner<3, 1>() = z;
  k.bottomLeftCorner<1, 3>() = z.transpose();
  k(3, 3) = sigma;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(k);
  const Eigen::Vector4d q = eig.eigenvectors().col(3);
  return Quat(q(3), q(0), q(1), q(2)).normalized().toRotationMatrix();
}

TEST(StaticAttitude, NoiseFreeSamplesGiveTheRotationBackForEveryMethod) {
  std::mt19937 prng(42);
  for (const AttitudeReferences& refs : {kMedallion, kPlusB}) {
    for (int trial = 0; trial < 1000; ++trial) {
      const Mat3 c = randomRotation(prng);
      const auto s = sensedAtRest(c, refs);
      auto triad = triadAttitude(s.acc_mps2, s.field_unit, refs);
      auto wahba = wahbaAttitude(s.acc_mps2, s.field_unit, refs);
      auto raw = reportRawMatrix(s.acc_mps2, s.field_unit, refs);
      ASSERT_TRUE(triad.ok() && wahba.ok() && raw.ok());
      EXPECT_LT(maxAbs(*triad - c), 1e-12);
      EXPECT_LT(maxAbs(*wahba - c), 1e-12);
      EXPECT_LT(maxAbs(*raw - c), 1e-12);
      // ... and through the quaternion.
      EXPECT_LT(maxAbs(matrixFromQuaternion(quaternionFromMatrix(*wahba)) - c), 1e-12);
    }
  }
}

TEST(StaticAttitude, WahbaSvdRecoversNoiseFreeRotationsFromTwoOrThreeVectors) {
  std::mt19937 prng(42);
  const Vec3 extra_earth(0.3, -0.8, 0.2);
  for (int trial = 0; trial < 500; ++trial) {
    const Mat3 c = randomRotation(prng);
    const auto s = sensedAtRest(c, kMedallion);
    const std::array<WahbaObservation, 3> obs = {
        WahbaObservation{s.acc_mps2, kMedallion.gravity_earth_mps2, 2.5e5},
        WahbaObservation{s.field_unit, kMedallion.field_earth_unit, 7.0e5},
        WahbaObservation{c.transpose() * extra_earth, extra_earth, 1.0e5}};
    auto two = wahbaSvd(std::span(obs).first(2));
    auto three = wahbaSvd(obs);
    ASSERT_TRUE(two.ok() && three.ok());
    EXPECT_LT(maxAbs(*two - c), 1e-12);
    EXPECT_LT(maxAbs(*three - c), 1e-12);
  }
}

TEST(StaticAttitude, RawReportMatrixIsNotOrthogonalWithNoiseButTriadAndWahbaAre) {
  std::mt19937 prng(42);
  double worst_raw = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const Mat3 c = randomRotation(prng);
    const auto s = sensedWithNoise(c, kMedallion, prng, kSeedSigmaAcc_mps2, kSeedSigmaField);
    const Mat3 raw = *reportRawMatrix(s.acc_mps2, s.field_unit, kMedallion);
    const Mat3 triad = *triadAttitude(s.acc_mps2, s.field_unit, kMedallion);
    const Mat3 wahba = *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion);
    worst_raw = std::max(worst_raw, orthogonalityError(raw));
    EXPECT_LT(orthogonalityError(triad), 1e-14);
    EXPECT_LT(orthogonalityError(wahba), 1e-14);
    EXPECT_NEAR(triad.determinant(), 1.0, 1e-14);
    EXPECT_NEAR(wahba.determinant(), 1.0, 1e-14);
    // All three are close to the truth at this noise (a few mrad).
    EXPECT_LT(rotationVector(triad * c.transpose()).norm(), 0.03);
    EXPECT_LT(maxAbs(raw - c), 0.03);
  }
  // The norm errors alone (σ ≈ 0.2 % on |G|, 0.12 % on |H|) make MᵀM − I of that order.
  EXPECT_GT(worst_raw, 1e-3);
}

TEST(StaticAttitude, TriadTrustsGravityFirst) {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 300; ++trial) {
    const Mat3 c = randomRotation(prng);
    auto s = sensedAtRest(c, kMedallion);
    // A badly disturbed field: 20° off, 30 % too strong.
    s.field_unit = 1.3 * (rotationX(0.35) * s.field_unit);
    s.acc_mps2 += testing::gaussianVec3(prng, 0.05);
    const Mat3 triad = *triadAttitude(s.acc_mps2, s.field_unit, kMedallion);
    // The measured gravity direction lands exactly on the vertical ...
    EXPECT_LT((triad * s.acc_mps2.normalized() - Vec3::UnitZ()).norm(), 1e-15);
    // ... and the measured field stays in the vertical plane of Ht (same side).
    const Vec3 h_earth = triad * s.field_unit;
    EXPECT_NEAR(h_earth.y(), 0.0, 1e-14);
    EXPECT_LT(h_earth.x(), 0.0);
    // Wahba, weighing the field in, does not keep gravity exactly vertical.
    const Mat3 wahba = *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion);
    EXPECT_GT((wahba * s.acc_mps2.normalized() - Vec3::UnitZ()).norm(), 1e-3);
  }
}

// Markley's SVD in long double (64-bit mantissa): the reference for the closed form. The double
// SVD is itself only accurate to ≈ ε · w_max / w_min (its small singular pair is separated from
// the zero one by the small weight), so at weight ratios of 1e6 it is the less accurate of the two.
Mat3 wahbaSvdLongDouble(const Vec3& g, const Vec3& h, const AttitudeReferences& r,
                        const ObservationNoise& noise) {
  using Vec3L = Eigen::Matrix<long double, 3, 1>;
  using Mat3L = Eigen::Matrix<long double, 3, 3>;
  auto unit = [](const Vec3& v) {
    const Vec3L l = v.cast<long double>();
    return Vec3L(l / l.norm());
  };
  const long double wg =
      1.0L / (static_cast<long double>(noise.gravity_sigma_rad) * noise.gravity_sigma_rad);
  const long double wh =
      1.0L / (static_cast<long double>(noise.field_sigma_rad) * noise.field_sigma_rad);
  const Mat3L b = wg * unit(r.gravity_earth_mps2) * unit(g).transpose() +
                  wh * unit(r.field_earth_unit) * unit(h).transpose();
  const Eigen::JacobiSVD<Mat3L> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const long double d =
      svd.matrixU().determinant() * svd.matrixV().determinant() < 0 ? -1.0L : 1.0L;
  const Mat3L c = svd.matrixU() * Vec3L(1.0L, 1.0L, d).asDiagonal() * svd.matrixV().transpose();
  return c.cast<double>();
}

TEST(StaticAttitude, WahbaClosedFormEqualsTheSvdOptimum) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> log_sigma(-4.0, -1.0);
  for (const AttitudeReferences& refs : {kMedallion, kPlusB}) {
    for (int trial = 0; trial < 1000; ++trial) {
      const Mat3 c = randomRotation(prng);
      const auto s = sensedWithNoise(c, refs, prng, 0.3, 0.05);  // far worse than the report's
      const ObservationNoise noise{std::pow(10.0, log_sigma(prng)),
                                   std::pow(10.0, log_sigma(prng))};
      const Mat3 closed = *wahbaAttitude(s.acc_mps2, s.field_unit, refs, noise);
      const std::array<WahbaObservation, 2> obs = {
          WahbaObservation{s.acc_mps2, refs.gravity_earth_mps2,
                           1.0 / std::pow(noise.gravity_sigma_rad, 2)},
          WahbaObservation{s.field_unit, refs.field_earth_unit,
                           1.0 / std::pow(noise.field_sigma_rad, 2)}};
      Mat3 b = Mat3::Zero();
      for (const auto& o : obs)
        b += o.weight * o.earth.normalized() * o.sensor.normalized().transpose();
      const Vec3 sv = Eigen::JacobiSVD<Mat3>(b).singularValues();
      const double kappa = sv(0) / sv(1);  // how far the small singular pair is from the zero one
      const double eps = std::numeric_limits<double>::epsilon();
      const double eps_ld = std::numeric_limits<long double>::epsilon();
      // Against the long-double SVD: rounding level, up to that SVD's own ε_ld · κ.
      EXPECT_LT(maxAbs(closed - wahbaSvdLongDouble(s.acc_mps2, s.field_unit, refs, noise)),
                4 * eps + 16 * eps_ld * kappa) << kappa;
      // Against the double SVD: agreement to that SVD's own accuracy, ε · κ.
      EXPECT_LT(maxAbs(closed - *wahbaSvd(obs)), 4 * eps + 16 * eps * kappa) << kappa;
    }
  }
}

TEST(StaticAttitude, WahbaClosedFormEqualsDavenportsQMethod) {
  std::mt19937 prng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    const Mat3 c = randomRotation(prng);
    const auto s = sensedWithNoise(c, kMedallion, prng, 0.2, 0.03);
    const ObservationNoise noise;  // the report's weights
    const Mat3 closed = *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion, noise);
    EXPECT_LT(maxAbs(closed - davenportQMethod(s.acc_mps2, s.field_unit, kMedallion, noise)),
              1e-11);
  }
}

TEST(StaticAttitude, WahbaLossIsNeverAboveTriadsOrAPerturbedSolutions) {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 500; ++trial) {
    const Mat3 c = randomRotation(prng);
    const auto s = sensedWithNoise(c, kMedallion, prng, 0.2, 0.02);
    const ObservationNoise noise;
    const Mat3 wahba = *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion, noise);
    const Mat3 triad = *triadAttitude(s.acc_mps2, s.field_unit, kMedallion);
    const double best = wahbaLoss(wahba, s.acc_mps2, s.field_unit, kMedallion, noise);
    EXPECT_LE(best, wahbaLoss(triad, s.acc_mps2, s.field_unit, kMedallion, noise) * (1 + 1e-12));
    const Vec3 axis = testing::gaussianVec3(prng, 1.0).normalized();
    const Mat3 nudged = Eigen::AngleAxisd(1e-4, axis).toRotationMatrix() * wahba;
    EXPECT_LT(best, wahbaLoss(nudged, s.acc_mps2, s.field_unit, kMedallion, noise));
  }
}

TEST(StaticAttitude, TriadAndWahbaIgnoreTheVectorsLengthsButTheRawMatrixDoesNot) {
  std::mt19937 prng(42);
  const Mat3 c = randomRotation(prng);
  const auto s = sensedWithNoise(c, kMedallion, prng, kSeedSigmaAcc_mps2, kSeedSigmaField);
  const Vec3 g2 = 1.07 * s.acc_mps2, h2 = 0.6 * s.field_unit;
  EXPECT_LT(maxAbs(*triadAttitude(g2, h2, kMedallion) -
                   *triadAttitude(s.acc_mps2, s.field_unit, kMedallion)),
            1e-15);
  EXPECT_LT(maxAbs(*wahbaAttitude(g2, h2, kMedallion) -
                   *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion)),
            1e-15);
  EXPECT_GT(maxAbs(*reportRawMatrix(g2, h2, kMedallion) -
                   *reportRawMatrix(s.acc_mps2, s.field_unit, kMedallion)),
            0.05);
}

TEST(StaticAttitude, WahbaTendsToTriadFromTheMorePreciseVector) {
  std::mt19937 prng(42);
  const Mat3 c = randomRotation(prng);
  const auto s = sensedWithNoise(c, kMedallion, prng, 0.1, 0.01);
  // Gravity far more precise: Wahba → TRIAD with gravity first.
  const Mat3 gravity_first = *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion, {1e-8, 1.0});
  EXPECT_LT(maxAbs(gravity_first - *triadAttitude(s.acc_mps2, s.field_unit, kMedallion)), 1e-12);
  // Field far more precise: the measured field direction lands exactly on Ht.
  const Mat3 field_first = *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion, {1.0, 1e-8});
  EXPECT_LT((field_first * s.field_unit.normalized() - kMedallion.field_earth_unit).norm(), 1e-12);
}

TEST(StaticAttitude, DegenerateSamplesAreErrorsWithAReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Vec3 g(0.1, 0.2, 9.8), h(-0.4, 0.1, 0.9);
  struct Case { Vec3 g, h; const char* word; };
  for (const Case& k :
       {Case{Vec3::Zero(), h, "acceleration"}, Case{g, Vec3::Zero(), "field"},
        Case{Vec3(nan, 0, 9.8), h, "acceleration"}, Case{g, Vec3(0, inf, 1), "field"},
        Case{g, 0.1 * g, "parallel"}, Case{g, -0.1 * g, "parallel"}}) {
    for (StaticMethod m : {StaticMethod::kRawReport, StaticMethod::kTriad, StaticMethod::kWahba}) {
      auto r = staticAttitude(k.g, k.h, kMedallion, m);
      ASSERT_FALSE(r.ok()) << k.word;
      EXPECT_EQ(r.error().kind, ErrorKind::kProcessing);
      EXPECT_NE(r.error().message.find(k.word), std::string::npos) << r.error().message;
    }
  }
  // Nearly but not exactly parallel (1e-4 rad) still gives a proper rotation.
  const Vec3 near = (rotationX(1e-4) * g).normalized();
  auto r = triadAttitude(g, near, kMedallion);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(orthogonalityError(*r), 1e-12);
}

TEST(StaticAttitude, InvalidReferencesOrNoiseAreInputErrors) {
  AttitudeReferences vertical = kMedallion;
  vertical.field_earth_unit = Vec3(0, 0, 1);
  auto r = triadAttitude(Vec3(0, 0, 9.8), Vec3(1, 0, 0), vertical);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  auto w = wahbaAttitude(Vec3(0, 0, 9.8), Vec3(1, 0, 1), kMedallion, {0.0, 1e-3});
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("sigma"), std::string::npos);
}

TEST(StaticAttitude, StaticAttitudeDispatchesToTheChosenMethod) {
  std::mt19937 prng(3);
  const Mat3 c = randomRotation(prng);
  const auto s = sensedWithNoise(c, kMedallion, prng, 0.05, 0.01);
  const ObservationNoise noise{3e-3, 1e-3};
  EXPECT_EQ(*staticAttitude(s.acc_mps2, s.field_unit, kMedallion, StaticMethod::kTriad),
            *triadAttitude(s.acc_mps2, s.field_unit, kMedallion));
  EXPECT_EQ(*staticAttitude(s.acc_mps2, s.field_unit, kMedallion, StaticMethod::kWahba, noise),
            *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion, noise));
  EXPECT_EQ(*staticAttitude(s.acc_mps2, s.field_unit, kMedallion, StaticMethod::kRawReport),
            *reportRawMatrix(s.acc_mps2, s.field_unit, kMedallion));
  // The three differ on noisy data (otherwise choosing would mean nothing).
  EXPECT_GT(maxAbs(*triadAttitude(s.acc_mps2, s.field_unit, kMedallion) -
                   *wahbaAttitude(s.acc_mps2, s.field_unit, kMedallion, noise)), 1e-6);
}

TEST(StaticAttitude, MethodNamesParseBack) {
  for (StaticMethod m : {StaticMethod::kRawReport, StaticMethod::kTriad, StaticMethod::kWahba}) {
    auto parsed = parseStaticMethod(staticMethodName(m));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, m);
  }
  auto bad = parseStaticMethod("quest");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::kUsage);
  EXPECT_NE(bad.error().message.find("triad"), std::string::npos);
}

TEST(StaticAttitude, WahbaSvdRefusesSetsThatDoNotFixTheAttitude) {
  const Vec3 a(0, 0, 1), b(1, 0, 0);
  const std::array<WahbaObservation, 1> one = {WahbaObservation{a, a, 1.0}};
  EXPECT_FALSE(wahbaSvd(one).ok());
  const std::array<WahbaObservation, 2> parallel = {WahbaObservation{a, a, 1.0},
                                                    WahbaObservation{-2.0 * a, -a, 3.0}};
  EXPECT_FALSE(wahbaSvd(parallel).ok());
  const std::array<WahbaObservation, 2> zero_weight = {WahbaObservation{a, a, 1.0},
                                                       WahbaObservation{b, b, 0.0}};
  auto r = wahbaSvd(zero_weight);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("observation 2"), std::string::npos);
  const std::array<WahbaObservation, 2> zero_vector = {WahbaObservation{a, a, 1.0},
                                                       WahbaObservation{Vec3::Zero(), b, 1.0}};
  EXPECT_FALSE(wahbaSvd(zero_vector).ok());
  EXPECT_FALSE(wahbaSvd({}).ok());
}

}  // namespace
}  // namespace geste::attitude
