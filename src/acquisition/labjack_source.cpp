#include "acquisition/labjack_source.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "acquisition/acquisition.h"

namespace geste::acq {
namespace {

using namespace labjack;

constexpr int kInterface = 0;
// Stream packets one USB read asks for at most: 16 x 64 bytes (1 KB, 400 samples).
constexpr std::size_t kMaxPacketsPerRead = 16;

std::string idsText(std::uint16_t product) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04x:%04x", kVendorId, product);
  return buf;
}

Result<long> parseWhole(std::string_view key, const std::string& text, long lo, long hi) {
  long v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < lo || v > hi) {
    return Error::usage("--source-option " + std::string(key) + ": expected a whole number from " +
                        std::to_string(lo) + " to " + std::to_string(hi) + ", found '" + text +
                        "'");
  }
  return v;
}

struct DriverSettings {
  std::uint8_t resolution_index = 0;
  std::uint8_t settling_factor = 0;
  std::uint8_t samples_per_packet = kMaxSamplesPerPacket;
};

Result<DriverSettings> parseDriverOptions(
    const std::vector<std::pair<std::string, std::string>>& keys) {
  DriverSettings d;
  for (const auto& [key, value] : keys) {
    if (key == "resolution_index") {
      auto v = parseWhole(key, value, 0, 8);
      if (!v) return v.error();
      d.resolution_index = static_cast<std::uint8_t>(*v);
    } else if (key == "settling_us") {
      auto v = parseWhole(key, value, 0, 2550);
      if (!v) return v.error();
      d.settling_factor = static_cast<std::uint8_t>((*v + 9) / 10);  // 10 µs steps, rounded up
    } else if (key == "samples_per_packet") {
      auto v = parseWhole(key, value, 1, kMaxSamplesPerPacket);
      if (!v) return v.error();
      d.samples_per_packet = static_cast<std::uint8_t>(*v);
    } else {
      return Error::usage(
          "--source-option: the LabJack U6 knows resolution_index, settling_us "
          "and samples_per_packet, not '" +
          key + "'");
    }
  }
  return d;
}

// "AIN3" (any case) -> 3.
int parseAin(const std::string& name) {
  if (name.size() < 4) return -1;
  std::string prefix = name.substr(0, 3);
  for (char& ch : prefix) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (prefix != "AIN") return -1;
  int v = -1;
  const auto r = std::from_chars(name.data() + 3, name.data() + name.size(), v);
  if (r.ec != std::errc() || r.ptr != name.data() + name.size()) return -1;
  return v;
}

DeviceInfo describe(const U6Identity& id, const std::string& location) {
  DeviceInfo d;
  d.id = std::to_string(id.serial_number);
  d.model = id.model();
  d.serial_number = std::to_string(id.serial_number);
  d.description = "firmware " + id.firmware() + ", hardware " + std::to_string(id.hardware_major) +
                  "." + std::to_string(id.hardware_minor) + ", USB " + idsText(kU6ProductId) +
                  " at " + location;
  for (int k = 0; k < kU6AnalogInputs; ++k)
    d.physical_channels.push_back("AIN" + std::to_string(k));
  d.ranges_V.assign(kU6RangesV.begin(), kU6RangesV.end());
  d.max_aggregate_rate_hz = kU6MaxStreamSamplesPerSecond;
  d.max_channels = kMaxStreamChannels;
  return d;
}

// Sends a command and reads its response on the command endpoints.
Result<std::vector<std::uint8_t>> exchange(UsbTransport& t, std::span<const std::uint8_t> bytes,
                                           std::size_t response_bytes, std::string_view what,
                                           std::chrono::milliseconds timeout) {
  const UsbTransfer w = t.write(kCommandOutEndpoint, bytes, timeout);
  if (w.status == kUsbErrorNoDevice) return Error::io("", "the LabJack U6 is gone (unplugged)");
  if (!w.ok() || w.transferred != bytes.size()) {
    return Error::io("", "LabJack U6: the " + std::string(what) + " command could not be sent (" +
                             std::string(usbStatusName(w.status)) + ")");
  }
  std::vector<std::uint8_t> response(response_bytes, 0);
  const UsbTransfer r = t.read(kCommandInEndpoint, response, timeout);
  if (r.status == kUsbErrorNoDevice) return Error::io("", "the LabJack U6 is gone (unplugged)");
  if (!r.ok() && r.transferred == 0) {
    return Error::io("", "LabJack U6: no response to " + std::string(what) + " (" +
                             std::string(usbStatusName(r.status)) + ")");
  }
  response.resize(r.transferred);
  return response;
}

