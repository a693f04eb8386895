// The simulator source: its stream is sim::simulate()'s bit for bit (any channel order), its
// configuration refusals, the range coercion, its fault drills (a gap event then the stream
// further on, an unplug), its pacing (lower bounds only: a slow machine is never a failure).

#include "acquisition/simulator_source.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "acquisition_test_support.h"
#include "core/sim/simulator.h"

namespace geste::acq {
namespace {

SimulatorSourceOptions fastOptions(sim::Scenario scenario = sim::Scenario::kStatic) {
  SimulatorSourceOptions o;
  o.scenario.scenario = scenario;
  o.scenario.seed = 3;
  o.speed = 0.0;
  return o;
}

// The batch simulator with the source's options (the scenario's own length: the source
// leaves duration_s unset too, and some layouts depend on it).
sim::SimulatedSession simulated(const SimulatorSourceOptions& o, double rate_hz) {
  sim::ScenarioOptions s = o.scenario;
  s.rate_hz = rate_hz;
  auto r = sim::simulate(s);
  EXPECT_TRUE(r.ok());
  return std::move(*r);
}

// Reads blocks until `samples` scans (events are returned apart).
std::vector<Block> readScans(Source& source, std::uint64_t samples, std::vector<Event>* events = nullptr) {
  std::vector<Block> blocks;
  std::uint64_t got = 0;
  Block b;
  Event e;
  while (got < samples) {
    const ReadStatus st = source.read(b, e, std::chrono::milliseconds(100));
    if (st == ReadStatus::kBlock) {
      blocks.push_back(b);
      got += b.scans;
    } else if (st == ReadStatus::kEvent) {
      if (events) events->push_back(e);
      if (isFinal(e.kind)) break;
    }
  }
  return blocks;
}

TEST(SimulatorSource, StreamsSimulatesVoltagesBitForBit) {
  const SimulatorSourceOptions o = fastOptions(sim::Scenario::kArchery);
  SimulatorSource source(o);
  ASSERT_TRUE(source.open().ok());
  AcquisitionConfig config = AcquisitionConfig::medallion(500.0);
  config.block_period_s = 0.01;
  auto applied = source.configure(config);
  ASSERT_TRUE(applied.ok()) << applied.error().toString();
  EXPECT_EQ(applied->rate_hz, 500.0);
  EXPECT_EQ(applied->block_scans, 5u);
  ASSERT_TRUE(source.start().ok());
  const auto blocks = readScans(source, 2500);
  const sim::SimulatedSession truth = simulated(o, 500.0);
  std::uint64_t next = 0;
  for (const Block& b : blocks) {
    ASSERT_EQ(b.first_sample_index, next);
    ASSERT_EQ(b.channels, 7u);
    EXPECT_GT(b.host_receive_ns, 0);
    for (std::uint32_t s = 0; s < b.scans; ++s) {
      for (std::size_t c = 0; c < 7; ++c) {
        ASSERT_EQ(b.at(s, c), truth.session.channels[c].values[next + s]) << next + s;
      }
    }
    next += b.scans;
  }
  EXPECT_EQ(next, 2500u);
}

TEST(SimulatorSource, ChannelsComeInTheOrderAskedByTheirInputNames) {
  const SimulatorSourceOptions o = fastOptions();
  SimulatorSource source(o);
  ASSERT_TRUE(source.open().ok());
  AcquisitionConfig config;
  config.rate_hz = 200.0;
  config.channels = {{"supply", "vcc", 10.0, {}}, {"x", "ax", 10.0, {}}};
  ASSERT_TRUE(source.configure(config).ok());
  ASSERT_TRUE(source.start().ok());
  const auto blocks = readScans(source, 100);
  const sim::SimulatedSession truth = simulated(o, 200.0);
  std::uint64_t next = 0;
  for (const Block& b : blocks) {
    ASSERT_EQ(b.channels, 2u);
    for (std::uint32_t s = 0; s < b.scans && next + s < 100; ++s) {
      EXPECT_EQ(b.at(s, 0), truth.session.channels[6].values[next + s]);
      EXPECT_EQ(b.at(s, 1), truth.session.channels[0].values[next + s]);
    }
    next += b.scans;
  }
}

TEST(SimulatorSource, RefusesWhatTheDeviceCannotDo) {
  SimulatorSource source(fastOptions());
  ASSERT_TRUE(source.open().ok());
  AcquisitionConfig eight = AcquisitionConfig::medallion();
  eight.channels.push_back({"extra", "", 10.0, {}});
  EXPECT_FALSE(source.configure(eight).ok());
  AcquisitionConfig unknown;
  unknown.channels = {{"a", "ai9", 10.0, {}}};
  auto u = source.configure(unknown);
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.error().message.find("ai9"), std::string::npos);
  AcquisitionConfig twice;
  twice.channels = {{"a", "ax", 10.0, {}}, {"b", "ax", 10.0, {}}};
  EXPECT_FALSE(source.configure(twice).ok());
  AcquisitionConfig mixed = AcquisitionConfig::medallion();
  mixed.channels[3].range_V = 1.0;
  EXPECT_FALSE(source.configure(mixed).ok());
  AcquisitionConfig big = AcquisitionConfig::medallion();
  for (auto& c : big.channels) c.range_V = 20.0;
  EXPECT_FALSE(source.configure(big).ok());
  AcquisitionConfig driver = AcquisitionConfig::medallion();
  driver.driver_options = {{"resolution_index", "8"}};
  EXPECT_FALSE(source.configure(driver).ok());
}

TEST(SimulatorSource, ARangeIsCoercedUpAndTheAdcQuantizesAtIt) {
  SimulatorSource source(fastOptions());
  ASSERT_TRUE(source.open().ok());
  AcquisitionConfig config = AcquisitionConfig::medallion();
  for (auto& c : config.channels) c.range_V = 6.0;
  auto applied = source.configure(config);
  ASSERT_TRUE(applied.ok());
  EXPECT_EQ(applied->ranges_V.front(), 10.0);
  EXPECT_FALSE(applied->warnings.empty());
  for (auto& c : config.channels) c.range_V = 4.0;
  applied = source.configure(config);
  ASSERT_TRUE(applied.ok());
  EXPECT_EQ(applied->ranges_V.front(), 5.0);
  ASSERT_TRUE(source.start().ok());
  const double lsb = 10.0 / 65536.0;  // ±5 V, 16 bits
  for (const Block& b : readScans(source, 50)) {
    for (std::uint32_t s = 0; s < b.scans; ++s) {
      for (std::size_t c = 0; c < 6; ++c) {
        const double code = b.at(s, c) / lsb;
        EXPECT_NEAR(code, std::round(code), 1e-6);
      }
      EXPECT_LE(b.at(s, 6), 5.0);  // the 5 V supply clips at the top of the range
    }
  }
}

TEST(SimulatorSource, AGapDrillSendsAnEventThenResumesFurtherOn) {
  SimulatorSourceOptions o = fastOptions();
  o.gaps = {{0.5, 20}};
  SimulatorSource source(o);
  ASSERT_TRUE(source.open().ok());
  ASSERT_TRUE(source.configure(AcquisitionConfig::medallion(200.0)).ok());
  ASSERT_TRUE(source.start().ok());
  std::vector<Event> events;
  const auto blocks = readScans(source, 200, &events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, EventKind::kGap);
  EXPECT_EQ(events[0].sample_index, 100u);
  EXPECT_EQ(events[0].samples, 20u);
  const sim::SimulatedSession truth = simulated(o, 200.0);
  std::uint64_t next = 0;
  for (const Block& b : blocks) {
    if (next == 100) next = 120;  // the hole
    ASSERT_EQ(b.first_sample_index, next);
    for (std::uint32_t s = 0; s < b.scans; ++s) {
      ASSERT_EQ(b.at(s, 0), truth.session.channels[0].values[next + s]);  // continuous signal
    }
    next += b.scans;
  }
}

TEST(SimulatorSource, AnUnplugDrillEndsWithDeviceLostAtItsSample) {
  SimulatorSourceOptions o = fastOptions();
  o.unplug_at_s = 1.0;
  SimulatorSource source(o);
  ASSERT_TRUE(source.open().ok());
  ASSERT_TRUE(source.configure(AcquisitionConfig::medallion(200.0)).ok());
  ASSERT_TRUE(source.start().ok());
  std::vector<Event> events;
  const auto blocks = readScans(source, 1000, &events);
  std::uint64_t scans = 0;
  for (const Block& b : blocks) scans += b.scans;
  EXPECT_EQ(scans, 200u);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, EventKind::kDeviceLost);
  EXPECT_EQ(events[0].sample_index, 200u);
  Block b;
  Event again;
  EXPECT_EQ(source.read(b, again, std::chrono::milliseconds(1)), ReadStatus::kEvent);
  EXPECT_EQ(again.kind, EventKind::kDeviceLost);  // a final event repeats
}

