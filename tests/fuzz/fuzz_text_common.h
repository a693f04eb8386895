#pragma once
// The body of the delimited-text fuzz targets (fuzz_text_reader: NI text, fuzz_csv_reader:
// CSV): the reader's in-memory door read four ways, and the invariants every caller relies on.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "core/io/bad_rows.h"
#include "core/io/csv_writer.h"
#include "core/io/delimited_reader.h"
#include "fuzz_checks.h"

namespace geste::fuzz {

inline const char*& targetName() {
  static const char* name = "fuzz";
  return name;
}

inline void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "%s: invariant broken: %s\n", targetName(), what);
    std::abort();
  }
}

inline io::DelimitedReadTuning smallBuffers(std::string_view bytes) {
  // Lines up to the largest input, and the in-memory door: the reader of readSession, with
  // no file and no buffer to fill.
  io::DelimitedReadTuning tuning;
  tuning.lines.chunk_bytes = 4096;
  tuning.lines.max_line_bytes = 1 << 16;
  tuning.lines.bytes = bytes;
  return tuning;
}

// The CSV writer's output read back keeps every value's bits. The writer writes files, so
// this one round trip goes through /dev/shm; only inputs that read at all get here.
inline void checkCsvRoundTrip(const Session& s) {
  static const std::string csv =
      "/dev/shm/geste_fuzz_roundtrip_" + std::to_string(::getpid()) + ".csv";
  static const bool registered = [] {
    std::atexit([] { std::remove(csv.c_str()); });
    return true;
  }();
  (void)registered;
  const Status written = io::writeSessionCsv(csv, s);
  if (!written.ok()) {
    // Only an absurd time base (times beyond a double) may stop the writer.
    check(written.error().kind == ErrorKind::kProcessing, "the writer refuses only bad values");
    return;
  }
  io::DelimitedReadTuning tuning;
  tuning.lines.chunk_bytes = 4096;
  tuning.lines.max_line_bytes = 1 << 16;
  auto back = io::readDelimitedText(csv, {}, {}, tuning);
  check(back.ok(), "the CSV writer's output reads back");
  check(back->rows() == s.rows(), "same rows after the CSV round trip");
  check(back->channels.size() == s.channels.size(), "same channels after the CSV round trip");
  for (std::size_t k = 0; k < s.channels.size(); ++k) {
    check(std::memcmp(back->channels[k].values.data(), s.channels[k].values.data(),
                      s.rows() * sizeof(double)) == 0,
          "the CSV round trip keeps every value's bits");
  }
}

// One read; the session when it read.
inline std::optional<Session> checkRead(const std::string& name, std::string_view bytes,
                                        const io::ReadOptions& base) {
  double last_progress = -1.0;
  io::ReadOptions options = base;
  options.progress = [&](double f) {
    check(f >= last_progress && f >= 0.0 && f <= 1.0, "progress is in [0, 1], non-decreasing");
    last_progress = f;
    return true;
  };
  auto r = io::readDelimitedText(name, options, {}, smallBuffers(bytes));
  if (!r.ok()) {
    const Error& e = r.error();
    check(!e.message.empty(), "an error has a message");
    check(e.kind != ErrorKind::kCancelled && e.kind != ErrorKind::kProcessing,
          "an input, I/O or usage error");
    check(e.file == name, "an error names the file");
    if (e.kind == ErrorKind::kInput) check(e.line >= 1 && e.column >= 1, "a line and a column");
    if (options.skip_bad_rows) {
      check(e.fixed_by != Option::kSkipBadRows, "with skip_bad_rows no row error is left");
    }
    return std::nullopt;
  }
  check(last_progress == 1.0, "progress ends at 1");
  check(r->format == toString(SessionFormat::kNiText) || r->format == toString(SessionFormat::kCsv),
        "format ni-text or csv");
  for (const Channel& c : r->channels) check(!c.name.empty(), "every channel has a name");
  checkSessionShape(*r, check);
  std::size_t listed = 0;
  for (const std::string& w : r->warnings) listed += w.find("skipped a damaged row") != std::string::npos;
  check(listed == std::min(r->skipped_rows, io::kListedBadRows), "the first rows left out are listed");
  if (!options.skip_bad_rows) check(r->skipped_rows == 0, "no row left out unless asked");
  return std::move(*r);
}

inline void fuzzDelimited(const std::string& name, std::string_view bytes, const char* target) {
  targetName() = target;
  auto plain = checkRead(name, bytes, {});
  if (plain) checkCsvRoundTrip(*plain);
  // The other branch of every "no usable time" decision.
  io::ReadOptions with_rate;
  with_rate.rate_hz = 123.0;
  checkRead(name, bytes, with_rate);
  // --columns: roles decide, fewer or more roles than columns.
  io::ReadOptions with_columns;
  with_columns.columns = parseColumnSpec("time,ax,-,az").value();
  with_columns.rate_hz = 50.0;
  checkRead(name, bytes, with_columns);
  // --skip-bad-rows: a file that read as it is reads the same (nothing to leave out).
  io::ReadOptions skipping;
  skipping.skip_bad_rows = true;
  auto skipped = checkRead(name, bytes, skipping);
  if (plain) {
    check(skipped.has_value(), "a file that reads also reads with skip_bad_rows");
    check(skipped->skipped_rows == 0 && skipped->rows() == plain->rows(),
          "skip_bad_rows leaves nothing out of a file that reads");
  }
}

}  // namespace geste::fuzz