Result<U6Identity> identify(UsbTransport& t, std::chrono::milliseconds timeout) {
  const auto command = buildConfigU6();
  auto response = exchange(t, command, kConfigU6ResponseBytes, "ConfigU6", timeout);
  if (!response) return response.error();
  return parseConfigU6Response(*response);
}

}  // namespace

bool LabJackSourceOptions::isValid(std::string* why) const {
  if (!serial.empty() && !std::all_of(serial.begin(), serial.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
      })) {
    if (why) *why = "a LabJack serial number is decimal digits (found '" + serial + "')";
    return false;
  }
  if (command_timeout.count() <= 0) {
    if (why) *why = "the command timeout must be positive";
    return false;
  }
  return true;
}

Result<LabJackSourceOptions> labjackOptionsFor(
    const std::string& argument, const std::vector<std::pair<std::string, std::string>>& keys) {
  LabJackSourceOptions o;
  o.serial = argument;
  o.driver_options = keys;
  if (auto d = parseDriverOptions(keys); !d) return d.error();
  std::string why;
  if (!o.isValid(&why)) return Error::usage("--source labjack:SERIAL: " + why);
  return o;
}

// Collects the decoder's scans into Blocks of at most block_scans_ consecutive scans and its
// events, in order, into the source's pending items.
class LabJackSource::Sink final : public StreamSink {
 public:
  Sink(LabJackSource& s, std::int64_t now) : s_(s), now_(now) {}
  void onScan(std::uint64_t index, const double* volts, float fill) override {
    const std::size_t channels = s_.gains_.size();
    Item* last = s_.pending_.empty() ? nullptr : &s_.pending_.back();
    if (!last || last->is_event || last->block.scans >= s_.block_scans_ ||
        last->block.endSampleIndex() != index) {
      last = &s_.pending_.emplace_back();
      last->block.first_sample_index = index;
      last->block.channels = static_cast<std::uint32_t>(channels);
      last->block.scans = 0;
    }
    Block& b = last->block;
    std::copy_n(volts, channels, b.volts.begin() + static_cast<std::ptrdiff_t>(b.scans * channels));
    ++b.scans;
    b.device_buffer_fill = fill;
    b.host_receive_ns = now_;
  }
  void onEvent(const Event& e) override {
    Item& item = s_.pending_.emplace_back();
    item.is_event = true;
    item.event = e;
    if (item.event.host_time_ns == 0) item.event.host_time_ns = now_;
  }

 private:
  LabJackSource& s_;
  std::int64_t now_;
};

LabJackSource::LabJackSource(std::shared_ptr<UsbBus> bus, LabJackSourceOptions options)
    : bus_(std::move(bus)), options_(std::move(options)) {
  pending_.reserve(4 * kMaxPacketsPerRead);
}

LabJackSource::~LabJackSource() { close(); }

DeviceInfo LabJackSource::device() const {
  if (identity_) return describe(*identity_, location_);
  DeviceInfo d;
  d.id = options_.serial;
  d.model = "LabJack U6";
  d.serial_number = options_.serial;
  d.description = "not opened";
  return d;
}

AcquisitionConfig LabJackSource::defaultConfig() const {
  AcquisitionConfig config = AcquisitionConfig::medallion();
  config.driver_options = options_.driver_options;
  return config;
}

Result<std::vector<DeviceInfo>> LabJackSource::listDevices(UsbBus& bus) {
  auto refs = bus.devices(kVendorId, kU6ProductId);
  if (!refs) return refs.error();
  std::vector<DeviceInfo> devices;
  for (const UsbDeviceRef& ref : *refs) {
    auto t = bus.open(ref, kInterface, kLabJackUdevHint);
    if (!t) {
      DeviceInfo d;
      d.id = "?";
      d.model = "LabJack U6";
      d.description = "at " + ref.location + ", cannot be opened: " + t.error().message;
      devices.push_back(d);
      continue;
    }
    auto id = identify(**t, std::chrono::milliseconds(500));
    if (id) devices.push_back(describe(*id, ref.location));
  }
  return devices;
}

