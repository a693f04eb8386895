#include "acquisition/labjack_protocol.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace geste::acq::labjack {
namespace {

std::uint8_t foldChecksum8(unsigned sum) {
  // The User's Guide: the sum's quotient and remainder by 256 added, twice.
  sum = (sum & 0xFF) + (sum >> 8);
  sum = (sum & 0xFF) + (sum >> 8);
  return static_cast<std::uint8_t>(sum);
}

std::uint16_t le16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
void putLe16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFF);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void putLe32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF);
}

// Checks an extended response: length, checksums, the three command bytes.
CheckResult checkExtended(std::span<const std::uint8_t> r, std::size_t size, std::uint8_t words,
                          std::uint8_t command) {
  if (r.size() >= 2 && r[0] == 0xB8 && r[1] == 0xB8) return CheckResult::kDeviceChecksumError;
  if (r.size() < size) return CheckResult::kTooShort;
  const auto packet = r.first(size);
  if (extendedChecksum8(packet) != packet[0]) return CheckResult::kBadChecksum8;
  if (extendedChecksum16(packet) != le16(&packet[4])) return CheckResult::kBadChecksum16;
  if (packet[1] != 0xF8 || packet[2] != words || packet[3] != command) {
    return CheckResult::kBadHeader;
  }
  return CheckResult::kOk;
}

Error responseError(std::string_view what, CheckResult r) {
  return Error::io("", "LabJack U6: the " + std::string(what) +
                           " response was rejected: " + std::string(checkResultText(r)));
}

Error errorcodeError(std::string_view what, std::uint8_t code) {
  return Error::io("", "LabJack U6: " + std::string(what) + " failed with " + errorcodeName(code));
}

Result<std::uint8_t> parseStartStop(std::span<const std::uint8_t> r, std::uint8_t expected,
                                    std::string_view what) {
  if (r.size() >= 2 && r[0] == 0xB8 && r[1] == 0xB8) {
    return responseError(what, CheckResult::kDeviceChecksumError);
  }
  if (r.size() < kStreamStartStopResponseBytes) return responseError(what, CheckResult::kTooShort);
  const auto packet = r.first(kStreamStartStopResponseBytes);
  if (normalChecksum8(packet) != packet[0]) return responseError(what, CheckResult::kBadChecksum8);
  if (packet[1] != expected || packet[3] != 0x00)
    return responseError(what, CheckResult::kBadHeader);
  return packet[2];
}

std::array<std::uint8_t, kStreamStartStopResponseBytes> startStopResponse(std::uint8_t command,
                                                                          std::uint8_t e) {
  std::array<std::uint8_t, kStreamStartStopResponseBytes> r{0, command, e, 0};
  sealNormal(r);
  return r;
}

}  // namespace

std::uint8_t normalChecksum8(std::span<const std::uint8_t> packet) {
  unsigned sum = 0;
  for (std::size_t i = 1; i < packet.size(); ++i) sum += packet[i];
  return foldChecksum8(sum);
}

std::uint8_t extendedChecksum8(std::span<const std::uint8_t> packet) {
  unsigned sum = 0;
  for (std::size_t i = 1; i < 6 && i < packet.size(); ++i) sum += packet[i];
  return foldChecksum8(sum);
}

std::uint16_t extendedChecksum16(std::span<const std::uint8_t> packet) {
  unsigned sum = 0;
  for (std::size_t i = 6; i < packet.size(); ++i) sum += packet[i];
  return static_cast<std::uint16_t>(sum & 0xFFFF);
}

void sealExtended(std::span<std::uint8_t> packet) {
  assert(packet.size() >= 6);
  putLe16(&packet[4], extendedChecksum16(packet));
  packet[0] = extendedChecksum8(packet);
}

void sealNormal(std::span<std::uint8_t> packet) {
  assert(!packet.empty());
  packet[0] = normalChecksum8(packet);
}

