// The U6 packet layer against the User's Guide's definitions: checksums worked by hand from
// their definition (section 5.1), the StreamConfig of LabJack's own stream example laid out byte
// by byte from the guide's table, the 32.32 fixed-point format, the nominal calibration, and
// the stream decoder fed hand-built packets (scans across packets, lost and corrupt packets,
// auto-recovery, errorcodes), with a seeded property loop checking that exactly the complete
// scans come out, with their volts, and the rest is reported lost.

#include "acquisition/labjack_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>

namespace geste::acq::labjack {
namespace {

TEST(LabJackChecksum, Checksum8FoldsTheCarryTwice) {
  // Bytes 1..5 = FF FF 01 00 00: sum 0x1FF -> 0xFF + 0x01 = 0x100 -> 0x00 + 0x01 = 0x01.
  const std::array<std::uint8_t, 6> a = {0, 0xFF, 0xFF, 0x01, 0x00, 0x00};
  EXPECT_EQ(extendedChecksum8(a), 0x01);
  // FF x5: 0x4FB -> 0xFB + 0x04 = 0xFF.
  const std::array<std::uint8_t, 6> b = {0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_EQ(extendedChecksum8(b), 0xFF);
  // A normal command sums everything after byte 0: StreamStart is A8 A8 in the guide.
  EXPECT_EQ(buildStreamStart(), (std::array<std::uint8_t, 2>{0xA8, 0xA8}));
  EXPECT_EQ(buildStreamStop(), (std::array<std::uint8_t, 2>{0xB0, 0xB0}));
}

TEST(LabJackChecksum, Checksum16IsThePlainSumFromByte6) {
  std::vector<std::uint8_t> p(40, 0);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>(200 + i);
  unsigned sum = 0;
  for (std::size_t i = 6; i < p.size(); ++i) sum += p[i];
  EXPECT_EQ(extendedChecksum16(p), sum & 0xFFFF);
}

TEST(LabJackCommands, ConfigU6ReadOnly) {
  // F8 0A 08, WriteMask 0: Checksum16 = 0, Checksum8 = F8 + 0A + 08 = 0x10A -> 0x0B.
  const auto c = buildConfigU6();
  ASSERT_EQ(c.size(), 26u);
  EXPECT_EQ(c[0], 0x0B);
  EXPECT_EQ(c[1], 0xF8);
  EXPECT_EQ(c[2], 0x0A);
  EXPECT_EQ(c[3], 0x08);
  for (std::size_t i = 4; i < c.size(); ++i) EXPECT_EQ(c[i], 0) << i;
}

TEST(LabJackCommands, StreamConfigOfLabJacksFiveChannelExample) {
  // LabJack's u6Stream example: 5 channels AIN0-AIN4 at gain x1, resolution index 1, 25 samples
  // per packet, automatic settling, 4 MHz clock, interval 4000 (1 kHz). Byte table of the
  // guide's StreamConfig; checksums by hand: bytes 6.. sum to 0xD8, and F8+09+11+D8+00 = 0x1EA
  // -> 0xEB.
  StreamSettings s;
  for (std::uint8_t k = 0; k < 5; ++k) s.channels.push_back({k, 0, false});
  s.resolution_index = 1;
  s.samples_per_packet = 25;
  s.clock.interval = 4000;
  const std::vector<std::uint8_t> expected = {0xEB, 0xF8, 0x09, 0x11, 0xD8, 0x00, 0x05, 0x01,
                                              0x19, 0x00, 0x00, 0x00, 0xA0, 0x0F, 0x00, 0x00,
                                              0x01, 0x00, 0x02, 0x00, 0x03, 0x00, 0x04, 0x00};
  EXPECT_EQ(buildStreamConfig(s), expected);
  auto back = parseStreamConfigCommand(expected);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->channels.size(), 5u);
  EXPECT_EQ(back->clock.interval, 4000);
  EXPECT_DOUBLE_EQ(back->clock.rateHz(), 1000.0);
}

TEST(LabJackCommands, ChannelOptionsBits) {
  EXPECT_EQ((StreamChannel{2, 3, true}.options()), 0x80 | 0x30);
  EXPECT_EQ((StreamChannel{2, 1, false}.options()), 0x10);
}

TEST(LabJackCommands, ConfigU6ResponseFields) {
  // LabJackPython's documented example: serial 360005087, firmware 0.88, bootloader 6.15,
  // hardware 2.0, local ID 1, product 6, VersionInfo 4.
  U6Identity id;
  id.serial_number = 360005087;
  id.product_id = 6;
  id.local_id = 1;
  id.firmware_major = 0;
  id.firmware_minor = 88;
  id.bootloader_major = 6;
  id.bootloader_minor = 15;
  id.hardware_major = 2;
  id.version_info = 4;
  const auto r = buildConfigU6Response(id);
  // Serial number little-endian at bytes 15-18: 360005087 = 0x15753DDF.
  EXPECT_EQ(r[15], 0xDF);
  EXPECT_EQ(r[16], 0x3D);
  EXPECT_EQ(r[17], 0x75);
  EXPECT_EQ(r[18], 0x15);
  EXPECT_EQ(r[19], 6);
  EXPECT_EQ(r[10], 0);  // firmware major
  EXPECT_EQ(r[9], 88);  // firmware minor
  auto parsed = parseConfigU6Response(r);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->serial_number, 360005087u);
  EXPECT_EQ(parsed->firmware(), "0.88");
  EXPECT_EQ(parsed->model(), "LabJack U6");
  id.version_info = 12;
  EXPECT_EQ(id.model(), "LabJack U6-Pro");
}

TEST(LabJackCommands, ResponsesAreChecked) {
  auto r = buildConfigU6Response(U6Identity{});
  auto bad = r;
  bad[20] ^= 1;  // a data byte: Checksum16 no longer matches
  auto e = parseConfigU6Response(bad);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("Checksum16"), std::string::npos) << e.error().message;
  bad = r;
  bad[0] ^= 1;
  EXPECT_NE(parseConfigU6Response(bad).error().message.find("Checksum8"), std::string::npos);
  EXPECT_NE(parseConfigU6Response(std::span(r).first(20)).error().message.find("short"),
            std::string::npos);
  const std::array<std::uint8_t, 2> b8 = {0xB8, 0xB8};
  EXPECT_NE(parseConfigU6Response(b8).error().message.find("0xB8"), std::string::npos);
  const auto error_response = buildConfigU6Response(U6Identity{}, 50);
  EXPECT_NE(parseConfigU6Response(error_response).error().message.find("STREAM_CONFIG_INVALID"),
            std::string::npos);
  EXPECT_TRUE(parseStreamConfigResponse(buildStreamConfigResponse(0)));
  EXPECT_NE(parseStreamConfigResponse(buildStreamConfigResponse(58))
                .error()
                .message.find("STREAM_SCAN_RATE_INVALID (58)"),
            std::string::npos);
  EXPECT_EQ(*parseStreamStartResponse(buildStreamStartResponse(0)), 0);
  EXPECT_EQ(*parseStreamStopResponse(buildStreamStopResponse(52)), 52);
  EXPECT_FALSE(parseStreamStartResponse(buildStreamStopResponse(0)));  // B1 is not A9
}

