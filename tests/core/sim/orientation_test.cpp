// Euler conventions against explicit matrices (docs/method.md §2), and angular velocities against
// finite differences of the orientation.

#include "core/sim/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim_test_support.h"

namespace geste::sim {
namespace {

Mat3 rx(double a) {
  Mat3 m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Mat3 ry(double a) {
  Mat3 m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Mat3 rz(double a) {
  Mat3 m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

TEST(Euler, QuaternionIsRzRyRxOfTheSeed) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> any(-180.0, 180.0);
  for (int i = 0; i < 200; ++i) {
    const double r = any(prng), p = any(prng) / 2, y = any(prng);
    const Mat3 expected = rz(y * kRadPerDeg) * ry(p * kRadPerDeg) * rx(r * kRadPerDeg);
    EXPECT_LT((quatFromEulerDeg(r, p, y).toRotationMatrix() - expected).norm(), 1e-14);
  }
}

TEST(Euler, RoundTripsAndStaysInItsRanges) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> any(-180.0, 180.0);
  std::uniform_real_distribution<double> pitch(-89.0, 89.0);
  for (int i = 0; i < 500; ++i) {
    const Vec3 in(any(prng), pitch(prng), any(prng));
    const Vec3 out = eulerDegFromQuat(quatFromEulerDeg(in.x(), in.y(), in.z()));
    EXPECT_LT((out - in).norm(), 1e-9) << in.transpose();
    EXPECT_GT(out.x(), -180.0);
    EXPECT_LE(out.x(), 180.0);
    EXPECT_GT(out.z(), -180.0);
    EXPECT_LE(out.z(), 180.0);
  }
  // −180 is written +180: the contract's interval is (−180, 180].
  const Vec3 e = eulerDegFromQuat(quatFromEulerDeg(-180.0, 0.0, -180.0));
  EXPECT_NEAR(e.x(), 180.0, 1e-9);
  EXPECT_NEAR(e.z(), 180.0, 1e-9);
}

TEST(AxisChain, AngularVelocityMatchesTheOrientationsDerivative) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<AxisFactor> chain;
  for (int i = 0; i < 5; ++i) {
    AxisFactor f{Vec3(u(prng), u(prng), u(prng)).normalized(), ScalarProfile(u(prng))};
    f.angle_rad.addStep(0.1, 0.8, 2.0 * u(prng));
    f.angle_rad.addSine(0.01, 9.0 + i, u(prng));
    chain.push_back(std::move(f));
  }
  auto at = [&](double t) { return evaluateAxisChain(chain, t); };
  for (double t = 0.0; t < 1.0; t += 0.0173) {
    EXPECT_LT((testing::finiteDifferenceOmega(at, t) - at(t).omega_sensor_radps).norm(), 1e-6);
  }
}

TEST(KeyframePath, TurnsReachTheirTargetWithTheRightAngularVelocity) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> any(-180.0, 180.0);
  KeyframePath path(quatFromEulerDeg(10, 20, 30));
  std::vector<Quat> targets;
  for (int i = 0; i < 6; ++i) {
    path.holdUntil(path.endTimeS() + 0.5);
    targets.push_back(quatFromEulerDeg(any(prng), any(prng) / 2, any(prng)));
    path.turnTo(targets.back(), 1.0);
  }
  auto at = [&](double t) { return path.at(t); };
  for (double t = 0.0; t < path.endTimeS() + 1.0; t += 0.0113) {
    EXPECT_LT((testing::finiteDifferenceOmega(at, t) - at(t).omega_sensor_radps).norm(), 1e-6);
  }
  // Each hold after a turn is at the target (up to the quaternion's sign).
  // Turn i runs over [0.5 + 1.5 i, 1.5 + 1.5 i]; a quarter second later the path holds.
  for (int i = 0; i < 6; ++i) {
    const double t_hold = 1.5 + 1.5 * i + 0.25;
    const Quat q = path.at(t_hold).q_sensor_to_earth;
    EXPECT_LT(testing::rotationAngle(q, targets[static_cast<std::size_t>(i)]), 1e-12) << i;
    EXPECT_EQ(path.at(t_hold).omega_sensor_radps, Vec3::Zero());
  }
}

TEST(Compose, FollowsTheCompositionRule) {
  // C = A·B with A turning about earth z and B about its own x: ω = Bᵀ ω_A + ω_B.
  Attitude a{axisAngle(Vec3::UnitZ(), 0.3), Vec3(0, 0, 1.0)};
  Attitude b{axisAngle(Vec3::UnitX(), 0.5), Vec3(2.0, 0, 0)};
  const Attitude c = compose(a, b);
  const Vec3 expected = rx(0.5).transpose() * Vec3(0, 0, 1.0) + Vec3(2.0, 0, 0);
  EXPECT_LT((c.omega_sensor_radps - expected).norm(), 1e-15);
  EXPECT_LT((c.q_sensor_to_earth.toRotationMatrix() - rz(0.3) * rx(0.5)).norm(), 1e-15);
}

}  // namespace
}  // namespace geste::sim