std::string_view checkResultText(CheckResult result) {
  switch (result) {
    case CheckResult::kOk:
      return "ok";
    case CheckResult::kTooShort:
      return "too short (a short USB read)";
    case CheckResult::kBadChecksum8:
      return "bad Checksum8";
    case CheckResult::kBadChecksum16:
      return "bad Checksum16";
    case CheckResult::kBadHeader:
      return "unexpected command bytes";
    case CheckResult::kDeviceChecksumError:
      return "the device reported a bad checksum in the command (0xB8 0xB8)";
  }
  return "unknown";
}

std::string errorcodeName(std::uint8_t code) {
  const char* name = nullptr;
  switch (code) {
    case 48:
      name = "STREAM_IS_ACTIVE";
      break;
    case 49:
      name = "STREAM_TABLE_INVALID";
      break;
    case 50:
      name = "STREAM_CONFIG_INVALID";
      break;
    case 52:
      name = "STREAM_NOT_RUNNING";
      break;
    case 54:
      name = "STREAM_ADC0_BUFFER_OVERFLOW";
      break;
    case 55:
      name = "STREAM_SCAN_OVERLAP";
      break;
    case 56:
      name = "STREAM_SAMPLE_NUM_INVALID";
      break;
    case 57:
      name = "STREAM_BIPOLAR_GAIN_INVALID";
      break;
    case 58:
      name = "STREAM_SCAN_RATE_INVALID";
      break;
    case 59:
      name = "STREAM_AUTORECOVER_ACTIVE";
      break;
    case 60:
      name = "STREAM_AUTORECOVER_REPORT";
      break;
    case 63:
      name = "STREAM_AUTORECOVER_OVERFLOW";
      break;
    default:
      break;
  }
  return name ? std::string(name) + " (" + std::to_string(code) + ")"
              : "errorcode " + std::to_string(code);
}

// ---------------------------------------------------------------------------------------------

std::string U6Identity::firmware() const {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%u.%02u", firmware_major, firmware_minor);
  return buf;
}

std::array<std::uint8_t, kConfigU6CommandBytes> buildConfigU6() {
  std::array<std::uint8_t, kConfigU6CommandBytes> c{};
  c[1] = 0xF8;
  c[2] = 0x0A;  // data words: (26 - 6) / 2
  c[3] = 0x08;
  // WriteMask (byte 6) 0: read only.
  sealExtended(c);
  return c;
}

Result<U6Identity> parseConfigU6Response(std::span<const std::uint8_t> r) {
  if (CheckResult c = checkExtended(r, kConfigU6ResponseBytes, 0x10, 0x08); c != CheckResult::kOk) {
    return responseError("ConfigU6", c);
  }
  if (r[6] != 0) return errorcodeError("ConfigU6", r[6]);
  U6Identity id;
  id.firmware_minor = r[9];
  id.firmware_major = r[10];
  id.bootloader_minor = r[11];
  id.bootloader_major = r[12];
  id.hardware_minor = r[13];
  id.hardware_major = r[14];
  id.serial_number = le32(&r[15]);
  id.product_id = le16(&r[19]);
  id.local_id = r[21];
  id.version_info = r[37];
  return id;
}

std::array<std::uint8_t, kConfigU6ResponseBytes> buildConfigU6Response(const U6Identity& id,
                                                                       std::uint8_t errorcode) {
  std::array<std::uint8_t, kConfigU6ResponseBytes> r{};
  r[1] = 0xF8;
  r[2] = 0x10;
  r[3] = 0x08;
  r[6] = errorcode;
  r[9] = id.firmware_minor;
  r[10] = id.firmware_major;
  r[11] = id.bootloader_minor;
  r[12] = id.bootloader_major;
  r[13] = id.hardware_minor;
  r[14] = id.hardware_major;
  putLe32(&r[15], id.serial_number);
  putLe16(&r[19], id.product_id);
  r[21] = id.local_id;
  r[37] = id.version_info;
  sealExtended(r);
  return r;
}