Result<std::vector<std::uint8_t>> LabJackSource::command(std::span<const std::uint8_t> bytes,
                                                         std::size_t response_bytes,
                                                         std::string_view what) {
  assert(transport_);
  return exchange(*transport_, bytes, response_bytes, what, options_.command_timeout);
}

void LabJackSource::drainStream() {
  // A stream stopped (by us or by another program) may leave packets in the endpoint; they
  // must not be taken for the next stream's first packets.
  std::array<std::uint8_t, kMaxPacketsPerRead * kUsbPacketBytes> scratch{};
  for (int i = 0; i < 64; ++i) {
    const UsbTransfer r =
        transport_->read(kStreamInEndpoint, scratch, std::chrono::milliseconds(10));
    if (r.transferred == 0) break;
  }
}

Status LabJackSource::open() {
  std::string why;
  if (!options_.isValid(&why)) return Error::usage("labjack: " + why);
  close();
  auto refs = bus_->devices(kVendorId, kU6ProductId);
  if (!refs) return refs.error();
  if (refs->empty()) {
    auto u3 = bus_->devices(kVendorId, kU3ProductId);
    if (u3 && !u3->empty()) {
      return Error::input("a LabJack U3 is connected (USB " + idsText(kU3ProductId) +
                          "), but its inputs (0-2.44 V, ±10 V on AIN0-AIN3 of a U3-HV only) cannot "
                          "take the medallion's seven ±10 V channels: use a LabJack U6");
    }
    return Error::input("no LabJack U6 found (USB " + idsText(kU6ProductId) +
                        "): is it plugged in and the udev rule installed?");
  }
  std::vector<std::string> seen;
  std::optional<Error> open_error;
  for (const UsbDeviceRef& ref : *refs) {
    auto t = bus_->open(ref, kInterface, kLabJackUdevHint);
    if (!t) {
      open_error = t.error();
      continue;
    }
    auto id = identify(**t, options_.command_timeout);
    if (!id) {
      open_error = id.error();
      continue;
    }
    if (!options_.serial.empty() && std::to_string(id->serial_number) != options_.serial) {
      seen.push_back(std::to_string(id->serial_number));
      continue;
    }
    transport_ = std::move(*t);
    identity_ = *id;
    location_ = ref.location;
    break;
  }
  if (!transport_) {
    if (open_error && seen.empty()) return *open_error;
    std::string list;
    for (const std::string& s : seen) list += (list.empty() ? "" : ", ") + s;
    return Error::input("no LabJack U6 with serial number " + options_.serial + " (found: " +
                        (list.empty() ? std::string("none that answered") : list) + ")");
  }
  // The calibration constants of this very device, from its flash.
  std::array<std::array<std::uint8_t, kCalBlockBytes>, 4> blocks{};
  for (std::uint8_t b = 0; b < 4; ++b) {
    const auto read_cal = buildReadCal(b);
    auto response = command(read_cal, kReadMemResponseBytes, "ReadCal");
    if (!response) return response.error();
    auto data = parseReadCalResponse(*response, b);
    if (!data) return data.error();
    blocks[b] = *data;
  }
  auto calibration = U6Calibration::fromBlocks(blocks);
  if (!calibration) return calibration.error();
  calibration_ = *calibration;
  // A stream left running (a crashed program) is stopped; "not running" is the usual answer.
  const auto stop = buildStreamStop();
  auto response = command(stop, kStreamStartStopResponseBytes, "StreamStop");
  if (!response) return response.error();
  drainStream();
  return {};
}

