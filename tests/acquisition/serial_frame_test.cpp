// The Geste serial frame against an independent oracle (make_serial_frame_examples.py: struct
// and Python's binascii CRC), the decoder's resynchronisation (garbage, bad CRCs, impossible
// headers, bytes arriving one at a time or in random pieces) and the sequencer's rules (gaps
// counted, late and repeated frames dropped, a format change fatal), with a seeded property loop
// checking that nothing is invented and every lost scan is counted.

#include "acquisition/serial_frame.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace geste::acq::serial {
namespace {

// From make_serial_frame_examples.py.
const std::vector<std::uint8_t> kUnipolar12 = {
    0xA5, 0x5A, 0x01, 0x00, 0x0C, 0x02, 0x02, 0xE8, 0x03, 0x00, 0x00, 0xA0, 0x86, 0x01, 0x00,
    0xA0, 0x5A, 0x32, 0x00, 0x00, 0x08, 0x00, 0x04, 0xFF, 0x0F, 0x00, 0x00, 0x36, 0x9F};
const std::vector<std::uint8_t> kBipolar24 = {0xA5, 0x5A, 0x01, 0x01, 0x18, 0x01, 0x01, 0x07,
                                              0x00, 0x00, 0x00, 0x40, 0x42, 0x0F, 0x00, 0x80,
                                              0x96, 0x98, 0x00, 0x79, 0x29, 0xED, 0xBB, 0xB4};

TEST(SerialFrame, CrcCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc16CcittFalse(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())),
            0x29B1);
}

TEST(SerialFrame, EncodesTheOraclesBytes) {
  FrameHeader h;
  h.bits = 12;
  h.channels = 2;
  h.scans = 2;
  h.first_scan = 1000;
  h.rate_mhz = 100000;
  h.vref_uv = 3300000;
  const std::vector<std::int32_t> counts = {2048, 1024, 4095, 0};
  EXPECT_EQ(encodeFrame(h, counts), kUnipolar12);
  FrameHeader b;
  b.flags = 1;
  b.bits = 24;
  b.channels = 1;
  b.scans = 1;
  b.first_scan = 7;
  b.rate_mhz = 1000000;
  b.vref_uv = 10000000;
  const std::vector<std::int32_t> one = {-1234567};
  EXPECT_EQ(encodeFrame(b, one), kBipolar24);
}

TEST(SerialFrame, DecodesTheOraclesBytes) {
  FrameDecoder d;
  d.push(kUnipolar12);
  d.push(kBipolar24);
  Frame f;
  ASSERT_TRUE(d.next(f));
  EXPECT_EQ(f.header.first_scan, 1000u);
  EXPECT_DOUBLE_EQ(f.header.rateHz(), 100.0);
  EXPECT_EQ(f.counts[0], 2048);
  EXPECT_EQ(f.counts[2], 4095);
  EXPECT_DOUBLE_EQ(f.header.voltsPerCount(), 3.3 / 4096.0);
  ASSERT_TRUE(d.next(f));
  EXPECT_TRUE(f.header.bipolar());
  EXPECT_EQ(f.counts[0], -1234567);
  EXPECT_DOUBLE_EQ(f.header.voltsPerCount(), 10.0 / 8388608.0);
  EXPECT_FALSE(d.next(f));
  EXPECT_EQ(d.stats().frames, 2u);
  EXPECT_EQ(d.stats().skipped_bytes, 0u);
}

TEST(SerialFrame, ResynchronisesAfterGarbageBadCrcAndFalseSync) {
  std::vector<std::uint8_t> stream = {0x00, 0xA5, 0x13, 0xA5, 0x5A, 0x07};  // a false sync
  stream.insert(stream.end(), kUnipolar12.begin(), kUnipolar12.end());
  auto garbled = kUnipolar12;
  garbled[20] ^= 0x04;  // a flipped bit: CRC fails
  stream.insert(stream.end(), garbled.begin(), garbled.end());
  stream.insert(stream.end(), kBipolar24.begin(), kBipolar24.end());
  // One byte at a time: a frame may be cut anywhere.
  FrameDecoder d;
  Frame f;
  std::vector<std::uint32_t> got;
  for (std::uint8_t b : stream) {
    d.push(std::span(&b, 1));
    while (d.next(f)) got.push_back(f.header.first_scan);
  }
  EXPECT_EQ(got, (std::vector<std::uint32_t>{1000, 7}));
  EXPECT_EQ(d.stats().bad_crc, 1u);
  EXPECT_GE(d.stats().bad_headers, 1u);
}

