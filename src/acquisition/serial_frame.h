#pragma once
// The Geste serial frame: how a microcontroller board (USB-CDC or a UART) sends ADC counts to
// Geste. Byte table, worked example and the reasons for each choice in
// docs/acquisition-protocols.md ("Serial frame"). Pure: no I/O, so it is unit-tested and fuzzed
// (tests/fuzz/fuzz_serial_frame.cpp); serial_source.h moves the bytes.
//
//   offset size field
//   0      2    sync 0xA5 0x5A
//   2      1    version (1)
//   3      1    flags: bit 0 = bipolar (two's complement counts, ±Vref), else unipolar (0..Vref)
//   4      1    ADC bits (8..24): 2 bytes per count up to 16 bits, 3 above
//   5      1    channels per scan (1..32)
//   6      1    scans in this frame (1..255)
//   7      4    first scan: the board's scan counter of the frame's first scan (wraps at 2^32)
//   11     4    scan rate [mHz]
//   15     4    reference voltage Vref [µV]
//   19     n    counts, scan by scan, little-endian (n = scans x channels x bytes per count)
//   19+n   2    CRC-16/CCITT-FALSE of bytes 2 .. 18+n (not the sync), little-endian
// Multi-byte fields are little-endian (what every ARM and AVR board stores natively).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "acquisition/block.h"

namespace geste::acq::serial {

inline constexpr std::uint8_t kSync0 = 0xA5;
inline constexpr std::uint8_t kSync1 = 0x5A;
inline constexpr std::uint8_t kVersion = 1;
inline constexpr std::size_t kHeaderBytes = 19;
inline constexpr std::size_t kCrcBytes = 2;
inline constexpr std::size_t kMaxPayloadBytes = 4096;
inline constexpr std::size_t kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kCrcBytes;
inline constexpr std::size_t kMaxFrameValues = kMaxPayloadBytes / 2;

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR
// (check value 0x29B1 for "123456789").
std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes);

struct FrameHeader {
  std::uint8_t version = kVersion;
  std::uint8_t flags = 0;
  std::uint8_t bits = 16;
  std::uint8_t channels = 7;
  std::uint8_t scans = 1;
  std::uint32_t first_scan = 0;
  std::uint32_t rate_mhz = 200000;  // [mHz]
  std::uint32_t vref_uv = 3300000;  // [µV]

  bool bipolar() const { return (flags & 0x01) != 0; }
  std::size_t bytesPerCount() const { return bits <= 16 ? 2 : 3; }
  std::size_t values() const { return static_cast<std::size_t>(channels) * scans; }
  std::size_t payloadBytes() const { return values() * bytesPerCount(); }
  std::size_t frameBytes() const { return kHeaderBytes + payloadBytes() + kCrcBytes; }
  double rateHz() const { return static_cast<double>(rate_mhz) * 1e-3; }
  double vrefV() const { return static_cast<double>(vref_uv) * 1e-6; }
  // Volts of one count: Vref / 2^bits (unipolar) or Vref / 2^(bits-1) (bipolar).
  double voltsPerCount() const;
  // The counts' valid interval: [0, 2^bits) or [-2^(bits-1), 2^(bits-1)).
  std::int32_t minCount() const { return bipolar() ? -(1 << (bits - 1)) : 0; }
  std::int32_t maxCount() const { return bipolar() ? (1 << (bits - 1)) - 1 : (1 << bits) - 1; }
  // The checks a receiver makes before trusting the length (version, bits, counts, sizes, a
  // nonzero rate and reference).
  bool isValid(std::string* why) const;
  // Same format (everything but first_scan and scans): a board does not change it mid-stream.
  bool sameFormat(const FrameHeader& other) const;
};

struct Frame {
  FrameHeader header;
  std::array<std::int32_t, kMaxFrameValues> counts{};  // header.values() of them
};

// The frame's bytes (what the board sends). `counts` has header.values() values in range.
std::vector<std::uint8_t> encodeFrame(const FrameHeader& header,
                                      std::span<const std::int32_t> counts);

struct FrameDecoderStats {
  std::uint64_t frames = 0;         // good frames
  std::uint64_t bad_crc = 0;        // frames whose CRC failed (lost)
  std::uint64_t bad_headers = 0;    // a sync followed by an impossible header
  std::uint64_t skipped_bytes = 0;  // bytes that were not part of a good frame
};

// Finds frames in a byte stream that may be cut anywhere, garbled, or start mid-frame: it looks
// for the sync, checks the header, waits for the whole frame, checks the CRC; on any failure
// it moves one byte past that sync and looks again (never trusting a length whose CRC has not
// been checked), so it resynchronises on the next good frame whatever came before.
class FrameDecoder {
 public:
  void push(std::span<const std::uint8_t> bytes);
  // The next good frame; false when the bytes so far hold none.
  bool next(Frame& out);
  const FrameDecoderStats& stats() const { return stats_; }
  std::size_t buffered() const { return buffer_.size() - head_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t head_ = 0;
  FrameDecoderStats stats_;
};

// Turns good frames into scans (in volts) and events, by the frame's scan counter:
// - a counter ahead of the expected one is a gap: a kGap event with the scans missing, and the
//   next scans keep their true index;
// - a counter behind it (a late, reordered or repeated frame) is dropped with a kWarning: its
//   scans were already reported lost or delivered, and delivering them now would take the
//   sample index back (docs/acquisition-protocols.md, "Reordered frames");
// - a change of format (channels, bits, rate, Vref, flags) ends the stream with kError.
// Index 0 is the first frame's first scan. The 32-bit counter is extended to 64 bits by the
// shortest distance, so a board running past 2^32 scans goes on.
class ScanSink {
 public:
  virtual ~ScanSink() = default;
  virtual void onScan(std::uint64_t scan_index, const double* volts) = 0;
  virtual void onEvent(const Event& event) = 0;
};

struct FrameSequencerStats {
  std::uint64_t scans = 0;        // delivered
  std::uint64_t gap_scans = 0;    // reported lost in kGap events
  std::uint64_t late_frames = 0;  // dropped as behind the expected counter
};

class FrameSequencer {
 public:
  void reset();
  // One good frame; `channel_map[c]` is the frame channel of output channel c.
  void frame(const Frame& frame, std::span<const int> channel_map, ScanSink& sink,
             std::int64_t host_time_ns);
  bool failed() const { return failed_; }
  bool started() const { return started_; }
  const FrameHeader& format() const { return format_; }
  std::uint64_t nextScanIndex() const { return next_; }
  const FrameSequencerStats& stats() const { return stats_; }

 private:
  bool started_ = false;
  bool failed_ = false;
  FrameHeader format_;
  std::uint32_t last_counter_ = 0;  // the board's counter at next_ (mod 2^32)
  std::uint64_t next_ = 0;          // the next scan index expected
  FrameSequencerStats stats_;
  std::array<double, kMaxChannels> scan_{};
};

}  // namespace geste::acq::serial
