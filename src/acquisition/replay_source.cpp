#include "acquisition/replay_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace geste::acq {

bool ReplaySourceOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (path.empty()) return fail("replay needs a file: --source replay:FILE");
  if (!std::isfinite(speed) || speed < 0.0) return fail("the speed must be >= 0 (0 = flat out)");
  return read.isValid(why);
}

ReplaySource::ReplaySource(ReplaySourceOptions options) : options_(std::move(options)) {}

DeviceInfo ReplaySource::device() const {
  DeviceInfo d;
  d.id = options_.path;
  d.model = "replay";
  d.description = options_.path;
  if (opened_) {
    d.description += " (" + session_.format + ", " + std::to_string(session_.rows()) + " rows)";
    for (const Channel& c : session_.channels) d.physical_channels.push_back(c.name);
    d.max_channels = static_cast<std::uint32_t>(session_.channels.size());
  }
  d.ranges_V = {10.0};
  return d;
}

AcquisitionConfig ReplaySource::defaultConfig() const {
  AcquisitionConfig config;
  config.rate_hz = 0.0;
  for (const Channel& c : session_.channels) {
    ChannelConfig channel;
    channel.name = c.name;
    channel.physical = c.name;
    config.channels.push_back(channel);
  }
  return config;
}

Status ReplaySource::open() {
  std::string why;
  if (!options_.isValid(&why)) return Error::usage("replay: " + why);
  auto session = io::readSession(options_.path, options_.read);
  if (!session) return session.error();
  session_ = std::move(*session);
  if (session_.rows() == 0) return Error::input("replay: " + options_.path + " has no rows");
  if (session_.channels.size() > kMaxChannels) {
    return Error::input("replay: " + options_.path + " has " +
                        std::to_string(session_.channels.size()) + " channels, at most " +
                        std::to_string(kMaxChannels) + " can be streamed");
  }
  if (auto rate = session_.time.rateHz()) {
    rate_hz_ = *rate;
  } else {
    const double step = session_.time.meanStepS();
    rate_hz_ = step > 0.0 ? 1.0 / step : 0.0;
  }
  if (!(rate_hz_ > 0.0) || !std::isfinite(rate_hz_)) {
    return Error::input("replay: " + options_.path + " has no usable sample rate");
  }
  opened_ = true;
  return {};
}

Result<AppliedConfig> ReplaySource::configure(const AcquisitionConfig& config) {
  if (!opened_) return Error::usage("replay: open() the file before configure()");
  std::string why;
  if (!config.isValid(&why)) return Error::usage(why);
  if (!config.driver_options.empty()) {
    return Error::usage("replay takes no driver option (found '" +
                        config.driver_options.front().first + "')");
  }
  char rate_text[32];
  std::snprintf(rate_text, sizeof rate_text, "%.6g", rate_hz_);
  if (config.rate_hz > 0.0 && std::abs(config.rate_hz - rate_hz_) > 1e-9 * rate_hz_) {
    return Error::input("replay streams " + options_.path + " at its own rate, " + rate_text +
                        " Hz (--speed changes the pace, not the rate)");
  }
  AppliedConfig applied;
  applied.requested = config;
  applied.rate_hz = rate_hz_;
  if (!session_.time.isUniform()) {
    applied.warnings.push_back(std::string("the file's time column is not uniform: it is "
                                           "streamed at its mean rate, ") + rate_text + " Hz");
  }
  columns_.clear();
  for (const ChannelConfig& c : config.channels) {
    const std::string& name = c.physical.empty() ? c.name : c.physical;
    const Channel* channel = session_.find(name);
    if (channel == nullptr) {
      std::string known;
      for (const Channel& k : session_.channels) known += (known.empty() ? "" : " ") + k.name;
      return Error::input("replay: " + options_.path + " has no channel '" + name +
                          "' (it has " + known + ")");
    }
    columns_.push_back(&channel->values);
    applied.ranges_V.push_back(c.range_V);
  }
  block_scans_ = static_cast<std::size_t>(
      std::clamp<double>(std::round(rate_hz_ * config.block_period_s), 1.0,
                         static_cast<double>(Block::maxScans(config.channels.size()))));
  applied.block_scans = block_scans_;
  return applied;
}

Status ReplaySource::start() {
  if (columns_.empty()) return Error::usage("replay: configure() before start()");
  pacer_.start(rate_hz_, options_.speed);
  next_index_ = 0;
  running_ = true;
  final_.reset();
  return {};
}

ReadStatus ReplaySource::read(Block& block, Event& event, std::chrono::milliseconds timeout) {
  if (final_) {
    event = *final_;
    return ReadStatus::kEvent;
  }
  const std::uint64_t rows = session_.rows();
  if (!running_ || next_index_ >= rows) {
    final_ = running_ ? Event::make(EventKind::kEnd, next_index_, "the end of the file")
                      : Event::make(EventKind::kError, next_index_, "replay is not running");
    final_->host_time_ns = steadyNowNs();
    event = *final_;
    return ReadStatus::kEvent;
  }
  const std::size_t scans =
      static_cast<std::size_t>(std::min<std::uint64_t>(block_scans_, rows - next_index_));
  if (!pacer_.waitFor(next_index_ + scans, timeout)) return ReadStatus::kTimeout;
  const std::size_t channels = columns_.size();
  block.channels = static_cast<std::uint32_t>(channels);
  block.scans = static_cast<std::uint32_t>(scans);
  block.first_sample_index = next_index_;
  block.device_buffer_fill = -1.0f;
  for (std::size_t s = 0; s < scans; ++s) {
    const std::size_t row = static_cast<std::size_t>(next_index_) + s;
    double* out = block.volts.data() + s * channels;
    for (std::size_t c = 0; c < channels; ++c) out[c] = (*columns_[c])[row];
  }
  next_index_ += scans;
  block.host_receive_ns = steadyNowNs();
  return ReadStatus::kBlock;
}

Status ReplaySource::stop() {
  running_ = false;
  return {};
}

void ReplaySource::close() {
  running_ = false;
  columns_.clear();
}

}  // namespace geste::acq