TEST(SerialFrame, HeaderChecks) {
  FrameHeader h;
  std::string why;
  EXPECT_TRUE(h.isValid(&why)) << why;
  h.bits = 25;
  EXPECT_FALSE(h.isValid(&why));
  h.bits = 16;
  h.channels = 33;
  EXPECT_FALSE(h.isValid(&why));
  h.channels = 32;
  h.scans = 65;  // 32 x 65 x 2 = 4160 bytes > 4096
  EXPECT_FALSE(h.isValid(&why));
  EXPECT_NE(why.find("4096"), std::string::npos);
  h.scans = 64;
  EXPECT_TRUE(h.isValid(&why));
  h.rate_mhz = 0;
  EXPECT_FALSE(h.isValid(&why));
}

struct Collected : ScanSink {
  std::map<std::uint64_t, std::vector<double>> scans;
  std::vector<std::uint64_t> order;
  std::vector<Event> events;
  std::size_t channels = 0;
  void onScan(std::uint64_t i, const double* v) override {
    order.push_back(i);
    scans[i] = std::vector<double>(v, v + channels);
  }
  void onEvent(const Event& e) override { events.push_back(e); }
};

// The count of value i of the frame whose first scan is `first` (distinct per scan and channel).
std::int32_t countOf(std::uint32_t first, std::uint8_t channels, std::size_t i) {
  return static_cast<std::int32_t>((static_cast<std::uint64_t>(first) * channels + i) % 65536);
}

Frame makeFrame(std::uint32_t first, std::uint8_t scans, std::uint8_t channels = 3) {
  Frame f;
  f.header.bits = 16;
  f.header.channels = channels;
  f.header.scans = scans;
  f.header.first_scan = first;
  f.header.rate_mhz = 1000000;
  f.header.vref_uv = 5000000;
  for (std::size_t i = 0; i < f.header.values(); ++i) f.counts[i] = countOf(first, channels, i);
  return f;
}

TEST(SerialSequencer, GapsLateFramesAndFormatChanges) {
  FrameSequencer q;
  Collected out;
  out.channels = 2;
  const std::vector<int> map = {2, 0};      // output channel 0 is the board's ch2
  q.frame(makeFrame(500, 4), map, out, 0);  // index 0..3
  q.frame(makeFrame(504, 4), map, out, 0);  // 4..7
  q.frame(makeFrame(512, 4), map, out, 0);  // 508..511 lost: gap of 4, then 12..15
  q.frame(makeFrame(508, 4), map, out, 0);  // late: dropped
  q.frame(makeFrame(512, 4), map, out, 0);  // repeated: dropped
  q.frame(makeFrame(516, 2), map, out, 0);  // 16..17
  ASSERT_EQ(out.events.size(), 3u);
  EXPECT_EQ(out.events[0].kind, EventKind::kGap);
  EXPECT_EQ(out.events[0].sample_index, 8u);
  EXPECT_EQ(out.events[0].samples, 4u);
  EXPECT_EQ(out.events[1].kind, EventKind::kWarning);
  EXPECT_EQ(out.events[2].kind, EventKind::kWarning);
  std::vector<std::uint64_t> expected = {0, 1, 2, 3, 4, 5, 6, 7, 12, 13, 14, 15, 16, 17};
  EXPECT_EQ(out.order, expected);
  const double vpc = 5.0 / 65536.0;
  EXPECT_EQ(out.scans[12][0], static_cast<double>(countOf(512, 3, 2)) * vpc);
  EXPECT_EQ(out.scans[12][1], static_cast<double>(countOf(512, 3, 0)) * vpc);
  EXPECT_EQ(q.stats().late_frames, 2u);
  Frame other = makeFrame(518, 1);
  other.header.rate_mhz = 2000000;
  q.frame(other, map, out, 0);
  EXPECT_TRUE(q.failed());
  EXPECT_EQ(out.events.back().kind, EventKind::kError);
}

