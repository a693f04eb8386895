// libFuzzer target of the Geste serial frame: the resynchronising decoder fed arbitrary bytes in
// arbitrary pieces, then the sequencer. Input: byte 0 seeds how the rest is cut (1..256-byte
// pieces), then the bytes. Checked besides "no crash, no leak, no UB": every frame decoded has a
// valid header and its counts in range, re-encoding it and decoding again gives it back, no
// more bytes are accounted for than were pushed, scan indices strictly increase, the volts are
// within ±Vref, and lost scans plus delivered ones equal the last index + 1.
// fuzz-seeds: tests/data/serial-frames

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "acquisition/serial_frame.h"

namespace {

using namespace geste::acq;
using namespace geste::acq::serial;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_serial_frame: invariant broken: %s\n", what);
    std::abort();
  }
}

struct Checker : ScanSink {
  std::size_t channels = 0;
  double vref = 0.0;
  bool any = false;
  std::uint64_t last = 0, scans = 0, lost = 0;
  void onScan(std::uint64_t index, const double* volts) override {
    check(!any || index > last, "scan indices must increase");
    for (std::size_t c = 0; c < channels; ++c) {
      check(std::isfinite(volts[c]) && std::fabs(volts[c]) <= vref * (1.0 + 1e-12),
            "|volts| <= Vref");
    }
    any = true;
    last = index;
    ++scans;
  }
  void onEvent(const Event& e) override {
    check(!e.textView().empty(), "events say what happened");
    if (e.kind == EventKind::kGap) {
      check(!any || e.sample_index > last, "a gap before a delivered scan");
      lost += e.samples;
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::uint32_t cut = data[0] * 2654435761u + 1;
  FrameDecoder decoder;
  FrameSequencer sequencer;
  Checker checker;
  std::vector<int> map;
  Frame frame;
  std::size_t at = 1;
  while (at < size) {
    cut = cut * 1103515245u + 12345u;
    const std::size_t n = std::min<std::size_t>(size - at, 1 + (cut >> 16) % 256);
    decoder.push(std::span<const std::uint8_t>(data + at, n));
    at += n;
    while (decoder.next(frame)) {
      const FrameHeader& h = frame.header;
      check(h.isValid(nullptr), "a decoded frame has a valid header");
      for (std::size_t i = 0; i < h.values(); ++i) {
        check(frame.counts[i] >= h.minCount() && frame.counts[i] <= h.maxCount(), "count range");
      }
      const std::vector<std::uint8_t> again =
          encodeFrame(h, std::span<const std::int32_t>(frame.counts.data(), h.values()));
      FrameDecoder second;
      second.push(again);
      Frame back;
      check(second.next(back), "a re-encoded frame decodes");
      check(std::equal(back.counts.begin(),
                       back.counts.begin() + static_cast<std::ptrdiff_t>(h.values()),
                       frame.counts.begin()),
            "a re-encoded frame gives its counts back");
      if (!sequencer.started()) {
        checker.channels = h.channels;
        checker.vref = h.vrefV();
        map.resize(h.channels);
        for (std::size_t c = 0; c < h.channels; ++c) map[c] = static_cast<int>(c);
      }
      sequencer.frame(frame, map, checker, 1);
    }
  }
  const FrameDecoderStats& s = decoder.stats();
  check(s.skipped_bytes + decoder.buffered() <= size - 1, "bytes accounted for");
  if (checker.any) check(checker.lost + checker.scans == checker.last + 1, "every loss counted");
  return 0;
}