// ---------------------------------------------------------------------------------------------

std::array<std::uint8_t, kReadMemCommandBytes> buildReadCal(std::uint8_t block) {
  std::array<std::uint8_t, kReadMemCommandBytes> c{};
  c[1] = 0xF8;
  c[2] = 0x01;
  c[3] = 0x2D;
  c[6] = 0x00;
  c[7] = block;
  sealExtended(c);
  return c;
}

Result<std::array<std::uint8_t, kCalBlockBytes>> parseReadCalResponse(
    std::span<const std::uint8_t> r, std::uint8_t block) {
  if (CheckResult c = checkExtended(r, kReadMemResponseBytes, 0x11, 0x2D); c != CheckResult::kOk) {
    return responseError("ReadCal (block " + std::to_string(block) + ")", c);
  }
  if (r[6] != 0) return errorcodeError("ReadCal (block " + std::to_string(block) + ")", r[6]);
  std::array<std::uint8_t, kCalBlockBytes> data{};
  std::copy_n(r.begin() + 8, kCalBlockBytes, data.begin());
  return data;
}

std::array<std::uint8_t, kReadMemResponseBytes> buildReadCalResponse(
    std::uint8_t, const std::array<std::uint8_t, kCalBlockBytes>& data, std::uint8_t errorcode) {
  std::array<std::uint8_t, kReadMemResponseBytes> r{};
  r[1] = 0xF8;
  r[2] = 0x11;
  r[3] = 0x2D;
  r[6] = errorcode;
  r[7] = 0x00;
  std::copy(data.begin(), data.end(), r.begin() + 8);
  sealExtended(r);
  return r;
}

double fixedPointToDouble(std::span<const std::uint8_t, 8> b) {
  const std::uint32_t fraction = le32(&b[0]);
  const auto whole = static_cast<std::int32_t>(le32(&b[4]));
  return static_cast<double>(whole) + static_cast<double>(fraction) / 4294967296.0;
}

std::array<std::uint8_t, 8> doubleToFixedPoint(double value) {
  assert(std::isfinite(value) && std::fabs(value) < 2147483648.0);
  const double whole = std::floor(value);
  const double fraction = std::floor((value - whole) * 4294967296.0);
  std::array<std::uint8_t, 8> b{};
  putLe32(&b[0], static_cast<std::uint32_t>(fraction));
  putLe32(&b[4], static_cast<std::uint32_t>(static_cast<std::int32_t>(whole)));
  return b;
}

int gainIndexForRange(double range_V) {
  int best = -1;
  for (std::size_t g = 0; g < kU6RangesV.size(); ++g) {
    if (kU6RangesV[g] >= range_V * (1.0 - 1e-12)) best = static_cast<int>(g);
  }
  return best;
}

U6Calibration U6Calibration::nominal() {
  U6Calibration c;
  c.positive_slope_V = {3.1580578e-4, 3.1580578e-5, 3.1580578e-6, 3.1580578e-7};
  c.offset_V = {-10.5869565220, -1.05869565220, -0.105869565220, -0.0105869565220};
  c.negative_slope_V = {-3.158058e-4, -3.158058e-5, -3.158058e-6, -3.158058e-7};
  c.center_counts = {33523.0, 33523.0, 33523.0, 33523.0};
  return c;
}

