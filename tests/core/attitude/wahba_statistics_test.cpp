// Error statistics of TRIAD and Wahba at the report's noise, against first-order theory.
// Thousands of seeded trials: the empirical covariance of the attitude error (a rotation
// vector in the earth frame, δ with C_est = exp([δ]×) C_true) must match the predicted one
// within 10 % in every principal direction (the sampling error of a variance over 5000
// trials is √(2/5000) ≈ 2 %).

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <vector>

#include "attitude_test_support.h"
#include "core/attitude/static_attitude.h"

namespace geste::attitude {
namespace {

using testing::kSeedSigmaAcc_mps2;
using testing::kSeedSigmaField;
using testing::randomRotation;
using testing::sensedWithNoise;

constexpr int kTrials = 5000;

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Mat3 covariance(const std::vector<Vec3>& errors) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& e : errors) mean += e;
  mean /= static_cast<double>(errors.size());
  Mat3 c = Mat3::Zero();
  for (const Vec3& e : errors) c += (e - mean) * (e - mean).transpose();
  return c / static_cast<double>(errors.size() - 1);
}

// Every principal variance of `predicted` is matched by `empirical` within `tolerance`, and the
// cross terms are right too (checked in the predicted eigenbasis, off-diagonal relative to the
// geometric mean of the two variances).
void expectCovarianceMatches(const Mat3& empirical, const Mat3& predicted, double tolerance) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(predicted);
  const Mat3 v = eig.eigenvectors();
  const Mat3 e = v.transpose() * empirical * v;
  for (int i = 0; i < 3; ++i) {
    const double lambda = eig.eigenvalues()(i);
    EXPECT_NEAR(e(i, i) / lambda, 1.0, tolerance) << "principal direction " << i;
    for (int j = i + 1; j < 3; ++j) {
      EXPECT_LT(std::abs(e(i, j)) / std::sqrt(lambda * eig.eigenvalues()(j)), tolerance);
    }
  }
}

struct Trials {
  std::vector<Vec3> triad, wahba;
};

Trials runTrials(const AttitudeReferences& refs, const ObservationNoise& noise, unsigned seed) {
  std::mt19937 prng(seed);
  Trials t;
  for (int k = 0; k < kTrials; ++k) {
    const Mat3 c = randomRotation(prng);
    const auto s = sensedWithNoise(c, refs, prng, kSeedSigmaAcc_mps2, kSeedSigmaField);
    t.triad.push_back(
        rotationVector(*triadAttitude(s.acc_mps2, s.field_unit, refs) * c.transpose()));
    t.wahba.push_back(
        rotationVector(*wahbaAttitude(s.acc_mps2, s.field_unit, refs, noise) * c.transpose()));
  }
  return t;
}

// The report's noise as direction noise: σ per perpendicular component of each unit vector.
const ObservationNoise kSeedNoise{kSeedSigmaAcc_mps2 / 9.81, kSeedSigmaField};

TEST(AttitudeStatistics, TriadRollAndPitchErrorsAreSigmaGOverG) {
  // Level poses with a random heading: roll and pitch errors are the tilt errors, whose σ is
  // the gravity direction's noise σ_G / g whatever the field does.
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> yaw(-180.0, 180.0);
  const AttitudeReferences refs = AttitudeReferences::reportDefaults();
  double sum_roll = 0.0, sum_pitch = 0.0;
  for (int k = 0; k < kTrials; ++k) {
    const Mat3 c = matrixFromEuler({0.0, 0.0, yaw(prng)});
    const auto s = sensedWithNoise(c, refs, prng, kSeedSigmaAcc_mps2, kSeedSigmaField);
    const EulerZyxDeg e = eulerFromMatrix(*triadAttitude(s.acc_mps2, s.field_unit, refs));
    sum_roll += std::pow(e.roll_deg * kRadPerDeg, 2);
    sum_pitch += std::pow(e.pitch_deg * kRadPerDeg, 2);
  }
  const double expected = kSeedSigmaAcc_mps2 / 9.81;  // ≈ 2.0e-3 rad ≈ 0.11°
  EXPECT_NEAR(std::sqrt(sum_roll / kTrials) / expected, 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum_pitch / kTrials) / expected, 1.0, 0.05);
}

