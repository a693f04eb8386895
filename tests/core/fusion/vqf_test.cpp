#include "core/fusion/vqf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "core/fusion/evaluation.h"
#include "core/fusion/orientation_filter.h"
#include "core/sim/gyroscope.h"
#include "core/sim/simulator.h"

namespace geste::fusion {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A simulated 9-axis IMU on the simulator's ground truth.
struct SimRun {
  sim::SimulatedSession sim;
  ImuSeries imu;
};

SimRun simulateRun(sim::Scenario scenario, const sim::GyroOptions& gyro, double rate_hz = 200.0) {
  sim::ScenarioOptions o;
  o.scenario = scenario;
  o.rate_hz = rate_hz;
  o.seed = 7;
  auto s = sim::simulate(o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().toString());
  auto imu = sim::simulateImu(s->truth, gyro);
  EXPECT_TRUE(imu.ok());
  return {std::move(*s), std::move(*imu)};
}

double errorDeg(const Quaternion& est, const sim::Quat& truth) {
  return errorAngles(est, {truth.w(), truth.x(), truth.y(), truth.z()}).total_rad / kDeg;
}

// Strapdown: a constant rate for T seconds is the rotation exp(ω T / 2), whatever the steps.
TEST(Vqf, ConstantRateIntegratesToTheClosedForm) {
  Vqf vqf(VqfParams{}, VqfRates::uniform(500.0));
  const Vec3d axis = {0.36, 0.48, 0.8};
  const double rate = 1.7;  // [rad/s]
  const int n = 5000;       // 10 s: 17 rad, several turns
  for (int i = 0; i < n; ++i) vqf.updateGyr({rate * axis[0], rate * axis[1], rate * axis[2]});
  Quaternion expect = fromAxisAngle(axis, rate * n / 500.0);
  const Quaternion got = alignedWith(vqf.quat3d(), expect);
  EXPECT_NEAR(got.w, expect.w, 1e-11);
  EXPECT_NEAR(got.x, expect.x, 1e-11);
  EXPECT_NEAR(got.y, expect.y, 1e-11);
  EXPECT_NEAR(got.z, expect.z, 1e-11);
}

TEST(Vqf, ParamsAreChecked) {
  std::string why;
  EXPECT_TRUE(VqfParams{}.isValid(&why));
  VqfParams p;
  p.tau_acc_s = 0.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_NE(why.find("tau_acc_s"), std::string::npos);
  p = {};
  p.rest_threshold_gyr_dps = std::nan("");
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_FALSE(VqfRates{}.isValid(&why));
}

// Known gyro bias, held poses: rest detection finds the holds and the bias estimate converges
// to the simulated bias; the 9D orientation follows the truth.
TEST(Vqf, EstimatesTheSimulatedGyroBiasAtRest) {
  sim::GyroOptions gyro;
  gyro.bias_rps = Vec3(0.4, -0.6, 0.3) * kDeg;
  gyro.noise_rps = 0.02 * kDeg;
  gyro.acc_noise_mps2 = 0.01;
  gyro.mag_noise_uT = 0.1;
  SimRun run = simulateRun(sim::Scenario::kStatic, gyro);
  auto series = estimateOrientation(run.imu, FusionOptions{});
  ASSERT_TRUE(series.ok());
  const Vec3d b = series->gyro_bias_rps.back();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], gyro.bias_rps(c), 0.01 * kDeg) << c;
  // Rest is found in every hold (8 holds of 5 s: at least 1.5 s each once the detector has
  // seen rest_min_s) and never while the sensor turns faster than the detector's threshold
  // (2 °/s: the slow ends of the minimum-jerk turns are below it, and legitimately at rest).
  std::size_t rest = 0, false_rest = 0;
  for (std::size_t i = 0; i < series->rest.size(); ++i) {
    if (!series->rest[i]) continue;
    ++rest;
    if (run.sim.truth.series[i].omega_sensor_radps.norm() > 2.0 * kDeg) ++false_rest;
  }
  EXPECT_GT(rest, static_cast<std::size_t>(8 * 1.5 * run.imu.sample_rate_hz));
  EXPECT_EQ(false_rest, 0u);
  // The last hold: orientation within 0.5° of the truth.
  const std::size_t last = run.imu.size() - 1;
  EXPECT_LT(errorDeg(series->quaternion[last], run.sim.truth.series[last].q_sensor_to_earth), 0.5);
}

