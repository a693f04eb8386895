#include "core/attitude/dynamic_mode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "attitude_test_support.h"
#include "core/attitude/static_attitude.h"

namespace geste::attitude {
namespace {

using testing::maxAbs;
using testing::randomRotation;

const AttitudeReferences kRefs = AttitudeReferences::reportDefaults();
constexpr FreeAxis kAxes[] = {FreeAxis::kX, FreeAxis::kY, FreeAxis::kZ};

// A constrained motion, synthesised exactly: static pose M, angle θ(t) about the free axis,
// earth-frame acceleration a(t). The sensor sees Ac = C(t)ᵀ (a + Gt), H = C(t)ᵀ Ht with
// C(t) = M R(θ)ᵀ (docs/method.md §6).
struct Motion {
  std::vector<Vec3> acc, field;
};
Motion synthesise(const Mat3& m, FreeAxis axis, const std::vector<double>& theta_rad,
                  const std::vector<Vec3>& acc_earth_mps2) {
  Motion out;
  for (std::size_t t = 0; t < theta_rad.size(); ++t) {
    const Mat3 c = m * rotationAboutAxis(axis, theta_rad[t]).transpose();
    out.acc.push_back(c.transpose() * (acc_earth_mps2[t] + kRefs.gravity_earth_mps2));
    out.field.push_back(c.transpose() * kRefs.field_earth_unit);
  }
  return out;
}

DynamicSetup setupFor(const Mat3& m, FreeAxis axis) {
  DynamicSetup s;
  s.static_sensor_to_earth = m;
  s.static_field_sensor_unit = m.transpose() * kRefs.field_earth_unit;
  s.axis = axis;
  return s;
}

// A random static pose whose field is well away from the free axis.
Mat3 usablePose(std::mt19937& prng, FreeAxis axis) {
  for (;;) {
    const Mat3 m = randomRotation(prng);
    std::string why;
    if (setupFor(m, axis).isValid(&why) &&
        std::abs((m.transpose() * kRefs.field_earth_unit)[static_cast<int>(axis)]) < 0.9) {
      return m;
    }
  }
}

TEST(DynamicMode, AngleAboutTheAxisIsRecoveredFromTheField) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-kPi + 1e-9, kPi);
  for (FreeAxis axis : kAxes) {
    for (int trial = 0; trial < 500; ++trial) {
      const Mat3 m = usablePose(prng, axis);
      const Vec3 h0 = m.transpose() * kRefs.field_earth_unit;
      const double theta = angle(prng);
      EXPECT_NEAR(rotationAngleAboutAxis(axis, h0, rotationAboutAxis(axis, theta) * h0), theta,
                  1e-12);
    }
  }
}

TEST(DynamicMode, TheAngleIsTheReportsSineAndCosineRatios) {
  // For z: sin θ ∝ x0·y1 − x1·y0, cos θ ∝ x0·x1 + y0·y1; x and y by cyclic permutation.
  const Vec3 h0(0.3, -0.7, 0.5), h1(-0.2, 0.4, 0.9);
  EXPECT_DOUBLE_EQ(
      rotationAngleAboutAxis(FreeAxis::kZ, h0, h1),
      std::atan2(h0.x() * h1.y() - h1.x() * h0.y(), h0.x() * h1.x() + h0.y() * h1.y()));
  EXPECT_DOUBLE_EQ(
      rotationAngleAboutAxis(FreeAxis::kX, h0, h1),
      std::atan2(h0.y() * h1.z() - h1.y() * h0.z(), h0.y() * h1.y() + h0.z() * h1.z()));
  EXPECT_DOUBLE_EQ(
      rotationAngleAboutAxis(FreeAxis::kY, h0, h1),
      std::atan2(h0.z() * h1.x() - h1.z() * h0.x(), h0.z() * h1.z() + h0.x() * h1.x()));
  // The axial component does not enter.
  EXPECT_EQ(rotationAngleAboutAxis(FreeAxis::kZ, h0, Vec3(h1.x(), h1.y(), -5.0)),
            rotationAngleAboutAxis(FreeAxis::kZ, h0, h1));
}