TEST(AttitudeStatistics, TriadCovarianceMatchesFirstOrderTheory) {
  // Derivation (earth frame, r1 = ĝ_t first, r2 = ĥ_t, c = r1·r2, s = |r1×r2|, n = r1×r2/s,
  // εᵢ = the perpendicular direction noise of vector i, cov σᵢ²(I − rᵢrᵢᵀ)):
  //  TRIAD maps the measured gravity exactly: δ × r1 = −ε1, so δ⊥ = ε1 × r1 = −[r1]× ε1;
  //  the measured field must stay in the (r1, r2) plane: n·(ε2 + δ × r2) = 0, which gives
  //  δ∥ = (c (δ⊥·r2)/s − n·ε2)/s along r1.
  for (const AttitudeReferences& refs :
       {AttitudeReferences::reportDefaults(), AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kPlusB),
        AttitudeReferences::fromSite(9.81, 20.0, FieldPolarity::kPlusB)}) {
    const Vec3 r1 = refs.gravity_earth_mps2.normalized();
    const Vec3 r2 = refs.field_earth_unit.normalized();
    const double c = r1.dot(r2), s = r1.cross(r2).norm();
    const Vec3 n = r1.cross(r2) / s;
    const Mat3 j1 = -skew(r1) - (c / (s * s)) * r1 * (r2.transpose() * skew(r1));
    const Mat3 j2 = -(1.0 / s) * r1 * n.transpose();
    const double s1 = kSeedNoise.gravity_sigma_rad, s2 = kSeedNoise.field_sigma_rad;
    const Mat3 predicted =
        j1 * (s1 * s1 * (Mat3::Identity() - r1 * r1.transpose())) * j1.transpose() +
        j2 * (s2 * s2 * (Mat3::Identity() - r2 * r2.transpose())) * j2.transpose();
    const Trials t = runTrials(refs, kSeedNoise, 42);
    expectCovarianceMatches(covariance(t.triad), predicted, 0.10);
  }
}

TEST(AttitudeStatistics, WahbaCovarianceMatchesMarkleyAndShuster) {
  // P = (Σ wᵢ (I − rᵢ rᵢᵀ))⁻¹ with wᵢ = 1/σᵢ² (Shuster's QUEST covariance, written in the earth
  // frame with the reference vectors, where it does not depend on the attitude).
  for (const AttitudeReferences& refs :
       {AttitudeReferences::reportDefaults(), AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kPlusB),
        AttitudeReferences::fromSite(9.81, 20.0, FieldPolarity::kPlusB)}) {
    const Vec3 r1 = refs.gravity_earth_mps2.normalized();
    const Vec3 r2 = refs.field_earth_unit.normalized();
    const double w1 = 1.0 / std::pow(kSeedNoise.gravity_sigma_rad, 2);
    const double w2 = 1.0 / std::pow(kSeedNoise.field_sigma_rad, 2);
    const Mat3 information = w1 * (Mat3::Identity() - r1 * r1.transpose()) +
                             w2 * (Mat3::Identity() - r2 * r2.transpose());
    const Mat3 predicted = information.inverse();
    const Trials t = runTrials(refs, kSeedNoise, 43);
    expectCovarianceMatches(covariance(t.wahba), predicted, 0.10);
  }
}

TEST(AttitudeStatistics, WahbaIsNoWorseThanTriadInAnyDirection) {
  // The optimal estimator's covariance is below TRIAD's (P_triad − P_wahba ⪰ 0); empirically,
  // allowing the 10 % sampling margin, no direction has a larger Wahba variance.
  const AttitudeReferences refs = AttitudeReferences::reportDefaults();
  const Trials t = runTrials(refs, kSeedNoise, 44);
  const Mat3 pt = covariance(t.triad), pw = covariance(t.wahba);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(pt);
  for (int i = 0; i < 3; ++i) {
    const Vec3 v = eig.eigenvectors().col(i);
    EXPECT_LE(v.dot(pw * v), 1.10 * v.dot(pt * v));
  }
  EXPECT_LT(pw.trace(), pt.trace());
}

}  // namespace
}  // namespace geste::attitude
