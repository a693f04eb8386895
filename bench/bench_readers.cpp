// The session readers' speed on the file the brief names: one hour at 1 kHz, 8 columns (time
// + 7 channels) of NI text as the simulator and NI MAX write it (tab, %.6f time, %.7f volts,
// LF). The file is generated here into /tmp, never committed.
//
//   bench_readers                         Google Benchmark run (makes the files if missing)
//   bench_readers --generate=PATH [--french] [--minutes=N]   only write a file, then exit
//
// Figures: docs/performance.md, "Session readers". Peak memory of the whole command is measured
// by bench/readers_whole_command.sh (/usr/bin/time on `geste info`), not here.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/cell_parse.h"
#include "core/io/csv_writer.h"
#include "core/io/session_reader.h"

namespace {

constexpr int kRateHz = 1000;

struct Splitmix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

void appendFixed(std::string& out, double v, int decimals, bool comma) {
  char buf[48];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (comma) {
    for (char* p = buf; p < r.ptr; ++p) {
      if (*p == '.') *p = ',';
    }
  }
  out.append(buf, r.ptr);
}

// Slow medallion-like motion plus the report's noise (0.7 mV accelerometer, 1 mV magnetometer),
// so the digits vary as in a real log.
bool generate(const std::string& path, int minutes, bool french) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const char* eol = french ? "\r\n" : "\n";
  std::string out = french
                        ? "Nom de la t\xE2"
                          "che\tSimulateur Geste\r\nDate\t13/12/2026\r\n"
                          "Heure de d\xE9"
                          "but\t10:31:12,345\r\nFr\xE9quence d'\xE9"
                          "chantillonnage (Hz)\t1000\r\nVoies\t7\r\n\r\n"
                          "Temps (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\tVcc (V)\r\n"
                        : "Task Name\tGeste simulator\nDate\t2026-12-13\nStart Time\t10:31:12.345\n"
                          "Sample Rate (Hz)\t1000\nChannels\t7\n\n"
                          "Time (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\tVcc (V)\n";
  const double base[7] = {2.5, 2.5, 3.2, 2.74, 1.65, 2.26, 5.0};
  const double swing[7] = {0.35, 0.35, 0.2, 0.16, 0.16, 0.16, 0.0};
  const double noise[7] = {0.7e-3, 0.7e-3, 0.7e-3, 1e-3, 1e-3, 1e-3, 0.2e-3};
  Splitmix prng{42};
  const long rows = static_cast<long>(minutes) * 60 * kRateHz;
  for (long i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) / kRateHz;
    appendFixed(out, t, 6, french);
    for (int k = 0; k < 7; ++k) {
      const double v = base[k] + swing[k] * std::sin(0.3 * t + k) +
                       noise[k] * (prng.uniform() + prng.uniform() - 1.0) * 2.45;
      out += '\t';
      appendFixed(out, v, 7, french);
    }
    out += eol;
    if (out.size() > (1u << 20)) {
      if (std::fwrite(out.data(), 1, out.size(), f) != out.size()) break;
      out.clear();
    }
  }
  const bool ok = std::fwrite(out.data(), 1, out.size(), f) == out.size();
  return std::fclose(f) == 0 && ok;
}

const std::string& fileOf(bool french, int minutes) {
  static std::string paths[2][2];
  std::string& path = paths[french][minutes == 60];
  if (path.empty()) {
    path = "/tmp/geste_bench_" + std::string(french ? "fr" : "en") + "_" + std::to_string(minutes) +
           "min_1khz.txt";
    if (!std::filesystem::exists(path) && !generate(path, minutes, french)) {
      std::fprintf(stderr, "bench_readers: cannot write %s\n", path.c_str());
      std::exit(1);
    }
  }
  return path;
}

long peakRssKiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void readFile(benchmark::State& state, const std::string& path) {
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  std::size_t rows = 0;
  for (auto _ : state) {
    auto session = geste::io::readSession(path);
    if (!session) {
      state.SkipWithError(session.error().toString().c_str());
      return;
    }
    rows = session->rows();
    benchmark::DoNotOptimize(session->channels.data());
  }
  state.SetBytesProcessed(bytes * state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(rows) * state.iterations());
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["process_peak_rss_MB"] = static_cast<double>(peakRssKiB()) / 1024.0;
}

// The brief's file: 1 h at 1 kHz, 8 columns, English NI text (~330 MB).
void BM_ReadNiText_1h_1kHz_8col(benchmark::State& state) { readFile(state, fileOf(false, 60)); }
// Rates are per CPU second (no UseRealTime): the benchmark machine's cores are shared, and
// the wall time there measures the other builds as much as the reader.
BENCHMARK(BM_ReadNiText_1h_1kHz_8col)->Unit(benchmark::kMillisecond)->Iterations(3);

// The French variant (Windows-1252 header, decimal comma, CRLF), 10 minutes.
void BM_ReadNiTextFrench_10min_1kHz_8col(benchmark::State& state) {
  readFile(state, fileOf(true, 10));
}
BENCHMARK(BM_ReadNiTextFrench_10min_1kHz_8col)->Unit(benchmark::kMillisecond)->Iterations(5);

// The inner parse alone: one cell like "2.4512031" (what a row is made of).
void BM_ParseCell(benchmark::State& state) {
  const std::string_view cells[] = {"2.4512031\t", "-0.0031045\t", "3599.999000\t", "5.0012001\t",
                                    "1.6521987\n"};
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const std::string_view c = cells[i++ % 5];
    double v = 0.0;
    benchmark::DoNotOptimize(geste::io::parseNumberPrefix(c.data(), c.data() + c.size(), '.', v));
    sum += v;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseCell);

// The CSV writer on the 10-minute session (7 channels, shortest round-trip numbers).
void BM_WriteCsv_10min_1kHz_7ch(benchmark::State& state) {
  auto session = geste::io::readSession(fileOf(false, 10));
  if (!session) {
    state.SkipWithError(session.error().toString().c_str());
    return;
  }
  const std::string out = "/tmp/geste_bench_write.csv";
  for (auto _ : state) {
    const auto s = geste::io::writeSessionCsv(out, *session);
    if (!s.ok()) state.SkipWithError(s.error().toString().c_str());
  }
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(out));
  state.SetBytesProcessed(bytes * state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(session->rows()) * state.iterations());
  std::filesystem::remove(out);
}
BENCHMARK(BM_WriteCsv_10min_1kHz_7ch)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  std::string generate_path;
  bool french = false;
  int minutes = 60;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--generate=", 0) == 0) generate_path = a.substr(11);
    if (a == "--french") french = true;
    if (a.rfind("--minutes=", 0) == 0) minutes = std::stoi(a.substr(10));
  }
  if (!generate_path.empty()) {
    if (!generate(generate_path, minutes, french)) {
      std::fprintf(stderr, "bench_readers: cannot write %s\n", generate_path.c_str());
      return 1;
    }
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
