#include "core/attitude/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "attitude_test_support.h"

namespace geste::attitude {
namespace {

using testing::maxAbs;
using testing::randomRotation;

TEST(Rotation, ElementaryRotationsAreTheSeedsActiveRightHandedOnes) {
  const double a = 0.3;
  const double c = std::cos(a), s = std::sin(a);
  Mat3 rx, ry, rz;
  rx << 1, 0, 0, 0, c, -s, 0, s, c;  // docs/method.md §2, written out
  ry << c, 0, s, 0, 1, 0, -s, 0, c;
  rz << c, -s, 0, s, c, 0, 0, 0, 1;
  EXPECT_EQ(rotationX(a), rx);
  EXPECT_EQ(rotationY(a), ry);
  EXPECT_EQ(rotationZ(a), rz);
  // Active and right-handed: a positive yaw of 90° turns north (x) toward west (y).
  EXPECT_LT((matrixFromEuler({0.0, 0.0, 90.0}) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-16);
  // A positive pitch of 90° turns the sensor's x axis toward down (−z).
  EXPECT_LT((matrixFromEuler({0.0, 90.0, 0.0}) * Vec3::UnitX() + Vec3::UnitZ()).norm(), 1e-16);
}

TEST(Rotation, MatrixFromEulerIsRzRyRx) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), pitch(-90.0, 90.0);
  for (int trial = 0; trial < 500; ++trial) {
    const EulerZyxDeg e{angle(prng), pitch(prng), angle(prng)};
    const Mat3 expected = rotationZ(e.yaw_deg * kRadPerDeg) * rotationY(e.pitch_deg * kRadPerDeg) *
                          rotationX(e.roll_deg * kRadPerDeg);
    EXPECT_LT(maxAbs(matrixFromEuler(e) - expected), 1e-15);
  }
}

TEST(Rotation, EulerAnglesRoundTripOverRandomAngles) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), pitch(-89.99, 89.99);
  for (int trial = 0; trial < 2000; ++trial) {
    const EulerZyxDeg e{angle(prng), pitch(prng), angle(prng)};
    const EulerZyxDeg back = eulerFromMatrix(matrixFromEuler(e));
    EXPECT_NEAR(back.pitch_deg, e.pitch_deg, 1e-11);
    // Angle differences compared modulo 360 (−180 and 180 are one angle).
    EXPECT_NEAR(wrapDeg180(back.roll_deg - e.roll_deg), 0.0, 1e-9);
    EXPECT_NEAR(wrapDeg180(back.yaw_deg - e.yaw_deg), 0.0, 1e-9);
    EXPECT_GT(back.roll_deg, -180.0);
    EXPECT_LE(back.roll_deg, 180.0);
    EXPECT_GT(back.yaw_deg, -180.0);
    EXPECT_LE(back.yaw_deg, 180.0);
  }
}

TEST(Rotation, MatrixRoundTripsThroughEulerAngles) {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 2000; ++trial) {
    const Mat3 c = randomRotation(prng);
    EXPECT_LT(maxAbs(matrixFromEuler(eulerFromMatrix(c)) - c), 1e-14);
  }
}

TEST(Rotation, QuaternionAndMatrixRoundTrip) {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 2000; ++trial) {
    const Mat3 c = randomRotation(prng);
    const Quat q = quaternionFromMatrix(c);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_GE(q.w(), 0.0);
    EXPECT_LT(maxAbs(matrixFromQuaternion(q) - c), 1e-14);
    // The quaternion rotates vectors as the matrix does: v' = q v q*.
    const Vec3 v(0.3, -1.2, 0.7);
    const Quat rotated = q * Quat(0.0, v.x(), v.y(), v.z()) * q.conjugate();
    EXPECT_LT((rotated.vec() - c * v).norm(), 1e-14);
  }
}

TEST(Rotation, QuaternionFromEulerAgreesWithTheMatrixPath) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), pitch(-90.0, 90.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const EulerZyxDeg e{angle(prng), pitch(prng), angle(prng)};
    const Quat q = quaternionFromEuler(e);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_GE(q.w(), 0.0);
    EXPECT_LT(maxAbs(matrixFromQuaternion(q) - matrixFromEuler(e)), 1e-15);
    EXPECT_LT(maxAbs(matrixFromEuler(eulerFromQuaternion(q)) - matrixFromEuler(e)), 1e-14);
  }
}

TEST(Rotation, GimbalLockAtExactlyPlusAndMinus90PutsEverythingIntoYaw) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (double pitch : {90.0, -90.0}) {
    for (int trial = 0; trial < 200; ++trial) {
      const EulerZyxDeg e{angle(prng), pitch, angle(prng)};
      const Mat3 c = matrixFromEuler(e);
      EXPECT_EQ(c(2, 1), 0.0);  // exact degree trigonometry: cos 90° is 0
      EXPECT_EQ(c(2, 2), 0.0);
      const EulerZyxDeg back = eulerFromMatrix(c);
      EXPECT_EQ(back.roll_deg, 0.0);
      EXPECT_EQ(back.pitch_deg, pitch);
      // At +90° only yaw − roll is seen, at −90° only yaw + roll.
      const double combined = pitch > 0 ? e.yaw_deg - e.roll_deg : e.yaw_deg + e.roll_deg;
      EXPECT_NEAR(wrapDeg180(back.yaw_deg - combined), 0.0, 1e-12);
      EXPECT_LT(maxAbs(matrixFromEuler(back) - c), 1e-15);
    }
  }
}

