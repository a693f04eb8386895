// SampleStream, the simulator one sample at a time: simulate() is this stream read count()
// times (so every scenario's session is the stream's, bit for bit), the truth it gives per
// sample is simulate()'s, and the stream goes on past the scenario's end holding its last state.

#include "core/sim/sample_stream.h"

#include <gtest/gtest.h>

#include <array>

#include "core/sim/simulator.h"

namespace geste::sim {
namespace {

TEST(SampleStream, EveryScenarioEqualsSimulateBitForBit) {
  for (std::string_view name : scenarioNames()) {
    ScenarioOptions o;
    o.scenario = *scenarioFromName(name);
    o.seed = 5;
    o.rate_hz = 250.0;
    o.duration_s = 3.0;
    auto batch = simulate(o);
    ASSERT_TRUE(batch.ok()) << name << ": " << batch.error().toString();
    auto stream = SampleStream::create(o);
    ASSERT_TRUE(stream.ok());
    ASSERT_EQ(stream->count(), batch->session.rows());
    std::array<double, 7> v{};
    TruthSample truth;
    for (std::size_t n = 0; n < stream->count(); ++n) {
      ASSERT_EQ(stream->index(), n);
      stream->next(v, &truth);
      for (std::size_t c = 0; c < 7; ++c) {
        ASSERT_EQ(v[c], batch->session.channels[c].values[n]) << name << " n=" << n << " c=" << c;
      }
      ASSERT_EQ(truth.time_s, batch->truth.series[n].time_s);
      ASSERT_EQ(truth.euler_deg, batch->truth.series[n].euler_deg);
      ASSERT_EQ(truth.phase_id, batch->truth.series[n].phase_id);
    }
    EXPECT_EQ(stream->truth().device.accelerometer.model.K, batch->truth.device.accelerometer.model.K);
  }
}

TEST(SampleStream, GoesOnPastTheScenarioHoldingItsLastState) {
  ScenarioOptions o;
  o.scenario = Scenario::kStatic;
  o.rate_hz = 100.0;
  o.chain.noise = false;
  auto stream = SampleStream::create(o);
  ASSERT_TRUE(stream.ok());
  std::array<double, 7> v{}, last{};
  TruthSample truth;
  const std::size_t n = stream->count();  // 54 s
  for (std::size_t i = 0; i < n; ++i) stream->next(last, &truth);
  const Vec3 final_pose = truth.euler_deg;
  for (std::size_t i = 0; i < 500; ++i) stream->next(v, &truth);
  EXPECT_EQ(stream->index(), n + 500);
  EXPECT_LT((truth.euler_deg - final_pose).norm(), 1e-9);  // still the last pose
  for (std::size_t c = 0; c < 7; ++c) EXPECT_NEAR(v[c], last[c], 1e-3);  // one ADC code
}

TEST(SampleStream, InvalidOptionsAreUsageErrors) {
  ScenarioOptions o;
  o.rate_hz = -1.0;
  auto bad = SampleStream::create(o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::kUsage);
}

}  // namespace
}  // namespace geste::sim
