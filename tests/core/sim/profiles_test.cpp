// The motion primitives' closed forms: derivatives agree with finite differences of the
// values, and integrals of acceleration give the velocity and position (Simpson on a fine
// grid, independent of the closed forms).

#include "core/sim/profiles.h"

#include <gtest/gtest.h>

#include <random>

namespace geste::sim {
namespace {

TEST(MinJerk, EndsAtRestAndPeaksWhereTheTheorySays) {
  EXPECT_EQ(minJerk(0.0), 0.0);
  EXPECT_EQ(minJerk(1.0), 1.0);
  EXPECT_EQ(minJerkRate(0.0), 0.0);
  EXPECT_EQ(minJerkRate(1.0), 0.0);
  EXPECT_EQ(minJerkAccel(0.0), 0.0);
  EXPECT_NEAR(minJerkAccel(1.0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(minJerkIntegral(1.0), 0.5);
  EXPECT_NEAR(minJerkRate(0.5), 1.875, 1e-15);
  // Peak acceleration at τ = (3 − √3)/6, = 10/√3 (Flash & Hogan).
  const double tau_peak = (3.0 - std::sqrt(3.0)) / 6.0;
  EXPECT_NEAR(minJerkAccel(tau_peak), 10.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(kMinJerkPeakAccel, 10.0 / std::sqrt(3.0), 1e-15);
  for (double tau = 0.0; tau <= 1.0; tau += 0.001) {
    EXPECT_LE(std::abs(minJerkAccel(tau)), kMinJerkPeakAccel + 1e-12);
  }
}

TEST(MinJerk, DerivativesMatchCentralDifferences) {
  const double h = 1e-5;
  for (double tau = 0.01; tau < 0.99; tau += 0.0137) {
    EXPECT_NEAR((minJerk(tau + h) - minJerk(tau - h)) / (2 * h), minJerkRate(tau), 1e-8);
    EXPECT_NEAR((minJerkRate(tau + h) - minJerkRate(tau - h)) / (2 * h), minJerkAccel(tau), 1e-7);
    EXPECT_NEAR((minJerkIntegral(tau + h) - minJerkIntegral(tau - h)) / (2 * h), minJerk(tau),
                1e-8);
  }
}

// Simpson integration of f over [a, b] with n (even) intervals.
template <typename F>
Vec3 simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  Vec3 sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

TEST(TranslationPath, VelocityAndPositionAreTheIntegralsOfAcceleration) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Segment ends on multiples of 10 ms fall on Simpson panel boundaries (h = 0.2 ms): the
  // jerk jumps there, and a jump inside a panel would cost Simpson its order.
  auto on_grid = [](double t) { return std::round(t * 100.0) / 100.0; };
  TranslationPath path;
  for (int i = 0; i < 6; ++i) {
    path.addMove(on_grid(0.5 + i * 0.9 + 0.3 * u(prng)), on_grid(0.4 + 0.3 * std::abs(u(prng))),
                 Vec3(u(prng), u(prng), u(prng)));
  }
  path.addVelocityRamp(1.2, 0.7, Vec3(0.01, -0.02, 0.005));
  path.addVelocityRamp(4.0, 0.3, Vec3(-0.01, 0.02, 0.0));
  path.addAccelOscillation(Vec3(0.03, 0.02, 0.01), 9.3, 0.4);
  path.addOscillation(Vec3(0.001, 0.0, 0.002), 1.7, 1.1);
  const double t0 = 0.0;
  const TranslationState s0 = path.at(t0);
  for (double t1 : {0.9, 2.3, 4.1, 6.0, 8.0}) {
    const TranslationState s1 = path.at(t1);
    const int n = static_cast<int>(std::lround(t1 / 0.0002));  // h = 0.2 ms
    const Vec3 dv = simpson([&](double t) { return path.at(t).acc_mps2; }, t0, t1, n);
    const Vec3 dp = simpson([&](double t) { return path.at(t).vel_mps; }, t0, t1, n);
    EXPECT_LT((s1.vel_mps - s0.vel_mps - dv).norm(), 1e-9) << "t1 = " << t1;
    EXPECT_LT((s1.pos_m - s0.pos_m - dp).norm(), 1e-9) << "t1 = " << t1;
  }
}

TEST(TranslationPath, AMoveEndsAtItsDisplacementAndAtRest) {
  TranslationPath path;
  path.addMove(1.0, 2.0, Vec3(0.3, -0.2, 0.1));
  const TranslationState before = path.at(0.5);
  const TranslationState after = path.at(3.5);
  EXPECT_EQ(before.pos_m, Vec3::Zero());
  EXPECT_EQ(after.pos_m, Vec3(0.3, -0.2, 0.1));
  EXPECT_EQ(after.vel_mps, Vec3::Zero());
  EXPECT_EQ(after.acc_mps2, Vec3::Zero());
}

TEST(TranslationPath, AVelocityRampKeepsItsVelocity) {
  TranslationPath path;
  path.addVelocityRamp(0.0, 1.0, Vec3(0.002, 0.0, 0.0));
  const TranslationState s = path.at(3.0);
  EXPECT_DOUBLE_EQ(s.vel_mps.x(), 0.002);
  // Half the ramp time at the mean speed, then 2 s at full speed.
  EXPECT_NEAR(s.pos_m.x(), 0.002 * (0.5 + 2.0), 1e-15);
  EXPECT_EQ(s.acc_mps2.x(), 0.0);
}

TEST(ScalarProfile, RateIsTheDerivativeOfTheValue) {
  ScalarProfile p(0.3);
  p.addStep(0.2, 1.0, 2.0);
  p.addStep(0.9, 0.5, -1.0);
  p.addSine(0.01, 10.0, 0.2);
  EXPECT_DOUBLE_EQ(p.finalValue(), 1.3);
  const double h = 1e-6;
  for (double t = 0.0; t < 2.0; t += 0.0371) {
    EXPECT_NEAR((p.at(t + h).value - p.at(t - h).value) / (2 * h), p.at(t).rate, 1e-6);
    EXPECT_NEAR((p.at(t + h).rate - p.at(t - h).rate) / (2 * h), p.at(t).accel, 2e-4);
  }
}

}  // namespace
}  // namespace geste::sim
