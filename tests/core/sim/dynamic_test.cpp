// The constrained dynamic scenarios (docs/method.md §6): rotation only about the free sensor
// axis, a still start, and the report's example for dynamic-z (pushed south, then stopped).

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/math_types.h"
#include "sim_test_support.h"

namespace geste::sim {
namespace {

class FreeAxis : public ::testing::TestWithParam<int> {};

Scenario scenarioFor(int axis) {
  return axis == 0 ? Scenario::kDynamicX : axis == 1 ? Scenario::kDynamicY : Scenario::kDynamicZ;
}

TEST_P(FreeAxis, RotatesOnlyAboutTheFreeAxis) {
  const int axis = GetParam();
  const SimulatedSession s = testing::run(testing::idealOptions(scenarioFor(axis)));
  ASSERT_TRUE(s.truth.free_axis.has_value());
  EXPECT_EQ(*s.truth.free_axis, axis);
  const Quat c0 = *s.truth.initial_attitude;
  const Vec3 e = Vec3::Unit(axis);
  const double along0 = s.truth.series.front().field_sensor[axis];
  double turned = 0.0;
  for (const TruthSample& ts : s.truth.series) {
    // C0ᵀ C(t) leaves the free axis where it is...
    const Quat r = c0.conjugate() * ts.q_sensor_to_earth;
    ASSERT_LT((r * e - e).norm(), 1e-12);
    // ... so the field component along it is constant in the sensor frame,
    ASSERT_NEAR(ts.field_sensor[axis], along0, 1e-12);
    // ... and the angular velocity has no other component.
    for (int k = 0; k < 3; ++k) {
      if (k != axis) {
        ASSERT_EQ(ts.omega_sensor_radps[k], 0.0);
      }
    }
    turned = std::max(turned, testing::rotationAngle(c0, ts.q_sensor_to_earth));
  }
  EXPECT_GT(turned * kDegPerRad, 20.0);  // it does turn
}

TEST_P(FreeAxis, FieldAngleAboutTheAxisRebuildsTheAttitudeAndGravity) {
  // The report's method, written out: θ(t) from the field projections on the plane normal to
  // the axis (atan2 of the cross and dot products), C = C0 · R(θ); then C · Ac − Gt is the
  // motion alone and C · Gc stays (0, 0, g).
  const int axis = GetParam();
  const SimulatedSession s = testing::run(testing::idealOptions(scenarioFor(axis)));
  const Quat c0 = *s.truth.initial_attitude;
  const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
  const Vec3 h0 = s.truth.series.front().field_sensor;
  for (const TruthSample& ts : s.truth.series) {
    const Vec3& h = ts.field_sensor;
    // H(t) = R(θ)ᵀ H0 for a sensor turned by R(θ): the field turns the other way.
    const double sin_t = h0[i2] * h[i1] - h0[i1] * h[i2];
    const double cos_t = h0[i1] * h[i1] + h0[i2] * h[i2];
    const double theta = std::atan2(sin_t, cos_t);
    const Quat c = c0 * axisAngle(Vec3::Unit(axis), theta);
    ASSERT_LT(testing::rotationAngle(c, ts.q_sensor_to_earth), 1e-9);
    const Vec3 at = c * ts.specific_force_sensor_mps2 - Vec3(0, 0, 9.81);
    ASSERT_LT((at - ts.acc_earth_mps2).norm(), 1e-8);
    const Vec3 gc = ts.q_sensor_to_earth.conjugate() * Vec3(0, 0, 9.81);
    ASSERT_LT((c * gc - Vec3(0, 0, 9.81)).norm(), 1e-8);
  }
}

TEST_P(FreeAxis, StartsStillForAtLeastTwoSeconds) {
  const SimulatedSession s = testing::run(testing::idealOptions(scenarioFor(GetParam())));
  ASSERT_FALSE(s.truth.holds.empty());
  EXPECT_EQ(s.truth.holds.front().start_s, 0.0);
  EXPECT_GE(s.truth.holds.front().end_s, 2.0);
  for (const TruthSample& ts : s.truth.series) {
    if (ts.time_s > s.truth.holds.front().end_s) break;
    ASSERT_EQ(ts.acc_earth_mps2, Vec3::Zero());
    ASSERT_EQ(ts.omega_sensor_radps, Vec3::Zero());
    ASSERT_NEAR(ts.specific_force_sensor_mps2.norm(), 9.81, 1e-12);
  }
  // Pushes stay within the announced peak acceleration.
  double peak = 0.0;
  for (const TruthSample& ts : s.truth.series) peak = std::max(peak, ts.acc_earth_mps2.norm());
  EXPECT_LE(peak, 2.5 + 1e-9);
  EXPECT_GT(peak, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Sim, FreeAxis, ::testing::Values(0, 1, 2));

TEST(DynamicZ, FirstPushGoesSouthThenStops) {
  const SimulatedSession s = testing::run(testing::idealOptions(Scenario::kDynamicZ));
  // Flat on the table by default.
  EXPECT_LT(testing::rotationAngle(*s.truth.initial_attitude, Quat::Identity()), 1e-15);
  const Phase* push = nullptr;
  int push_id = -1;
  for (std::size_t i = 0; i < s.truth.phases.size(); ++i) {
    if (s.truth.phases[i].label == "push-1") {
      push = &s.truth.phases[i];
      push_id = static_cast<int>(i);
    }
  }
  ASSERT_NE(push, nullptr);
  double t_most_south = -1, t_most_north = -1, most_south = 0, most_north = 0;
  for (const TruthSample& ts : s.truth.series) {
    if (ts.phase_id != push_id) continue;
    const Vec3& a = ts.acc_earth_mps2;
    EXPECT_EQ(a.y(), 0.0);
    EXPECT_EQ(a.z(), 0.0);
    EXPECT_LE(ts.vel_earth_mps.x(), 0.0);  // moving south (x is north) all along
    if (a.x() < most_south) {
      most_south = a.x();
      t_most_south = ts.time_s;
    }
    if (a.x() > most_north) {
      most_north = a.x();
      t_most_north = ts.time_s;
    }
  }
  // Acceleration first towards the south (−x), then deceleration (towards +x).
  EXPECT_LT(most_south, -1.5);
  EXPECT_GT(most_north, 1.5);
  EXPECT_LT(t_most_south, t_most_north);
  const MotionState end = s.trajectory->at(push->end_s);
  EXPECT_NEAR(end.translation.vel_mps.norm(), 0.0, 1e-15);
  EXPECT_LT(end.translation.pos_m.x(), -0.29);
  // On the table the whole session: never any vertical motion.
  for (const TruthSample& ts : s.truth.series) ASSERT_EQ(ts.pos_earth_m.z(), 0.0);
}

TEST(DynamicZ, DurationOptionFitsThePushes) {
  ScenarioOptions o = testing::idealOptions(Scenario::kDynamicZ);
  o.duration_s = 40.0;
  const SimulatedSession s = testing::run(o);
  EXPECT_EQ(s.session.rows(), 8000u);
  EXPECT_EQ(s.truth.phases.back().label, "still");
  EXPECT_EQ(s.truth.phases.back().end_s, 40.0);
  EXPECT_GE(s.truth.phases.back().end_s - s.truth.phases.back().start_s, 2.0);
  int pushes = 0;
  for (const Phase& p : s.truth.phases) pushes += p.label.rfind("push-", 0) == 0;
  EXPECT_GT(pushes, 8);
}

}  // namespace
}  // namespace geste::sim