Result<U6Calibration> U6Calibration::fromBlocks(
    std::span<const std::array<std::uint8_t, kCalBlockBytes>> blocks) {
  if (blocks.size() < 4) {
    return Error::input("LabJack U6: the calibration needs blocks 0 to 3 of its memory");
  }
  auto constant = [&](std::size_t k) {
    const auto& block = blocks[k / 4];
    return fixedPointToDouble(std::span<const std::uint8_t, 8>(block.data() + 8 * (k % 4), 8));
  };
  U6Calibration c;
  // Blocks 0-1: positive slope and offset per gain; blocks 2-3: negative slope and center.
  for (std::size_t g = 0; g < 4; ++g) {
    c.positive_slope_V[g] = constant(2 * g);
    c.offset_V[g] = constant(2 * g + 1);
    c.negative_slope_V[g] = constant(8 + 2 * g);
    c.center_counts[g] = constant(9 + 2 * g);
  }
  std::string why;
  if (!c.isValid(&why)) {
    return Error::input("LabJack U6: the calibration memory holds implausible constants (" + why +
                        "): the device may need recalibrating by LabJack");
  }
  return c;
}

std::array<std::array<std::uint8_t, kCalBlockBytes>, 4> U6Calibration::toBlocks() const {
  std::array<std::array<std::uint8_t, kCalBlockBytes>, 4> blocks{};
  auto put = [&](std::size_t k, double v) {
    const auto b = doubleToFixedPoint(v);
    std::copy(b.begin(), b.end(), blocks[k / 4].begin() + static_cast<std::ptrdiff_t>(8 * (k % 4)));
  };
  for (std::size_t g = 0; g < 4; ++g) {
    put(2 * g, positive_slope_V[g]);
    put(2 * g + 1, offset_V[g]);
    put(8 + 2 * g, negative_slope_V[g]);
    put(9 + 2 * g, center_counts[g]);
  }
  return blocks;
}

bool U6Calibration::isValid(std::string* why) const {
  const U6Calibration n = nominal();
  for (std::size_t g = 0; g < 4; ++g) {
    // A real U6 is within a few percent of nominal; 20 % rejects a blank memory (0 or -1).
    auto near = [](double v, double nominal_v) {
      return std::isfinite(v) && std::fabs(v / nominal_v - 1.0) < 0.2;
    };
    if (!near(positive_slope_V[g], n.positive_slope_V[g]) ||
        !near(negative_slope_V[g], n.negative_slope_V[g])) {
      if (why) *why = "slope of gain index " + std::to_string(g);
      return false;
    }
    if (!(center_counts[g] > 30000.0 && center_counts[g] < 36000.0)) {
      if (why) *why = "center of gain index " + std::to_string(g);
      return false;
    }
  }
  return true;
}

std::uint16_t U6Calibration::counts(double volts, int gain_index) const {
  const auto g = static_cast<std::size_t>(gain_index);
  const double c = volts >= 0.0 ? center_counts[g] + volts / positive_slope_V[g]
                                : center_counts[g] - volts / negative_slope_V[g];
  return static_cast<std::uint16_t>(std::clamp(std::round(c), 0.0, 65535.0));
}

// ---------------------------------------------------------------------------------------------

double ScanClock::rateHz() const {
  const double base = (clock_48mhz ? 48e6 : 4e6) / (divide_by_256 ? 256.0 : 1.0);
  return base / static_cast<double>(interval);
}

Result<ScanClock> chooseScanClock(double rate_hz) {
  if (!(std::isfinite(rate_hz) && rate_hz > 0.0)) {
    return Error::input("LabJack U6: the scan rate must be a positive number of hertz");
  }
  ScanClock best;
  double best_error = -1.0;
  for (bool fast : {true, false}) {
    for (bool divide : {false, true}) {
      ScanClock c;
      c.clock_48mhz = fast;
      c.divide_by_256 = divide;
      const double base = (fast ? 48e6 : 4e6) / (divide ? 256.0 : 1.0);
      const double interval = std::round(base / rate_hz);
      if (interval < 1.0 || interval > 65535.0) continue;
      c.interval = static_cast<std::uint16_t>(interval);
      const double error = std::fabs(c.rateHz() - rate_hz);
      if (best_error < 0.0 || error < best_error) {
        best = c;
        best_error = error;
      }
    }
  }
  if (best_error < 0.0) {
    return Error::input("LabJack U6: scan rate " + std::to_string(rate_hz) +
                        " Hz is outside the stream clock's 0.24 Hz to 48 MHz");
  }
  return best;
}

