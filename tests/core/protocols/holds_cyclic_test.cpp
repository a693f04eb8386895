// Holds and cyclic against the simulator's truth: hold durations within 0.1 s and their
// attitude within 1°, the minimum-hold rule; cycles and cadence, the reaction time to the
// start marker within a sample.

#include <gtest/gtest.h>

#include <cmath>

#include "core/protocols/cyclic.h"
#include "core/protocols/holds.h"
#include "protocols_test_helpers.h"

namespace geste::protocols {
namespace {

using testing::scenario;
using testing::simulateSession;

double angleDiffDeg(double a, double b) {
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return std::abs(d);
}

TEST(Holds, DurationsAttitudesAndTheMinimumRuleMatchTruth) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto s = simulateSession(scenario(sim::Scenario::kHolds, seed));
    ASSERT_TRUE(s);
    auto r = analyzeHolds(s->session);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    const auto& truth = s->sim.truth.holds;
    ASSERT_EQ(r->holds.size(), truth.size());
    int counted = 0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      SCOPED_TRACE("hold " + std::to_string(k + 1));
      const Hold& h = r->holds[k];
      const double duration = truth[k].end_s - truth[k].start_s;
      EXPECT_NEAR(h.duration_s, duration, 0.1);
      EXPECT_NEAR(h.start_s, truth[k].start_s, 0.1);
      const Vec3 e = sim::eulerDegFromQuat(truth[k].q_sensor_to_earth);
      if (std::abs(e.y()) < 80.0) {
        EXPECT_LT(angleDiffDeg(h.roll_deg, e.x()), 1.0);
        EXPECT_LT(angleDiffDeg(h.yaw_deg, e.z()), 1.0);
      }
      EXPECT_LT(std::abs(h.pitch_deg - e.y()), 1.0);
      EXPECT_EQ(h.meets_minimum, duration >= 2.0);
      counted += duration >= 2.0 ? 1 : 0;
    }
    EXPECT_EQ(r->counted, counted);
  }
}

TEST(Cyclic, CadenceCyclesAndReactionTimeMatchTruth) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto s = simulateSession(scenario(sim::Scenario::kCyclic, seed));
    ASSERT_TRUE(s);
    const sim::CyclicTruth& truth = *s->sim.truth.cyclic;
    CyclicOptions options;
    options.start_marker_s = truth.start_marker_s;
    auto r = analyzeCyclic(s->session, options);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    ASSERT_TRUE(r->reaction && r->reaction->reaction_time_s);
    // The first sample after the onset (5 ms at 200 Hz), plus the sensor's 1 ms lag.
    EXPECT_NEAR(*r->reaction->reaction_time_s, truth.reaction_time_s + 0.003, 0.004);
    double mean = 0.0;
    for (const auto& c : truth.cycles) mean += c.duration_s;
    mean /= static_cast<double>(truth.cycles.size());
    EXPECT_NEAR(r->cadence_hz, 1.0 / mean, 0.02 / mean);
    // Each counted cycle against the truth cycle it starts in.
    ASSERT_GE(r->cycles.size(), truth.cycles.size() - 2);
    for (const Cycle& c : r->cycles) {
      const sim::CycleTruth* t = nullptr;
      for (const auto& tc : truth.cycles) {
        if (c.start_s >= tc.start_s - 0.2 && c.start_s < tc.start_s + tc.duration_s - 0.2) t = &tc;
      }
      ASSERT_NE(t, nullptr) << c.start_s;
      EXPECT_NEAR(c.duration_s, t->duration_s, 0.03) << "cycle at " << c.start_s;
    }
  }
}

}  // namespace
}  // namespace geste::protocols
