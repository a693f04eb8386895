// The static accuracy target (docs/accuracy.md) on the simulator's `static` sessions (8 holds at known
// attitudes, the report's noise, the whole measurement chain): with a calibration of the same
// device, the median error over each hold is ≤ 0.1° in roll and pitch and ≤ 0.2° in yaw
// (yaw against the truth's magnetic north, which is the simulator's x axis).

#include <gtest/gtest.h>

#include <cstdio>

#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

using testing::deviceCalibration;
using testing::median;
using testing::simulateScenario;

struct HoldErrors {
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;  // signed medians over the hold
  double abs_roll_deg = 0.0, abs_yaw_deg = 0.0;           // median |per-sample error|
};

std::vector<HoldErrors> holdErrors(const ProcessingResult& r, const sim::Truth& truth) {
  std::vector<HoldErrors> out;
  for (const sim::HoldTruth& hold : truth.holds) {
    std::vector<double> er, ep, ey, ar, ay;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double t = r.time.at(i);
      if (t < hold.start_s || t > hold.end_s) continue;
      const Vec3& e = truth.series[i].euler_deg;
      er.push_back(attitude::wrapDeg180(r.roll_deg[i] - e.x()));
      ep.push_back(r.pitch_deg[i] - e.y());
      ey.push_back(attitude::wrapDeg180(r.yaw_deg[i] - e.z()));
      ar.push_back(std::abs(er.back()));
      ay.push_back(std::abs(ey.back()));
    }
    EXPECT_GT(er.size(), 500u);
    out.push_back({median(er), median(ep), median(ey), median(ar), median(ay)});
  }
  return out;
}

class StaticAccuracy : public ::testing::TestWithParam<attitude::StaticMethod> {};

TEST_P(StaticAccuracy, MedianErrorOverEachHoldMeetsTheAccuracyTarget) {
  // Per hold, the worst |median error| over the devices and seeds (docs/accuracy.md's table).
  std::vector<Vec3> worst(8, Vec3::Zero()), pose(8, Vec3::Zero());
  // Two devices (the sample data's and another), each calibrated from its own tumble.
  for (std::uint64_t device_seed : {2007u, 4242u}) {
    for (std::uint64_t seed : {101u, 102u, 103u, 104u, 105u}) {
      const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, seed, device_seed);
      ProcessingOptions o;
      o.calibration = deviceCalibration(device_seed);
      o.method = GetParam();
      auto r = process(s.session, o);
      ASSERT_TRUE(r.ok()) << r.error().toString();
      EXPECT_EQ(r->summary.no_attitude, 0u);
      const auto holds = holdErrors(*r, s.truth);
      ASSERT_EQ(holds.size(), 8u);
      for (std::size_t h = 0; h < holds.size(); ++h) {
        // The hold's pose (the same for every seed): the truth's angles at its middle.
        const double middle_s = 0.5 * (s.truth.holds[h].start_s + s.truth.holds[h].end_s);
        std::size_t i = 0;
        while (i + 1 < r->size() && r->time.at(i) < middle_s) ++i;
        pose[h] = s.truth.series[i].euler_deg;
        SCOPED_TRACE("device " + std::to_string(device_seed) + " seed " + std::to_string(seed) +
                     " hold " + std::to_string(h));
        EXPECT_LE(std::abs(holds[h].roll_deg), 0.1);
        EXPECT_LE(std::abs(holds[h].pitch_deg), 0.1);
        EXPECT_LE(std::abs(holds[h].yaw_deg), 0.2);
        worst[h] = worst[h].cwiseMax(Vec3(std::abs(holds[h].roll_deg),
                                          std::abs(holds[h].pitch_deg),
                                          std::abs(holds[h].yaw_deg)));
      }
    }
  }
  const std::string method(attitude::staticMethodName(GetParam()));
  Vec3 overall = Vec3::Zero();
  for (std::size_t h = 0; h < worst.size(); ++h) {
    std::printf(
        "[ figures ] %s hold %zu (roll %.0f, pitch %.0f, yaw %.0f): worst |median "
        "error| over 2 devices x 5 seeds: roll %.4f, pitch %.4f, yaw %.4f deg\n",
        method.c_str(), h, std::round(pose[h].x()) + 0.0, std::round(pose[h].y()) + 0.0,
        std::round(pose[h].z()) + 0.0, worst[h].x(), worst[h].y(), worst[h].z());
    overall = overall.cwiseMax(worst[h]);
  }
  std::printf("[ figures ] %s all holds: roll %.4f, pitch %.4f, yaw %.4f deg\n", method.c_str(),
              overall.x(), overall.y(), overall.z());
}

INSTANTIATE_TEST_SUITE_P(Methods, StaticAccuracy,
                         ::testing::Values(attitude::StaticMethod::kTriad,
                                           attitude::StaticMethod::kWahba),
                         [](const auto& param_info) {
                           return std::string(attitude::staticMethodName(param_info.param));
                         });

// The per-sample noise is what the attitude module's theory says (TRIAD: roll and pitch
// σ ≈ σ_G/g ≈ 0.11°, so a median |error| of 0.674σ ≈ 0.08°, scaled up near the pitch of 75°);
// the median over a hold removes it and leaves the calibration's and the chain's bias.
TEST(StaticAccuracy, PerSampleErrorIsTheSensorNoise) {
  constexpr std::uint64_t kDeviceSeed = 2007;
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, 101, kDeviceSeed);
  ProcessingOptions o;
  o.calibration = deviceCalibration(kDeviceSeed);
  auto r = process(s.session, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  const auto holds = holdErrors(*r, s.truth);
  // The first hold is flat: roll σ = σ_G/g, yaw σ ≈ 0.28° (docs/attitude.md).
  EXPECT_GT(holds[0].abs_roll_deg, 0.5 * 0.674 * 0.114);
  EXPECT_LT(holds[0].abs_roll_deg, 1.5 * 0.674 * 0.114);
  EXPECT_GT(holds[0].abs_yaw_deg, 0.5 * 0.674 * 0.284);
  EXPECT_LT(holds[0].abs_yaw_deg, 1.5 * 0.674 * 0.284);
}

// The low-pass of the angle series (the report's 2 Hz order 5) leaves the holds' attitude
// where it was and takes the noise down by the filter's noise bandwidth.
TEST(StaticAccuracy, LowpassedAnglesKeepTheHoldsAndLoseTheNoise) {
  constexpr std::uint64_t kDeviceSeed = 2007;
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, 102, kDeviceSeed);
  ProcessingOptions o;
  o.calibration = deviceCalibration(kDeviceSeed);
  o.filter.lowpass_hz = 2.0;
  auto r = process(s.session, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  const auto holds = holdErrors(*r, s.truth);
  for (const HoldErrors& h : holds) {
    EXPECT_LE(std::abs(h.roll_deg), 0.1);
    EXPECT_LE(std::abs(h.pitch_deg), 0.1);
    EXPECT_LE(std::abs(h.yaw_deg), 0.2);
  }
  // Zero-phase 2 Hz at 200 Hz: the noise bandwidth is ≈ 2 Hz of the 100 Hz, σ down ≈ 7×.
  EXPECT_LT(holds[0].abs_roll_deg, 0.674 * 0.114 / 3.0);
  EXPECT_LT(holds[0].abs_yaw_deg, 0.674 * 0.284 / 3.0);
}

}  // namespace
}  // namespace geste::pipeline
