// What each remaining scenario promises: static holds at the listed attitudes, the disturbed
// field up to 2× and flagged, the archery phases (draw length, end speed, release shock), the
// guided lift (vertical only, known mass, rep power), the shaker, and --duration.

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/math_types.h"
#include "sim_test_support.h"

namespace geste::sim {
namespace {

int phaseId(const Truth& t, const std::string& label) {
  for (std::size_t i = 0; i < t.phases.size(); ++i) {
    if (t.phases[i].label == label) return static_cast<int>(i);
  }
  return -1;
}

TEST(StaticScenario, HoldsAreStillAtTheListedAttitudes) {
  const ScenarioOptions o = testing::idealOptions(Scenario::kStatic);
  const SimulatedSession s = testing::run(o);
  ASSERT_EQ(s.truth.holds.size(), 8u);
  EXPECT_NEAR(s.truth.duration_s, 8 * 5.0 + 7 * 2.0, 1e-12);
  for (std::size_t k = 0; k < 8; ++k) {
    const HoldTruth& h = s.truth.holds[k];
    const Pose& p = o.static_poses.poses[k];
    EXPECT_NEAR(h.end_s - h.start_s, 5.0, 1e-12);
    EXPECT_LT(testing::rotationAngle(h.q_sensor_to_earth,
                                  quatFromEulerDeg(p.roll_deg, p.pitch_deg, p.yaw_deg)),
              1e-12);
    for (const TruthSample& ts : s.truth.series) {
      if (ts.time_s < h.start_s || ts.time_s >= h.end_s) continue;
      ASSERT_LT(testing::rotationAngle(ts.q_sensor_to_earth, h.q_sensor_to_earth), 1e-12);
      ASSERT_EQ(ts.omega_sensor_radps, Vec3::Zero());
      ASSERT_EQ(ts.phase_id, static_cast<int>(2 * k));
    }
  }
  // The poses include large roll and pitch and several yaws.
  double max_roll = 0, max_pitch = 0;
  for (const Pose& p : o.static_poses.poses) {
    max_roll = std::max(max_roll, std::abs(p.roll_deg));
    max_pitch = std::max(max_pitch, std::abs(p.pitch_deg));
  }
  EXPECT_GE(max_roll, 120.0);
  EXPECT_GE(max_pitch, 60.0);
}

TEST(DisturbedScenario, FieldReachesTwiceTheReferenceAndIsFlagged) {
  const SimulatedSession s = testing::run(testing::idealOptions(Scenario::kDisturbed));
  ASSERT_EQ(s.truth.disturbances.size(), 3u);
  double peak = 0.0;
  bool peak_flagged = false;
  double dip_change = 0.0;
  const Vec3 ref = s.truth.field_reference_earth;
  const double ref_dip = std::atan2(ref.z(), std::hypot(ref.x(), ref.y()));
  for (const TruthSample& ts : s.truth.series) {
    const double norm = ts.field_sensor.norm();
    if (!ts.disturbed) {
      ASSERT_NEAR(norm, 1.0, 1e-12) << ts.time_s;
      ASSERT_EQ(ts.disturbance_earth, Vec3::Zero());
    }
    if (norm > peak) {
      peak = norm;
      peak_flagged = ts.disturbed;
    }
    const Vec3 earth = ts.q_sensor_to_earth * ts.field_sensor;
    dip_change = std::max(dip_change,
                          std::abs(std::atan2(earth.z(), std::hypot(earth.x(), earth.y())) - ref_dip));
  }
  EXPECT_GE(peak, 1.9);
  EXPECT_NEAR(peak, 2.0, 1e-9);  // the plateau of a 2× window
  EXPECT_TRUE(peak_flagged);
  EXPECT_GT(dip_change * kDegPerRad, 5.0);  // not only the norm: the direction too
  // One window lies across a turn ("slow moves with a metal object nearby").
  const DisturbanceWindow& w = s.truth.disturbances[1];
  EXPECT_LT(w.start_s, s.truth.holds[2].end_s);
  EXPECT_GT(w.end_s, s.truth.holds[3].start_s);
}

TEST(DisturbedScenario, ExtraWindowsWorkOnAnyScenario) {
  ScenarioOptions o = testing::idealOptions(Scenario::kLifting);
  o.extra_disturbances.push_back({5.0, 12.0, 1.7, 1.0});
  const SimulatedSession s = testing::run(o);
  ASSERT_EQ(s.truth.disturbances.size(), 1u);
  double peak = 0.0;
  for (const TruthSample& ts : s.truth.series) {
    peak = std::max(peak, ts.field_sensor.norm());
    EXPECT_EQ(ts.disturbed, ts.time_s > 5.0 && ts.time_s < 12.0);
  }
  EXPECT_NEAR(peak, 1.7, 1e-9);
  // The trajectory is the same as without the window.
  o.extra_disturbances.clear();
  const SimulatedSession plain = testing::run(o);
  EXPECT_EQ(plain.truth.series[1000].pos_earth_m, s.truth.series[1000].pos_earth_m);
}

TEST(ArcheryScenario, PhasesDrawAndRelease) {
  const ScenarioOptions o = testing::idealOptions(Scenario::kArchery);
  const SimulatedSession s = testing::run(o);
  std::vector<std::string> labels;
  for (const Phase& p : s.truth.phases) labels.push_back(p.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"rest", "raise", "set", "draw", "anchor", "release",
                                              "follow-through", "rest"}));
  const Truth& t = s.truth;
  const Phase& draw = t.phases[static_cast<std::size_t>(phaseId(t, "draw"))];
  const Phase& anchor = t.phases[static_cast<std::size_t>(phaseId(t, "anchor"))];
  const Phase& release = t.phases[static_cast<std::size_t>(phaseId(t, "release"))];
  const Vec3 ahead(1, 0, 0);  // target azimuth 0: north
  // The hand travels the draw length backwards from the start of the draw to the anchor.
  const double travel =
      -(s.trajectory->at(release.start_s).translation.pos_m -
        s.trajectory->at(draw.start_s).translation.pos_m).dot(ahead);
  EXPECT_NEAR(travel, 0.6, 0.002);  // the tremor moves the hand by well under a millimetre
  // The main pull lasts about 2 s, and the end of the draw creeps at 1-2 mm/s.
  const double end_speed = s.trajectory->at(draw.end_s - 0.2).translation.vel_mps.norm();
  EXPECT_GT(end_speed, 0.001);
  EXPECT_LT(end_speed, 0.002);
  double peak_draw_speed = 0.0;
  for (double x = draw.start_s; x < draw.end_s; x += 0.01) {
    peak_draw_speed = std::max(peak_draw_speed, s.trajectory->at(x).translation.vel_mps.norm());
  }
  EXPECT_GT(peak_draw_speed, 0.4);  // 0.6 m in ~2 s
  // Anchor: tiny motion only, once the creep has stopped.
  for (double x = anchor.start_s + 0.6; x < anchor.end_s; x += 0.01) {
    ASSERT_LT(s.trajectory->at(x).translation.vel_mps.norm(), 3e-4);
    ASSERT_LT(s.trajectory->at(x).translation.acc_mps2.norm(), 0.01);
  }
  // Release: a backward jolt of several g whose acceleration lobe lasts about 20 ms (then
  // the deceleration lobe, as long).
  double peak = 0.0, lobe = 0.0, above_2g = 0.0;
  const double dt = 1e-4;
  for (double x = release.start_s; x < release.end_s; x += dt) {
    const Vec3 a = s.trajectory->at(x).translation.acc_mps2;
    peak = std::max(peak, a.norm());
    const double backwards = -a.dot(ahead);
    if (backwards > 5.0) lobe += dt;  // above the follow-through (< 1 m/s²)
    if (backwards > 2.0 * 9.81) above_2g += dt;
  }
  EXPECT_GT(peak, 4.0 * 9.81);
  EXPECT_LT(peak, 6.0 * 9.81);
  EXPECT_NEAR(lobe, 0.02, 0.003);
  EXPECT_GT(above_2g, 0.01);
}