bool StreamSettings::isValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (channels.empty() || channels.size() > static_cast<std::size_t>(kMaxStreamChannels)) {
    return fail("a U6 stream scans 1 to 25 channels");
  }
  if (resolution_index > 8) return fail("the stream resolution index is 0 to 8");
  if (samples_per_packet < 1 || samples_per_packet > kMaxSamplesPerPacket) {
    return fail("samples per packet are 1 to 25");
  }
  if (clock.interval == 0) return fail("the scan interval is 1 to 65535");
  for (const StreamChannel& c : channels) {
    if (c.gain_index > 3) return fail("the gain index is 0 to 3");
  }
  return true;
}

std::vector<std::uint8_t> buildStreamConfig(const StreamSettings& s) {
  assert(s.isValid(nullptr));
  const std::size_t n = s.channels.size();
  std::vector<std::uint8_t> c(14 + 2 * n, 0);
  c[1] = 0xF8;
  c[2] = static_cast<std::uint8_t>(4 + n);  // data words
  c[3] = 0x11;
  c[6] = static_cast<std::uint8_t>(n);
  c[7] = s.resolution_index;
  c[8] = s.samples_per_packet;
  c[9] = 0;  // reserved
  c[10] = s.settling_factor;
  c[11] = static_cast<std::uint8_t>((s.clock.clock_48mhz ? 0x08 : 0x00) |
                                    (s.clock.divide_by_256 ? 0x02 : 0x00));
  putLe16(&c[12], s.clock.interval);
  for (std::size_t i = 0; i < n; ++i) {
    c[14 + 2 * i] = s.channels[i].number;
    c[15 + 2 * i] = s.channels[i].options();
  }
  sealExtended(c);
  return c;
}

Status parseStreamConfigResponse(std::span<const std::uint8_t> r) {
  if (CheckResult c = checkExtended(r, kStreamConfigResponseBytes, 0x01, 0x11);
      c != CheckResult::kOk) {
    return responseError("StreamConfig", c);
  }
  if (r[6] != 0) return errorcodeError("StreamConfig", r[6]);
  return {};
}

std::array<std::uint8_t, kStreamConfigResponseBytes> buildStreamConfigResponse(std::uint8_t e) {
  std::array<std::uint8_t, kStreamConfigResponseBytes> r{0, 0xF8, 0x01, 0x11, 0, 0, e, 0};
  sealExtended(r);
  return r;
}

Result<StreamSettings> parseStreamConfigCommand(std::span<const std::uint8_t> c) {
  if (c.size() < 14) return responseError("StreamConfig command", CheckResult::kTooShort);
  const std::size_t n = c[6];
  if (CheckResult r = checkExtended(c, 14 + 2 * n, static_cast<std::uint8_t>(4 + n), 0x11);
      r != CheckResult::kOk) {
    return responseError("StreamConfig command", r);
  }
  StreamSettings s;
  s.resolution_index = c[7];
  s.samples_per_packet = c[8];
  s.settling_factor = c[10];
  s.clock.clock_48mhz = (c[11] & 0x08) != 0;
  s.clock.divide_by_256 = (c[11] & 0x02) != 0;
  s.clock.interval = le16(&c[12]);
  for (std::size_t i = 0; i < n; ++i) {
    StreamChannel ch;
    ch.number = c[14 + 2 * i];
    ch.differential = (c[15 + 2 * i] & 0x80) != 0;
    ch.gain_index = static_cast<std::uint8_t>((c[15 + 2 * i] >> 4) & 0x03);
    s.channels.push_back(ch);
  }
  std::string why;
  if (!s.isValid(&why)) return Error::input("StreamConfig command: " + why);
  return s;
}

