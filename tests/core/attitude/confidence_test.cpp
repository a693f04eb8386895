#include "core/attitude/confidence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "attitude_test_support.h"

namespace geste::attitude {
namespace {

using testing::kSeedSigmaAcc_mps2;
using testing::kSeedSigmaField;
using testing::randomRotation;
using testing::sensedAtRest;
using testing::sensedWithNoise;

const AttitudeReferences kMedallion = AttitudeReferences::reportDefaults();
const AttitudeReferences kPlusB = AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kPlusB);

TEST(Confidence, ARestingSampleInAnUndisturbedFieldHasNoError) {
  std::mt19937 prng(42);
  for (const AttitudeReferences& refs : {kMedallion, kPlusB}) {
    for (int trial = 0; trial < 500; ++trial) {
      const auto s = sensedAtRest(randomRotation(prng), refs);
      const SampleQuality q = assessSample(s.acc_mps2, s.field_unit, refs);
      EXPECT_NEAR(q.gravity_norm_error_mps2, 0.0, 1e-13);
      EXPECT_NEAR(q.field_norm_error, 0.0, 1e-14);
      EXPECT_NEAR(q.dip_error_deg, 0.0, 1e-11);
      EXPECT_TRUE(q.trustworthy());
    }
  }
}

TEST(Confidence, TheDipReferenceComesFromTheVectorsNotFromAConstant) {
  // The same physical situation seen by a −B and a +B sensor: each is right against its own
  // references and badly wrong (about 128°) against the other's.
  std::mt19937 prng(1);
  const Mat3 c = randomRotation(prng);
  const auto minus = sensedAtRest(c, kMedallion);
  const auto plus = sensedAtRest(c, kPlusB);
  EXPECT_FALSE(assessSample(minus.acc_mps2, minus.field_unit, kMedallion).disturbed);
  EXPECT_FALSE(assessSample(plus.acc_mps2, plus.field_unit, kPlusB).disturbed);
  const SampleQuality crossed = assessSample(minus.acc_mps2, minus.field_unit, kPlusB);
  EXPECT_TRUE(crossed.disturbed);
  EXPECT_NEAR(crossed.dip_error_deg, 26.0 - 154.0, 1e-10);
}

TEST(Confidence, TheSeedsNoiseRaisesNoFlag) {
  std::mt19937 prng(42);
  const ConfidenceAssessor assessor(kMedallion, {});
  double sum_sq_g = 0.0, sum_sq_h = 0.0, sum_sq_dip = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const auto s = sensedWithNoise(randomRotation(prng), kMedallion, prng, kSeedSigmaAcc_mps2,
                                   kSeedSigmaField);
    const SampleQuality q = assessor.assess(s.acc_mps2, s.field_unit);
    ASSERT_TRUE(q.trustworthy()) << k;
    sum_sq_g += q.gravity_norm_error_mps2 * q.gravity_norm_error_mps2;
    sum_sq_h += q.field_norm_error * q.field_norm_error;
    sum_sq_dip += q.dip_error_deg * q.dip_error_deg;
  }
  // The norm errors have the per-axis σ (noise along the vector), the dip the quadratic sum of
  // both direction noises (in the plane of G and H), as the options' comments say.
  EXPECT_NEAR(std::sqrt(sum_sq_g / n) / kSeedSigmaAcc_mps2, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum_sq_h / n) / kSeedSigmaField, 1.0, 0.02);
  const double dip_sigma_deg =
      std::hypot(kSeedSigmaAcc_mps2 / 9.81, kSeedSigmaField) * kDegPerRad;  // ≈ 0.13°
  EXPECT_NEAR(std::sqrt(sum_sq_dip / n) / dip_sigma_deg, 1.0, 0.02);
}

TEST(Confidence, AnAccelerationAlongGravityIsMovingASidewaysOneHardlyShows) {
  std::mt19937 prng(5);
  const Mat3 c = randomRotation(prng);
  const auto s = sensedAtRest(c, kMedallion);
  const Vec3 up_sensor = c.transpose() * Vec3::UnitZ();
  const Vec3 north_sensor = c.transpose() * Vec3::UnitX();
  const SampleQuality lifted = assessSample(s.acc_mps2 + 0.5 * up_sensor, s.field_unit, kMedallion);
  EXPECT_TRUE(lifted.moving);
  EXPECT_NEAR(lifted.gravity_norm_error_mps2, 0.5, 1e-12);
  EXPECT_FALSE(lifted.disturbed);  // the field is fine; the dip moved by < 3°
  const SampleQuality pushed =
      assessSample(s.acc_mps2 + 1.0 * north_sensor, s.field_unit, kMedallion);
  EXPECT_NEAR(pushed.gravity_norm_error_mps2, std::hypot(9.81, 1.0) - 9.81, 1e-12);  // 0.05
  EXPECT_FALSE(pushed.moving);  // the documented blind spot
  // Free fall is moving too.
  EXPECT_TRUE(assessSample(Vec3::Zero(), s.field_unit, kMedallion).moving);
}

