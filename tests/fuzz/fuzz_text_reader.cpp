// libFuzzer target of the NI text / CSV reader. The reader streams files, so each input is
// written to a file in /dev/shm (memory, one per process) and read back, three ways: as it is,
// with --rate, and with a --columns spec. Besides "no crash, no leak, no UB", it checks what
// callers rely on — a session's channels have one finite value per row and a valid time base,
// a refusal names the file (and a line, for input errors), progress only goes forward and
// ends at 1 — and that a session it reads survives the CSV writer: written and read back, the
// channel values are the same bits.
// fuzz-seeds: tests/data/ni-text tests/data/csv

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/io/csv_writer.h"
#include "core/io/delimited_reader.h"
#include "fuzz_checks.h"

namespace {

using namespace geste;

std::string shmPath(const char* what) {
  return std::string("/dev/shm/geste_fuzz_text_") + std::to_string(::getpid()) + what;
}

const std::string& inputPath() {
  static const std::string path = [] {
    std::atexit([] {
      std::remove(shmPath(".txt").c_str());
      std::remove(shmPath(".csv").c_str());
    });
    return shmPath(".txt");
  }();
  return path;
}

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_text_reader: invariant broken: %s\n", what);
    std::abort();
  }
}

io::DelimitedReadTuning smallBuffers() {
  // 4 KiB chunks (inputs are up to 64 KiB, so lines meet chunk edges often) and lines up to
  // the largest input: the reader of readSession, with buffers that cost nothing under ASan.
  io::DelimitedReadTuning tuning;
  tuning.lines.chunk_bytes = 4096;
  tuning.lines.max_line_bytes = 1 << 16;
  return tuning;
}

void checkSession(const Session& s) {
  check(s.format == toString(SessionFormat::kNiText) || s.format == toString(SessionFormat::kCsv),
        "format ni-text or csv");
  for (const Channel& c : s.channels) check(!c.name.empty(), "every channel has a name");
  fuzz::checkSessionShape(s, check);
}

void checkCsvRoundTrip(const Session& s) {
  const std::string csv = shmPath(".csv");
  const Status written = io::writeSessionCsv(csv, s);
  if (!written.ok()) {
    // Only an absurd time base (times beyond a double) may stop the writer.
    check(written.error().kind == ErrorKind::kProcessing, "the writer refuses only bad values");
    return;
  }
  auto back = io::readDelimitedText(csv, {}, {}, smallBuffers());
  check(back.ok(), "the CSV writer's output reads back");
  check(back->rows() == s.rows(), "same rows after the CSV round trip");
  check(back->channels.size() == s.channels.size(), "same channels after the CSV round trip");
  for (std::size_t k = 0; k < s.channels.size(); ++k) {
    check(std::memcmp(back->channels[k].values.data(), s.channels[k].values.data(),
                      s.rows() * sizeof(double)) == 0,
          "the CSV round trip keeps every value's bits");
  }
}

void checkRead(const io::ReadOptions& base, bool round_trip) {
  double last_progress = -1.0;
  io::ReadOptions options = base;
  options.progress = [&](double f) {
    check(f >= last_progress && f >= 0.0 && f <= 1.0, "progress is in [0, 1], non-decreasing");
    last_progress = f;
    return true;
  };
  auto r = io::readDelimitedText(inputPath(), options, {}, smallBuffers());
  if (!r.ok()) {
    const Error& e = r.error();
    check(!e.message.empty(), "an error has a message");
    check(e.kind != ErrorKind::kCancelled && e.kind != ErrorKind::kProcessing,
          "an input, I/O or usage error");
    check(e.file == inputPath(), "an error names the file");
    if (e.kind == ErrorKind::kInput) check(e.line >= 1 && e.column >= 1, "a line and a column");
    return;
  }
  check(last_progress == 1.0, "progress ends at 1");
  checkSession(*r);
  if (round_trip) checkCsvRoundTrip(*r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(inputPath().c_str(), "wb");
  if (f == nullptr) return 0;
  const bool written = std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  if (!written) return 0;
  checkRead({}, true);
  // The other branch of every "no usable time" decision.
  io::ReadOptions with_rate;
  with_rate.rate_hz = 123.0;
  checkRead(with_rate, false);
  // --columns: roles decide, fewer or more roles than columns.
  io::ReadOptions with_columns;
  with_columns.columns = parseColumnSpec("time,ax,-,az").value();
  with_columns.rate_hz = 50.0;
  checkRead(with_columns, false);
  return 0;
}