TEST(Rotation, GimbalLockNeighbourhoodRoundTripsTheMatrix) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), rounding(-1e-16, 1e-16);
  for (double offset_deg : {1e-6, 1e-9, 1e-12, 1e-15}) {
    for (double sign : {1.0, -1.0}) {
      for (int trial = 0; trial < 100; ++trial) {
        const EulerZyxDeg e{angle(prng), sign * (90.0 - offset_deg), angle(prng)};
        const Mat3 c = matrixFromEuler(e);
        const EulerZyxDeg back = eulerFromMatrix(c);
        EXPECT_LT(maxAbs(matrixFromEuler(back) - c), 1e-12) << offset_deg;
        EXPECT_NEAR(back.pitch_deg, e.pitch_deg, 1e-9);
        // Also a matrix that only *almost* is a rotation at the lock, as a solver returns it:
        // rounding-level noise on every entry.
        const Mat3 noisy = c + Mat3::NullaryExpr([&] { return rounding(prng); });
        const EulerZyxDeg nb = eulerFromMatrix(noisy);
        EXPECT_LT(maxAbs(matrixFromEuler(nb) - noisy), 1e-12) << offset_deg;
      }
    }
  }
  // 1e-6° off the lock the triple is still resolved (roll is not zeroed there).
  const EulerZyxDeg near{30.0, 90.0 - 1e-6, 50.0};
  const EulerZyxDeg back = eulerFromMatrix(matrixFromEuler(near));
  EXPECT_NEAR(back.roll_deg, 30.0, 1e-6);
  EXPECT_NEAR(back.yaw_deg, 50.0, 1e-6);
}

TEST(Rotation, YawOf180StaysAt180) {
  EXPECT_EQ(eulerFromMatrix(matrixFromEuler({0.0, 0.0, 180.0})).yaw_deg, 180.0);
  EXPECT_EQ(eulerFromMatrix(matrixFromEuler({0.0, 0.0, -180.0})).yaw_deg, 180.0);
  EXPECT_EQ(eulerFromQuaternion(quaternionFromEuler({0.0, 0.0, 180.0})).yaw_deg, 180.0);
  // A matrix whose C10 is −0 (atan2 would say −180).
  Mat3 c = Mat3::Zero();
  c(0, 0) = -1.0;
  c(1, 0) = -0.0;
  c(1, 1) = -1.0;
  c(2, 2) = 1.0;
  EXPECT_EQ(eulerFromMatrix(c).yaw_deg, 180.0);
  // Roll too: an upside-down sensor reads roll 180, not −180.
  EXPECT_EQ(eulerFromMatrix(matrixFromEuler({-180.0, 0.0, 0.0})).roll_deg, 180.0);
}

TEST(Rotation, WrapDeg180IsHalfOpen) {
  EXPECT_EQ(wrapDeg180(180.0), 180.0);
  EXPECT_EQ(wrapDeg180(-180.0), 180.0);
  EXPECT_EQ(wrapDeg180(540.0), 180.0);
  EXPECT_EQ(wrapDeg180(-540.0), 180.0);
  EXPECT_EQ(wrapDeg180(190.0), -170.0);
  EXPECT_EQ(wrapDeg180(-190.0), 170.0);
  EXPECT_EQ(wrapDeg180(0.0), 0.0);
  EXPECT_EQ(wrapDeg180(720.0 + 12.5), 12.5);
  EXPECT_NEAR(wrapDeg180(359.999), -0.001, 1e-12);
}

TEST(Rotation, SinCosDegIsExactAtQuadrantsAndAccurateElsewhere) {
  double s, c;
  struct Case { double deg, s, c; };
  for (const Case& k : {Case{0, 0, 1}, Case{90, 1, 0}, Case{180, 0, -1}, Case{270, -1, 0},
                        Case{-90, -1, 0}, Case{450, 1, 0}, Case{-180, 0, -1}}) {
    sinCosDeg(k.deg, &s, &c);
    EXPECT_EQ(s, k.s) << k.deg;
    EXPECT_EQ(c, k.c) << k.deg;
  }
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-1000.0, 1000.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double a = angle(prng);
    sinCosDeg(a, &s, &c);
    EXPECT_NEAR(s, std::sin(a * kRadPerDeg), 1e-13);
    EXPECT_NEAR(c, std::cos(a * kRadPerDeg), 1e-13);
  }
}

TEST(Rotation, RotationVectorIsAxisTimesAngle) {
  EXPECT_LT((rotationVector(rotationZ(1e-5)) - Vec3(0, 0, 1e-5)).norm(), 1e-18);
  EXPECT_LT((rotationVector(rotationX(-0.4)) - Vec3(-0.4, 0, 0)).norm(), 1e-15);
  EXPECT_LT(rotationVector(Mat3::Identity()).norm(), 1e-300);
}

}  // namespace
}  // namespace geste::attitude
