// The acquisition thread and its fan-out: every consumer receives every block in order with
// consecutive sequence numbers; a stalled consumer loses blocks that are counted (and seen as
// sequence jumps) while the others lose nothing; the stream's end reaches every consumer as a
// final event (stopped, end, device lost, error); a driver's exception or broken promise
// becomes a kError event, never an exception across threads.

#include "acquisition/acquisition.h"

#include <gtest/gtest.h>

#include <thread>

#include "acquisition/simulator_source.h"
#include "acquisition_test_support.h"

namespace geste::acq {
namespace {

using testing::drain;
using testing::Received;
using testing::ScriptedSource;
using testing::Step;

std::unique_ptr<SimulatorSource> simulator(double speed, std::optional<double> unplug = {},
                                           std::vector<SimulatedGap> gaps = {}) {
  SimulatorSourceOptions o;
  o.speed = speed;
  o.unplug_at_s = unplug;
  o.gaps = std::move(gaps);
  return std::make_unique<SimulatorSource>(o);
}

TEST(Acquisition, EveryConsumerGetsEveryBlockInOrderThenTheStop) {
  AcquisitionConfig config = AcquisitionConfig::medallion(1000.0);
  config.block_period_s = 0.02;  // a block every 1 ms at 20x: the rings hold 1 s of slack
  auto a = Acquisition::open(simulator(20.0), config);
  ASSERT_TRUE(a.ok()) << a.error().toString();
  Consumer& first = (*a)->addConsumer("first");
  Consumer& second = (*a)->addConsumer("second");
  ASSERT_TRUE((*a)->start().ok());
  Received r1, r2;
  std::thread t1([&] { r1 = drain(first); });
  std::thread t2([&] { r2 = drain(second); });
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  (*a)->requestStop();
  t1.join();
  t2.join();
  (*a)->join();
  for (const Received* r : {&r1, &r2}) {
    ASSERT_TRUE(r->final.has_value());
    EXPECT_EQ(r->final->kind, EventKind::kStopped);
    ASSERT_FALSE(r->blocks.empty());
    std::uint64_t next = 0;
    for (std::size_t k = 0; k < r->blocks.size(); ++k) {
      EXPECT_EQ(r->blocks[k].sequence, k);
      EXPECT_EQ(r->blocks[k].first_sample_index, next);
      next = r->blocks[k].endSampleIndex();
    }
    EXPECT_EQ(r->final->sample_index, next);
  }
  EXPECT_EQ(r1.blocks.size(), r2.blocks.size());
  const AcquisitionStats stats = (*a)->stats();
  EXPECT_EQ(stats.blocks, r1.blocks.size());
  EXPECT_EQ(first.droppedBlocks(), 0u);
  EXPECT_FALSE(stats.running);
  EXPECT_GT(stats.thread_cpu_s, 0.0);
  ASSERT_TRUE((*a)->finalEvent().has_value());
  EXPECT_EQ((*a)->finalEvent()->kind, EventKind::kStopped);
}

TEST(Acquisition, AStalledConsumerLosesCountedBlocksAndTheOthersNothing) {
  AcquisitionOptions options;
  options.ring_packets = 8;
  options.final_event_wait_s = 5.0;
  auto source = std::make_unique<ScriptedSource>(3);
  for (int k = 0; k < 200; ++k) source->addBlock(static_cast<std::uint64_t>(k) * 10, 10);
  auto a = Acquisition::open(std::move(source), ScriptedSource(3).defaultConfig(),
                             options);
  ASSERT_TRUE(a.ok());
  Consumer& live = (*a)->addConsumer("live");
  Consumer& stalled = (*a)->addConsumer("stalled");
  ASSERT_TRUE((*a)->start().ok());
  Received fast = drain(live);  // keeps up (the producer only ever waits for the final event)
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  Received slow = drain(stalled);  // popped only now: its ring overflowed long ago
  (*a)->join();
  ASSERT_TRUE(slow.final.has_value());
  EXPECT_EQ(slow.final->kind, EventKind::kEnd);
  // The fast one: loss only if it was descheduled; whatever it lost is counted.
  EXPECT_EQ(fast.blocks.size() + live.droppedBlocks(), 200u);
  EXPECT_EQ(slow.blocks.size() + stalled.droppedBlocks(), 200u);
  EXPECT_GE(stalled.droppedBlocks(), 200u - 8u);
  EXPECT_EQ(stalled.droppedSamples(), 10 * stalled.droppedBlocks());
  // The losses show as jumps in the sequence numbers.
  std::uint64_t jumped = 0;
  for (std::size_t k = 0; k < slow.blocks.size(); ++k) {
    const std::uint64_t expected = k == 0 ? 0 : slow.blocks[k - 1].sequence + 1;
    jumped += slow.blocks[k].sequence - expected;
  }
  jumped += 199 - (slow.blocks.empty() ? 0 : slow.blocks.back().sequence);
  EXPECT_EQ(jumped, stalled.droppedBlocks());
}

TEST(Acquisition, ThrownAndBrokenPromisesBecomeErrorEvents) {
  {
    auto source = std::make_unique<ScriptedSource>(2);
    source->addBlock(0, 5);
    Step boom;
    boom.kind = Step::kThrow;
    source->steps.push_back(boom);
    auto a = Acquisition::open(std::move(source), ScriptedSource(2).defaultConfig());
    ASSERT_TRUE(a.ok());
    Consumer& c = (*a)->addConsumer("c");
    ASSERT_TRUE((*a)->start().ok());
    const Received r = drain(c);
    ASSERT_TRUE(r.final.has_value());
    EXPECT_EQ(r.final->kind, EventKind::kError);
    EXPECT_NE(r.final->textView().find("driver exploded"), std::string_view::npos);
    EXPECT_EQ(r.blocks.size(), 1u);
  }
  {
    auto source = std::make_unique<ScriptedSource>(2);
    source->addBlock(0, 5);
    source->addBlock(3, 5);  // back in time
    auto a = Acquisition::open(std::move(source), ScriptedSource(2).defaultConfig());
    ASSERT_TRUE(a.ok());
    Consumer& c = (*a)->addConsumer("c");
    ASSERT_TRUE((*a)->start().ok());
    const Received r = drain(c);
    ASSERT_TRUE(r.final.has_value());
    EXPECT_EQ(r.final->kind, EventKind::kError);
    EXPECT_NE(r.final->textView().find("went back"), std::string_view::npos);
  }
  {
    auto source = std::make_unique<ScriptedSource>(2);
    Step wrong;
    wrong.block.channels = 3;  // configured for 2
    wrong.block.scans = 1;
    source->steps.push_back(wrong);
    auto a = Acquisition::open(std::move(source), ScriptedSource(2).defaultConfig());
    ASSERT_TRUE(a.ok());
    Consumer& c = (*a)->addConsumer("c");
    ASSERT_TRUE((*a)->start().ok());
    const Received r = drain(c);
    ASSERT_TRUE(r.final.has_value());
    EXPECT_EQ(r.final->kind, EventKind::kError);
    EXPECT_NE(r.final->textView().find("malformed"), std::string_view::npos);
  }
}

TEST(Acquisition, DeviceGapsAreEventsAndCountedAndAnUnplugEndsTheStream) {
  auto a = Acquisition::open(simulator(0.0, 2.0, {{0.5, 30}}), AcquisitionConfig::medallion(200.0));
  ASSERT_TRUE(a.ok());
  Consumer& c = (*a)->addConsumer("c");
  ASSERT_TRUE((*a)->start().ok());
  const Received r = drain(c);
  (*a)->join();
  ASSERT_TRUE(r.final.has_value());
  EXPECT_EQ(r.final->kind, EventKind::kDeviceLost);
  EXPECT_EQ(r.final->sample_index, 400u);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, EventKind::kGap);
  const AcquisitionStats s = (*a)->stats();
  EXPECT_EQ(s.device_gaps, 1u);
  EXPECT_EQ(s.device_gap_samples, 30u);
  EXPECT_EQ(s.samples, 400u - 30u);
}

TEST(Acquisition, ABadConfigurationIsRefusedAtOpenAndTheSourceClosed) {
  AcquisitionConfig bad = AcquisitionConfig::medallion();
  bad.channels[0].physical = "ai42";
  auto a = Acquisition::open(simulator(0.0), bad);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("ai42"), std::string::npos);
  AcquisitionOptions o;
  o.ring_packets = 1;
  EXPECT_FALSE(Acquisition::open(simulator(0.0), AcquisitionConfig::medallion(), o).ok());
}

}  // namespace
}  // namespace geste::acq
