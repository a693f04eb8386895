#pragma once
// The LabJack U6's low-level USB protocol, as its User's Guide (section 5, "Low-level function
// reference") defines it: packets built and parsed, checksums, the calibration constants and
// the counts -> volts conversion, the stream packets and their decoding into scans. Pure: no
// I/O, no clock, no allocation on the stream path, so it is unit-tested against the guide's
// bytes and fuzzed (tests/fuzz/fuzz_labjack_stream.cpp); the Source (labjack_source.h) moves
// these bytes over a UsbTransport. docs/acquisition-protocols.md has the byte tables.
//
// Written from the published protocol, not on top of LabJack's Exodriver: the Exodriver is a
// thin libusb wrapper that is not packaged by Debian, and the protocol itself is small.

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "acquisition/block.h"
#include "core/common/result.h"

namespace geste::acq::labjack {

inline constexpr std::uint16_t kVendorId = 0x0CD5;
inline constexpr std::uint16_t kU3ProductId = 0x0003;
inline constexpr std::uint16_t kU6ProductId = 0x0006;
// Bulk endpoints: commands out on EP1, their responses in on EP2, stream data in on EP3.
inline constexpr std::uint8_t kCommandOutEndpoint = 0x01;
inline constexpr std::uint8_t kCommandInEndpoint = 0x82;
inline constexpr std::uint8_t kStreamInEndpoint = 0x83;
inline constexpr std::size_t kUsbPacketBytes = 64;

// U6 analog inputs AIN0..AIN13 on the device itself (channel numbers up to 143 reach a Mux80
// extension board, which Geste does not drive).
inline constexpr int kU6AnalogInputs = 14;
// Stream mode: at most 25 channels per scan and 25 samples per packet; 25 samples make the
// 64-byte packets that can be read several at a time.
inline constexpr int kMaxStreamChannels = 25;
inline constexpr int kMaxSamplesPerPacket = 25;
// The U6's stream rate limit at resolution index 1 and gain 1 (User's Guide, "Stream Mode"):
// above it the device reports scan overlaps or auto-recovery.
inline constexpr double kU6MaxStreamSamplesPerSecond = 50000.0;

// ---------------------------------------------------------------------------------------------
// Checksums (User's Guide 5.1 "Command/Response").

// Checksum8 of a "normal" command: the bytes 1..n-1 summed, the sum's two bytes added, twice.
std::uint8_t normalChecksum8(std::span<const std::uint8_t> packet);
// Checksum8 of an extended command's header: the same over bytes 1..5.
std::uint8_t extendedChecksum8(std::span<const std::uint8_t> packet);
// Checksum16 of an extended command: the plain 16-bit sum of bytes 6..n-1.
std::uint16_t extendedChecksum16(std::span<const std::uint8_t> packet);
// Writes Checksum16 (bytes 4-5, little-endian) and then Checksum8 (byte 0) into `packet`.
void sealExtended(std::span<std::uint8_t> packet);
void sealNormal(std::span<std::uint8_t> packet);  // byte 0 = normalChecksum8

enum class CheckResult : std::uint8_t {
  kOk,
  kTooShort,  // fewer bytes than the packet needs
  kBadChecksum8,
  kBadChecksum16,
  kBadHeader,            // the command bytes are not the expected response's
  kDeviceChecksumError,  // the U6 answered 0xB8 0xB8: it found a bad checksum in our command
};
std::string_view checkResultText(CheckResult result);

// ---------------------------------------------------------------------------------------------
// Errorcodes the U6 puts in its responses (User's Guide, "Low-level errorcodes").
inline constexpr std::uint8_t kErrorStreamIsActive = 48;
inline constexpr std::uint8_t kErrorStreamConfigInvalid = 50;
inline constexpr std::uint8_t kErrorStreamNotRunning = 52;
inline constexpr std::uint8_t kErrorStreamScanOverlap = 55;
inline constexpr std::uint8_t kErrorStreamAutoRecoverActive = 59;
inline constexpr std::uint8_t kErrorStreamAutoRecoverReport = 60;
inline constexpr std::uint8_t kErrorStreamAutoRecoverOverflow = 63;
// "STREAM_SCAN_OVERLAP (55)", or "errorcode 17" for a code this table does not name.
std::string errorcodeName(std::uint8_t code);

// ---------------------------------------------------------------------------------------------
// ConfigU6 (extended command 0x08): read-only here (WriteMask 0), it identifies the device.
struct U6Identity {
  std::uint32_t serial_number = 0;
  std::uint16_t product_id = 0;  // 6
  std::uint8_t local_id = 0;
  std::uint8_t firmware_major = 0, firmware_minor = 0;
  std::uint8_t bootloader_major = 0, bootloader_minor = 0;
  std::uint8_t hardware_major = 0, hardware_minor = 0;
  std::uint8_t version_info = 0;  // bit 3: the high-resolution converter of a U6-Pro
  bool isPro() const { return (version_info & 0x08) != 0; }
  std::string model() const { return isPro() ? "LabJack U6-Pro" : "LabJack U6"; }
  std::string firmware() const;  // "1.43"
};
inline constexpr std::size_t kConfigU6CommandBytes = 26;
inline constexpr std::size_t kConfigU6ResponseBytes = 38;
std::array<std::uint8_t, kConfigU6CommandBytes> buildConfigU6();
// The response's errorcode is reported as an Error naming it.
Result<U6Identity> parseConfigU6Response(std::span<const std::uint8_t> response);
// What the fake device and the tests send back (the inverse of parseConfigU6Response).
std::array<std::uint8_t, kConfigU6ResponseBytes> buildConfigU6Response(const U6Identity& id,
                                                                       std::uint8_t errorcode = 0);

// ---------------------------------------------------------------------------------------------
// Calibration memory (ReadCal, extended command 0x2D): 32-byte blocks of 64-bit fixed-point
// constants, each a signed 32.32 number stored little-endian (4 bytes of fraction, then the
// signed 4-byte integer part).
inline constexpr std::size_t kReadMemCommandBytes = 8;
inline constexpr std::size_t kReadMemResponseBytes = 40;
inline constexpr std::size_t kCalBlockBytes = 32;
std::array<std::uint8_t, kReadMemCommandBytes> buildReadCal(std::uint8_t block);
// The 32 data bytes of block `block`.
Result<std::array<std::uint8_t, kCalBlockBytes>> parseReadCalResponse(
    std::span<const std::uint8_t> response, std::uint8_t block);
std::array<std::uint8_t, kReadMemResponseBytes> buildReadCalResponse(
    std::uint8_t block, const std::array<std::uint8_t, kCalBlockBytes>& data,
    std::uint8_t errorcode = 0);

double fixedPointToDouble(std::span<const std::uint8_t, 8> bytes);
// The nearest 32.32 value (truncated towards -inf in the last fraction bit); |value| < 2^31.
std::array<std::uint8_t, 8> doubleToFixedPoint(double value);

// Gain index of a U6 analog input: 0 = x1 (±10 V), 1 = x10 (±1 V), 2 = x100 (±0.1 V),
// 3 = x1000 (±0.01 V).
inline constexpr std::array<double, 4> kU6RangesV = {10.0, 1.0, 0.1, 0.01};
// The smallest range that holds ±range_V; -1 when even ±10 V does not.
int gainIndexForRange(double range_V);

// The analog-input constants the stream uses (blocks 0..3 of the calibration memory; the
// U6-Pro's high-resolution converter has its own in blocks 6..9, but stream mode does not use
// it). Volts = (counts - center) * positive_slope at or above the center, and
// (center - counts) * negative_slope below it (the negative slope is negative).
struct U6Calibration {
  std::array<double, 4> positive_slope_V{};  // [V/count] per gain index
  std::array<double, 4> offset_V{};          // [V] the single-slope offset, kept for display
  std::array<double, 4> negative_slope_V{};  // [V/count]
  std::array<double, 4> center_counts{};     // [counts]

