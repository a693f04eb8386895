#include "acquisition/simulator_source.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include "core/model/session.h"

namespace geste::acq {
namespace {

constexpr std::array<double, 7> kRangesV = {10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1};

Result<double> parseNumber(const std::string& key, const std::string& text) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) {
    return Error::usage("--source-option " + key + ": expected a number, found " +
                        quoteFound(text));
  }
  return v;
}

Result<std::uint64_t> parseCount(const std::string& key, const std::string& text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    return Error::usage("--source-option " + key + ": expected a whole number, found " +
                        quoteFound(text));
  }
  return v;
}

}  // namespace

bool SimulatorSourceOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(speed) || speed < 0.0) return fail("the speed must be >= 0 (0 = flat out)");
  if (unplug_at_s && !(std::isfinite(*unplug_at_s) && *unplug_at_s >= 0.0)) {
    return fail("the unplug time must be a time >= 0 s");
  }
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    if (!(std::isfinite(gaps[i].at_s) && gaps[i].at_s >= 0.0) || gaps[i].samples == 0) {
      return fail("a simulated gap needs a time >= 0 s and at least one sample");
    }
    if (i > 0 && gaps[i].at_s <= gaps[i - 1].at_s) return fail("simulated gaps must be in time order");
  }
  return true;
}

Status applySimulatorOptions(const std::vector<std::pair<std::string, std::string>>& keys,
                             SimulatorSourceOptions& o) {
  for (const auto& [key, value] : keys) {
    if (key == "seed" || key == "device_seed") {
      auto n = parseCount(key, value);
      if (!n) return n.error();
      (key == "seed" ? o.scenario.seed : o.scenario.device_seed.emplace()) = *n;
    } else if (key == "duration") {
      auto v = parseNumber(key, value);
      if (!v) return v.error();
      o.scenario.duration_s = *v;
    } else if (key == "unplug") {
      auto v = parseNumber(key, value);
      if (!v) return v.error();
      o.unplug_at_s = *v;
    } else if (key == "gap") {
      const std::size_t colon = value.find(':');
      if (colon == std::string::npos) {
        return Error::usage("--source-option gap: expected TIME_S:SAMPLES, found " +
                            quoteFound(value));
      }
      auto t = parseNumber(key, value.substr(0, colon));
      if (!t) return t.error();
      auto n = parseCount(key, value.substr(colon + 1));
      if (!n) return n.error();
      o.gaps.push_back({*t, *n});
    } else if (key == "no_noise") {
      o.scenario.chain.noise = !(value == "1" || value == "true" || value == "yes");
    } else {
      return Error::usage("--source-option: the simulator knows seed, device_seed, duration, "
                          "unplug, gap and no_noise, not " + quoteFound(key));
    }
  }
  std::string why;
  if (!o.isValid(&why)) return Error::usage("simulator: " + why);
  return {};
}

SimulatorSource::SimulatorSource(SimulatorSourceOptions options) : options_(std::move(options)) {}

DeviceInfo SimulatorSource::device() const {
  DeviceInfo d;
  const sim::ScenarioOptions& s = options_.scenario;
  d.id = std::string(sim::scenarioName(s.scenario));
  d.model = "Geste medallion simulator";
  d.serial_number = "SIM-" + std::to_string(s.deviceSeed());
  d.description = "scenario " + d.id + ", seed " + std::to_string(s.seed) + ", device seed " +
                  std::to_string(s.deviceSeed()) + " (simulated data, not measured)";
  for (std::string_view name : kMedallionChannels) d.physical_channels.emplace_back(name);
  d.ranges_V.assign(kRangesV.begin(), kRangesV.end());
  d.max_aggregate_rate_hz = 7e6;
  d.max_channels = 7;
  return d;
}

Status SimulatorSource::open() {
  std::string why;
  if (!options_.isValid(&why)) return Error::usage("simulator: " + why);
  return {};
}