// Free 3-D motion (the calibration tumble), noisy biased gyro: the 9D estimate tracks the truth.
TEST(Vqf, TracksAFreeTumble) {
  sim::GyroOptions gyro;
  gyro.bias_rps = Vec3(0.3, 0.2, -0.4) * kDeg;
  gyro.bias_random_walk_rps_per_sqrt_s = 0.002 * kDeg;
  gyro.noise_rps = 0.05 * kDeg;
  gyro.acc_noise_mps2 = 0.02;
  gyro.mag_noise_uT = 0.2;
  SimRun run = simulateRun(sim::Scenario::kCalibration, gyro);
  for (FilterKind kind : {FilterKind::kVqf, FilterKind::kVqfOffline}) {
    FusionOptions options;
    options.filter = kind;
    auto series = estimateOrientation(run.imu, options);
    ASSERT_TRUE(series.ok());
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = run.imu.size() / 5; i < run.imu.size(); ++i) {  // after convergence
      const double e = errorDeg(series->quaternion[i], run.sim.truth.series[i].q_sensor_to_earth);
      sum += e * e;
      ++n;
    }
    EXPECT_LT(std::sqrt(sum / n), 1.5) << filterName(kind);
  }
}

// A stream cut into blocks of random sizes, the filter saved and restored into a fresh one
// between blocks, gives the offline pass's numbers bit for bit.
TEST(Vqf, LiveBlocksWithSaveRestoreEqualOffline) {
  sim::GyroOptions gyro;
  gyro.bias_rps = Vec3(0.2, 0.1, -0.3) * kDeg;
  gyro.noise_rps = 0.05 * kDeg;
  gyro.acc_noise_mps2 = 0.02;
  SimRun run = simulateRun(sim::Scenario::kCalibration, gyro);
  for (FilterKind kind : {FilterKind::kVqf, FilterKind::kMadgwick, FilterKind::kMahony}) {
    for (bool nine_d : {true, false}) {
      FusionOptions options;
      options.filter = kind;
      options.use_magnetometer = nine_d;
      auto offline = estimateOrientation(run.imu, options);
      ASSERT_TRUE(offline.ok());
      std::mt19937 prng(42);
      std::uniform_int_distribution<std::size_t> block(1, 4000);
      std::size_t i = 0;
      std::optional<FilterState> saved;
      double worst = 0.0;
      while (i < run.imu.size()) {
        auto filter = makeOrientationFilter(options, run.imu.sample_rate_hz);
        ASSERT_TRUE(filter.ok());
        if (saved) {
          ASSERT_TRUE((*filter)->setState(*saved).ok());
        }
        const std::size_t end = std::min(run.imu.size(), i + block(prng));
        for (; i < end; ++i) {
          (*filter)->update(run.imu.gyr_rps[i], run.imu.acc_mps2[i], &run.imu.mag[i]);
          const Quaternion q = positiveW((*filter)->orientation());
          const Quaternion& r = offline->quaternion[i];
          worst = std::max({worst, std::abs(q.w - r.w), std::abs(q.x - r.x), std::abs(q.y - r.y),
                            std::abs(q.z - r.z)});
        }
        saved = (*filter)->state();
      }
      EXPECT_LE(worst, 1e-12) << filterName(kind) << (nine_d ? " 9D" : " 6D");
    }
  }
}

TEST(Vqf, StateOfAnotherFilterIsRefused) {
  auto vqf = makeOrientationFilter(FusionOptions{}, 100.0);
  ASSERT_TRUE(vqf.ok());
  EXPECT_FALSE((*vqf)->setState(MadgwickState{}).ok());
  FusionOptions offline;
  offline.filter = FilterKind::kVqfOffline;
  EXPECT_FALSE(makeOrientationFilter(offline, 100.0).ok());
}

}  // namespace
}  // namespace geste::fusion