TEST(LiftingScenario, VerticalRepsWithAKnownMass) {
  const SimulatedSession s = testing::run(testing::idealOptions(Scenario::kLifting));
  const Truth& t = s.truth;
  ASSERT_TRUE(t.mass_kg.has_value());
  EXPECT_EQ(*t.mass_kg, 40.0);
  ASSERT_EQ(t.reps.size(), 5u);
  const Quat q0 = t.series.front().q_sensor_to_earth;
  for (const TruthSample& ts : t.series) {
    ASSERT_EQ(ts.pos_earth_m.x(), 0.0);
    ASSERT_EQ(ts.pos_earth_m.y(), 0.0);
    ASSERT_EQ(ts.q_sensor_to_earth.coeffs(), q0.coeffs());
    ASSERT_GE(ts.pos_earth_m.z(), -1e-12);
    ASSERT_LE(ts.pos_earth_m.z(), 0.5 + 1e-12);
  }
  for (const RepTruth& r : t.reps) {
    EXPECT_NEAR(s.trajectory->at(r.up_end_s).translation.pos_m.z(), 0.5, 1e-12);
    EXPECT_NEAR(s.trajectory->at(r.down_end_s).translation.pos_m.z(), 0.0, 1e-12);
    // Mean concentric power from F = m (a + g), P = F v, integrated here (Simpson).
    const int n = 3000;
    const double h = (r.up_end_s - r.up_start_s) / n;
    double energy = 0.0;
    double peak_v = 0.0;
    for (int i = 0; i <= n; ++i) {
      const TranslationState st = s.trajectory->at(r.up_start_s + i * h).translation;
      const double p = 40.0 * (st.acc_mps2.z() + 9.81) * st.vel_mps.z();
      energy += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * p * h / 3.0;
      peak_v = std::max(peak_v, st.vel_mps.z());
    }
    EXPECT_NEAR(energy / (r.up_end_s - r.up_start_s), r.mean_concentric_power_W, 1e-9);
    EXPECT_NEAR(peak_v, r.peak_up_velocity_mps, 1e-9);
  }
  EXPECT_NEAR(t.reps[0].mean_concentric_power_W, 40.0 * 9.81 * 0.5 / 1.5, 1e-12);
}

