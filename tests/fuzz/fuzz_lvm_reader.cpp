// libFuzzer target of the LVM reader, through its in-memory door (LineReaderOptions::bytes:
// the same line reader and parser as a file's, the input read in place, no file written),
// read three ways: as it is, with --rate, with --skip-bad-rows. Besides
// "no crash, no leak, no UB", it checks what every caller relies on: a session has rows and
// channels of equal length, finite values, a valid time base; a refusal names the file and
// a line; progress never goes back and ends at 1; a damaged row left out is counted and
// listed, and a file that reads loses nothing with --skip-bad-rows.
// fuzz-seeds: tests/data/lvm

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "core/io/bad_rows.h"
#include "core/io/lvm_parser.h"
#include "core/io/lvm_reader.h"
#include "fuzz_checks.h"

namespace {

constexpr const char* kName = "fuzz.lvm";

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_lvm_reader: invariant broken: %s\n", what);
    std::abort();
  }
}

std::optional<geste::Session> checkRead(std::string_view bytes,
                                        const geste::io::ReadOptions& base) {
  using namespace geste;
  double last_progress = -1.0;
  io::ReadOptions options = base;
  options.progress = [&](double f) {
    check(f >= last_progress && f >= 0.0 && f <= 1.0, "progress is in [0, 1], non-decreasing");
    last_progress = f;
    return true;
  };
  // The in-memory door: the bytes read in place, lines up to the largest input.
  io::LineReaderOptions line_options;
  line_options.max_line_bytes = 1 << 16;
  line_options.bytes = bytes;
  auto r = io::lvm::readLvmStream(kName, options, line_options);
  if (!r.ok()) {
    const Error& e = r.error();
    check(!e.message.empty(), "an error has a message");
    check(e.kind == ErrorKind::kInput || e.kind == ErrorKind::kIo, "an input or I/O error");
    check(e.file == kName, "an error names the file");
    if (e.kind == ErrorKind::kInput) check(e.line >= 1, "an input error names a line");
    if (options.skip_bad_rows) {
      check(e.fixed_by != Option::kSkipBadRows, "with skip_bad_rows no row error is left");
    }
    return std::nullopt;
  }
  const Session& s = *r;
  check(last_progress == 1.0, "progress ends at 1");
  check(s.format == toString(SessionFormat::kLvm), "format lvm");
  fuzz::checkSessionShape(s, check);
  std::size_t listed = 0;
  for (const std::string& w : s.warnings) listed += w.find("skipped a damaged row") != std::string::npos;
  check(listed == std::min(s.skipped_rows, io::kListedBadRows), "the first rows left out are listed");
  if (!options.skip_bad_rows) check(s.skipped_rows == 0, "no row left out unless asked");
  return std::move(*r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)geste::io::looksLikeLvm(bytes);
  auto plain = checkRead(bytes, {});
  geste::io::ReadOptions with_rate;
  with_rate.rate_hz = 250.0;
  checkRead(bytes, with_rate);
  geste::io::ReadOptions skipping;
  skipping.skip_bad_rows = true;
  auto skipped = checkRead(bytes, skipping);
  if (plain) {
    check(skipped.has_value(), "a file that reads also reads with skip_bad_rows");
    check(skipped->skipped_rows == 0 && skipped->rows() == plain->rows(),
          "skip_bad_rows leaves nothing out of a file that reads");
  }
  return 0;
}
