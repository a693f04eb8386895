// The pipeline's fusion mode against the simulator's truth, and against the fusion core it
// wraps (the workbench and `geste orientation` must give what estimateOrientation gives).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/fusion/evaluation.h"
#include "core/fusion/orientation_filter.h"
#include "core/pipeline/export.h"
#include "core/pipeline/process.h"
#include "core/sim/device.h"
#include "core/sim/gyroscope.h"
#include "core/sim/simulator.h"

namespace geste::pipeline {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct SimRun {
  sim::SimulatedSession sim;
  ImuSeries imu;
};

SimRun simulate(sim::Scenario scenario, const sim::GyroOptions& gyro) {
  sim::ScenarioOptions o;
  o.scenario = scenario;
  o.seed = 11;
  auto s = sim::simulate(o);
  EXPECT_TRUE(s.ok());
  auto imu = sim::simulateImu(s->truth, gyro);
  EXPECT_TRUE(imu.ok());
  return {std::move(*s), std::move(*imu)};
}

// A 9-axis session as a digital IMU's log gives it: m/s², deg/s, µT.
Session imuSession(const ImuSeries& imu, bool with_field = true) {
  Session s;
  s.source_path = "imu.csv";
  s.format = "csv";
  s.time = TimeBase::uniform(imu.sample_rate_hz, 0.0, imu.size());
  auto add = [&](const char* prefix, const char* unit, const std::vector<std::array<double, 3>>& v,
                 double scale) {
    for (int c = 0; c < 3; ++c) {
      Channel ch{std::string(prefix) + "xyz"[c], unit, "", std::vector<double>(v.size())};
      for (std::size_t i = 0; i < v.size(); ++i) ch.values[i] = v[i][c] * scale;
      s.channels.push_back(std::move(ch));
    }
  };
  add("a", "m/s^2", imu.acc_mps2, 1.0);
  add("g", "deg/s", imu.gyr_rps, 180.0 / M_PI);
  if (with_field) add("h", "uT", imu.mag, 1.0);
  return s;
}

ProcessingOptions fusionOptions() {
  ProcessingOptions o;
  o.profile = SensorProfile::generic();
  o.mode = Mode::kFusion;
  return o;
}

TEST(ProcessFusion, EqualsTheFusionCoreAndTracksTheTruth) {
  sim::GyroOptions gyro;
  gyro.bias_rps = Vec3(0.3, -0.2, 0.25) * kDeg;
  gyro.noise_rps = 0.05 * kDeg;
  gyro.acc_noise_mps2 = 0.02;
  gyro.mag_noise_uT = 0.2;
  const SimRun run = simulate(sim::Scenario::kCalibration, gyro);
  ProcessingOptions o = fusionOptions();
  o.fusion.gyro_calibration = GyroCalibrationMode::kNone;
  auto r = process(imuSession(run.imu), o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  auto core = fusion::estimateOrientation(run.imu, fusion::FusionOptions{});
  ASSERT_TRUE(core.ok());
  double worst = 0.0, sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r->size(); ++i) {
    const fusion::Quaternion& q = core->quaternion[i];
    // The channels went through deg/s and back: a rounding apart, not more.
    worst = std::max({worst, std::abs(r->q_w[i] - q.w), std::abs(r->q_x[i] - q.x),
                      std::abs(r->q_y[i] - q.y), std::abs(r->q_z[i] - q.z)});
    if (i < r->size() / 5) continue;
    const auto& t = run.sim.truth.series[i].q_sensor_to_earth;
    const double e = fusion::errorAngles({r->q_w[i], r->q_x[i], r->q_y[i], r->q_z[i]},
                                         {t.w(), t.x(), t.y(), t.z()})
                         .total_rad /
                     kDeg;
    sum += e * e;
    ++n;
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(std::sqrt(sum / n), 1.5);
  EXPECT_EQ(r->roll_deg.size(), r->size());
  EXPECT_EQ(r->gyro_bias_x_rps.size(), r->size());
}

// The automatic bias at rest removes the simulated bias before the filter starts.
TEST(ProcessFusion, GyroBiasAtRestIsTheSimulatedOne) {
  sim::GyroOptions gyro;
  gyro.bias_rps = Vec3(1.0, -0.7, 0.4) * kDeg;
  gyro.noise_rps = 0.05 * kDeg;
  const SimRun run = simulate(sim::Scenario::kStatic, gyro);
  ProcessingOptions o = fusionOptions();
  o.fusion.gyro_calibration = GyroCalibrationMode::kBias;
  auto r = process(imuSession(run.imu), o);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->gyro_calibration.has_value());
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(r->gyro_calibration->calibration.bias_rps[c], gyro.bias_rps(c), 0.005 * kDeg);
  }
  std::size_t rest = 0;
  for (auto f : r->flags) rest += (f & kFlagRest) ? 1 : 0;
  EXPECT_GT(rest, 0u);
}

