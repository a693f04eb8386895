// The live pipeline consumer end to end: the simulator source through the acquisition thread
// and the pipeline's ring and thread, its per-sample outputs popped from the view's ring,
// against pipeline::process() with the causal filter on sim::simulate()'s session of the same
// options (the same voltages: SampleStream) — equal to 1e-9 — and its latency histogram.

#include "acquisition/live_pipeline.h"

#include <gtest/gtest.h>

#include <thread>

#include "acquisition/simulator_source.h"
#include "acquisition_test_support.h"
#include "core/pipeline/process.h"
#include "core/sim/simulator.h"

namespace geste::acq {
namespace {

TEST(LivePipeline, LiveCurvesEqualTheBatchWithTheCausalFilter) {
  SimulatorSourceOptions so;
  so.scenario.scenario = sim::Scenario::kStatic;
  so.scenario.seed = 9;
  so.speed = 0.0;  // flat out: the view's ring is read as it fills
  sim::ScenarioOptions batch_options = so.scenario;
  batch_options.rate_hz = 200.0;
  auto batch_session = sim::simulate(batch_options);
  ASSERT_TRUE(batch_session.ok());
  const std::size_t n = 4000;  // 20 s of the 54 s scenario

  pipeline::ProcessingOptions po;
  po.calibration = sim::trueCalibration(batch_session->truth.device, 9.81);
  po.filter.lowpass_hz = 2.0;
  po.filter.zero_phase = false;
  po.threads = 1;

  AcquisitionOptions ao;
  ao.ring_packets = 512;  // room for the 200 blocks compared: this test checks values
  AcquisitionConfig config = AcquisitionConfig::medallion(200.0);
  config.block_period_s = 0.1;  // 20 scans a block
  auto a = Acquisition::open(std::make_unique<SimulatorSource>(so), config, ao);
  ASSERT_TRUE(a.ok()) << a.error().toString();
  LivePipelineOptions lo;
  lo.processing = po;
  lo.sample_ring = 1 << 13;
  auto live = LivePipeline::create(**a, lo);
  ASSERT_TRUE(live.ok()) << live.error().toString();
  (*live)->start();
  ASSERT_TRUE((*a)->start().ok());

  std::vector<pipeline::LiveSample> got;
  pipeline::LiveSample s;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (got.size() < n && std::chrono::steady_clock::now() < deadline) {
    if ((*live)->samples().tryPop(s)) {
      got.push_back(s);
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  (*a)->requestStop();
  (*a)->join();
  (*live)->join();
  ASSERT_EQ(got.size(), n);
  EXPECT_EQ((*live)->viewOverruns(), 0u);

  Session first = batch_session->session;  // the batch on the same first n samples
  first.time = TimeBase::uniform(200.0, 0.0, n);
  for (Channel& c : first.channels) c.values.resize(n);
  auto batch = pipeline::process(first, po);
  ASSERT_TRUE(batch.ok()) << batch.error().toString();
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(got[i].index, i);
    ASSERT_NEAR(got[i].roll_deg, batch->roll_deg[i], 1e-9) << i;
    ASSERT_NEAR(got[i].pitch_deg, batch->pitch_deg[i], 1e-9) << i;
    ASSERT_NEAR(got[i].yaw_deg, batch->yaw_deg[i], 1e-9) << i;
    ASSERT_NEAR(got[i].acc_mps2.z(), batch->acc_z_mps2[i], 1e-9) << i;
    ASSERT_NEAR(got[i].field.x(), batch->field_x[i], 1e-9) << i;
    ASSERT_EQ(got[i].flags, batch->flags[i]) << i;
  }
  const LatencyHistogram& h = (*live)->latency();
  EXPECT_GT(h.count(), 0u);
  EXPECT_GE(h.quantile(0.99), h.quantile(0.5));
  EXPECT_GE(h.maxSeconds(), h.quantile(0.99));
}

TEST(LatencyHistogram, QuantilesAreTheUpperEdgesOfTheirBins) {
  LatencyHistogram h;
  EXPECT_EQ(h.quantile(0.5), 0.0);
  for (int i = 0; i < 99; ++i) h.add(0.001);  // 1 ms
  h.add(0.5);                                  // beyond the last bin: counted there
  EXPECT_EQ(h.count(), 100u);
  EXPECT_NEAR(h.quantile(0.5), 0.00101, 1e-12);
  EXPECT_NEAR(h.quantile(0.99), 0.00101, 1e-12);
  EXPECT_NEAR(h.quantile(1.0), 0.1, 1e-12);
  EXPECT_NEAR(h.maxSeconds(), 0.1, 1e-12);
}

}  // namespace
}  // namespace geste::acq
