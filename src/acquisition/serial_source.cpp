#include "acquisition/serial_source.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "acquisition/acquisition.h"
#include "core/model/session.h"

namespace geste::acq {
namespace {

std::string channelName(std::size_t i, std::size_t channels) {
  if (channels == kMedallionChannels.size()) return std::string(kMedallionChannels[i]);
  return "ch" + std::to_string(i);
}

}  // namespace

bool SerialSourceOptions::isValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (port.empty()) return fail("the serial source needs a port (serial:/dev/ttyACM0)");
  if (!isSupportedBaud(baud)) return fail(std::to_string(baud) + " baud is not a termios rate");
  if (!(first_frame_timeout_s > 0.0 && first_frame_timeout_s <= 60.0)) {
    return fail("the first-frame timeout must be in (0, 60] s");
  }
  return true;
}

Result<SerialSourceOptions> serialOptionsFor(
    const std::string& port, const std::vector<std::pair<std::string, std::string>>& keys) {
  SerialSourceOptions o;
  o.port = port;
  for (const auto& [key, value] : keys) {
    if (key == "baud") {
      int v = 0;
      const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size()) {
        return Error::usage("--source-option baud: expected a whole number, found '" + value + "'");
      }
      o.baud = v;
    } else if (key == "first_frame_timeout") {
      double v = 0.0;
      const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size()) {
        return Error::usage("--source-option first_frame_timeout: expected seconds, found '" +
                            value + "'");
      }
      o.first_frame_timeout_s = v;
    } else {
      return Error::usage(
          "--source-option: the serial source knows baud and first_frame_timeout, "
          "not '" +
          key + "'");
    }
  }
  std::string why;
  if (!o.isValid(&why)) return Error::usage("serial: " + why);
  return o;
}

class SerialSource::Sink final : public serial::ScanSink {
 public:
  Sink(SerialSource& s, std::int64_t now) : s_(s), now_(now) {}
  void onScan(std::uint64_t index, const double* volts) override {
    const std::size_t channels = s_.channel_map_.size();
    Item* last = s_.pending_.empty() ? nullptr : &s_.pending_.back();
    if (!last || last->is_event || last->block.scans >= s_.block_scans_ ||
        last->block.endSampleIndex() != index) {
      last = &s_.pending_.emplace_back();
      last->block.first_sample_index = index;
      last->block.channels = static_cast<std::uint32_t>(channels);
      last->block.scans = 0;
      last->block.device_buffer_fill = -1.0f;
    }
    Block& b = last->block;
    std::copy_n(volts, channels, b.volts.begin() + static_cast<std::ptrdiff_t>(b.scans * channels));
    ++b.scans;
    b.host_receive_ns = now_;
  }
  void onEvent(const Event& e) override {
    Item& item = s_.pending_.emplace_back();
    item.is_event = true;
    item.event = e;
  }

 private:
  SerialSource& s_;
  std::int64_t now_;
};

SerialSource::SerialSource(SerialSourceOptions options) : options_(std::move(options)) {
  buffer_.resize(16384);
  pending_.reserve(64);
}

SerialSource::~SerialSource() { close(); }

DeviceInfo SerialSource::device() const {
  DeviceInfo d;
  d.id = options_.port;
  d.model = "serial ADC board (Geste frames)";
  if (!format_) {
    d.description = "not opened";
    return d;
  }
  const serial::FrameHeader& h = *format_;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%u channels, %u-bit %s, Vref %.6g V, %.6g Hz, %u scans/frame, %d baud",
                static_cast<unsigned>(h.channels), static_cast<unsigned>(h.bits),
                h.bipolar() ? "bipolar" : "unipolar", h.vrefV(), h.rateHz(),
                static_cast<unsigned>(h.scans), options_.baud);
  d.description = buf;
  for (std::size_t i = 0; i < h.channels; ++i)
    d.physical_channels.push_back("ch" + std::to_string(i));
  d.ranges_V = {h.vrefV()};
  d.max_aggregate_rate_hz = h.rateHz() * h.channels;
  d.max_channels = h.channels;
  return d;
}