Result<AppliedConfig> LabJackSource::configure(const AcquisitionConfig& config) {
  if (!transport_) return Error::usage("the LabJack source must be opened before configure()");
  std::string why;
  if (!config.isValid(&why)) return Error::usage(why);
  auto driver = parseDriverOptions(config.driver_options);
  if (!driver) return driver.error();
  if (config.channels.size() > static_cast<std::size_t>(kMaxStreamChannels)) {
    return Error::input("a U6 stream scans at most 25 channels (asked " +
                        std::to_string(config.channels.size()) + ")");
  }
  StreamSettings s;
  s.resolution_index = driver->resolution_index;
  s.settling_factor = driver->settling_factor;
  s.samples_per_packet = driver->samples_per_packet;
  AppliedConfig applied;
  applied.requested = config;
  gains_.clear();
  for (std::size_t i = 0; i < config.channels.size(); ++i) {
    const ChannelConfig& c = config.channels[i];
    const int ain = c.physical.empty() ? static_cast<int>(i) : parseAin(c.physical);
    if (ain < 0 || ain >= kU6AnalogInputs) {
      return Error::input("channel '" + c.name + "': the U6's inputs are AIN0 to AIN13" +
                          (c.physical.empty() ? std::string(" (14 channels at most)")
                                              : ", not '" + c.physical + "'"));
    }
    const int gain = gainIndexForRange(c.range_V);
    if (gain < 0) {
      return Error::input("channel '" + c.name + "': the U6's largest range is ±10 V (asked ±" +
                          std::to_string(c.range_V) + " V)");
    }
    StreamChannel ch;
    ch.number = static_cast<std::uint8_t>(ain);
    ch.gain_index = static_cast<std::uint8_t>(gain);
    if (c.terminal == TerminalConfig::kNrse) {
      return Error::input("channel '" + c.name +
                          "': the U6 has no NRSE mode (single-ended inputs "
                          "are referred to GND: use RSE, or differential)");
    }
    if (c.terminal == TerminalConfig::kDifferential) {
      if (ain % 2 != 0 || ain + 1 >= kU6AnalogInputs) {
        return Error::input("channel '" + c.name +
                            "': a U6 differential input is an even AIN "
                            "against the next one (AIN0-AIN1 ... AIN12-AIN13), not AIN" +
                            std::to_string(ain));
      }
      ch.differential = true;
    }
    s.channels.push_back(ch);
    gains_.push_back(gain);
    applied.ranges_V.push_back(kU6RangesV[static_cast<std::size_t>(gain)]);
    if (kU6RangesV[static_cast<std::size_t>(gain)] != c.range_V) {
      applied.warnings.push_back("channel '" + c.name + "': range ±" + std::to_string(c.range_V) +
                                 " V set to ±" +
                                 std::to_string(kU6RangesV[static_cast<std::size_t>(gain)]) + " V");
    }
  }
  const double requested_rate = config.rate_hz > 0.0 ? config.rate_hz : 200.0;
  auto clock = chooseScanClock(requested_rate);
  if (!clock) return clock.error();
  s.clock = *clock;
  applied.rate_hz = clock->rateHz();
  if (std::fabs(applied.rate_hz - requested_rate) > 1e-9 * requested_rate) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "rate %.6g Hz set to %.9g Hz (the U6's scan clock: %s MHz%s / %u)",
                  requested_rate, applied.rate_hz, clock->clock_48mhz ? "48" : "4",
                  clock->divide_by_256 ? " / 256" : "", static_cast<unsigned>(clock->interval));
    applied.warnings.emplace_back(buf);
  }
  const double aggregate = applied.rate_hz * static_cast<double>(config.channels.size());
  if (aggregate > kU6MaxStreamSamplesPerSecond) {
    applied.warnings.push_back(
        std::to_string(static_cast<long>(aggregate)) +
        " samples/s is above the U6's 50 000 samples/s stream limit: expect scan overlaps or "
        "auto-recovery");
  }
  if (!s.isValid(&why)) return Error::input("LabJack U6: " + why);
  const std::vector<std::uint8_t> packet = buildStreamConfig(s);
  auto response = command(packet, kStreamConfigResponseBytes, "StreamConfig");
  if (!response) return response.error();
  if (Status ok = parseStreamConfigResponse(*response); !ok) return ok.error();
  settings_ = s;
  const std::size_t channels = config.channels.size();
  block_scans_ = static_cast<std::size_t>(
      std::clamp<double>(std::round(applied.rate_hz * config.block_period_s), 1.0,
                         static_cast<double>(Block::maxScans(channels))));
  // Several 64-byte packets per read only when they are 64 bytes (25 samples): a read asks for
  // about a block period of samples.
  const double samples_per_block =
      applied.rate_hz * static_cast<double>(channels) * config.block_period_s;
  packets_per_read_ =
      s.samples_per_packet == kMaxSamplesPerPacket
          ? static_cast<std::size_t>(std::clamp<double>(
                std::round(samples_per_block / kMaxSamplesPerPacket), 1.0, kMaxPacketsPerRead))
          : 1;
  buffer_.assign(packets_per_read_ * streamPacketBytes(s.samples_per_packet), 0);
  applied.block_scans = block_scans_;
  return applied;
}