TEST(ShakerScenario, SinusoidalSpecificForceAlongTheAxis) {
  ScenarioOptions o = testing::idealOptions(Scenario::kShaker);
  o.shaker.axis = 1;
  const SimulatedSession s = testing::run(o);
  for (const TruthSample& ts : s.truth.series) {
    const double expected = std::sin(2.0 * kPi * 50.0 * ts.time_s);
    ASSERT_NEAR(ts.specific_force_sensor_mps2.y(), expected, 1e-12);
    ASSERT_NEAR(ts.specific_force_sensor_mps2.z(), 9.81, 1e-15);
  }
}

TEST(DurationOption, PadsOrCutsTheSession) {
  ScenarioOptions o = testing::idealOptions(Scenario::kStatic);
  o.duration_s = 10.0;
  EXPECT_EQ(testing::run(o).session.rows(), 2000u);
  o.duration_s = 80.0;  // longer than the 54 s of poses: the last pose is held
  const SimulatedSession s = testing::run(o);
  EXPECT_EQ(s.session.rows(), 16000u);
  EXPECT_LT(testing::rotationAngle(s.truth.series.back().q_sensor_to_earth,
                                s.truth.holds.back().q_sensor_to_earth),
            1e-12);
  o.scenario = Scenario::kCalibration;
  o.duration_s = 60.0;  // the tumble fits itself to the duration
  const SimulatedSession c = testing::run(o);
  EXPECT_EQ(c.session.rows(), 12000u);
  EXPECT_EQ(c.truth.phases.back().end_s, 60.0);
}

}  // namespace
}  // namespace geste::sim