TEST(LabJackCalibration, FixedPoint3232) {
  // 33523 = 0x82F3: no fraction, whole part little-endian in bytes 4-7.
  EXPECT_EQ(doubleToFixedPoint(33523.0),
            (std::array<std::uint8_t, 8>{0, 0, 0, 0, 0xF3, 0x82, 0, 0}));
  EXPECT_EQ(doubleToFixedPoint(-1.0),
            (std::array<std::uint8_t, 8>{0, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(doubleToFixedPoint(0.5), (std::array<std::uint8_t, 8>{0, 0, 0, 0x80, 0, 0, 0, 0}));
  // -10.5 = -11 + 0.5.
  const std::array<std::uint8_t, 8> m = {0, 0, 0, 0x80, 0xF5, 0xFF, 0xFF, 0xFF};
  EXPECT_EQ(fixedPointToDouble(std::span<const std::uint8_t, 8>(m)), -10.5);
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(-40000.0, 40000.0);
  for (int i = 0; i < 1000; ++i) {
    const double v = u(prng);
    const auto b = doubleToFixedPoint(v);
    const double back = fixedPointToDouble(std::span<const std::uint8_t, 8>(b));
    EXPECT_LE(std::fabs(back - v), 1.0 / 4294967296.0) << v;
  }
}

TEST(LabJackCalibration, NominalConversionAndBlocks) {
  const U6Calibration n = U6Calibration::nominal();
  EXPECT_EQ(n.volts(33523, 0), 0.0);
  EXPECT_NEAR(n.volts(65535, 0), (65535.0 - 33523.0) * 3.1580578e-4, 1e-12);
  EXPECT_NEAR(n.volts(0, 0), -33523.0 * 3.158058e-4, 1e-12);
  EXPECT_NEAR(n.volts(65535, 0), 10.1096, 1e-4);  // the ±10 V range reaches a little past 10 V
  EXPECT_NEAR(n.volts(0, 0), -10.5868, 1e-4);
  std::string why;
  EXPECT_TRUE(n.isValid(&why)) << why;
  // The flash layout round trip (blocks 0-3), and counts() inverting volts() to one count.
  auto back = U6Calibration::fromBlocks(n.toBlocks());
  ASSERT_TRUE(back) << back.error().message;
  for (std::size_t g = 0; g < 4; ++g) {
    EXPECT_NEAR(back->positive_slope_V[g], n.positive_slope_V[g], 1e-9);
    EXPECT_NEAR(back->center_counts[g], n.center_counts[g], 1e-9);
  }
  for (int g = 0; g < 4; ++g) {
    for (std::uint32_t c = 0; c <= 65535; c += 97) {
      const double v = n.volts(static_cast<std::uint16_t>(c), g);
      EXPECT_EQ(n.counts(v, g), c) << "gain " << g;
    }
  }
  // A blank memory (all 0xFF) is refused, not used.
  std::array<std::array<std::uint8_t, kCalBlockBytes>, 4> blank{};
  for (auto& b : blank) b.fill(0xFF);
  EXPECT_FALSE(U6Calibration::fromBlocks(blank));
}

TEST(LabJackStreamConfig, GainAndClock) {
  EXPECT_EQ(gainIndexForRange(10.0), 0);
  EXPECT_EQ(gainIndexForRange(5.0), 0);
  EXPECT_EQ(gainIndexForRange(1.0), 1);
  EXPECT_EQ(gainIndexForRange(0.05), 2);
  EXPECT_EQ(gainIndexForRange(0.01), 3);
  EXPECT_EQ(gainIndexForRange(12.0), -1);
  for (double rate : {10000.0, 1000.0, 200.0, 50000.0, 0.5}) {
    auto c = chooseScanClock(rate);
    ASSERT_TRUE(c);
    EXPECT_DOUBLE_EQ(c->rateHz(), rate) << rate;
  }
  auto odd = chooseScanClock(333.0);  // 4e6 / 12012 = 333.000333 Hz is the nearest
  ASSERT_TRUE(odd);
  EXPECT_NEAR(odd->rateHz(), 333.0, 0.001);
  EXPECT_FALSE(chooseScanClock(0.1));
  EXPECT_FALSE(chooseScanClock(-1.0));
}

// ---------------------------------------------------------------------------------------------
// The decoder.

struct Collected : StreamSink {
  std::map<std::uint64_t, std::vector<double>> scans;
  std::vector<std::uint64_t> order;
  std::vector<Event> events;
  std::size_t channels = 0;
  void onScan(std::uint64_t index, const double* volts, float) override {
    order.push_back(index);
    scans[index] = std::vector<double>(volts, volts + channels);
  }
  void onEvent(const Event& e) override { events.push_back(e); }
  std::uint64_t lostIn(EventKind kind) const {
    std::uint64_t n = 0;
    for (const Event& e : events) n += e.kind == kind ? e.samples : 0;
    return n;
  }
};

// The raw count of sample `k` of the stream (distinct per scan and channel).
std::uint16_t rawOf(std::uint64_t k) { return static_cast<std::uint16_t>(1000 + (k * 37) % 60000); }

std::vector<std::uint8_t> makePackets(std::uint64_t first_sample, std::size_t packets,
                                      std::uint8_t first_counter, std::uint8_t errorcode = 0) {
  std::vector<std::uint8_t> out(packets * streamPacketBytes(25));
  for (std::size_t p = 0; p < packets; ++p) {
    StreamPacket sp;
    sp.samples = 25;
    sp.packet_counter = static_cast<std::uint8_t>(first_counter + p);
    sp.errorcode = errorcode;
    for (std::size_t i = 0; i < 25; ++i) sp.raw[i] = rawOf(first_sample + p * 25 + i);
    buildStreamPacket(sp, std::span(out).subspan(p * streamPacketBytes(25)));
  }
  return out;
}

TEST(LabJackStreamDecoder, ScansAcrossPacketsInOrder) {
  const U6Calibration cal = U6Calibration::nominal();
  StreamDecoder d(std::vector<int>(7, 0), 25, cal);
  Collected out;
  out.channels = 7;
  const auto bytes = makePackets(0, 14, 0);  // 350 samples = 50 scans of 7
  d.feed(bytes, out, 0);
  ASSERT_EQ(out.scans.size(), 50u);
  EXPECT_TRUE(out.events.empty());
  for (std::uint64_t s = 0; s < 50; ++s) {
    for (std::size_t c = 0; c < 7; ++c) {
      EXPECT_EQ(out.scans[s][c], cal.volts(rawOf(s * 7 + c), 0)) << s << " " << c;
    }
  }
  EXPECT_EQ(d.nextScanIndex(), 50u);
}

TEST(LabJackStreamDecoder, DecodesPacketsBuiltByAnIndependentImplementation) {
  // tests/data/labjack-stream/seven-channels.bin: 8 packets written by
  // tests/fuzz/make_device_seeds.py (Python struct, the guide's checksums), counts
  // (33523 + 97 k) mod 65536; after 3 bytes of fuzz-target settings.
  std::FILE* f = std::fopen(GESTE_TEST_DATA_DIR "/labjack-stream/seven-channels.bin", "rb");
  ASSERT_NE(f, nullptr);
  std::vector<std::uint8_t> bytes(4096);
  bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
  std::fclose(f);
  ASSERT_EQ(bytes.size(), 3u + 8u * 64u);
  const U6Calibration cal = U6Calibration::nominal();
  StreamDecoder d(std::vector<int>(7, 0), 25, cal);
  Collected out;
  out.channels = 7;
  d.feed(std::span(bytes).subspan(3), out, 0);
  EXPECT_TRUE(out.events.empty());
  EXPECT_EQ(d.stats().bad_packets, 0u);
  ASSERT_EQ(out.scans.size(), 200u / 7u);
  for (std::uint64_t s = 0; s < out.scans.size(); ++s) {
    for (std::size_t c = 0; c < 7; ++c) {
      const auto k = s * 7 + c;
      EXPECT_EQ(out.scans[s][c], cal.volts(static_cast<std::uint16_t>((33523 + 97 * k) % 65536), 0));
    }
  }
}

TEST(LabJackStreamDecoder, LostPacketLosesExactlyTheScansItTouched) {
  StreamDecoder d(std::vector<int>(7, 0), 25, U6Calibration::nominal());
  Collected out;
  out.channels = 7;
  auto a = makePackets(0, 2, 0);   // samples 0..49: scans 0..6 whole, scan 7 has 1 of 7
  auto b = makePackets(75, 2, 3);  // packet 2 (samples 50..74) missing
  d.feed(a, out, 0);
  d.feed(b, out, 0);
  // Samples 50..74 lost: scans 7 (49..55) .. 10 (70..76) are incomplete -> 4 scans lost.
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].kind, EventKind::kGap);
  EXPECT_EQ(out.events[0].sample_index, 7u);
  EXPECT_EQ(out.events[0].samples, 4u);
  std::set<std::uint64_t> got(out.order.begin(), out.order.end());
  for (std::uint64_t s = 7; s <= 10; ++s) EXPECT_FALSE(got.count(s)) << s;
  EXPECT_TRUE(got.count(6));
  EXPECT_TRUE(got.count(11));            // samples 77..83: whole
  EXPECT_EQ(*got.rbegin(), 16u);         // samples up to 124: scan 17 ends at 125 -> not complete
  EXPECT_EQ(out.order.size() + 4, 17u);  // 0..16 minus 4 lost
}

TEST(LabJackStreamDecoder, CorruptPacketIsAWarningAndAGap) {
  StreamDecoder d(std::vector<int>(5, 0), 25, U6Calibration::nominal());
  Collected out;
  out.channels = 5;
  auto bytes = makePackets(0, 3, 0);
  bytes[streamPacketBytes(25) + 20] ^= 0x01;  // a sample byte of packet 1
  d.feed(bytes, out, 0);
  ASSERT_EQ(out.events.size(), 2u);
  EXPECT_EQ(out.events[0].kind, EventKind::kWarning);
  EXPECT_NE(out.events[0].textView().find("Checksum16"), std::string_view::npos);
  EXPECT_EQ(out.events[1].kind, EventKind::kGap);
  EXPECT_EQ(out.events[1].sample_index, 5u);  // 25 samples = scans 5..9, aligned
  EXPECT_EQ(out.events[1].samples, 5u);
  EXPECT_EQ(out.scans.size(), 10u);
  EXPECT_EQ(d.stats().bad_packets, 1u);
}

TEST(LabJackStreamDecoder, ShortReadFragmentIsReported) {
  StreamDecoder d(std::vector<int>(5, 0), 25, U6Calibration::nominal());
  Collected out;
  out.channels = 5;
  auto bytes = makePackets(0, 2, 0);
  bytes.resize(64 + 30);
  d.feed(bytes, out, 0);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_NE(out.events[0].textView().find("30 bytes"), std::string_view::npos);
  EXPECT_EQ(out.scans.size(), 5u);
  d.feed(makePackets(50, 1, 2), out, 0);
  ASSERT_EQ(out.events.size(), 2u);
  EXPECT_EQ(out.events[1].kind, EventKind::kGap);
  EXPECT_EQ(out.events[1].samples, 5u);
}

TEST(LabJackStreamDecoder, AutoRecoveryDummyScanAndDiscardedCount) {
  // 5 channels: packet 0 normal, 1-2 errorcode 59 (buffered data, valid), packet 3 the report
  // (60): its first 5 samples continue scan 15..., then the dummy scan, then new data.
  const U6Calibration cal = U6Calibration::nominal();
  StreamDecoder d(std::vector<int>(5, 0), 25, cal);
  Collected out;
  out.channels = 5;
  d.feed(makePackets(0, 1, 0), out, 0);
  d.feed(makePackets(25, 2, 1, kErrorStreamAutoRecoverActive), out, 0);
  // The report packet: samples 75..79 are scan 15, then 5 x 0xFFFF (the dummy, scan 16), then
  // 15 new samples = scans 16 + D .. D + 18, D = 9 discarded (the dummy included).
  StreamPacket r;
  r.samples = 25;
  r.packet_counter = 3;
  r.errorcode = kErrorStreamAutoRecoverReport;
  r.timestamp = 9;
  for (int i = 0; i < 5; ++i) r.raw[i] = rawOf(75 + i);
  for (int i = 5; i < 10; ++i) r.raw[i] = 0xFFFF;
  for (int i = 10; i < 25; ++i) r.raw[i] = rawOf(1000 + i);
  std::vector<std::uint8_t> bytes(64);
  buildStreamPacket(r, bytes);
  d.feed(bytes, out, 0);
  ASSERT_EQ(out.events.size(), 2u);
  EXPECT_EQ(out.events[0].kind, EventKind::kWarning);
  EXPECT_EQ(out.events[0].device_code, 59);
  EXPECT_EQ(out.events[1].kind, EventKind::kOverflow);
  EXPECT_EQ(out.events[1].device_code, 60);
  EXPECT_EQ(out.events[1].sample_index, 16u);
  EXPECT_EQ(out.events[1].samples, 9u);
  // Scans 0..15 (the buffered data included), then 25, 26, 27.
  std::vector<std::uint64_t> expected;
  for (std::uint64_t s = 0; s <= 15; ++s) expected.push_back(s);
  for (std::uint64_t s = 25; s <= 27; ++s) expected.push_back(s);
  EXPECT_EQ(out.order, expected);
  EXPECT_EQ(out.scans[25][0], cal.volts(rawOf(1010), 0));
  EXPECT_EQ(d.nextScanIndex(), 28u);
}

TEST(LabJackStreamDecoder, FatalErrorcodeEndsTheStream) {
  StreamDecoder d(std::vector<int>(5, 0), 25, U6Calibration::nominal());
  Collected out;
  out.channels = 5;
  d.feed(makePackets(0, 1, 0, kErrorStreamAutoRecoverOverflow), out, 0);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].kind, EventKind::kError);
  EXPECT_EQ(out.events[0].device_code, 63);
  EXPECT_TRUE(out.scans.empty());  // nothing from a packet the device called failed
  EXPECT_TRUE(d.failed());
  d.feed(makePackets(25, 1, 1), out, 0);
  EXPECT_TRUE(out.scans.empty());
  // Scan overlap (55) is reported and the data kept.
  StreamDecoder o(std::vector<int>(5, 0), 25, U6Calibration::nominal());
  Collected out2;
  out2.channels = 5;
  o.feed(makePackets(0, 1, 0, kErrorStreamScanOverlap), out2, 0);
  ASSERT_EQ(out2.events.size(), 1u);
  EXPECT_EQ(out2.events[0].kind, EventKind::kOverflow);
  EXPECT_EQ(out2.scans.size(), 5u);
}

