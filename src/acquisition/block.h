#pragma once
// What a live source produces: Blocks of consecutive scans (volts per channel) and Events
// (gaps, overflows, warnings, the device lost, the end). Both are fixed-size and trivially
// copyable, so the acquisition thread can copy them into the consumers' lock-free rings
// without allocating (docs/acquisition.md, "Threading rules").
//
// A fixed capacity was preferred to a std::vector per block: a vector would allocate on the
// hot path whenever a ring slot is refilled, and a ring of pointers would need a free list
// shared by two threads. A source whose device hands over larger reads (NI-DAQmx reading
// 1000 scans at once) emits them as several Blocks.

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>

namespace geste::acq {

// Most channels one source may scan (the LabJack U6 has 14 analog inputs, an NI USB-6259
// 32 single-ended; the medallion needs 7).
inline constexpr std::size_t kMaxChannels = 32;
// Values (scans x channels) one Block holds: 512 doubles, 4 KB. At 7 channels that is 73
// scans, 7.3 ms at 10 kHz or 365 ms at 200 Hz. Small on purpose: the rings are arrays of
// Blocks, and a ring must hold seconds of the short (2 ms) blocks live latency wants without
// tens of megabytes per consumer; a larger device read is simply several Blocks.
inline constexpr std::size_t kBlockCapacityValues = 512;

// A run of consecutive scans of one source, interleaved scan by scan (the order DAQmx's
// GroupByScanNumber, the LabJack stream packets and the NI text rows use):
// volts[scan * channels + channel].
struct Block {
  // The acquisition's own block counter: 0, 1, 2, ... per started acquisition. A consumer that
  // sees it jump lost blocks in its ring (an overrun); the device's losses show in
  // first_sample_index instead.
  std::uint64_t sequence = 0;
  // The device's sample counter of the first scan (scans since start, per channel). A block
  // whose first_sample_index is beyond the previous block's end follows a gap: the samples
  // between were lost by the device or the link (LabJack packet lost, serial frame missing).
  std::uint64_t first_sample_index = 0;
  // Host monotonic time (std::chrono::steady_clock, ns since its epoch) at which the block's
  // last scan reached the host: what latency is measured from.
  std::int64_t host_receive_ns = 0;
  std::uint32_t channels = 0;  // values per scan, <= kMaxChannels
  std::uint32_t scans = 0;     // scans in this block, channels * scans <= kBlockCapacityValues
  // The device's own buffer fill when the block was read, 0..1 (LabJack backlog, DAQmx
  // AvailSampPerChan / buffer size); -1 when the device does not say.
  float device_buffer_fill = -1.0f;
  std::array<double, kBlockCapacityValues> volts{};  // [V]

  static constexpr std::size_t maxScans(std::size_t channel_count) {
    return channel_count == 0 ? 0 : kBlockCapacityValues / channel_count;
  }
  std::size_t values() const { return static_cast<std::size_t>(scans) * channels; }
  double at(std::size_t scan, std::size_t channel) const {
    assert(scan < scans && channel < channels);
    return volts[scan * channels + channel];
  }
  double& at(std::size_t scan, std::size_t channel) {
    assert(scan < scans && channel < channels);
    return volts[scan * channels + channel];
  }
  // One past the last scan's sample index.
  std::uint64_t endSampleIndex() const { return first_sample_index + scans; }
  // Copies the header and only the used values (a whole-array copy would move 4 KB per block).
  void copyFrom(const Block& other) {
    sequence = other.sequence;
    first_sample_index = other.first_sample_index;
    host_receive_ns = other.host_receive_ns;
    channels = other.channels;
    scans = other.scans;
    device_buffer_fill = other.device_buffer_fill;
    std::copy_n(other.volts.begin(), other.values(), volts.begin());
  }
};
static_assert(std::is_trivially_copyable_v<Block>);

enum class EventKind : std::uint8_t {
  // Samples the device or the link lost while the acquisition goes on: a sequence gap in the
  // serial frames, a lost LabJack packet. `samples` is how many (0 when not known).
  kGap,
  // The device's or driver's buffer overflowed (LabJack errorcode 55/59, DAQmx -200279): the
  // host did not read fast enough. Samples were lost; the acquisition may go on.
  kOverflow,
  // Something the user should know, acquisition unaffected (backlog high, rate coerced).
  kWarning,
  // The device disappeared (unplugged, powered off, stopped answering). Final: the
  // acquisition ends after this event.
  kDeviceLost,
  // An error the source cannot recover from. Final.
  kError,
  // A finite source (replay) delivered everything. Final.
  kEnd,
  // The acquisition was stopped on request (the user, the duration). Final. Sources never
  // emit it: the acquisition thread does, after stop().
  kStopped,
};

std::string_view eventKindName(EventKind kind);  // "gap", "overflow", ..., "end"
// True for the kinds after which the source delivers nothing more.
constexpr bool isFinal(EventKind kind) {
  return kind == EventKind::kDeviceLost || kind == EventKind::kError ||
         kind == EventKind::kEnd || kind == EventKind::kStopped;
}

// Something that happened in the stream, at a place in it. Fixed-size text so that events
// travel through the same allocation-free rings as blocks, in order with them.
struct Event {
  EventKind kind = EventKind::kWarning;
  // Where in the stream: the device sample index of the first sample concerned (for a gap,
  // the first missing sample; for an end, one past the last sample delivered).
  std::uint64_t sample_index = 0;
  std::uint64_t samples = 0;     // samples lost (gap, overflow); 0 = not known / none
  std::int64_t host_time_ns = 0; // steady_clock when the source noticed it
  std::int32_t device_code = 0;  // the driver's own code (LabJack errorcode, DAQmx status), 0 none
  std::array<char, 200> text{};  // what happened, for a user, NUL-terminated (cut to fit)

  void setText(std::string_view message) {
    const std::size_t n = std::min(message.size(), text.size() - 1);
    std::memcpy(text.data(), message.data(), n);
    text[n] = '\0';
  }
  std::string_view textView() const { return std::string_view(text.data()); }

  static Event make(EventKind kind, std::uint64_t sample_index, std::string_view message,
                    std::uint64_t samples = 0, std::int32_t device_code = 0) {
    Event e;
    e.kind = kind;
    e.sample_index = sample_index;
    e.samples = samples;
    e.device_code = device_code;
    e.setText(message);
    return e;
  }
};
static_assert(std::is_trivially_copyable_v<Event>);

}  // namespace geste::acq
