// The dynamic accuracy target (docs/accuracy.md) on the simulator's dynamic-x, -y and -z sessions (the
// whole chain, the report's noise), with a calibration of the same device: the earth-frame
// acceleration's RMS error over the motion part (first push to last push) is ≤ 0.03 m/s² per
// axis. Two comparisons, both honest about different things (docs/accuracy.md):
// - unfiltered estimate against the unfiltered truth: what a user gets sample by sample; the
//   floor is the accelerometer's own white noise (0.7 mV at 5/140 V per m/s² ≈ 0.020 m/s²),
//   which no algorithm removes;
// - the report's 2 Hz order-5 zero-phase low-pass on both the estimate and the truth: the noise
//   is mostly gone, what remains is the method's and the calibration's error.
// And the report's example (docs/method.md §6): flat, free about z, pushed south then stopped.

#include <gtest/gtest.h>

#include <cstdio>

#include "core/pipeline/series_ops.h"
#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

using testing::deviceCalibration;
using testing::rms;
using testing::simulateScenario;

constexpr std::uint64_t kDeviceSeed = 2007;

struct MotionErrors {
  Vec3 rms_mps2 = Vec3::Zero();  // per NWU axis
};

// [first push start, last push end] of the truth's phases.
std::pair<double, double> motionPart(const sim::Truth& truth) {
  double begin = 1e300, end = -1e300;
  for (const sim::Phase& p : truth.phases) {
    if (p.label.rfind("push", 0) != 0) continue;
    begin = std::min(begin, p.start_s);
    end = std::max(end, p.end_s);
  }
  return {begin, end};
}

MotionErrors motionErrors(const ProcessingResult& r, const sim::Truth& truth, bool filtered) {
  const std::size_t n = r.size();
  std::vector<double> tx(n), ty(n), tz(n);
  for (std::size_t i = 0; i < n; ++i) {
    tx[i] = truth.series[i].acc_earth_mps2.x();
    ty[i] = truth.series[i].acc_earth_mps2.y();
    tz[i] = truth.series[i].acc_earth_mps2.z();
  }
  if (filtered) {
    const std::span<double> channels[] = {tx, ty, tz};
    EXPECT_TRUE(lowpassChannels(channels, r.sample_rate_hz, 2.0, 5, true, "truth").ok());
  }
  const auto [begin, end] = motionPart(truth);
  std::vector<double> ex, ey, ez;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = r.time.at(i);
    if (t < begin || t > end) continue;
    ex.push_back(r.acc_earth_x_mps2[i] - tx[i]);
    ey.push_back(r.acc_earth_y_mps2[i] - ty[i]);
    ez.push_back(r.acc_earth_z_mps2[i] - tz[i]);
  }
  EXPECT_GT(ex.size(), 1000u);
  return {Vec3(rms(ex), rms(ey), rms(ez))};
}

struct AxisCase {
  sim::Scenario scenario;
  attitude::FreeAxis axis;
  const char* name;
};

class DynamicAccuracy : public ::testing::TestWithParam<AxisCase> {};

