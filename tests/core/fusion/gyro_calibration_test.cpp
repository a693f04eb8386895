#include "core/fusion/gyro_calibration.h"

#include <gtest/gtest.h>

#include "core/sim/gyroscope.h"
#include "core/sim/simulator.h"

namespace geste::fusion {
namespace {

constexpr double kDeg = M_PI / 180.0;

ImuSeries simulatedPoses(const sim::GyroOptions& gyro) {
  sim::ScenarioOptions o;
  o.scenario = sim::Scenario::kStatic;  // 8 held poses joined by 2 s turns
  o.seed = 3;
  auto s = sim::simulate(o);
  EXPECT_TRUE(s.ok());
  auto imu = sim::simulateImu(s->truth, gyro);
  EXPECT_TRUE(imu.ok());
  return *imu;
}

TEST(GyroCalibration, ApplyInvertsTheSimulatorsModel) {
  sim::GyroOptions g;
  g.scale_error = Vec3(0.02, -0.01, 0.015);
  g.misalignment_rad = Vec3(0.01, -0.02, 0.005);
  g.bias_rps = Vec3(0.01, 0.02, -0.03);
  GyroCalibration c;
  c.scale_error = {0.02, -0.01, 0.015};
  c.misalignment_rad = {0.01, -0.02, 0.005};
  c.bias_rps = {0.01, 0.02, -0.03};
  const Vec3 w(0.7, -1.3, 2.1);
  const Vec3 raw = g.scaleMisalignment() * w + g.bias_rps;
  const Vec3d back = c.apply({raw(0), raw(1), raw(2)});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], w(i), 1e-15);
}

// The bias at rest from the still periods, and scale and misalignment from the poses,
// recovered from a simulated gyro with known errors.
TEST(GyroCalibration, RecoversSimulatedBiasScaleAndMisalignment) {
  sim::GyroOptions g;
  g.bias_rps = Vec3(0.5, -0.8, 0.3) * kDeg;
  g.scale_error = Vec3(0.03, -0.02, 0.015);
  g.misalignment_rad = Vec3(0.01, -0.015, 0.008);
  g.noise_rps = 0.05 * kDeg;
  g.acc_noise_mps2 = 0.005;
  g.mag_noise_uT = 0.05;
  const ImuSeries imu = simulatedPoses(g);
  const auto still = detectStillPeriods(imu);
  EXPECT_EQ(still.size(), 8u);
  auto report = calibrateGyro(imu, still);
  ASSERT_TRUE(report.ok()) << report.error().message;
  const GyroCalibration& c = report->calibration;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.bias_rps[i], g.bias_rps(i), 0.005 * kDeg) << i;
    EXPECT_NEAR(c.scale_error[i], g.scale_error(i), 5e-4) << i;
    EXPECT_NEAR(c.misalignment_rad[i], g.misalignment_rad(i), 5e-4) << i;
  }
  EXPECT_TRUE(report->scale_estimated);
  EXPECT_LT(report->rms_gravity_misfit_rad, 1e-3);
}

TEST(GyroCalibration, NeedsAStillPeriod) {
  ImuSeries imu;
  imu.sample_rate_hz = 100.0;
  imu.time_s = {0.0, 0.01};
  imu.gyr_rps = {{0, 0, 0}, {0, 0, 0}};
  imu.acc_mps2 = {{0, 0, 9.8}, {0, 0, 9.8}};
  auto r = calibrateGyro(imu, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("still period"), std::string::npos);
}

}  // namespace
}  // namespace geste::fusion