AcquisitionConfig SerialSource::defaultConfig() const {
  AcquisitionConfig c;
  if (!format_) return AcquisitionConfig::medallion();
  c.rate_hz = format_->rateHz();
  for (std::size_t i = 0; i < format_->channels; ++i) {
    ChannelConfig ch;
    ch.name = channelName(i, format_->channels);
    ch.physical = "ch" + std::to_string(i);
    ch.range_V = format_->vrefV();
    c.channels.push_back(ch);
  }
  return c;
}

Status SerialSource::open() {
  std::string why;
  if (!options_.isValid(&why)) return Error::usage("serial: " + why);
  close();
  auto port = SerialPort::open(options_.port, options_.baud);
  if (!port) return port.error();
  port_ = std::move(*port);
  decoder_ = serial::FrameDecoder();
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(options_.first_frame_timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    const SerialRead r = port_.read(buffer_, std::chrono::milliseconds(20));
    if (r.status == SerialReadStatus::kHangup || r.status == SerialReadStatus::kError) {
      port_.close();
      return Error::io(options_.port, r.message);
    }
    if (r.status != SerialReadStatus::kData) continue;
    decoder_.push(std::span<const std::uint8_t>(buffer_.data(), r.bytes));
    if (decoder_.next(frame_)) {
      format_ = frame_.header;
      return {};
    }
  }
  const auto stats = decoder_.stats();
  port_.close();
  char buf[120];
  std::snprintf(buf, sizeof buf, "%.3g s", options_.first_frame_timeout_s);
  return Error::io(options_.port,
                   std::string("no Geste serial frame within ") + buf + " at " +
                       std::to_string(options_.baud) + " baud (" +
                       std::to_string(stats.skipped_bytes) + " bytes of something else, " +
                       std::to_string(stats.bad_crc) +
                       " bad CRCs): is it the board's port, is its firmware sending frames, is the "
                       "baud rate right (--source-option baud=N)?");
}

Result<AppliedConfig> SerialSource::configure(const AcquisitionConfig& config) {
  if (!format_ || !port_.isOpen()) {
    return Error::usage("the serial source must be opened before configure()");
  }
  std::string why;
  if (!config.isValid(&why)) return Error::usage(why);
  if (!config.driver_options.empty()) {
    return Error::usage("the serial source takes no driver option (found '" +
                        config.driver_options.front().first + "')");
  }
  const serial::FrameHeader& h = *format_;
  if (config.rate_hz > 0.0 && std::fabs(config.rate_hz - h.rateHz()) > 1e-9 * h.rateHz()) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "the board samples at %.9g Hz (its firmware sets the rate), not %.9g Hz",
                  h.rateHz(), config.rate_hz);
    return Error::input(buf);
  }
  AppliedConfig applied;
  applied.requested = config;
  applied.rate_hz = h.rateHz();
  channel_map_.clear();
  for (std::size_t i = 0; i < config.channels.size(); ++i) {
    const ChannelConfig& c = config.channels[i];
    int k = static_cast<int>(i);
    if (!c.physical.empty()) {
      k = -1;
      if (c.physical.rfind("ch", 0) == 0) {
        const auto r =
            std::from_chars(c.physical.data() + 2, c.physical.data() + c.physical.size(), k);
        if (r.ec != std::errc() || r.ptr != c.physical.data() + c.physical.size()) k = -1;
      }
    }
    if (k < 0 || k >= h.channels) {
      return Error::input("channel '" + c.name + "': the board sends " +
                          std::to_string(h.channels) + " channels (ch0 to ch" +
                          std::to_string(h.channels - 1) + ")" +
                          (c.physical.empty() ? std::string() : ", not '" + c.physical + "'"));
    }
    if (c.terminal == TerminalConfig::kNrse || c.terminal == TerminalConfig::kDifferential) {
      return Error::input("channel '" + c.name +
                          "': the board's wiring is fixed by its hardware "
                          "(leave the terminal configuration at its default)");
    }
    channel_map_.push_back(k);
    applied.ranges_V.push_back(h.vrefV());
    if (std::fabs(c.range_V - h.vrefV()) > 1e-9) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "channel '%s': the board's range is its Vref, %.6g V (asked %.6g V)",
                    c.name.c_str(), h.vrefV(), c.range_V);
      applied.warnings.emplace_back(buf);
    }
  }
  block_scans_ = static_cast<std::size_t>(
      std::clamp<double>(std::round(applied.rate_hz * config.block_period_s), 1.0,
                         static_cast<double>(Block::maxScans(channel_map_.size()))));
  applied.block_scans = block_scans_;
  configured_ = true;
  return applied;
}

