// Lifting against the simulator's truth: rep count exact, per-rep peak velocity within 5 %,
// phase boundaries within 50 ms, mean concentric power within 5 % of m·g·h/T (the truth's
// mean of F·v), velocity loss across a set with known per-rep velocities.

#include "core/protocols/lifting.h"

#include <gtest/gtest.h>

#include <cmath>

#include "protocols_test_helpers.h"

namespace geste::protocols {
namespace {

using testing::loadSample;
using testing::scenario;
using testing::simulateSession;

constexpr double kBoundaryTolerance_s = 0.050;
constexpr double kPeakVelocityTolerance = 0.05;

void expectRepsMatchTruth(const LiftingResult& r, const std::vector<sim::RepTruth>& truth,
                          double mass_kg) {
  ASSERT_EQ(r.reps.size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const LiftingRep& rep = r.reps[k];
    const sim::RepTruth& t = truth[k];
    SCOPED_TRACE("rep " + std::to_string(k + 1));
    EXPECT_NEAR(rep.start_s, t.up_start_s, kBoundaryTolerance_s);
    EXPECT_NEAR(rep.end_s, t.up_end_s, kBoundaryTolerance_s);
    EXPECT_NEAR(rep.eccentric_start_s, t.down_start_s, kBoundaryTolerance_s);
    EXPECT_NEAR(rep.eccentric_end_s, t.down_end_s, kBoundaryTolerance_s);
    EXPECT_NEAR(rep.peak_velocity_mps, t.peak_up_velocity_mps,
                kPeakVelocityTolerance * t.peak_up_velocity_mps);
    EXPECT_NEAR(rep.mean_power_W, t.mean_concentric_power_W, 0.05 * t.mean_concentric_power_W);
    const double lift_m = t.mean_concentric_power_W * (t.up_end_s - t.up_start_s) /
                          (mass_kg * 9.81);
    EXPECT_NEAR(rep.range_m, lift_m, 0.02);
    EXPECT_NEAR(rep.eccentric_range_m, lift_m, 0.02);
    // The mean of a minimum-jerk velocity over its phase is travel / duration.
    EXPECT_NEAR(rep.mean_velocity_mps, lift_m / (t.up_end_s - t.up_start_s),
                kPeakVelocityTolerance * t.peak_up_velocity_mps);
    EXPECT_NEAR(rep.time_under_tension_s,
                (t.up_end_s - t.up_start_s) + (t.down_end_s - t.down_start_s),
                2 * kBoundaryTolerance_s);
    EXPECT_LT(rep.residual_drift_mps2, 0.02);
  }
}

TEST(Lifting, BundledGuidedLiftMatchesItsTruth) {
  auto sample = loadSample("guided-lift");
  ASSERT_TRUE(sample);
  LiftingOptions options;
  options.mass_kg = sample->truth["mass_kg"].get<double>();
  auto r = analyzeLifting(sample->session, options);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  std::vector<sim::RepTruth> truth;
  for (const auto& t : sample->truth["reps"]) {
    truth.push_back({t["up_start_s"], t["up_end_s"], t["down_start_s"], t["down_end_s"],
                     t["peak_up_velocity_mps"], t["mean_concentric_power_W"]});
  }
  expectRepsMatchTruth(*r, truth, *options.mass_kg);
  EXPECT_EQ(r->set.reps, 5);
  // Five identical reps: no velocity loss beyond the noise.
  EXPECT_LT(std::abs(r->set.velocity_loss_pct), 2.0);
}

TEST(Lifting, SimulatedSetsOverSeedsMatchTruth) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto s = simulateSession(scenario(sim::Scenario::kLifting, seed));
    ASSERT_TRUE(s);
    LiftingOptions options;
    options.mass_kg = *s->sim.truth.mass_kg;
    auto r = analyzeLifting(s->session, options);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    expectRepsMatchTruth(*r, s->sim.truth.reps, *options.mass_kg);
  }
}

TEST(Lifting, NoMassGivesVelocitiesButNoPower) {
  auto s = simulateSession(scenario(sim::Scenario::kLifting, 3));
  ASSERT_TRUE(s);
  auto r = analyzeLifting(s->session, {});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->reps.size(), 5u);
  EXPECT_TRUE(std::isnan(r->reps[0].mean_power_W));
  EXPECT_TRUE(r->power_W.empty());
  EXPECT_GT(r->reps[0].peak_velocity_mps, 0.5);
}

TEST(Lifting, ASessionWithoutAStillStartIsAnErrorThatSaysWhatToDo) {
  auto options = scenario(sim::Scenario::kLifting, 2);
  options.lifting.still_s = 0.2;
  options.lifting.pause_s = 0.2;
  auto s = simulateSession(options);
  ASSERT_TRUE(s);
  auto r = analyzeLifting(s->session, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("hold the bar still"), std::string::npos);
}

TEST(Lifting, InvalidOptionsAreUsageErrors) {
  auto s = simulateSession(scenario(sim::Scenario::kLifting, 1));
  ASSERT_TRUE(s);
  LiftingOptions options;
  options.mass_kg = -3.0;
  auto r = analyzeLifting(s->session, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
}

}  // namespace
}  // namespace geste::protocols

namespace geste::protocols {
namespace {

TEST(Lifting, VelocityLossOfAFatiguingSetMatchesTruth) {
  for (double loss : {10.0, 25.0, 40.0}) {
    SCOPED_TRACE("loss " + std::to_string(loss));
    auto options = testing::scenario(sim::Scenario::kLifting, 7);
    options.lifting.reps = 8;
    options.lifting.velocity_loss_pct = loss;
    auto s = testing::simulateSession(options);
    ASSERT_TRUE(s);
    LiftingOptions lifting;
    lifting.mass_kg = 60.0;
    auto r = analyzeLifting(s->session, lifting);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    ASSERT_EQ(r->reps.size(), 8u);
    const auto& truth = s->sim.truth.reps;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      EXPECT_NEAR(r->reps[k].peak_velocity_mps, truth[k].peak_up_velocity_mps,
                  0.05 * truth[k].peak_up_velocity_mps);
      EXPECT_NEAR(r->reps[k].start_s, truth[k].up_start_s, 0.05);
      EXPECT_NEAR(r->reps[k].end_s, truth[k].up_end_s, 0.05);
    }
    // Mean velocity = lift / T_up, so its loss is the loss the scenario was built with.
    EXPECT_NEAR(r->set.velocity_loss_pct, loss, 1.5);
    EXPECT_NEAR(r->set.peak_velocity_loss_pct, loss, 1.5);
  }
}

TEST(Lifting, TouchAndGoRepsAreSplitAtTheBottomTurnaround) {
  auto options = testing::scenario(sim::Scenario::kLifting, 5);
  options.lifting.pause_s = 0.0;
  options.lifting.reps = 6;
  auto s = testing::simulateSession(options);
  ASSERT_TRUE(s);
  auto r = analyzeLifting(s->session, {});
  ASSERT_TRUE(r.ok()) << r.error().toString();
  const auto& truth = s->sim.truth.reps;
  ASSERT_EQ(r->reps.size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    SCOPED_TRACE("rep " + std::to_string(k + 1));
    EXPECT_NEAR(r->reps[k].peak_velocity_mps, truth[k].peak_up_velocity_mps,
                0.05 * truth[k].peak_up_velocity_mps);
    EXPECT_NEAR(r->reps[k].start_s, truth[k].up_start_s, 0.05);
    EXPECT_NEAR(r->reps[k].eccentric_end_s, truth[k].down_end_s, 0.05);
  }
}

}  // namespace
}  // namespace geste::protocols