std::array<std::uint8_t, 2> buildStreamStart() { return {0xA8, 0xA8}; }
std::array<std::uint8_t, 2> buildStreamStop() { return {0xB0, 0xB0}; }
Result<std::uint8_t> parseStreamStartResponse(std::span<const std::uint8_t> r) {
  return parseStartStop(r, 0xA9, "StreamStart");
}
Result<std::uint8_t> parseStreamStopResponse(std::span<const std::uint8_t> r) {
  return parseStartStop(r, 0xB1, "StreamStop");
}
std::array<std::uint8_t, kStreamStartStopResponseBytes> buildStreamStartResponse(std::uint8_t e) {
  return startStopResponse(0xA9, e);
}
std::array<std::uint8_t, kStreamStartStopResponseBytes> buildStreamStopResponse(std::uint8_t e) {
  return startStopResponse(0xB1, e);
}

// ---------------------------------------------------------------------------------------------

CheckResult parseStreamPacket(std::span<const std::uint8_t> bytes, std::size_t spp,
                              StreamPacket& out) {
  assert(spp >= 1 && spp <= static_cast<std::size_t>(kMaxSamplesPerPacket));
  const std::size_t size = streamPacketBytes(spp);
  if (bytes.size() < size) return CheckResult::kTooShort;
  const auto p = bytes.first(size);
  if (extendedChecksum8(p) != p[0]) return CheckResult::kBadChecksum8;
  if (extendedChecksum16(p) != le16(&p[4])) return CheckResult::kBadChecksum16;
  if (p[1] != 0xF9 || p[2] != 4 + spp || p[3] != 0xC0) return CheckResult::kBadHeader;
  out.timestamp = le32(&p[6]);
  out.packet_counter = p[10];
  out.errorcode = p[11];
  out.samples = static_cast<std::uint8_t>(spp);
  for (std::size_t i = 0; i < spp; ++i) out.raw[i] = le16(&p[12 + 2 * i]);
  out.backlog = p[12 + 2 * spp];
  return CheckResult::kOk;
}

void buildStreamPacket(const StreamPacket& packet, std::span<std::uint8_t> out) {
  const std::size_t spp = packet.samples;
  assert(spp >= 1 && spp <= static_cast<std::size_t>(kMaxSamplesPerPacket));
  assert(out.size() >= streamPacketBytes(spp));
  auto p = out.first(streamPacketBytes(spp));
  std::fill(p.begin(), p.end(), std::uint8_t{0});
  p[1] = 0xF9;
  p[2] = static_cast<std::uint8_t>(4 + spp);
  p[3] = 0xC0;
  putLe32(&p[6], packet.timestamp);
  p[10] = packet.packet_counter;
  p[11] = packet.errorcode;
  for (std::size_t i = 0; i < spp; ++i) putLe16(&p[12 + 2 * i], packet.raw[i]);
  p[12 + 2 * spp] = packet.backlog;
  sealExtended(p);
}

// ---------------------------------------------------------------------------------------------

StreamDecoder::StreamDecoder(std::vector<int> gain_index, std::size_t samples_per_packet,
                             const U6Calibration& calibration)
    : gain_(std::move(gain_index)),
      channels_(gain_.size()),
      samples_per_packet_(samples_per_packet),
      calibration_(calibration) {
  assert(channels_ >= 1 && channels_ <= static_cast<std::size_t>(kMaxStreamChannels));
  assert(samples_per_packet_ >= 1 &&
         samples_per_packet_ <= static_cast<std::size_t>(kMaxSamplesPerPacket));
  for (int g : gain_) {
    assert(g >= 0 && g < 4);
    (void)g;
  }
}

std::uint64_t StreamDecoder::nextScanIndex() const {
  const std::uint64_t scan = sample_counter_ / channels_;
  return (scan_broken_ && sample_counter_ % channels_ != 0) ? scan + 1 : scan;
}