TEST(SimulatorSource, PacedStreamsWaitForTheirSamples) {
  SimulatorSourceOptions o = fastOptions();
  o.speed = 20.0;  // 1 s of data in 50 ms
  SimulatorSource source(o);
  ASSERT_TRUE(source.open().ok());
  AcquisitionConfig config = AcquisitionConfig::medallion(200.0);
  config.block_period_s = 0.1;  // 20 scans per block, due every 5 ms at 20x
  ASSERT_TRUE(source.configure(config).ok());
  ASSERT_TRUE(source.start().ok());
  const auto t0 = std::chrono::steady_clock::now();
  readScans(source, 200);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(elapsed, 0.045);  // it did wait (a loaded machine only makes it longer)
  // A timeout shorter than the next block's due time returns kTimeout without a block.
  SimulatorSourceOptions slow = fastOptions();
  slow.speed = 1.0;
  SimulatorSource paced(slow);
  ASSERT_TRUE(paced.open().ok());
  ASSERT_TRUE(paced.configure(config).ok());  // 100 ms blocks in real time
  ASSERT_TRUE(paced.start().ok());
  Block b;
  Event e;
  EXPECT_EQ(paced.read(b, e, std::chrono::milliseconds(1)), ReadStatus::kTimeout);
}

TEST(SimulatorSource, StartingAgainStartsTheScenarioAgain) {
  SimulatorSource source(fastOptions());
  ASSERT_TRUE(source.open().ok());
  ASSERT_TRUE(source.configure(AcquisitionConfig::medallion(200.0)).ok());
  ASSERT_TRUE(source.start().ok());
  const auto first = readScans(source, 10);
  ASSERT_TRUE(source.stop().ok());
  ASSERT_TRUE(source.start().ok());
  const auto second = readScans(source, 10);
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(second.empty());
  EXPECT_EQ(second[0].first_sample_index, 0u);
  EXPECT_EQ(second[0].at(0, 0), first[0].at(0, 0));
}

}  // namespace
}  // namespace geste::acq
