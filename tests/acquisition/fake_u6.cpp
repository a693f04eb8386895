#include "fake_u6.h"

#include <time.h>

#include <algorithm>
#include <thread>

namespace geste::acq::testing {

using namespace labjack;

namespace {
double threadCpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

labjack::U6Calibration realisticU6Calibration() {
  // A U6's constants differ from the nominal ones by a fraction of a percent (slopes) and tens
  // of counts (center); these are such a unit's, within what U6Calibration::isValid accepts.
  U6Calibration c = U6Calibration::nominal();
  const std::array<double, 4> slope_error = {1.00137, 0.99912, 1.00051, 0.99876};
  const std::array<double, 4> center = {33401.25, 33498.5, 33587.75, 33623.0};
  for (std::size_t g = 0; g < 4; ++g) {
    c.positive_slope_V[g] *= slope_error[g];
    c.negative_slope_V[g] *= slope_error[g] * 1.00021;
    c.center_counts[g] = center[g];
  }
  // What the flash can hold exactly (32.32 fixed point).
  const auto blocks = c.toBlocks();
  return *U6Calibration::fromBlocks(blocks);
}

FakeU6::FakeU6(FakeU6Options options) : options_(std::move(options)) {
  flash_ = options_.calibration.toBlocks();
}

std::vector<std::uint8_t> FakeU6::respond(std::span<const std::uint8_t> c) {
  const std::vector<std::uint8_t> checksum_error = {0xB8, 0xB8};
  if (c.size() == 2) {  // StreamStart / StreamStop: a normal command, Checksum8 only
    if (normalChecksum8(c) != c[0]) return checksum_error;
    if (c[1] == 0xA8) {
      std::uint8_t e = 0;
      if (!settings_)
        e = kErrorStreamConfigInvalid;
      else if (streaming_)
        e = kErrorStreamIsActive;
      if (e == 0) {
        streaming_ = true;
        ++stream_starts_;
        started_ = std::chrono::steady_clock::now();
        packets_made_ = 0;
        counter_ = 0;
        next_scan_ = 0;
        fifo_.clear();
        scans_.clear();
        scan_slot_.clear();
        lost_packets_.clear();
        reads_ = 0;
        sim::ScenarioOptions o;
        o.seed = options_.seed;
        o.rate_hz = settings_->clock.rateHz();
        o.record_truth_samples = false;
        signal_.emplace(*sim::SampleStream::create(o));
      }
      const auto r = buildStreamStartResponse(e);
      return {r.begin(), r.end()};
    }
    if (c[1] == 0xB0) {
      const std::uint8_t e = streaming_ ? 0 : kErrorStreamNotRunning;
      streaming_ = false;
      const auto r = buildStreamStopResponse(e);
      return {r.begin(), r.end()};
    }
    return checksum_error;
  }
  if (c.size() < 6 || extendedChecksum8(c) != c[0] ||
      extendedChecksum16(c) != static_cast<std::uint16_t>(c[4] | (c[5] << 8))) {
    return checksum_error;
  }
  if (c[3] == 0x08 && c.size() == kConfigU6CommandBytes) {
    const auto r = buildConfigU6Response(options_.identity);
    return {r.begin(), r.end()};
  }
  if (c[3] == 0x2D && c.size() == kReadMemCommandBytes) {
    const std::uint8_t block = c[7];
    if (block >= flash_.size()) {
      // Blocks 4..9 exist on a real U6; this model only keeps the analog-input ones.
      const auto r = buildReadCalResponse(block, {}, 26 /* INVALID_BLOCK */);
      return {r.begin(), r.end()};
    }
    const auto r = buildReadCalResponse(block, flash_[block]);
    return {r.begin(), r.end()};
  }
  if (c[3] == 0x11) {
    std::uint8_t e = 0;
    if (streaming_) {
      e = kErrorStreamIsActive;
    } else {
      auto s = parseStreamConfigCommand(c);
      if (!s) {
        e = kErrorStreamConfigInvalid;
      } else {
        settings_ = *s;
      }
    }
    const auto r = buildStreamConfigResponse(e);
    return {r.begin(), r.end()};
  }
  return checksum_error;
}

UsbTransfer FakeU6::write(std::uint8_t endpoint, std::span<const std::uint8_t> data) {
  if (unplugged_) return {kUsbErrorNoDevice, 0};
  if (endpoint != kCommandOutEndpoint) return {kUsbErrorPipe, 0};
  commands.emplace_back(data.begin(), data.end());
  response_ = respond(data);
  return {kUsbOk, data.size()};
}

void FakeU6::pushScan() {
  const std::size_t n = settings_->channels.size();
  std::array<double, 7> volts{};
  signal_->next(volts);
  FakeScan scan;
  scan.index = next_scan_++;
  scan.counts.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const StreamChannel& ch = settings_->channels[c];
    const double v = ch.number < 7 ? volts[ch.number] : 0.0;
    scan.counts[c] = options_.calibration.counts(v, ch.gain_index);
    fifo_.emplace_back(scan.counts[c], scan.index);
  }
  if (options_.record_truth) {
    scan_slot_[scan.index] = scans_.size();
    scans_.push_back(std::move(scan));
  }
}

void FakeU6::makePacket(std::vector<std::uint8_t>& out) {
  const std::size_t spp = settings_->samples_per_packet;
  const std::size_t n = settings_->channels.size();
  const std::uint64_t number = packets_made_++;
  StreamPacket p;
  p.samples = static_cast<std::uint8_t>(spp);
  p.packet_counter = counter_++;
  if (faults.auto_recovery) {
    const auto& r = *faults.auto_recovery;
    if (number >= r.first_packet && number < r.first_packet + r.active_packets) {
      p.errorcode = kErrorStreamAutoRecoverActive;
    } else if (number == r.first_packet + r.active_packets) {
      // The buffer has emptied: a dummy scan of 0xFFFF, then new scans, the discarded ones
      // (the dummy's slot included) skipped in the device's scan sequence.
      p.errorcode = kErrorStreamAutoRecoverReport;
      p.timestamp = r.discarded_scans;
      FakeScan dummy;
      dummy.index = next_scan_;
      dummy.dummy = true;
      dummy.counts.assign(n, 0xFFFF);
      for (std::size_t c = 0; c < n; ++c) fifo_.emplace_back(0xFFFF, dummy.index);
      if (options_.record_truth) {
        scan_slot_[dummy.index] = scans_.size();
        scans_.push_back(dummy);
      }
      std::array<double, 7> skipped{};
      for (std::uint32_t k = 0; k < r.discarded_scans; ++k) signal_->next(skipped);
      next_scan_ += r.discarded_scans;
    }
  }
  if (auto it = faults.errorcodes.find(number); it != faults.errorcodes.end()) {
    p.errorcode = it->second;
  }
  while (fifo_.size() < spp) pushScan();
  for (std::size_t i = 0; i < spp; ++i) {
    const auto [count, scan] = fifo_.front();
    fifo_.pop_front();
    p.raw[i] = count;
    if (options_.record_truth) {
      FakeScan& s = scans_[scan_slot_.at(scan)];
      if (s.first_packet == kNoPacket) s.first_packet = number;
      s.last_packet = number;
      ++s.samples_sent;
    }
  }
  p.backlog = 0;
  if (faults.dropped_packets.count(number)) {
    lost_packets_.insert(number);
    return;  // made and counted, never sent
  }
  const std::size_t at = out.size();
  out.resize(at + streamPacketBytes(spp));
  buildStreamPacket(p, std::span<std::uint8_t>(out).subspan(at));
  if (faults.corrupt_packets.count(number)) {
    out[at + 4] ^= 0x5A;  // Checksum16's low byte
    lost_packets_.insert(number);
  }
}

std::size_t FakeU6::packetsDue() const {
  if (!options_.paced) return SIZE_MAX;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const double samples =
      elapsed * settings_->clock.rateHz() * static_cast<double>(settings_->channels.size());
  const auto due = static_cast<std::uint64_t>(samples / settings_->samples_per_packet);
  return due > packets_made_ ? static_cast<std::size_t>(due - packets_made_) : 0;
}

UsbTransfer FakeU6::read(std::uint8_t endpoint, std::span<std::uint8_t> data,
                         std::chrono::milliseconds timeout) {
  if (unplugged_) return {kUsbErrorNoDevice, 0};
  if (endpoint == kCommandInEndpoint) {
    if (response_.empty()) {
      std::this_thread::sleep_for(std::min(timeout, std::chrono::milliseconds(2)));
      return {kUsbErrorTimeout, 0};
    }
    const std::size_t n = std::min(data.size(), response_.size());
    std::copy_n(response_.begin(), n, data.begin());
    const bool overflow = response_.size() > data.size();
    response_.clear();
    return {overflow ? kUsbErrorOverflow : kUsbOk, n};
  }
  if (endpoint != kStreamInEndpoint) return {kUsbErrorPipe, 0};
  if (!streaming_) {
    std::this_thread::sleep_for(std::min(timeout, std::chrono::milliseconds(1)));
    return {kUsbErrorTimeout, 0};
  }
  const std::size_t size = streamPacketBytes(settings_->samples_per_packet);
  const std::size_t wanted = std::max<std::size_t>(1, data.size() / size);
  std::size_t due = packetsDue();
  if (due < wanted && options_.paced) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (due < wanted && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      due = packetsDue();
    }
  }
  const std::size_t count = std::min(wanted, due);
  const double cpu_before = threadCpuNow();
  std::vector<std::uint8_t> out;
  out.reserve(count * size);
  const std::uint64_t read_number = reads_++;
  bool unplug = false;
  for (std::size_t k = 0; k < count; ++k) {
    if (faults.unplug_at_packet && packets_made_ >= *faults.unplug_at_packet) {
      unplug = true;
      break;
    }
    makePacket(out);
  }
  if (unplug && out.empty()) {
    unplugged_ = true;
    streaming_ = false;
    return {kUsbErrorNoDevice, 0};
  }
  if (faults.short_read_at && *faults.short_read_at == read_number && out.size() >= size) {
    // The transfer ends 30 bytes into its last packet: that packet is lost.
    out.resize(out.size() - size + 30);
    lost_packets_.insert(packets_made_ - 1);
  }
  const std::size_t n = std::min(out.size(), data.size());
  std::copy_n(out.begin(), n, data.begin());
  model_cpu_s_ += threadCpuNow() - cpu_before;
  if (unplug) {
    unplugged_ = true;
    streaming_ = false;
  }
  return {n == data.size() ? kUsbOk : kUsbErrorTimeout, n};
}