Status SerialSource::start() {
  if (!configured_) return Error::usage("the serial source must be configured before it starts");
  // Index 0 is the first frame received after start: what came before is dropped.
  port_.flushInput();
  decoder_ = serial::FrameDecoder();
  sequencer_.reset();
  reported_bad_crc_ = 0;
  pending_.clear();
  pending_head_ = 0;
  final_.reset();
  running_ = true;
  return {};
}

ReadStatus SerialSource::fail(EventKind kind, std::string message, Event& event) {
  final_ = Event::make(kind, sequencer_.nextScanIndex(), message);
  final_->host_time_ns = steadyNowNs();
  running_ = false;
  event = *final_;
  return ReadStatus::kEvent;
}

ReadStatus SerialSource::pop(Block& block, Event& event) {
  Item& item = pending_[pending_head_++];
  if (item.is_event) {
    event = item.event;
    if (isFinal(event.kind)) {
      final_ = event;
      running_ = false;
    }
    return ReadStatus::kEvent;
  }
  block.copyFrom(item.block);
  return ReadStatus::kBlock;
}

void SerialSource::decode(std::int64_t now) {
  Sink sink(*this, now);
  while (!sequencer_.failed() && decoder_.next(frame_)) {
    if (decoder_.stats().bad_crc > reported_bad_crc_) {
      const std::uint64_t n = decoder_.stats().bad_crc - reported_bad_crc_;
      reported_bad_crc_ = decoder_.stats().bad_crc;
      Event e = Event::make(EventKind::kWarning, sequencer_.nextScanIndex(),
                            std::to_string(n) +
                                " garbled serial frame(s) (bad CRC): their scans "
                                "are lost");
      e.host_time_ns = now;
      sink.onEvent(e);
    }
    sequencer_.frame(frame_, channel_map_, sink, now);
  }
}

ReadStatus SerialSource::read(Block& block, Event& event, std::chrono::milliseconds timeout) {
  if (final_) {
    event = *final_;
    return ReadStatus::kEvent;
  }
  if (!running_) return fail(EventKind::kError, "the serial source is not running", event);
  if (pending_head_ < pending_.size()) return pop(block, event);
  pending_.clear();
  pending_head_ = 0;
  const SerialRead r = port_.read(buffer_, timeout);
  if (r.status == SerialReadStatus::kHangup) {
    return fail(EventKind::kDeviceLost, options_.port + ": " + r.message + " (board unplugged?)",
                event);
  }
  if (r.status == SerialReadStatus::kError) {
    return fail(EventKind::kError, options_.port + ": " + r.message, event);
  }
  if (r.status == SerialReadStatus::kData) {
    decoder_.push(std::span<const std::uint8_t>(buffer_.data(), r.bytes));
    decode(steadyNowNs());
  }
  if (pending_.empty()) return ReadStatus::kTimeout;
  return pop(block, event);
}

Status SerialSource::stop() {
  running_ = false;
  return {};
}

void SerialSource::close() {
  running_ = false;
  configured_ = false;
  port_.close();
}

}  // namespace geste::acq
