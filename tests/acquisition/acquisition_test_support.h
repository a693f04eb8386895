#pragma once
// Shared by the acquisition tests: a temporary folder per test, a scripted source (blocks,
// events and failures on cue, for the paths no healthy device takes), and reading every
// packet a consumer receives.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "acquisition/acquisition.h"
#include "acquisition/source.h"
#include "core/sim/simulator.h"

namespace geste::acq::testing {

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("geste_acq_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(static_cast<long>(::getpid())));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

// One step of a scripted source: a block, an event, or a throw.
struct Step {
  enum Kind { kBlock, kEvent, kThrow, kTimeout } kind = kBlock;
  Block block;
  Event event;
};

// Plays its steps in order, then returns kEnd.
class ScriptedSource final : public Source {
 public:
  explicit ScriptedSource(std::size_t channels, double rate_hz = 100.0)
      : channels_(channels), rate_hz_(rate_hz) {}
  std::deque<Step> steps;

  // Appends a block of `scans` scans from `first` whose values are index*10 + channel.
  void addBlock(std::uint64_t first, std::uint32_t scans) {
    Step s;
    s.kind = Step::kBlock;
    s.block.first_sample_index = first;
    s.block.scans = scans;
    s.block.channels = static_cast<std::uint32_t>(channels_);
    for (std::uint32_t i = 0; i < scans; ++i) {
      for (std::size_t c = 0; c < channels_; ++c) {
        s.block.volts[i * channels_ + c] = static_cast<double>(first + i) * 10.0 + static_cast<double>(c);
      }
    }
    steps.push_back(s);
  }
  void addEvent(Event e) {
    Step s;
    s.kind = Step::kEvent;
    s.event = e;
    steps.push_back(s);
  }

  std::string kind() const override { return "scripted"; }
  DeviceInfo device() const override {
    DeviceInfo d;
    d.id = "script";
    d.model = "scripted test source";
    d.serial_number = "T-1";
    return d;
  }
  AcquisitionConfig defaultConfig() const override {
    AcquisitionConfig c;
    for (std::size_t i = 0; i < channels_; ++i) c.channels.push_back({std::string("c").append(std::to_string(i)), "", 10.0, {}});
    c.rate_hz = rate_hz_;
    return c;
  }
  Status open() override { return {}; }
  Result<AppliedConfig> configure(const AcquisitionConfig& config) override {
    AppliedConfig a;
    a.requested = config;
    a.rate_hz = rate_hz_;
    a.ranges_V.assign(config.channels.size(), 10.0);
    a.block_scans = Block::maxScans(channels_);
    return a;
  }
  Status start() override {
    started = true;
    return {};
  }
  ReadStatus read(Block& block, Event& event, std::chrono::milliseconds) override {
    if (steps.empty()) {
      event = Event::make(EventKind::kEnd, 0, "end of script");
      return ReadStatus::kEvent;
    }
    Step s = steps.front();
    steps.pop_front();
    switch (s.kind) {
      case Step::kBlock: block.copyFrom(s.block); return ReadStatus::kBlock;
      case Step::kEvent: event = s.event; return ReadStatus::kEvent;
      case Step::kThrow: throw std::runtime_error("driver exploded");
      case Step::kTimeout: return ReadStatus::kTimeout;
    }
    return ReadStatus::kTimeout;
  }
  Status stop() override {
    stopped = true;
    return {};
  }
  void close() override { closed = true; }

  bool started = false, stopped = false, closed = false;

 private:
  std::size_t channels_;
  double rate_hz_;
};

// Everything a consumer receives until the final event (or drained).
struct Received {
  std::vector<Block> blocks;  // copies (tests only)
  std::vector<Event> events;  // non-final
  std::optional<Event> final;
};

inline Received drain(Consumer& consumer) {
  Received r;
  while (!r.final) {
    const bool got = consumer.waitPopWith(
        [&](const Packet& p) {
          if (p.kind == PacketKind::kBlock) {
            r.blocks.push_back(p.block);
          } else if (isFinal(p.event.kind)) {
            r.final = p.event;
          } else {
            r.events.push_back(p.event);
          }
        },
        std::chrono::seconds(30));
    if (!got) break;
  }
  return r;
}

}  // namespace geste::acq::testing
