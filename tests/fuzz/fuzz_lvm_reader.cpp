// libFuzzer target of the LVM reader. readLvm works on paths (it streams the file), so each
// input is written to a file in /dev/shm (memory, one per process) and read back. Besides
// "no crash, no leak, no UB", it checks what every caller relies on: a session has rows and
// channels of equal length, finite values, a valid time base; a refusal names the file and
// a line; progress never goes back and ends at 1.
// fuzz-seeds: tests/data/lvm

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/io/lvm_parser.h"
#include "core/io/lvm_reader.h"
#include "fuzz_checks.h"

namespace {

// A plain buffer, not a std::string: the atexit handler runs after static destructors of
// objects constructed before it was registered, and must not read a destroyed string.
char g_input_path[64] = {};

const char* inputPath() {
  if (g_input_path[0] == '\0') {
    std::snprintf(g_input_path, sizeof g_input_path, "/dev/shm/geste_fuzz_lvm_%ld.lvm",
                  static_cast<long>(::getpid()));
    std::atexit([] { std::remove(g_input_path); });
  }
  return g_input_path;
}

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_lvm_reader: invariant broken: %s\n", what);
    std::abort();
  }
}

void checkRead(const geste::io::ReadOptions& base) {
  using namespace geste;
  double last_progress = -1.0;
  io::ReadOptions options = base;
  options.progress = [&](double f) {
    check(f >= last_progress && f >= 0.0 && f <= 1.0, "progress is in [0, 1], non-decreasing");
    last_progress = f;
    return true;
  };
  // 4 KiB chunks (inputs are up to 64 KiB, so lines and chunk edges meet often) and lines up
  // to the largest input: the same reader as readLvm's, with buffers that cost nothing.
  io::LineReaderOptions line_options;
  line_options.chunk_bytes = 4096;
  line_options.max_line_bytes = 1 << 16;
  auto r = io::lvm::readLvmStream(inputPath(), options, line_options);
  if (!r.ok()) {
    const Error& e = r.error();
    check(!e.message.empty(), "an error has a message");
    check(e.kind == ErrorKind::kInput || e.kind == ErrorKind::kIo, "an input or I/O error");
    check(e.file == std::string(inputPath()), "an error names the file");
    if (e.kind == ErrorKind::kInput) check(e.line >= 1, "an input error names a line");
    return;
  }
  const Session& s = *r;
  check(last_progress == 1.0, "progress ends at 1");
  check(s.format == toString(SessionFormat::kLvm), "format lvm");
  fuzz::checkSessionShape(s, check);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)geste::io::looksLikeLvm(bytes);
  std::FILE* f = std::fopen(inputPath(), "wb");
  if (f == nullptr) return 0;
  const bool written = std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  if (!written) return 0;
  checkRead({});
  // The same bytes with --rate, the other branch of every "no usable time" decision.
  geste::io::ReadOptions with_rate;
  with_rate.rate_hz = 123.0;
  checkRead(with_rate);
  return 0;
}