void StreamDecoder::event(StreamSink& sink, Event e, std::int64_t now) {
  e.host_time_ns = now;
  sink.onEvent(e);
}

void StreamDecoder::feed(std::span<const std::uint8_t> bytes, StreamSink& sink, std::int64_t now) {
  if (failed_) return;
  const std::size_t size = streamPacketBytes(samples_per_packet_);
  std::size_t offset = 0;
  for (; offset + size <= bytes.size() && !failed_; offset += size) {
    StreamPacket p;
    const CheckResult r = parseStreamPacket(bytes.subspan(offset, size), samples_per_packet_, p);
    if (r != CheckResult::kOk) {
      // Nothing in it can be trusted, its counter included: the next good packet's counter
      // says how many samples went missing.
      ++stats_.bad_packets;
      event(sink,
            Event::make(EventKind::kWarning, nextScanIndex(),
                        "LabJack U6: a stream packet was rejected (" +
                            std::string(checkResultText(r)) + "); its samples are lost"),
            now);
      continue;
    }
    packet(p, sink, now);
  }
  if (!failed_ && offset < bytes.size()) {
    ++stats_.short_fragments;
    event(sink,
          Event::make(EventKind::kWarning, nextScanIndex(),
                      "LabJack U6: a USB read ended " + std::to_string(bytes.size() - offset) +
                          " bytes into a stream packet; that packet is lost"),
          now);
  }
}

void StreamDecoder::packet(const StreamPacket& p, StreamSink& sink, std::int64_t now) {
  const auto jump = static_cast<std::uint8_t>(p.packet_counter - expected_counter_);
  if (jump != 0) {
    stats_.lost_packets += jump;
    loseSamples(static_cast<std::uint64_t>(jump) * samples_per_packet_, sink, EventKind::kGap, 0,
                std::to_string(jump) + " stream packet(s) lost (packet counter " +
                    std::to_string(p.packet_counter) + ", expected " +
                    std::to_string(expected_counter_) + ")",
                now);
  }
  expected_counter_ = static_cast<std::uint8_t>(p.packet_counter + 1);
  ++stats_.packets;
  const float fill = static_cast<float>(p.backlog) / 256.0f;
  if (fill >= 0.75f && !backlog_warned_) {
    backlog_warned_ = true;
    event(sink,
          Event::make(EventKind::kWarning, nextScanIndex(),
                      "LabJack U6: the device's stream buffer is " +
                          std::to_string(static_cast<int>(fill * 100.0f)) +
                          " % full: the host is not keeping up"),
          now);
  } else if (fill < 0.5f) {
    backlog_warned_ = false;
  }
  bool report_packet = false;
  switch (p.errorcode) {
    case 0:
      break;
    case kErrorStreamAutoRecoverActive:
      if (!auto_recovery_) {
        auto_recovery_ = true;
        event(sink,
              Event::make(EventKind::kWarning, nextScanIndex(),
                          "LabJack U6: auto-recovery: the device's buffer is full and new scans "
                          "are discarded until the host catches up",
                          0, p.errorcode),
              now);
      }
      break;
    case kErrorStreamAutoRecoverReport:
      auto_recovery_ = false;
      awaiting_dummy_ = true;
      report_packet = true;
      discarded_scans_ = std::max<std::uint32_t>(p.timestamp, 1);
      break;
    case kErrorStreamScanOverlap:
      event(sink,
            Event::make(EventKind::kOverflow, nextScanIndex(),
                        "LabJack U6: scan overlap: a scan began before the last one ended (lower "
                        "the rate, the resolution index or the settling time)",
                        0, p.errorcode),
            now);
      break;
    default:
      failed_ = true;
      event(sink,
            Event::make(EventKind::kError, nextScanIndex(),
                        "LabJack U6: the stream failed with " + errorcodeName(p.errorcode) +
                            (p.errorcode == kErrorStreamAutoRecoverOverflow
                                 ? " (more scans were discarded than it can count)"
                                 : ""),
                        0, p.errorcode),
            now);
      return;
  }
  for (std::size_t i = 0; i < p.samples; ++i) sample(p.raw[i], sink, fill);
  if (awaiting_dummy_ && !report_packet) {
    // The separating scan should have begun in the report packet. A scan still being
    // assembled that is all 0xFFFF so far may be it; otherwise the discarded scans are placed
    // here, at the next scan boundary.
    const std::size_t c = sample_counter_ % channels_;
    const bool candidate =
        c != 0 && !scan_broken_ &&
        std::all_of(scan_raw_.begin(), scan_raw_.begin() + static_cast<std::ptrdiff_t>(c),
                    [](std::uint16_t v) { return v == 0xFFFF; });
    if (!candidate) {
      awaiting_dummy_ = false;
      // A scan in progress keeps its channel alignment and is lost with the discarded ones.
      loseSamples(static_cast<std::uint64_t>(discarded_scans_) * channels_, sink,
                  EventKind::kOverflow, kErrorStreamAutoRecoverReport,
                  "auto-recovery ended: " + std::to_string(discarded_scans_) +
                      " scans discarded (its separating scan was not found)",
                  now);
    }
  }
}

