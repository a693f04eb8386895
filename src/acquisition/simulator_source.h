#pragma once
// The default source, no hardware needed: the medallion simulator (core/sim, docs/simulator.md)
// streamed in real time (or N times faster, or flat out), any scenario. Its voltages are
// exactly sim::simulate()'s for the same options (the same SampleStream), so everything
// downstream of a live acquisition can be checked against the simulator's ground truth.
//
// Fault drills make it behave like a failing device, for tests and for a lab checking its
// scripts before a session: samples lost at a time (a kGap event, then the stream resumes
// further on, as a driver that saw a sequence jump does) and an unplug (kDeviceLost).

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "acquisition/pacer.h"
#include "acquisition/source.h"
#include "core/sim/sample_stream.h"
#include "core/sim/scenario_options.h"

namespace geste::acq {

struct SimulatedGap {
  double at_s = 0.0;          // the first lost sample's time [s]
  std::uint64_t samples = 0;  // how many are lost
};

struct SimulatorSourceOptions {
  // Scenario, seeds, duration (the trajectory's layout), chain and device; the rate and the
  // ADC range are set by configure(). After the scenario's length the trajectory holds its
  // last state, so the stream never ends by itself.
  sim::ScenarioOptions scenario;
  double speed = 1.0;  // times real time; 0 = as fast as possible [-]
  std::optional<double> unplug_at_s;  // fault drill: the device is lost at this time [s]
  std::vector<SimulatedGap> gaps;     // fault drill: samples lost (in time order)

  bool isValid(std::string* why) const;
};

class SimulatorSource final : public Source {
 public:
  explicit SimulatorSource(SimulatorSourceOptions options);

  std::string kind() const override { return "simulator"; }
  DeviceInfo device() const override;
  // As fast as possible (speed 0) nothing is due at any time, so nothing is lost by waiting.
  bool losesNothingWhenLate() const override { return options_.speed == 0.0; }
  Status open() override;
  Result<AppliedConfig> configure(const AcquisitionConfig& config) override;
  Status start() override;
  ReadStatus read(Block& block, Event& event, std::chrono::milliseconds timeout) override;
  Status stop() override;
  void close() override;

  // The truth of the configured stream (device calibration, phases, holds), for tests and
  // for the guided calibration's checks; nullptr before configure().
  const sim::Truth* truth() const { return stream_ ? &stream_->truth() : nullptr; }

 private:
  SimulatorSourceOptions options_;
  std::optional<sim::SampleStream> stream_;
  std::vector<int> channel_map_;  // scan position -> simulator channel (0..6: ax..vcc)
  std::size_t block_scans_ = 1;
  Pacer pacer_;
  bool running_ = false;
  std::uint64_t next_index_ = 0;  // the next sample the device makes
  std::optional<std::uint64_t> unplug_index_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> gaps_;  // (first index, count)
  std::size_t next_gap_ = 0;
  sim::ScenarioOptions configured_;  // what the stream was made with
  std::optional<Event> final_;
};

// Parses the --source-option keys the simulator knows into `options`:
// seed=N, device_seed=N, duration=S (the scenario's layout), unplug=S, gap=T:N (repeatable),
// no_noise=1. Unknown keys are an error naming them.
Status applySimulatorOptions(const std::vector<std::pair<std::string, std::string>>& keys,
                             SimulatorSourceOptions& options);

}  // namespace geste::acq
