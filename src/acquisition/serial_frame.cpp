#include "acquisition/serial_frame.h"

#include <algorithm>
#include <cassert>

namespace geste::acq::serial {
namespace {

std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
void putLe32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
}

FrameHeader parseHeader(const std::uint8_t* p) {
  FrameHeader h;
  h.version = p[2];
  h.flags = p[3];
  h.bits = p[4];
  h.channels = p[5];
  h.scans = p[6];
  h.first_scan = le32(p + 7);
  h.rate_mhz = le32(p + 11);
  h.vref_uv = le32(p + 15);
  return h;
}

}  // namespace

std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<std::uint16_t>(b) << 8));
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x8000) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                                : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

double FrameHeader::voltsPerCount() const {
  const int shift = bipolar() ? bits - 1 : bits;
  return vrefV() / static_cast<double>(1u << shift);
}

bool FrameHeader::isValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (version != kVersion) return fail("unknown frame version (this Geste reads version 1)");
  if ((flags & ~0x01) != 0) return fail("reserved flag bits set");
  if (bits < 8 || bits > 24) return fail("ADC bits must be 8 to 24");
  if (channels < 1 || channels > kMaxChannels) return fail("channels must be 1 to 32");
  if (scans < 1) return fail("a frame holds at least one scan");
  if (payloadBytes() > kMaxPayloadBytes) return fail("the payload is over 4096 bytes");
  if (rate_mhz == 0) return fail("the scan rate is 0");
  if (vref_uv == 0) return fail("the reference voltage is 0");
  return true;
}

bool FrameHeader::sameFormat(const FrameHeader& o) const {
  return version == o.version && flags == o.flags && bits == o.bits && channels == o.channels &&
         rate_mhz == o.rate_mhz && vref_uv == o.vref_uv;
}