void StreamDecoder::sample(std::uint16_t raw, StreamSink& sink, float fill) {
  const std::size_t c = sample_counter_ % channels_;
  if (c == 0) scan_broken_ = false;
  scan_raw_[c] = raw;
  scan_volts_[c] = calibration_.volts(raw, gain_[c]);
  ++sample_counter_;
  if (c + 1 < channels_) return;
  const std::uint64_t scan = sample_counter_ / channels_ - 1;
  if (scan_broken_) return;  // already counted in a gap
  if (awaiting_dummy_ &&
      std::all_of(scan_raw_.begin(), scan_raw_.begin() + static_cast<std::ptrdiff_t>(channels_),
                  [](std::uint16_t v) { return v == 0xFFFF; })) {
    // The dummy scan that separates the data from before auto-recovery from the new data; the
    // report's TimeStamp counts it with the discarded scans, so the next scan is that many on.
    awaiting_dummy_ = false;
    const std::uint64_t discarded = discarded_scans_;
    sample_counter_ += (discarded - 1) * channels_;
    counted_until_ = std::max(counted_until_, scan + discarded);
    stats_.lost_scans += discarded;
    const Event e =
        Event::make(EventKind::kOverflow, scan,
                    "LabJack U6: auto-recovery ended: the device discarded " +
                        std::to_string(discarded) + " scans (the host did not read fast enough)",
                    discarded, kErrorStreamAutoRecoverReport);
    sink.onEvent(e);
    return;
  }
  ++stats_.scans;
  sink.onScan(scan, scan_volts_.data(), fill);
}

void StreamDecoder::loseSamples(std::uint64_t count, StreamSink& sink, EventKind kind,
                                std::int32_t code, std::string_view why, std::int64_t now) {
  if (count == 0) return;
  const std::uint64_t old = sample_counter_;
  if (old % channels_ != 0) scan_broken_ = true;  // the scan in progress lost samples
  sample_counter_ += count;
  if (sample_counter_ % channels_ != 0) scan_broken_ = true;  // landing inside a scan
  const std::uint64_t first = std::max(old / channels_, counted_until_);
  const std::uint64_t next = (sample_counter_ + channels_ - 1) / channels_;
  const std::uint64_t lost = next > first ? next - first : 0;
  counted_until_ = std::max(counted_until_, next);
  stats_.lost_scans += lost;
  event(
      sink,
      Event::make(kind, first,
                  "LabJack U6: " + std::string(why) + ": " + std::to_string(lost) + " scan(s) lost",
                  lost, code),
      now);
}

}  // namespace geste::acq::labjack
