// For every scenario: the truth's velocity and position are the integrals of its acceleration
// (Simpson on a fine grid of the trajectory), its angular velocity is the derivative of its
// orientation, its Euler angles are in range and agree with its quaternion.

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/math_types.h"
#include "core/sim/simulator.h"
#include "sim_test_support.h"

namespace geste::sim {
namespace {

class EveryScenario : public ::testing::TestWithParam<Scenario> {
 protected:
  SimulatedSession make() const {
    ScenarioOptions o = testing::idealOptions(GetParam());
    return testing::run(o);
  }
};

TEST_P(EveryScenario, VelocityAndPositionAreExactIntegralsOfAcceleration) {
  const SimulatedSession s = make();
  const Trajectory& traj = *s.trajectory;
  const double end = s.truth.duration_s;
  const int n = 2 * static_cast<int>(std::ceil(end * 4000.0 / 2.0));  // even, ≥ 4 kHz
  const double h = end / n;
  // Running Simpson over pairs of steps; compare at every pair boundary.
  Vec3 v_int = traj.at(0.0).translation.vel_mps;
  Vec3 p_int = traj.at(0.0).translation.pos_m;
  double worst_v = 0, worst_p = 0;
  TranslationState prev = traj.at(0.0).translation;
  for (int i = 0; i + 2 <= n; i += 2) {
    const TranslationState mid = traj.at((i + 1) * h).translation;
    const TranslationState next = traj.at((i + 2) * h).translation;
    v_int += (prev.acc_mps2 + 4.0 * mid.acc_mps2 + next.acc_mps2) * (h / 3.0);
    p_int += (prev.vel_mps + 4.0 * mid.vel_mps + next.vel_mps) * (h / 3.0);
    worst_v = std::max(worst_v, (v_int - next.vel_mps).norm());
    worst_p = std::max(worst_p, (p_int - next.pos_m).norm());
    prev = next;
  }
  EXPECT_LT(worst_v, 1e-6) << scenarioName(GetParam());
  EXPECT_LT(worst_p, 1e-6) << scenarioName(GetParam());
}

TEST_P(EveryScenario, AngularVelocityIsTheDerivativeOfTheOrientation) {
  const SimulatedSession s = make();
  const Trajectory& traj = *s.trajectory;
  auto at = [&](double t) { return traj.at(t).attitude; };
  double worst = 0;
  for (double t = 0.01; t < s.truth.duration_s - 0.01; t += 0.0097) {
    const Vec3 w = at(t).omega_sensor_radps;
    const double err = (testing::finiteDifferenceOmega(at, t) - w).norm();
    worst = std::max(worst, err / (1e-3 + w.norm()));
  }
  EXPECT_LT(worst, 1e-5) << scenarioName(GetParam());
}

TEST_P(EveryScenario, SeriesIsTheTrajectoryAtTheSampleTimesWithEulerInRange) {
  const SimulatedSession s = make();
  ASSERT_EQ(s.truth.series.size(), s.truth.samples);
  for (std::size_t i = 0; i < s.truth.series.size(); i += 3) {
    const TruthSample& ts = s.truth.series[i];
    EXPECT_EQ(ts.time_s, static_cast<double>(i) / s.truth.rate_hz);
    const MotionState m = s.trajectory->at(ts.time_s);
    ASSERT_EQ(ts.pos_earth_m, m.translation.pos_m);
    ASSERT_EQ(ts.acc_earth_mps2, m.translation.acc_mps2);
    const Vec3 e = ts.euler_deg;
    ASSERT_GT(e.x(), -180.0);
    ASSERT_LE(e.x(), 180.0);
    ASSERT_GE(e.y(), -90.0);
    ASSERT_LE(e.y(), 90.0);
    ASSERT_GT(e.z(), -180.0);
    ASSERT_LE(e.z(), 180.0);
    const Quat from_euler = quatFromEulerDeg(e.x(), e.y(), e.z());
    ASSERT_LT(testing::rotationAngle(from_euler, ts.q_sensor_to_earth), 1e-7);
    ASSERT_NEAR(ts.q_sensor_to_earth.norm(), 1.0, 1e-12);
    // What the sensor feels is the earth-frame motion plus gravity, seen from the sensor.
    const Vec3 earth = ts.q_sensor_to_earth * ts.specific_force_sensor_mps2;
    ASSERT_LT((earth - ts.acc_earth_mps2 - Vec3(0, 0, s.truth.gravity_mps2)).norm(), 1e-9);
    ASSERT_GE(ts.phase_id, 0) << "t = " << ts.time_s;
  }
}

INSTANTIATE_TEST_SUITE_P(Sim, EveryScenario,
                         ::testing::Values(Scenario::kCalibration, Scenario::kStatic,
                                           Scenario::kDynamicX, Scenario::kDynamicY,
                                           Scenario::kDynamicZ, Scenario::kArchery,
                                           Scenario::kLifting, Scenario::kDisturbed,
                                           Scenario::kShaker),
                         [](const auto& param_info) {
                           std::string n(scenarioName(param_info.param));
                           for (char& c : n) {
                             if (c == '-') c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace geste::sim