TEST_P(DynamicAccuracy, EarthAccelerationRmsErrorMeetsTheAccuracyTarget) {
  Vec3 worst_raw = Vec3::Zero(), worst_filtered = Vec3::Zero();
  for (std::uint64_t device_seed : {kDeviceSeed, std::uint64_t{4242}})
  for (std::uint64_t seed : {201u, 202u, 203u}) {
    SCOPED_TRACE("device " + std::to_string(device_seed) + " seed " + std::to_string(seed));
    const sim::SimulatedSession s = simulateScenario(GetParam().scenario, seed, device_seed);
    ProcessingOptions o;
    o.calibration = deviceCalibration(device_seed);
    o.mode = Mode::kDynamic;
    o.dynamic.axis = GetParam().axis;
    auto raw = process(s.session, o);
    ASSERT_TRUE(raw.ok()) << raw.error().toString();
    o.filter.lowpass_hz = 2.0;
    auto filtered = process(s.session, o);
    ASSERT_TRUE(filtered.ok()) << filtered.error().toString();
    // The automatic static interval is the still start (3 s), not a later stop.
    ASSERT_TRUE(raw->static_interval.has_value());
    EXPECT_LT(raw->static_interval->start_s, 0.1);
    EXPECT_GT(raw->static_interval->end_s, 2.5);
    EXPECT_EQ(raw->summary.unconstrained, 0u);
    EXPECT_EQ(raw->summary.no_attitude, 0u);
    EXPECT_TRUE(raw->warnings.empty());

    const MotionErrors e_raw = motionErrors(*raw, s.truth, false);
    const MotionErrors e_filtered = motionErrors(*filtered, s.truth, true);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(e_raw.rms_mps2[k], 0.03) << "axis " << k;
      // The accelerometer noise sets a floor the estimate cannot go under (σ ≈ 0.0196).
      EXPECT_GT(e_raw.rms_mps2[k], 0.015) << "axis " << k;
      EXPECT_LE(e_filtered.rms_mps2[k], 0.015) << "axis " << k;
    }
    worst_raw = worst_raw.cwiseMax(e_raw.rms_mps2);
    worst_filtered = worst_filtered.cwiseMax(e_filtered.rms_mps2);
  }
  std::printf("[ figures ] %s: worst RMS error unfiltered %.4f %.4f %.4f, 2 Hz both %.4f %.4f "
              "%.4f m/s^2\n",
              GetParam().name, worst_raw.x(), worst_raw.y(), worst_raw.z(), worst_filtered.x(),
              worst_filtered.y(), worst_filtered.z());
}

INSTANTIATE_TEST_SUITE_P(
    FreeAxes, DynamicAccuracy,
    ::testing::Values(AxisCase{sim::Scenario::kDynamicX, attitude::FreeAxis::kX, "x"},
                      AxisCase{sim::Scenario::kDynamicY, attitude::FreeAxis::kY, "y"},
                      AxisCase{sim::Scenario::kDynamicZ, attitude::FreeAxis::kZ, "z"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// docs/method.md §6: "sensor flat on a table, free about z, pushed south then stopped: at shows
// an acceleration then a deceleration along x and almost nothing on z". South is −x in NWU.
TEST(DynamicAccuracy, ReportExampleFlatPushedSouthThenStopped) {
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kDynamicZ, 13, kDeviceSeed);
  ProcessingOptions o;
  o.calibration = deviceCalibration(kDeviceSeed);
  o.mode = Mode::kDynamic;
  o.dynamic.axis = attitude::FreeAxis::kZ;
  o.filter.lowpass_hz = 2.0;  // as the report's figure
  auto r = process(s.session, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  const sim::Phase* push = nullptr;
  for (const sim::Phase& p : s.truth.phases) {
    if (p.label == "push-1") push = &p;
  }
  ASSERT_NE(push, nullptr);
  double most_south = 0.0, most_north = 0.0, t_south = 0.0, t_north = 0.0, worst_z = 0.0;
  for (std::size_t i = 0; i < r->size(); ++i) {
    const double t = r->time.at(i);
    if (t < push->start_s || t > push->end_s) continue;
    const double x = r->acc_earth_x_mps2[i];
    if (x < most_south) most_south = x, t_south = t;
    if (x > most_north) most_north = x, t_north = t;
    worst_z = std::max(worst_z, std::abs(r->acc_earth_z_mps2[i]));
  }
  // The truth's push peaks at up to 2.5 m/s²: well above any noise.
  EXPECT_LT(most_south, -0.5);   // acceleration toward the south ...
  EXPECT_GT(most_north, 0.5);    // ... then deceleration
  EXPECT_LT(t_south, t_north);
  EXPECT_LT(worst_z, 0.05 * std::max(-most_south, most_north));  // "almost nothing on z"
  // The push ends at rest and where the truth says: velocity back to 0, position within 1 cm.
  std::size_t end = 0;
  while (end + 1 < r->size() && r->time.at(end + 1) <= push->end_s) ++end;
  EXPECT_LT(std::abs(r->vel_x_mps[end]), 0.01);
  EXPECT_NEAR(r->pos_x_m[end], s.truth.series[end].pos_earth_m.x(), 0.01);
  EXPECT_LT(r->pos_x_m[end], -0.2);  // it went south, by the push's 0.3–0.6 m
}

}  // namespace
}  // namespace geste::pipeline