TEST(DynamicMode, SensorToEarthIsMTimesRTransposed) {
  std::mt19937 prng(3);
  const Mat3 m = randomRotation(prng);
  for (FreeAxis axis : kAxes) {
    const double theta = 0.7;
    const Mat3 c = dynamicSensorToEarth(m, axis, theta);
    EXPECT_LT(maxAbs(c - m * rotationAboutAxis(axis, theta).transpose()), 1e-16);
    // The field the sensor then sees is R(θ)·H0 (the report's Eq. 1).
    const Vec3 h0 = m.transpose() * kRefs.field_earth_unit;
    EXPECT_LT((c.transpose() * kRefs.field_earth_unit - rotationAboutAxis(axis, theta) * h0).norm(),
              1e-15);
  }
}

TEST(DynamicMode, APureRotationAboutTheFreeAxisLeavesGravityAtGt) {
  std::mt19937 prng(42);
  std::normal_distribution<double> step(0.0, 0.05);
  for (FreeAxis axis : kAxes) {
    const Mat3 m = usablePose(prng, axis);
    std::vector<double> theta(4000);
    double a = 0.0;
    for (std::size_t t = 0; t < theta.size(); ++t)
      theta[t] = (a += 0.01 + step(prng));  // ≈ 6 turns
    const Motion motion = synthesise(m, axis, theta, std::vector<Vec3>(theta.size(), Vec3::Zero()));
    auto out = computeDynamic(motion.acc, motion.field, setupFor(m, axis), kRefs);
    ASSERT_TRUE(out.ok()) << out.error().message;
    for (std::size_t t = 0; t < theta.size(); ++t) {
      // at = At − Gt = 0, i.e. the earth-frame gravity stays (0, 0, g).
      EXPECT_LT(out->acc_earth_mps2[t].cwiseAbs().maxCoeff(), 1e-12) << t;
      EXPECT_NEAR(out->angle_deg[t], theta[t] * kDegPerRad, 1e-9);  // unwrapped, many turns
      EXPECT_EQ(out->status[t], DynamicStatus::kOk);
    }
    EXPECT_GT(out->angle_deg.back(), 360.0 * 5);
    EXPECT_LT(out->summary.max_abs_axial_deviation, 1e-14);
    EXPECT_EQ(out->summary.held_samples, 0u);
  }
}

TEST(DynamicMode, TheReportsExampleFlatFreeAboutZPushedSouthThenStopped) {
  // Flat on a table (z up), heading 30°, pushed toward the south (−x in NWU) and stopped:
  // a(t) = −A sin(2πt/T) x̂ for t in [0, T], with the hand turning the sensor by up to 15° about z.
  const double rate_hz = 1000.0, duration_s = 1.0, amplitude_mps2 = 2.0;
  const Mat3 m = matrixFromEuler({0.0, 0.0, 30.0});
  std::vector<double> theta;
  std::vector<Vec3> acc_earth;
  for (int k = 0; k < static_cast<int>(rate_hz * duration_s); ++k) {
    const double phase = 2.0 * kPi * k / (rate_hz * duration_s);
    theta.push_back(15.0 * kRadPerDeg * std::sin(0.5 * phase));
    acc_earth.push_back(Vec3(-amplitude_mps2 * std::sin(phase), 0.0, 0.0));
  }
  const Motion motion = synthesise(m, FreeAxis::kZ, theta, acc_earth);
  auto out = computeDynamic(motion.acc, motion.field, setupFor(m, FreeAxis::kZ), kRefs);
  ASSERT_TRUE(out.ok());
  const std::size_t half = theta.size() / 2;
  double first_x = 0.0, second_x = 0.0;
  for (std::size_t t = 0; t < theta.size(); ++t) {
    const Vec3& a = out->acc_earth_mps2[t];
    EXPECT_LT((a - acc_earth[t]).norm(), 1e-12);
    EXPECT_LT(std::abs(a.z()), 1e-12);  // "almost nothing on z"
    (t < half ? first_x : second_x) += a.x() / static_cast<double>(half);
  }
  // Acceleration toward the south, then deceleration: −2A/π then +2A/π on average.
  EXPECT_NEAR(first_x, -2.0 * amplitude_mps2 / kPi, 1e-2);
  EXPECT_NEAR(second_x, 2.0 * amplitude_mps2 / kPi, 1e-2);
  // The sensor-frame signal alone would not show it: Ac's x is turned by the heading.
  EXPECT_GT(std::abs(motion.acc[half / 2].y()), 0.5);
}

