// The dynamic mode on the simulator's dynamic-z session (src/core/sim): the whole measurement
// chain (Eq. 3 voltages, 200 Hz bandwidth, the report's noise, 16-bit ADC), converted back with the
// device's true calibration, then the way the CLI will run it: M and H0 from the still start,
// then at(t) for the rest, compared with the simulator's truth.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/attitude/dynamic_mode.h"
#include "core/attitude/static_attitude.h"
#include "core/sim/simulator.h"

namespace geste::attitude {
namespace {

TEST(SimulatedDynamic, DynamicZSessionGivesTheTrueEarthAcceleration) {
  sim::ScenarioOptions options;
  options.scenario = sim::Scenario::kDynamicZ;
  options.seed = 42;
  auto simulated = sim::simulate(options);
  ASSERT_TRUE(simulated.ok()) << simulated.error().toString();
  const Session& session = simulated->session;
  const sim::Truth& truth = simulated->truth;
  ASSERT_EQ(truth.series.size(), session.rows());
  ASSERT_FALSE(truth.holds.empty());

  // Volts → physical with the true calibration, per sample with the logged Vcc.
  const std::size_t n = session.rows();
  std::vector<Vec3> acc(n), field(n);
  auto channel = [&](const char* name) { return session.find(name)->values; };
  const auto ax = channel("ax"), ay = channel("ay"), az = channel("az");
  const auto hx = channel("hx"), hy = channel("hy"), hz = channel("hz"), vcc = channel("vcc");
  for (std::size_t i = 0; i < n; ++i) {
    acc[i] = truth.device.accelerometer.model.physicalFromVolts(Vec3(ax[i], ay[i], az[i]), vcc[i]);
    field[i] = truth.device.magnetometer.model.physicalFromVolts(Vec3(hx[i], hy[i], hz[i]), vcc[i]);
  }

  // The still start: its means give M and H0. (The first 0.2 s are skipped: the bandwidth
  // filter starts from rest.)
  const AttitudeReferences refs = AttitudeReferences::fromSite(
      truth.gravity_mps2, truth.inclination_deg, truth.polarity);
  Vec3 g_sum = Vec3::Zero(), h_sum = Vec3::Zero();
  std::size_t still = 0;
  for (std::size_t i = 0; i < n && truth.series[i].time_s < truth.holds.front().end_s; ++i) {
    if (truth.series[i].time_s < 0.2) continue;
    g_sum += acc[i];
    h_sum += field[i];
    ++still;
  }
  ASSERT_GT(still, 200u);
  auto m = staticAttitude(g_sum / still, h_sum / still, refs, StaticMethod::kTriad);
  ASSERT_TRUE(m.ok());
  // The static attitude is the truth's (flat) to well under the report's 0.5°.
  EXPECT_LT(
      rotationVector(*m * matrixFromQuaternion(truth.holds.front().q_sensor_to_earth).transpose())
              .norm() *
          kDegPerRad,
      0.1);

  DynamicSetup setup;
  setup.static_sensor_to_earth = *m;
  setup.static_field_sensor_unit = h_sum / still;
  setup.axis = FreeAxis::kZ;
  auto out = computeDynamic(acc, field, setup, refs);
  ASSERT_TRUE(out.ok()) << out.error().toString();
  EXPECT_EQ(out->summary.held_samples, 0u);

  // at(t) against the truth. Per sample the error is the accelerometer noise (σ ≈ 0.02 m/s²
  // per axis, the report's 0.7 mV) plus the heading noise turning the horizontal push
  // (σ_H / cos 64° ≈ 2.8e-3 rad × ≤ 2.5 m/s², mostly rest), so ≈ 0.02 per axis (measured:
  // 0.0199 for seed 42); 0.03 leaves room for the ADC and bandwidth, not for a wrong rotation.
  double sum_sq = 0.0, sum_sq_z = 0.0, sum_z = 0.0, most_south = 0.0, most_north = 0.0;
  double t_most_south = -1.0, t_most_north = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 err = out->acc_earth_mps2[i] - truth.series[i].acc_earth_mps2;
    sum_sq += err.squaredNorm() / 3.0;
    sum_sq_z += err.z() * err.z();
    sum_z += out->acc_earth_mps2[i].z();
    // The report's reading of the first push: acceleration toward the south, then deceleration.
    if (truth.phases[truth.series[i].phase_id].label == "push-1") {
      const double x = out->acc_earth_mps2[i].x();
      if (x < most_south) most_south = x, t_most_south = truth.series[i].time_s;
      if (x > most_north) most_north = x, t_most_north = truth.series[i].time_s;
    }
  }
  EXPECT_LT(std::sqrt(sum_sq / n), 0.03);
  EXPECT_LT(std::sqrt(sum_sq_z / n), 0.03);      // "almost nothing on z"
  EXPECT_LT(std::abs(sum_z / n), 0.01);
  EXPECT_LT(most_south, -1.0);
  EXPECT_GT(most_north, 1.0);
  EXPECT_LT(t_most_south, t_most_north);
  // The constraint holds: the axial field is constant up to the magnetometer noise (σ_H ≈ 1.2e-3).
  EXPECT_LT(out->summary.rms_axial_deviation, 1.5 * 1.2e-3);
  // θ follows the truth's heading (flat: C = Rz(yaw), and θ = −(yaw − yaw0)); σ_θ ≈ 0.16°, so
  // the worst of ≈ 5000 samples is ≈ 4σ.
  const double yaw0 = truth.series.front().euler_deg.z();
  double worst_deg = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double yaw = truth.series[i].euler_deg.z();
    worst_deg = std::max(worst_deg, std::abs(wrapDeg180(-out->angle_deg[i] - (yaw - yaw0))));
  }
  EXPECT_LT(worst_deg, 1.0);
}

}  // namespace
}  // namespace geste::attitude