  // The nominal constants of the User's Guide ("U6 calibration constants" table), what a
  // U6 whose memory cannot be read is assumed to have.
  static U6Calibration nominal();
  // From the data of calibration blocks 0..3, in order.
  static Result<U6Calibration> fromBlocks(
      std::span<const std::array<std::uint8_t, kCalBlockBytes>> blocks);
  // The blocks 0..3 that hold these constants (for the fake device and the tests).
  std::array<std::array<std::uint8_t, kCalBlockBytes>, 4> toBlocks() const;
  // Rejects slopes of the wrong sign or implausible size (a blank or corrupt memory).
  bool isValid(std::string* why) const;

  double volts(std::uint16_t counts, int gain_index) const {
    const auto g = static_cast<std::size_t>(gain_index);
    const double c = static_cast<double>(counts);
    return c < center_counts[g] ? (center_counts[g] - c) * negative_slope_V[g]
                                : (c - center_counts[g]) * positive_slope_V[g];
  }
  // The counts a U6 with these constants reports for `volts` (nearest, clamped to 0..65535).
  std::uint16_t counts(double volts, int gain_index) const;
};

// ---------------------------------------------------------------------------------------------
// StreamConfig (extended command 0x11), StreamStart (0xA8), StreamStop (0xB0).

// The scan clock: 4 MHz or 48 MHz, optionally divided by 256, over a 16-bit interval.
struct ScanClock {
  bool clock_48mhz = false;
  bool divide_by_256 = false;
  std::uint16_t interval = 1;
  double rateHz() const;
};
// The clock whose rate is nearest `rate_hz` (ties: the faster base clock, finer steps).
// Errors (kInput) below 4 MHz / 256 / 65535 = 0.238 Hz.
Result<ScanClock> chooseScanClock(double rate_hz);

struct StreamChannel {
  std::uint8_t number = 0;      // AIN number
  std::uint8_t gain_index = 0;  // 0..3
  bool differential = false;    // against AIN number + 1
  std::uint8_t options() const {
    return static_cast<std::uint8_t>((differential ? 0x80 : 0x00) | ((gain_index & 0x03) << 4));
  }
};

struct StreamSettings {
  std::vector<StreamChannel> channels;  // 1..25
  std::uint8_t resolution_index = 0;    // 0..8 (0 = the default, 1); stream has no hi-res
  std::uint8_t samples_per_packet = kMaxSamplesPerPacket;  // 1..25
  std::uint8_t settling_factor = 0;  // settling time in 10 µs steps; 0 = automatic
  ScanClock clock;
  bool isValid(std::string* why) const;
};
std::vector<std::uint8_t> buildStreamConfig(const StreamSettings& settings);
inline constexpr std::size_t kStreamConfigResponseBytes = 8;
Status parseStreamConfigResponse(std::span<const std::uint8_t> response);
std::array<std::uint8_t, kStreamConfigResponseBytes> buildStreamConfigResponse(
    std::uint8_t errorcode);
// The inverse of buildStreamConfig, for the fake device.
Result<StreamSettings> parseStreamConfigCommand(std::span<const std::uint8_t> command);

inline constexpr std::size_t kStreamStartStopResponseBytes = 4;
std::array<std::uint8_t, 2> buildStreamStart();
std::array<std::uint8_t, 2> buildStreamStop();
// Ok for errorcode 0; StreamStop's STREAM_NOT_RUNNING is an Error too (the caller decides).
Result<std::uint8_t> parseStreamStartResponse(std::span<const std::uint8_t> response);
Result<std::uint8_t> parseStreamStopResponse(std::span<const std::uint8_t> response);
std::array<std::uint8_t, kStreamStartStopResponseBytes> buildStreamStartResponse(std::uint8_t e);
std::array<std::uint8_t, kStreamStartStopResponseBytes> buildStreamStopResponse(std::uint8_t e);

// ---------------------------------------------------------------------------------------------
// StreamData packets (command 0xC0 on the stream endpoint): 14 + 2 x SamplesPerPacket bytes.
//   0 Checksum8, 1 0xF9, 2 4 + SamplesPerPacket, 3 0xC0, 4-5 Checksum16, 6-9 TimeStamp (after
//   auto-recovery: the scans discarded, the separating dummy scan included), 10 PacketCounter
//   (8 bits, wraps), 11 Errorcode, 12.. the samples (16-bit little-endian), then Backlog
//   (0..255, the device buffer's fill in 256ths) and a reserved byte.
struct StreamPacket {
  std::uint32_t timestamp = 0;
  std::uint8_t packet_counter = 0;
  std::uint8_t errorcode = 0;
  std::uint8_t backlog = 0;
  std::uint8_t samples = 0;
  std::array<std::uint16_t, kMaxSamplesPerPacket> raw{};
};
constexpr std::size_t streamPacketBytes(std::size_t samples_per_packet) {
  return 14 + 2 * samples_per_packet;
}
CheckResult parseStreamPacket(std::span<const std::uint8_t> bytes, std::size_t samples_per_packet,
                              StreamPacket& out);
// Writes the packet (checksums included) into `out` (streamPacketBytes(p.samples) bytes).
void buildStreamPacket(const StreamPacket& packet, std::span<std::uint8_t> out);

// ---------------------------------------------------------------------------------------------
// The stream decoder: USB reads in, scans (in volts) and events out. It keeps the device's
// sample counter (every sample since StreamStart, lost ones included), so a scan that straddles
// packets is put together, and a lost packet (its counter skipped, or a packet whose checksum
// fails) loses exactly its samples: a scan missing any of its samples is not delivered (never
// invented), and the scans not delivered are reported as a kGap with their count; the next scan
// delivered has its true index. Auto-recovery (errorcode 59, then 60 with the dummy scan and
// the count of scans discarded) becomes a kWarning and then a kOverflow with the count, the
// index moving past the discarded scans.
class StreamSink {
 public:
  virtual ~StreamSink() = default;
  // One complete scan: `volts` holds one value per channel, in scan order.
  virtual void onScan(std::uint64_t scan_index, const double* volts, float buffer_fill) = 0;
  virtual void onEvent(const Event& event) = 0;
};

struct StreamDecoderStats {
  std::uint64_t packets = 0;          // packets parsed whole
  std::uint64_t bad_packets = 0;      // checksum or header failures (their samples lost)
  std::uint64_t lost_packets = 0;     // counter jumps
  std::uint64_t short_fragments = 0;  // trailing bytes of a read that were not a whole packet
  std::uint64_t scans = 0;            // scans delivered
  std::uint64_t lost_scans = 0;       // scans reported in kGap/kOverflow events
};

class StreamDecoder {
 public:
  // `gain_index[c]` for each channel of the scan; `calibration` converts the counts.
  StreamDecoder(std::vector<int> gain_index, std::size_t samples_per_packet,
                const U6Calibration& calibration);