TEST(DynamicMode, TheReportsExampleWithNoiseAndAMeasuredStaticInterval) {
  // The same push, now with the report's noise and M, H0 taken from a 1 s static interval's means
  // (the way the CLI will call it).
  std::mt19937 prng(42);
  const double sigma_acc = testing::kSeedSigmaAcc_mps2, sigma_field = testing::kSeedSigmaField;
  const Mat3 truth = matrixFromEuler({0.0, 0.0, -120.0});
  Vec3 g_sum = Vec3::Zero(), h_sum = Vec3::Zero();
  const int static_samples = 1000;
  for (int k = 0; k < static_samples; ++k) {
    const auto s = testing::sensedWithNoise(truth, kRefs, prng, sigma_acc, sigma_field);
    g_sum += s.acc_mps2;
    h_sum += s.field_unit;
  }
  const Vec3 g_mean = g_sum / static_samples, h_mean = h_sum / static_samples;
  auto m = staticAttitude(g_mean, h_mean, kRefs, StaticMethod::kTriad);
  ASSERT_TRUE(m.ok());
  DynamicSetup setup;
  setup.static_sensor_to_earth = *m;
  setup.static_field_sensor_unit = h_mean;
  setup.axis = FreeAxis::kZ;
  std::vector<double> theta;
  std::vector<Vec3> acc_earth;
  for (int k = 0; k < 1000; ++k) {
    const double phase = 2.0 * kPi * k / 1000.0;
    theta.push_back(0.2 * std::sin(0.5 * phase));
    acc_earth.push_back(Vec3(-2.0 * std::sin(phase), 0.0, 0.0));
  }
  Motion motion = synthesise(truth, FreeAxis::kZ, theta, acc_earth);
  for (std::size_t t = 0; t < theta.size(); ++t) {
    motion.acc[t] += testing::gaussianVec3(prng, sigma_acc);
    motion.field[t] += testing::gaussianVec3(prng, sigma_field);
  }
  auto out = computeDynamic(motion.acc, motion.field, setup, kRefs);
  ASSERT_TRUE(out.ok());
  double first_x = 0.0, second_x = 0.0, mean_z = 0.0, mean_y = 0.0;
  for (std::size_t t = 0; t < theta.size(); ++t) {
    const Vec3& a = out->acc_earth_mps2[t];
    (t < 500 ? first_x : second_x) += a.x() / 500.0;
    mean_z += a.z() / 1000.0;
    mean_y += a.y() / 1000.0;
  }
  EXPECT_NEAR(first_x, -4.0 / kPi, 0.02);
  EXPECT_NEAR(second_x, 4.0 / kPi, 0.02);
  EXPECT_NEAR(mean_z, 0.0, 0.01);
  EXPECT_NEAR(mean_y, 0.0, 0.02);
  // Noise on the constraint check: σ_H per sample, nothing systematic.
  EXPECT_NEAR(out->summary.rms_axial_deviation / sigma_field, 1.0, 0.1);
  EXPECT_LT(std::abs(out->summary.mean_axial_deviation), 0.2e-3);
}

TEST(DynamicMode, AViolatedConstraintShowsInTheAxialFieldDeviation) {
  // Free about z, but the hand also tilts the sensor about x by up to 10°.
  const Mat3 m = matrixFromEuler({0.0, 0.0, 45.0});
  const DynamicSetup setup = setupFor(m, FreeAxis::kZ);
  std::vector<Vec3> acc, field;
  double worst = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double tilt = 10.0 * kRadPerDeg * k / 100.0;
    const Mat3 c = m * rotationX(tilt).transpose() * rotationZ(0.01 * k).transpose();
    acc.push_back(c.transpose() * kRefs.gravity_earth_mps2);
    field.push_back(c.transpose() * kRefs.field_earth_unit);
    worst = std::max(worst, std::abs(field.back().z() - setup.static_field_sensor_unit.z()));
  }
  auto out = computeDynamic(acc, field, setup, kRefs);
  ASSERT_TRUE(out.ok());
  EXPECT_DOUBLE_EQ(out->summary.max_abs_axial_deviation, worst);
  EXPECT_GT(worst, 0.03);
  EXPECT_DOUBLE_EQ(out->axial_field_deviation.back(),
                   field.back().z() - setup.static_field_sensor_unit.z());
  EXPECT_DOUBLE_EQ(out->summary.static_axial_field, setup.static_field_sensor_unit.z());
  EXPECT_GT(out->summary.rms_axial_deviation, 0.0);
  // And the earth-frame acceleration is no longer clean: the constraint matters.
  EXPECT_GT(out->acc_earth_mps2.back().norm(), 0.5);
}