// Free motion with pushes and stops (the dynamic-x scenario, but nothing constrained): earth-
// frame acceleration and velocity with ZUPT, against the truth.
TEST(ProcessFusion, EarthFrameAccelerationAndVelocity) {
  sim::GyroOptions gyro;
  gyro.noise_rps = 0.02 * kDeg;
  gyro.acc_noise_mps2 = 0.01;
  gyro.mag_noise_uT = 0.1;
  const SimRun run = simulate(sim::Scenario::kDynamicX, gyro);
  ProcessingOptions o = fusionOptions();
  o.fusion.kinematics = true;
  auto r = process(imuSession(run.imu), o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_EQ(r->vel_x_mps.size(), r->size());
  double acc_sq = 0.0, vel_sq = 0.0, vel_peak = 0.0;
  for (std::size_t i = 0; i < r->size(); ++i) {
    const auto& t = run.sim.truth.series[i];
    const Vec3 a(r->acc_earth_x_mps2[i], r->acc_earth_y_mps2[i], r->acc_earth_z_mps2[i]);
    const Vec3 v(r->vel_x_mps[i], r->vel_y_mps[i], r->vel_z_mps[i]);
    acc_sq += (a - t.acc_earth_mps2).squaredNorm();
    vel_sq += (v - t.vel_earth_mps).squaredNorm();
    vel_peak = std::max(vel_peak, t.vel_earth_mps.norm());
  }
  const double n = static_cast<double>(r->size());
  // Measured: 0.057 m/s² (the filter's 0.3° inclination error during the pushes, times g) and
  // 0.059 m/s for a 0.86 m/s peak (stops shorter than the rest detector needs join two pushes
  // into one ZUPT segment). The bounds: an inclination within 0.5° (g·sin 0.5° = 0.086 m/s²)
  // and a velocity within 10 % of the peak.
  EXPECT_LT(std::sqrt(acc_sq / n), 0.086);          // m/s²
  EXPECT_LT(std::sqrt(vel_sq / n), 0.1 * vel_peak);  // m/s
  EXPECT_FALSE(r->zupt_segments.empty());
}

TEST(ProcessFusion, RepeatedSamplesAreDroppedAndSixDNeedsNoField) {
  sim::GyroOptions gyro;
  const SimRun run = simulate(sim::Scenario::kStatic, gyro);
  Session s = imuSession(run.imu, /*with_field=*/false);
  // A logger that repeated every 10th sample.
  std::vector<double> times = s.time.materialize();
  for (std::size_t i = 10; i < times.size(); i += 10) times[i] = times[i - 1];
  s.time = TimeBase::explicitTimes(times);
  ProcessingOptions o = fusionOptions();
  auto nine = process(s, o);
  ASSERT_FALSE(nine.ok());
  EXPECT_NE(nine.error().message.find("--6d"), std::string::npos);
  o.fusion.filter.use_magnetometer = false;
  auto six = process(s, o);
  ASSERT_TRUE(six.ok()) << six.error().toString();
  EXPECT_LT(six->size(), s.rows());
  bool said = false;
  for (const auto& w : six->warnings) said |= w.find("repeated samples") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(ProcessFusion, ExportWritesTheOrientationContract) {
  const SimRun run = simulate(sim::Scenario::kStatic, sim::GyroOptions{});
  auto r = process(imuSession(run.imu), fusionOptions());
  ASSERT_TRUE(r.ok());
  ExportOptions e;
  auto table = exportTable(*r, e);
  ASSERT_TRUE(table.ok());
  EXPECT_EQ(table->names(), (std::vector<std::string>{"time_s", "qw", "qx", "qy", "qz",
                                                       "roll_deg", "pitch_deg", "yaw_deg"}));
  e.acceleration = e.gyro_bias = e.flags = true;
  auto wide = exportTable(*r, e);
  ASSERT_TRUE(wide.ok());
  EXPECT_EQ(wide->names().size(), 8u + 3u + 3u + 2u);
}

// The medallion with an added gyro: its voltages through its calibration (−B field channels)
// next to gx gy gz; the heading must come out right, not 180° off.
TEST(ProcessFusion, MedallionWithAGyroscope) {
  sim::GyroOptions gyro;
  gyro.noise_rps = 0.02 * kDeg;
  SimRun run = simulate(sim::Scenario::kCalibration, gyro);
  Session s = run.sim.session;  // ax ay az hx hy hz vcc [V]
  const Session imu = imuSession(run.imu);
  for (const char* name : {"gx", "gy", "gz"}) s.channels.push_back(*imu.find(name));
  ProcessingOptions o;
  o.mode = Mode::kFusion;
  o.calibration = sim::trueCalibration(run.sim.truth.device, run.sim.truth.gravity_mps2);
  auto r = process(s, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = r->size() / 5; i < r->size(); ++i) {
    const auto& t = run.sim.truth.series[i].q_sensor_to_earth;
    const double e = fusion::errorAngles({r->q_w[i], r->q_x[i], r->q_y[i], r->q_z[i]},
                                         {t.w(), t.x(), t.y(), t.z()})
                         .total_rad /
                     kDeg;
    sum += e * e;
    ++n;
  }
  EXPECT_LT(std::sqrt(sum / n), 2.0);
}

TEST(ProcessFusion, MissingGyroChannelsAreNamed) {
  const SimRun run = simulate(sim::Scenario::kStatic, sim::GyroOptions{});
  Session s = imuSession(run.imu);
  s.channels.erase(s.channels.begin() + 3, s.channels.begin() + 6);  // gx gy gz
  auto r = process(s, fusionOptions());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("gx gy gz"), std::string::npos);
}

}  // namespace
}  // namespace geste::pipeline