  // Decodes one USB read (any length: whole packets are used, a trailing fragment is lost
  // and reported). Final problems (errorcode 63, or any errorcode other than the stream's
  // recoverable ones) are an event of kind kError, after which feed() delivers nothing more.
  void feed(std::span<const std::uint8_t> bytes, StreamSink& sink, std::int64_t host_time_ns);

  bool failed() const { return failed_; }
  std::uint64_t nextScanIndex() const;  // the next scan index a delivered scan can have
  const StreamDecoderStats& stats() const { return stats_; }

 private:
  void packet(const StreamPacket& p, StreamSink& sink, std::int64_t now);
  void sample(std::uint16_t raw, StreamSink& sink, float fill);
  void loseSamples(std::uint64_t count, StreamSink& sink, EventKind kind, std::int32_t code,
                   std::string_view why, std::int64_t now);
  void event(StreamSink& sink, Event e, std::int64_t now);

  std::vector<int> gain_;
  std::size_t channels_;
  std::size_t samples_per_packet_;
  U6Calibration calibration_;
  std::uint64_t sample_counter_ = 0;  // the device's: every sample since start, lost included
  std::uint8_t expected_counter_ = 0;
  bool scan_broken_ = false;         // the scan being assembled lost a sample
  std::uint64_t counted_until_ = 0;  // scans before this index are delivered or reported lost
  std::array<std::uint16_t, kMaxStreamChannels> scan_raw_{};
  std::array<double, kMaxStreamChannels> scan_volts_{};
  bool auto_recovery_ = false;         // errorcode 59 seen, the report (60) not yet
  bool awaiting_dummy_ = false;        // in the report packet: the next all-0xFFFF scan
  std::uint32_t discarded_scans_ = 0;  // the report's TimeStamp
  bool backlog_warned_ = false;
  bool failed_ = false;
  StreamDecoderStats stats_;
};

}  // namespace geste::acq::labjack