Status LabJackSource::start() {
  if (!settings_) return Error::usage("the LabJack source must be configured before it starts");
  const auto start = buildStreamStart();
  auto response = command(start, kStreamStartStopResponseBytes, "StreamStart");
  if (!response) return response.error();
  auto code = parseStreamStartResponse(*response);
  if (!code) return code.error();
  if (*code != 0) {
    return Error::io("", "LabJack U6: StreamStart failed with " + errorcodeName(*code));
  }
  decoder_.emplace(gains_, settings_->samples_per_packet, calibration_);
  pending_.clear();
  pending_head_ = 0;
  final_.reset();
  running_ = true;
  return {};
}

ReadStatus LabJackSource::fail(EventKind kind, std::string message, Event& event,
                               std::int32_t code) {
  final_ = Event::make(kind, decoder_ ? decoder_->nextScanIndex() : 0, message, 0, code);
  final_->host_time_ns = steadyNowNs();
  running_ = false;
  event = *final_;
  return ReadStatus::kEvent;
}

ReadStatus LabJackSource::pop(Block& block, Event& event) {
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

ReadStatus LabJackSource::read(Block& block, Event& event, std::chrono::milliseconds timeout) {
  if (final_) {
    event = *final_;
    return ReadStatus::kEvent;
  }
  if (!running_ || !transport_ || !decoder_) {
    return fail(EventKind::kError, "the LabJack source is not running", event);
  }
  if (pending_head_ < pending_.size()) return pop(block, event);
  pending_.clear();
  pending_head_ = 0;
  const std::string who = "the LabJack U6 #" + std::to_string(identity_->serial_number);
  if (transport_->departed()) {
    return fail(EventKind::kDeviceLost, who + " was unplugged (USB hot-plug)", event,
                kUsbErrorNoDevice);
  }
  const UsbTransfer t = transport_->read(kStreamInEndpoint, buffer_, timeout);
  if (t.status == kUsbErrorNoDevice) {
    return fail(EventKind::kDeviceLost, who + " was unplugged (LIBUSB_ERROR_NO_DEVICE)", event,
                kUsbErrorNoDevice);
  }
  if (!t.ok() && t.status != kUsbErrorTimeout) {
    return fail(EventKind::kError,
                who + ": the stream read failed (" + std::string(usbStatusName(t.status)) + ")",
                event, t.status);
  }
  if (t.transferred > 0) {
    Sink sink(*this, steadyNowNs());
    decoder_->feed(std::span<const std::uint8_t>(buffer_.data(), t.transferred), sink,
                   steadyNowNs());
  }
  if (pending_.empty()) return ReadStatus::kTimeout;
  return pop(block, event);
}

Status LabJackSource::stop() {
  if (!transport_) return {};
  const bool was_running = running_ || decoder_.has_value();
  running_ = false;
  if (!was_running || (final_ && final_->kind == EventKind::kDeviceLost)) return {};
  const auto stop = buildStreamStop();
  auto response = command(stop, kStreamStartStopResponseBytes, "StreamStop");
  if (!response) return response.error();
  auto code = parseStreamStopResponse(*response);
  if (!code) return code.error();
  drainStream();
  if (*code != 0 && *code != kErrorStreamNotRunning) {
    return Error::io("", "LabJack U6: StreamStop failed with " + errorcodeName(*code));
  }
  return {};
}

void LabJackSource::close() {
  if (transport_ && running_) (void)stop();
  running_ = false;
  transport_.reset();
  settings_.reset();
}

}  // namespace geste::acq