// ---------------------------------------------------------------------------------------------

namespace {

class FakeTransport final : public UsbTransport {
 public:
  explicit FakeTransport(std::shared_ptr<FakeU6> device) : device_(std::move(device)) {}
  UsbTransfer write(std::uint8_t endpoint, std::span<const std::uint8_t> data,
                    std::chrono::milliseconds) override {
    return device_->write(endpoint, data);
  }
  UsbTransfer read(std::uint8_t endpoint, std::span<std::uint8_t> data,
                   std::chrono::milliseconds timeout) override {
    return device_->read(endpoint, data, timeout);
  }
  std::string location() const override { return "bus 1 port 4 (fake)"; }

 private:
  std::shared_ptr<FakeU6> device_;
};

}  // namespace

Result<std::vector<UsbDeviceRef>> FakeUsbBus::devices(std::uint16_t vendor_id,
                                                      std::uint16_t product_id) {
  std::vector<UsbDeviceRef> refs;
  if (vendor_id != kVendorId) return refs;
  const std::size_t n = product_id == kU6ProductId   ? u6.size()
                        : product_id == kU3ProductId ? static_cast<std::size_t>(u3_count)
                                                     : 0;
  for (std::size_t i = 0; i < n; ++i) {
    UsbDeviceRef r;
    r.vendor_id = vendor_id;
    r.product_id = product_id;
    r.bus = 1;
    r.address = static_cast<std::uint8_t>(product_id == kU6ProductId ? 10 + i : 40 + i);
    r.location = "bus 1 port " + std::to_string(4 + i);
    if (product_id == kU6ProductId && u6[i]->unplugged()) continue;
    refs.push_back(r);
  }
  return refs;
}

Result<std::unique_ptr<UsbTransport>> FakeUsbBus::open(const UsbDeviceRef& ref, int,
                                                       std::string_view permission_hint) {
  if (deny_access) {
    return Error::io("", "permission denied on USB 0cd5:0006 at " + ref.location + ": " +
                             std::string(permission_hint));
  }
  if (ref.product_id != kU6ProductId || ref.address < 10 ||
      static_cast<std::size_t>(ref.address - 10) >= u6.size()) {
    return Error::io("", "no such fake device");
  }
  return std::unique_ptr<UsbTransport>(
      std::make_unique<FakeTransport>(u6[static_cast<std::size_t>(ref.address - 10)]));
}

}  // namespace geste::acq::testing
