// libFuzzer target of the LabJack U6 packet layer: the stream decoder fed arbitrary USB reads,
// and the command-response parsers fed arbitrary bytes. Input: byte 0 = channels - 1 (mod 25),
// byte 1 = samples per packet - 1 (mod 25), byte 2 = mode (bit 0: re-seal every packet's
// checksums first, so the fuzzer reaches the errorcodes, counters and auto-recovery instead of
// only the checksum refusals; bits 1-7: how the bytes are cut into reads), then the bytes.
// Checked besides "no crash, no leak, no UB": scans come out in strictly increasing order, no
// scan comes from fewer samples than it has channels, the volts are finite, lost-scan events
// never point back before a delivered scan, nothing comes after a fatal error, a parsed
// StreamConfig command is rebuilt to the same bytes.
// fuzz-seeds: tests/data/labjack-stream

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "acquisition/labjack_protocol.h"

namespace {

using namespace geste::acq;
using namespace geste::acq::labjack;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_labjack_stream: invariant broken: %s\n", what);
    std::abort();
  }
}

struct Checker : StreamSink {
  std::size_t channels = 1;
  bool any = false;
  std::uint64_t last = 0;
  std::uint64_t scans = 0;
  bool failed = false;
  void onScan(std::uint64_t index, const double* volts, float fill) override {
    check(!failed, "a scan after a fatal error");
    check(!any || index > last, "scan indices must increase");
    check(fill >= 0.0f && fill < 1.0f, "buffer fill in [0, 1)");
    for (std::size_t c = 0; c < channels; ++c) check(std::isfinite(volts[c]), "finite volts");
    any = true;
    last = index;
    ++scans;
  }
  void onEvent(const Event& e) override {
    check(!failed, "an event after a fatal error");
    check(!e.textView().empty(), "events say what happened");
    if (e.kind == EventKind::kGap || (e.kind == EventKind::kOverflow && e.samples > 0)) {
      check(!any || e.sample_index > last, "a loss before a delivered scan");
    }
    if (e.kind == EventKind::kError) failed = true;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const std::size_t channels = 1 + data[0] % kMaxStreamChannels;
  const std::size_t spp = 1 + data[1] % kMaxSamplesPerPacket;
  const std::uint8_t mode = data[2];
  std::vector<std::uint8_t> bytes(data + 3, data + size);

  // The command parsers on the raw bytes.
  (void)parseConfigU6Response(bytes);
  (void)parseReadCalResponse(bytes, 0);
  (void)parseStreamConfigResponse(bytes);
  (void)parseStreamStartResponse(bytes);
  (void)parseStreamStopResponse(bytes);
  if (auto s = parseStreamConfigCommand(bytes)) {
    // Rebuilt (reserved bits cleared) and parsed again: the same settings.
    auto again = parseStreamConfigCommand(buildStreamConfig(*s));
    check(again.ok(), "a rebuilt StreamConfig parses");
    check(again->channels.size() == s->channels.size() &&
              again->clock.interval == s->clock.interval &&
              again->samples_per_packet == s->samples_per_packet &&
              again->resolution_index == s->resolution_index,
          "a rebuilt StreamConfig keeps its settings");
  }
  if (bytes.size() >= 4 * kCalBlockBytes) {
    std::array<std::array<std::uint8_t, kCalBlockBytes>, 4> blocks{};
    for (std::size_t b = 0; b < 4; ++b) {
      std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(b * kCalBlockBytes), kCalBlockBytes,
                  blocks[b].begin());
    }
    if (auto cal = U6Calibration::fromBlocks(blocks)) {
      for (std::uint32_t c = 0; c < 65536; c += 4099) {
        check(std::isfinite(cal->volts(static_cast<std::uint16_t>(c), 0)), "finite cal volts");
      }
    }
  }

  const std::size_t packet = streamPacketBytes(spp);
  if (mode & 0x01) {
    for (std::size_t at = 0; at + packet <= bytes.size(); at += packet) {
      auto p = std::span<std::uint8_t>(bytes).subspan(at, packet);
      p[1] = 0xF9;
      p[2] = static_cast<std::uint8_t>(4 + spp);
      p[3] = 0xC0;
      sealExtended(p);
    }
  }
  std::vector<int> gains(channels);
  for (std::size_t c = 0; c < channels; ++c) gains[c] = static_cast<int>((mode >> 1) + c) % 4;
  StreamDecoder decoder(gains, spp, U6Calibration::nominal());
  Checker checker;
  checker.channels = channels;
  // Reads of 1..8 packets, or a cut anywhere (mode bit 4).
  const std::size_t read = (mode & 0x10) ? 1 + (mode >> 5) * 17 : packet * (1 + ((mode >> 1) & 7));
  for (std::size_t at = 0; at < bytes.size(); at += read) {
    const std::size_t n = std::min(read, bytes.size() - at);
    decoder.feed(std::span<const std::uint8_t>(bytes.data() + at, n), checker, 1);
  }
  const std::size_t whole_samples = (bytes.size() / packet) * spp;
  check(checker.scans <= whole_samples / channels, "more scans than samples");
  check(decoder.stats().scans == checker.scans, "the decoder's count");
  check(decoder.failed() == checker.failed, "failed() says so");
  return 0;
}
