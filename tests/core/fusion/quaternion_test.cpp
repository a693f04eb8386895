#include "core/fusion/quaternion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

namespace geste::fusion {
namespace {

Quaternion randomUnit(std::mt19937& prng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return normalized({n(prng), n(prng), n(prng), n(prng)});
}

TEST(Quaternion, ProductAndRotationMatchEigen) {
  std::mt19937 prng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Quaternion a = randomUnit(prng), b = randomUnit(prng);
    const Eigen::Quaterniond ea = toEigen(a), eb = toEigen(b);
    const Quaternion ab = a * b;
    const Eigen::Quaterniond eab = ea * eb;
    EXPECT_NEAR(ab.w, eab.w(), 1e-15);
    EXPECT_NEAR(ab.x, eab.x(), 1e-15);
    EXPECT_NEAR(ab.y, eab.y(), 1e-15);
    EXPECT_NEAR(ab.z, eab.z(), 1e-15);
    const Vec3d v = {n(prng), n(prng), n(prng)};
    const Vec3d r = rotate(a, v);
    const Eigen::Vector3d er = ea * Eigen::Vector3d(v[0], v[1], v[2]);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(r[c], er(c), 1e-14);
    // rotateHeading(q, a) is Rz(a) ⊗ q.
    const double angle = n(prng);
    const Quaternion h = rotateHeading(a, angle);
    const Quaternion ref = fromAxisAngle({0, 0, 1}, angle) * a;
    EXPECT_NEAR(h.w, ref.w, 1e-15);
    EXPECT_NEAR(h.z, ref.z, 1e-15);
  }
}

// The frame change on a synthetic rotation: a sensor whose x axis points north (NWU identity)
// has its x axis on ENU's y (north) and its y axis (west) on ENU's −x.
TEST(Quaternion, NwuToEnuIsPlusNinetyAboutUp) {
  const Quaternion enu = nwuToEnu(Quaternion::identity());
  const Vec3d x = rotate(enu, {1, 0, 0});
  const Vec3d y = rotate(enu, {0, 1, 0});
  const Vec3d z = rotate(enu, {0, 0, 1});
  EXPECT_NEAR(x[0], 0.0, 1e-15);
  EXPECT_NEAR(x[1], 1.0, 1e-15);
  EXPECT_NEAR(y[0], -1.0, 1e-15);
  EXPECT_NEAR(z[2], 1.0, 1e-15);
  // A sensor turned 30° west of north (NWU yaw +30°): its x axis in ENU is at 30° from north
  // toward west, i.e. (−sin 30°, cos 30°, 0).
  const Quaternion yaw30 = fromAxisAngle({0, 0, 1}, 30.0 * M_PI / 180.0);
  const Vec3d xe = rotate(nwuToEnu(yaw30), {1, 0, 0});
  EXPECT_NEAR(xe[0], -0.5, 1e-15);
  EXPECT_NEAR(xe[1], std::sqrt(3.0) / 2.0, 1e-15);
  // And back.
  const Quaternion back = enuToNwu(nwuToEnu(yaw30));
  EXPECT_NEAR(back.w, yaw30.w, 1e-15);
  EXPECT_NEAR(back.z, yaw30.z, 1e-15);
}

TEST(Quaternion, RotationVectorStepIsTheExponential) {
  const Vec3d axis = {0.48, -0.6, 0.64};  // unit
  const Quaternion q = fromRotationVector({2.0 * axis[0], 2.0 * axis[1], 2.0 * axis[2]}, 0.25);
  const Quaternion ref = fromAxisAngle(axis, 0.5);
  EXPECT_NEAR(q.w, ref.w, 1e-16);
  EXPECT_NEAR(q.x, ref.x, 1e-16);
  EXPECT_NEAR(q.y, ref.y, 1e-16);
  EXPECT_NEAR(q.z, ref.z, 1e-16);
  const Quaternion zero = fromRotationVector({0, 0, 0}, 1.0);
  EXPECT_EQ(zero.w, 1.0);
}

}  // namespace
}  // namespace geste::fusion