TEST(LabJackStreamDecoder, CounterWrapsAt256) {
  StreamDecoder d(std::vector<int>(1, 0), 25, U6Calibration::nominal());
  Collected out;
  out.channels = 1;
  for (int p = 0; p < 600; ++p) {
    d.feed(makePackets(static_cast<std::uint64_t>(p) * 25, 1, static_cast<std::uint8_t>(p)), out,
           0);
  }
  EXPECT_TRUE(out.events.empty());
  EXPECT_EQ(out.scans.size(), 600u * 25u);
}

TEST(LabJackStreamDecoder, RandomLossesNeverInventAndAlwaysCount) {
  // Seeded property loop: packets dropped or corrupted at random, reads split at random. Every
  // scan delivered has exactly its own samples' volts, a scan is delivered iff all its samples
  // arrived, and delivered + reported lost = every scan up to the last complete one.
  std::mt19937 prng(42);
  const U6Calibration cal = U6Calibration::nominal();
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t channels = 1 + prng() % 12;
    StreamDecoder d(std::vector<int>(channels, 0), 25, cal);
    Collected out;
    out.channels = channels;
    std::vector<bool> sample_arrived;
    std::vector<std::uint8_t> stream;
    const int packets = 60 + static_cast<int>(prng() % 60);
    for (int p = 0; p < packets; ++p) {
      const int fate = static_cast<int>(prng() % 20);  // 0: dropped, 1: corrupt, else good
      auto bytes = makePackets(static_cast<std::uint64_t>(p) * 25, 1, static_cast<std::uint8_t>(p));
      if (fate == 1) bytes[30] ^= 0x10;
      for (int i = 0; i < 25; ++i) sample_arrived.push_back(fate > 1);
      if (fate != 0) stream.insert(stream.end(), bytes.begin(), bytes.end());
    }
    // Last packet always good so every loss is seen by a counter jump.
    const auto last = makePackets(static_cast<std::uint64_t>(packets) * 25, 1,
                                  static_cast<std::uint8_t>(packets));
    stream.insert(stream.end(), last.begin(), last.end());
    for (int i = 0; i < 25; ++i) sample_arrived.push_back(true);
    // Fed in reads of whole packets, 1..8 at a time.
    std::size_t at = 0;
    while (at < stream.size()) {
      const std::size_t n = std::min<std::size_t>(stream.size() - at, 64 * (1 + prng() % 8));
      d.feed(std::span(stream).subspan(at, n), out, 0);
      at += n;
    }
    const std::size_t total_scans = sample_arrived.size() / channels;
    std::uint64_t complete = 0;
    for (std::size_t s = 0; s < total_scans; ++s) {
      bool all = true;
      for (std::size_t c = 0; c < channels; ++c) all = all && sample_arrived[s * channels + c];
      ASSERT_EQ(out.scans.count(s) == 1, all) << "trial " << trial << " scan " << s;
      if (!all) continue;
      ++complete;
      for (std::size_t c = 0; c < channels; ++c) {
        ASSERT_EQ(out.scans[s][c], cal.volts(rawOf(s * channels + c), 0));
      }
    }
    EXPECT_EQ(out.scans.size(), complete);
    // The scans reported lost are exactly those missing before the last delivered one.
    const std::uint64_t last_delivered = out.order.back();
    EXPECT_EQ(out.lostIn(EventKind::kGap) + out.order.size(), last_delivered + 1)
        << "trial " << trial;
    for (std::size_t i = 1; i < out.order.size(); ++i) ASSERT_LT(out.order[i - 1], out.order[i]);
  }
}

}  // namespace
}  // namespace geste::acq::labjack