TEST(Confidence, AFieldChangeOfNormOrDipIsDisturbed) {
  std::mt19937 prng(6);
  const Mat3 c = randomRotation(prng);
  const auto s = sensedAtRest(c, kMedallion);
  const SampleQuality stronger = assessSample(s.acc_mps2, 1.15 * s.field_unit, kMedallion);
  EXPECT_TRUE(stronger.disturbed);
  EXPECT_FALSE(stronger.moving);
  EXPECT_NEAR(stronger.field_norm_error, 0.15, 1e-12);
  EXPECT_NEAR(stronger.dip_error_deg, 0.0, 1e-10);
  // Same norm, dip opened by 5°: turn H away from G about the normal n = G×H of their plane.
  const Vec3 normal = s.acc_mps2.cross(s.field_unit).normalized();
  const Vec3 tilted = Eigen::AngleAxisd(5.0 * kRadPerDeg, normal) * s.field_unit;
  const SampleQuality bent = assessSample(s.acc_mps2, tilted, kMedallion);
  EXPECT_NEAR(bent.dip_error_deg, 5.0, 1e-10);
  EXPECT_NEAR(bent.field_norm_error, 0.0, 1e-14);
  EXPECT_TRUE(bent.disturbed);
  // 2° stays under the default 3°.
  const Vec3 slightly = Eigen::AngleAxisd(2.0 * kRadPerDeg, normal) * s.field_unit;
  EXPECT_FALSE(assessSample(s.acc_mps2, slightly, kMedallion).disturbed);
  // A heading error (field turned about the vertical) is invisible, as documented.
  const Vec3 g_dir = s.acc_mps2.normalized();
  const Vec3 turned = Eigen::AngleAxisd(0.5, g_dir) * s.field_unit;
  EXPECT_FALSE(assessSample(s.acc_mps2, turned, kMedallion).disturbed);
}

TEST(Confidence, ThresholdsAreTheOptionsOnes) {
  const auto s = sensedAtRest(Mat3::Identity(), kMedallion);
  ConfidenceOptions tight;
  tight.moving_threshold_mps2 = 0.01;
  const Vec3 g = s.acc_mps2 * (1.0 + 0.02 / 9.81);  // |G| 0.02 m/s² high
  EXPECT_FALSE(assessSample(g, s.field_unit, kMedallion).moving);
  EXPECT_TRUE(assessSample(g, s.field_unit, kMedallion, tight).moving);
  ConfidenceOptions loose;
  loose.field_norm_threshold = 0.5;
  EXPECT_FALSE(assessSample(s.acc_mps2, 1.3 * s.field_unit, kMedallion, loose).disturbed);
  EXPECT_TRUE(assessSample(s.acc_mps2, 1.3 * s.field_unit, kMedallion).disturbed);
}

TEST(Confidence, NonFiniteSamplesAreNeverTrustworthy) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto s = sensedAtRest(Mat3::Identity(), kMedallion);
  const SampleQuality a = assessSample(Vec3(nan, 0, 9.81), s.field_unit, kMedallion);
  EXPECT_TRUE(a.moving);
  EXPECT_TRUE(a.disturbed);  // the dip is NaN too
  const SampleQuality h = assessSample(s.acc_mps2, Vec3(0, nan, 1), kMedallion);
  EXPECT_FALSE(h.moving);
  EXPECT_TRUE(h.disturbed);
}

TEST(Confidence, OptionsValidation) {
  std::string why;
  EXPECT_TRUE(ConfidenceOptions{}.isValid(&why)) << why;
  for (int field = 0; field < 3; ++field) {
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
      ConfidenceOptions o;
      (field == 0   ? o.moving_threshold_mps2
       : field == 1 ? o.field_norm_threshold
                    : o.dip_threshold_deg) = bad;
      EXPECT_FALSE(o.isValid(&why));
      EXPECT_NE(why.find("threshold"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace geste::attitude