Result<AppliedConfig> SimulatorSource::configure(const AcquisitionConfig& config) {
  std::string why;
  if (!config.isValid(&why)) return Error::usage(why);
  if (!config.driver_options.empty()) {
    return Error::usage("the simulator takes no driver option (found '" +
                        config.driver_options.front().first + "')");
  }
  AppliedConfig applied;
  applied.requested = config;
  channel_map_.clear();
  const double range = config.channels.front().range_V;
  for (std::size_t i = 0; i < config.channels.size(); ++i) {
    const ChannelConfig& c = config.channels[i];
    if (c.range_V != range) {
      return Error::input("the simulator has one input range for all channels: channel '" +
                          c.name + "' asks for another");
    }
    int index = -1;
    if (c.physical.empty()) {
      index = static_cast<int>(i);
    } else {
      for (std::size_t k = 0; k < kMedallionChannels.size(); ++k) {
        if (c.physical == kMedallionChannels[k]) index = static_cast<int>(k);
      }
    }
    if (index < 0 || index >= static_cast<int>(kMedallionChannels.size())) {
      return Error::input("channel '" + c.name + "': the simulator's inputs are ax ay az hx hy "
                          "hz vcc" + (c.physical.empty() ? std::string(" (7 channels at most)")
                                                         : ", not '" + c.physical + "'"));
    }
    if (std::find(channel_map_.begin(), channel_map_.end(), index) != channel_map_.end()) {
      return Error::input("channel '" + c.name + "': input " +
                          std::string(kMedallionChannels[index]) + " is scanned twice");
    }
    channel_map_.push_back(index);
  }
  // The smallest range that holds the request, as a card would choose it.
  double applied_range = kRangesV.front();
  for (double r : kRangesV) {
    if (r >= range) applied_range = r;
  }
  if (range > kRangesV.front()) {
    return Error::input("the simulator's largest range is ±10 V (asked ±" + std::to_string(range) +
                        " V)");
  }
  sim::ScenarioOptions scenario = options_.scenario;
  scenario.rate_hz = config.rate_hz > 0.0 ? config.rate_hz : 200.0;
  scenario.chain.adc_range_V = applied_range;
  scenario.record_truth_samples = false;
  scenario.progress = nullptr;
  auto stream = sim::SampleStream::create(scenario);
  if (!stream) return stream.error();
  stream_.emplace(std::move(*stream));
  configured_ = scenario;
  applied.rate_hz = scenario.rate_hz;
  applied.ranges_V.assign(config.channels.size(), applied_range);
  if (applied_range != range) {
    applied.warnings.push_back("range ±" + std::to_string(range) + " V set to ±" +
                               std::to_string(applied_range) + " V");
  }
  block_scans_ = static_cast<std::size_t>(
      std::clamp<double>(std::round(applied.rate_hz * config.block_period_s), 1.0,
                         static_cast<double>(Block::maxScans(config.channels.size()))));
  applied.block_scans = block_scans_;
  unplug_index_.reset();
  if (options_.unplug_at_s) {
    unplug_index_ = static_cast<std::uint64_t>(std::llround(*options_.unplug_at_s * applied.rate_hz));
  }
  gaps_.clear();
  for (const SimulatedGap& g : options_.gaps) {
    gaps_.emplace_back(static_cast<std::uint64_t>(std::llround(g.at_s * applied.rate_hz)), g.samples);
  }
  return applied;
}

Status SimulatorSource::start() {
  if (!stream_) return Error::usage("the simulator must be configured before it starts");
  if (stream_->index() != 0) {  // started again after a stop: sample 0 is the scenario's start
    auto stream = sim::SampleStream::create(configured_);
    if (!stream) return stream.error();
    stream_.emplace(std::move(*stream));
  }
  pacer_.start(stream_->rateHz(), options_.speed);
  running_ = true;
  next_index_ = 0;
  next_gap_ = 0;
  final_.reset();
  return {};
}

ReadStatus SimulatorSource::read(Block& block, Event& event, std::chrono::milliseconds timeout) {
  if (final_) {
    event = *final_;
    return ReadStatus::kEvent;
  }
  if (!running_) {
    final_ = Event::make(EventKind::kError, next_index_, "the simulator is not running");
    event = *final_;
    return ReadStatus::kEvent;
  }
  if (unplug_index_ && next_index_ >= *unplug_index_) {
    if (!pacer_.waitFor(next_index_, timeout)) return ReadStatus::kTimeout;
    final_ = Event::make(EventKind::kDeviceLost, next_index_,
                         "the device stopped answering (simulated unplug)");
    final_->host_time_ns = steadyNowNs();
    event = *final_;
    return ReadStatus::kEvent;
  }
  std::size_t scans = block_scans_;
  if (unplug_index_) scans = std::min<std::uint64_t>(scans, *unplug_index_ - next_index_);
  if (next_gap_ < gaps_.size()) {
    const auto [gap_index, gap_count] = gaps_[next_gap_];
    if (next_index_ >= gap_index) {
      // The lost samples are made (the signal stays continuous) but not delivered; the
      // event comes first, as from a driver that sees the sequence number jump.
      if (!pacer_.waitFor(gap_index + gap_count, timeout)) return ReadStatus::kTimeout;
      std::array<double, 7> skipped{};
      while (stream_->index() < gap_index + gap_count) stream_->next(skipped);
      event = Event::make(EventKind::kGap, gap_index, "samples lost (simulated)", gap_count);
      event.host_time_ns = steadyNowNs();
      next_index_ = gap_index + gap_count;
      ++next_gap_;
      return ReadStatus::kEvent;
    } else {
      scans = std::min<std::uint64_t>(scans, gap_index - next_index_);
    }
  }
  if (!pacer_.waitFor(next_index_ + scans, timeout)) return ReadStatus::kTimeout;
  const std::size_t channels = channel_map_.size();
  block.channels = static_cast<std::uint32_t>(channels);
  block.scans = static_cast<std::uint32_t>(scans);
  block.first_sample_index = next_index_;
  block.device_buffer_fill = -1.0f;
  std::array<double, 7> sample{};
  for (std::size_t s = 0; s < scans; ++s) {
    stream_->next(sample);
    double* out = block.volts.data() + s * channels;
    for (std::size_t c = 0; c < channels; ++c) out[c] = sample[static_cast<std::size_t>(channel_map_[c])];
  }
  next_index_ += scans;
  block.host_receive_ns = steadyNowNs();
  return ReadStatus::kBlock;
}

Status SimulatorSource::stop() {
  running_ = false;
  return {};
}

void SimulatorSource::close() {
  running_ = false;
  stream_.reset();
}

}  // namespace geste::acq