std::vector<std::uint8_t> encodeFrame(const FrameHeader& h, std::span<const std::int32_t> counts) {
  assert(h.isValid(nullptr));
  assert(counts.size() == h.values());
  std::vector<std::uint8_t> out;
  out.reserve(h.frameBytes());
  out.push_back(kSync0);
  out.push_back(kSync1);
  out.push_back(h.version);
  out.push_back(h.flags);
  out.push_back(h.bits);
  out.push_back(h.channels);
  out.push_back(h.scans);
  putLe32(out, h.first_scan);
  putLe32(out, h.rate_mhz);
  putLe32(out, h.vref_uv);
  const std::size_t width = h.bytesPerCount();
  for (std::int32_t c : counts) {
    assert(c >= h.minCount() && c <= h.maxCount());
    const auto u = static_cast<std::uint32_t>(c);
    for (std::size_t i = 0; i < width; ++i)
      out.push_back(static_cast<std::uint8_t>((u >> (8 * i)) & 0xFF));
  }
  const std::uint16_t crc = crc16CcittFalse(std::span(out).subspan(2));
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

void FrameDecoder::push(std::span<const std::uint8_t> bytes) {
  // Compact once the consumed part dominates, so the buffer stays about one frame long.
  if (head_ > 0 && head_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

bool FrameDecoder::next(Frame& out) {
  for (;;) {
    const std::uint8_t* data = buffer_.data();
    const std::size_t end = buffer_.size();
    // Find the sync.
    std::size_t at = head_;
    while (at + 1 < end && !(data[at] == kSync0 && data[at + 1] == kSync1)) ++at;
    if (at + 1 >= end) {
      // Keep a last byte that may be the first half of a sync.
      const std::size_t keep = (end > head_ && data[end - 1] == kSync0) ? end - 1 : end;
      stats_.skipped_bytes += keep - head_;
      head_ = keep;
      return false;
    }
    stats_.skipped_bytes += at - head_;
    head_ = at;
    if (end - at < kHeaderBytes) return false;
    const FrameHeader h = parseHeader(data + at);
    if (!h.isValid(nullptr)) {
      ++stats_.bad_headers;
      ++stats_.skipped_bytes;
      ++head_;  // this sync was data; look past it
      continue;
    }
    const std::size_t size = h.frameBytes();
    if (end - at < size) return false;
    const std::uint16_t crc = crc16CcittFalse(std::span(data + at + 2, size - 2 - kCrcBytes));
    const auto stored =
        static_cast<std::uint16_t>(data[at + size - 2] | (data[at + size - 1] << 8));
    if (crc != stored) {
      ++stats_.bad_crc;
      ++stats_.skipped_bytes;
      ++head_;
      continue;
    }
    out.header = h;
    const std::size_t width = h.bytesPerCount();
    const std::uint8_t* p = data + at + kHeaderBytes;
    for (std::size_t i = 0; i < h.values(); ++i, p += width) {
      std::uint32_t u = p[0] | (static_cast<std::uint32_t>(p[1]) << 8);
      if (width == 3) u |= static_cast<std::uint32_t>(p[2]) << 16;
      std::int32_t v = static_cast<std::int32_t>(u);
      if (h.bipolar()) {
        const std::uint32_t sign = 1u << (h.bits - 1);
        const std::uint32_t mask = (1u << h.bits) - 1;
        u &= mask;
        v = static_cast<std::int32_t>(u ^ sign) - static_cast<std::int32_t>(sign);
      } else {
        v = static_cast<std::int32_t>(u & ((1u << h.bits) - 1));
      }
      out.counts[i] = v;
    }
    head_ = at + size;
    ++stats_.frames;
    return true;
  }
}

void FrameSequencer::reset() { *this = FrameSequencer(); }

void FrameSequencer::frame(const Frame& f, std::span<const int> channel_map, ScanSink& sink,
                           std::int64_t now) {
  if (failed_) return;
  const FrameHeader& h = f.header;
  auto event = [&](EventKind kind, std::uint64_t index, std::string text, std::uint64_t samples) {
    Event e = Event::make(kind, index, text, samples);
    e.host_time_ns = now;
    sink.onEvent(e);
  };
  if (!started_) {
    started_ = true;
    format_ = h;
    last_counter_ = h.first_scan;
    next_ = 0;
  } else if (!h.sameFormat(format_)) {
    failed_ = true;
    event(EventKind::kError, next_,
          "the board changed its frame format mid-stream (channels, bits, rate or Vref): "
          "restart the recording",
          0);
    return;
  }
  const auto delta = static_cast<std::int32_t>(h.first_scan - last_counter_);
  if (delta < 0) {
    // Late: everything it holds was delivered or reported lost already.
    ++stats_.late_frames;
    event(EventKind::kWarning, next_,
          "a frame arrived late (scan counter " + std::to_string(h.first_scan) + ", " +
              std::to_string(-static_cast<std::int64_t>(delta)) +
              " scans behind): dropped, its scans stay counted as lost",
          0);
    return;
  }
  if (delta > 0) {
    stats_.gap_scans += static_cast<std::uint64_t>(delta);
    event(EventKind::kGap, next_,
          "serial frames lost (scan counter jumped from " + std::to_string(last_counter_) + " to " +
              std::to_string(h.first_scan) + ")",
          static_cast<std::uint64_t>(delta));
    next_ += static_cast<std::uint64_t>(delta);
  }
  const double vpc = h.voltsPerCount();
  const std::size_t channels = channel_map.size();
  for (std::size_t s = 0; s < h.scans; ++s) {
    const std::int32_t* counts = f.counts.data() + s * h.channels;
    for (std::size_t c = 0; c < channels; ++c) {
      scan_[c] = static_cast<double>(counts[channel_map[c]]) * vpc;
    }
    sink.onScan(next_ + s, scan_.data());
  }
  stats_.scans += h.scans;
  next_ += h.scans;
  last_counter_ = h.first_scan + h.scans;
}

}  // namespace geste::acq::serial