TEST(SerialSequencer, CounterWrapsPast2To32) {
  FrameSequencer q;
  Collected out;
  out.channels = 1;
  const std::vector<int> map = {0};
  q.frame(makeFrame(0xFFFFFFFEu, 4, 1), map, out, 0);
  q.frame(makeFrame(2, 4, 1), map, out, 0);
  EXPECT_TRUE(out.events.empty());
  EXPECT_EQ(out.order.back(), 7u);
}

TEST(SerialSequencer, RandomGarbleDropReorderNeverInventsAndCountsEveryLoss) {
  // Seeded: frames dropped, garbled (a bit flipped), swapped with the next one, garbage between
  // them, the bytes cut in random pieces. Delivered: exactly the frames that arrive intact and
  // are not behind a newer one, with their own volts; every scan missing before the last one
  // delivered is in a kGap.
  std::mt19937 prng(42);
  enum Fate { kGood, kDropped, kGarbled };
  for (int trial = 0; trial < 30; ++trial) {
    const auto channels = static_cast<std::uint8_t>(1 + prng() % 8);
    const auto scans = static_cast<std::uint8_t>(1 + prng() % 20);
    const std::uint32_t start = prng();
    const std::size_t n = 80;
    std::vector<Fate> fate(n, kGood);
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = k;
    for (std::size_t k = 1; k + 2 < n; ++k) {
      const int r = static_cast<int>(prng() % 12);
      if (r == 0) fate[k] = kDropped;
      if (r == 1) fate[k] = kGarbled;
      if (r == 2) std::swap(order[k], order[k + 1]), ++k;
    }
    std::vector<std::uint8_t> stream;
    std::vector<bool> delivered(n, false);
    std::uint64_t highest = 0;
    for (std::size_t k : order) {
      if (prng() % 5 == 0) {
        for (int g = 0; g < 7; ++g) stream.push_back(static_cast<std::uint8_t>(prng()));
      }
      if (fate[k] == kDropped) continue;
      const std::uint32_t first = start + static_cast<std::uint32_t>(k * scans);
      const Frame f = makeFrame(first, scans, channels);
      auto bytes = encodeFrame(f.header, std::span(f.counts.data(), f.header.values()));
      if (fate[k] == kGarbled) {
        bytes[kHeaderBytes + prng() % (bytes.size() - kHeaderBytes - 2)] ^= 0x20;
      } else if ((k + 1) * scans > highest) {
        delivered[k] = true;
        highest = (k + 1) * scans;
      }
      stream.insert(stream.end(), bytes.begin(), bytes.end());
    }
    FrameDecoder d;
    FrameSequencer q;
    Collected out;
    out.channels = channels;
    std::vector<int> map(channels);
    for (int c = 0; c < channels; ++c) map[static_cast<std::size_t>(c)] = c;
    std::size_t at = 0;
    Frame f;
    while (at < stream.size()) {
      const std::size_t piece = std::min<std::size_t>(stream.size() - at, 1 + prng() % 300);
      d.push(std::span(stream).subspan(at, piece));
      at += piece;
      while (d.next(f)) q.frame(f, map, out, 0);
    }
    std::uint64_t expected_scans = 0;
    const double vpc = 5.0 / 65536.0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t first = start + static_cast<std::uint32_t>(k * scans);
      for (std::size_t s = 0; s < scans; ++s) {
        const std::uint64_t index = k * scans + s;
        ASSERT_EQ(out.scans.count(index) == 1, delivered[k]) << "trial " << trial << " frame " << k;
        if (!delivered[k]) continue;
        ++expected_scans;
        for (std::size_t c = 0; c < channels; ++c) {
          ASSERT_EQ(out.scans[index][c],
                    static_cast<double>(countOf(first, channels, s * channels + c)) * vpc);
        }
      }
    }
    EXPECT_EQ(out.scans.size(), expected_scans);
    std::uint64_t gaps = 0;
    for (const Event& e : out.events) gaps += e.kind == EventKind::kGap ? e.samples : 0;
    EXPECT_EQ(gaps + out.order.size(), out.order.back() + 1) << "trial " << trial;
    for (std::size_t i = 1; i < out.order.size(); ++i) ASSERT_LT(out.order[i - 1], out.order[i]);
  }
}

}  // namespace
}  // namespace geste::acq::serial