TEST(DynamicMode, AFreeAxisAlongTheFieldIsRefusedAndBadSamplesAreHeld) {
  // The field along the sensor's z: no measurable angle about z.
  // M ẑ = Ĥt, i.e. Mᵀ Ht is along the sensor's z.
  const Vec3 h = kRefs.field_earth_unit.normalized();
  Mat3 m;
  m.col(2) = h;
  m.col(0) = Vec3::UnitY().cross(h).normalized();
  m.col(1) = m.col(2).cross(m.col(0));
  DynamicSetup setup = setupFor(m, FreeAxis::kZ);
  std::string why;
  EXPECT_FALSE(setup.isValid(&why));
  EXPECT_NE(why.find("free axis z"), std::string::npos) << why;
  std::vector<Vec3> one(1, Vec3(0, 0, 9.81));
  auto refused = computeDynamic(one, one, setup, kRefs);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::kInput);

  // Per sample: a NaN field and a field along the axis hold θ; the others go on.
  const Mat3 flat = Mat3::Identity();
  setup = setupFor(flat, FreeAxis::kZ);
  std::vector<double> theta = {0.1, 0.2, 0.3, 0.4, 0.5};
  Motion motion = synthesise(flat, FreeAxis::kZ, theta, std::vector<Vec3>(5, Vec3::Zero()));
  motion.field[1] = Vec3(std::nan(""), 0.0, 1.0);
  motion.field[3] = Vec3(1e-4, 0.0, 0.9);
  auto out = computeDynamic(motion.acc, motion.field, setup, kRefs);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->status[1], DynamicStatus::kFieldUnusable);
  EXPECT_EQ(out->status[3], DynamicStatus::kFieldAlongAxis);
  EXPECT_EQ(out->summary.held_samples, 2u);
  EXPECT_NEAR(out->angle_deg[1], 0.1 * kDegPerRad, 1e-12);
  EXPECT_NEAR(out->angle_deg[3], 0.3 * kDegPerRad, 1e-12);
  EXPECT_NEAR(out->angle_deg[4], 0.5 * kDegPerRad, 1e-12);
  EXPECT_TRUE(std::isnan(out->axial_field_deviation[1]));
  EXPECT_FALSE(std::isnan(out->summary.rms_axial_deviation));
}

TEST(DynamicMode, QuaternionOutputBuffersAndCancellation) {
  std::mt19937 prng(9);
  const Mat3 m = usablePose(prng, FreeAxis::kY);
  std::vector<double> theta(300);
  for (std::size_t t = 0; t < theta.size(); ++t) theta[t] = 0.02 * t;
  const Motion motion =
      synthesise(m, FreeAxis::kY, theta, std::vector<Vec3>(theta.size(), Vec3::Zero()));
  std::vector<Quat> q(theta.size());
  DynamicOutputs out;
  out.sensor_to_earth = q;
  ASSERT_TRUE(
      computeDynamicInto(motion.acc, motion.field, setupFor(m, FreeAxis::kY), kRefs, out).ok());
  for (std::size_t t = 0; t < theta.size(); ++t) {
    EXPECT_LT(maxAbs(matrixFromQuaternion(q[t]) - dynamicSensorToEarth(m, FreeAxis::kY, theta[t])),
              1e-12);
  }
  std::vector<double> short_buffer(3);
  DynamicOutputs wrong;
  wrong.angle_deg = short_buffer;
  EXPECT_FALSE(
      computeDynamicInto(motion.acc, motion.field, setupFor(m, FreeAxis::kY), kRefs, wrong).ok());
  EXPECT_FALSE(computeDynamic(motion.acc, std::span(motion.field).first(10),
                              setupFor(m, FreeAxis::kY), kRefs)
                   .ok());
  auto cancelled = computeDynamic(motion.acc, motion.field, setupFor(m, FreeAxis::kY), kRefs,
                                  [](double) { return false; });
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error().kind, ErrorKind::kCancelled);
}

TEST(DynamicMode, FreeAxisNamesParseBack) {
  for (FreeAxis a : kAxes) {
    auto parsed = parseFreeAxis(freeAxisName(a));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, a);
    EXPECT_EQ(freeAxisVector(a)[static_cast<int>(a)], 1.0);
  }
  auto bad = parseFreeAxis("w");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::kUsage);
}

}  // namespace
}  // namespace geste::attitude
