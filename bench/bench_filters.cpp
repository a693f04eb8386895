// Filter benchmarks (docs/performance.md, "## Filters"). The target: zero-phase order-5
// Butterworth (the report's 2 Hz low-pass) on 6 channels × 3.6 M samples (one hour at 1 kHz)
// in under 100 ms on one core, and ≥ 3× faster than scipy.signal.sosfiltfilt on the same data
// (bench/filters_vs_scipy.sh runs both and prints the ratio).
//
// Extra flags, before Google Benchmark's own:
//   --data=FILE       6 channels of float64, channel after channel (written by
//                     bench/scipy_filtfilt.py); without it the data are a seeded random walk
//   --reference=FILE  scipy's output for FILE; the program prints max |geste − scipy| / range
// GESTE_DSP_ISA=generic|avx2 in the environment caps the SIMD variant used.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"
#include "core/dsp/sos_filter.h"

namespace {

using namespace geste::dsp;

constexpr std::size_t kChannels = 6;
constexpr std::size_t kHourAt1kHz = 3'600'000;

std::string g_data_path;
std::string g_reference_path;

Sos reportFilter() {
  ButterworthSpec spec;  // low-pass, order 5, 2 Hz
  spec.sample_rate_hz = 1000.0;
  return *designButterworth(spec);
}

std::vector<std::vector<double>> readChannels(const std::string& path, std::size_t channels) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    std::fprintf(stderr, "bench_filters: cannot read %s\n", path.c_str());
    std::exit(1);
  }
  const auto bytes = static_cast<std::size_t>(in.tellg());
  const std::size_t n = bytes / sizeof(double) / channels;
  in.seekg(0);
  std::vector<std::vector<double>> x(channels, std::vector<double>(n));
  for (auto& c : x) in.read(reinterpret_cast<char*>(c.data()), std::streamsize(n * sizeof(double)));
  return x;
}

const std::vector<std::vector<double>>& sessionData() {
  static const std::vector<std::vector<double>> data = [] {
    if (!g_data_path.empty()) return readChannels(g_data_path, kChannels);
    std::mt19937 prng(42);
    std::normal_distribution<double> step(0.0, 1e-3);
    std::vector<std::vector<double>> x(kChannels, std::vector<double>(kHourAt1kHz));
    for (auto& c : x) {
      double v = 2.5;
      for (double& s : c) s = (v += step(prng));
    }
    return x;
  }();
  return data;
}

void runFiltfilt(benchmark::State& state, std::size_t channels, bool in_place) {
  const Sos sos = reportFilter();
  const auto& data = sessionData();
  std::vector<std::vector<double>> out(channels, std::vector<double>(data[0].size()));
  std::vector<std::span<const double>> in;
  std::vector<std::span<double>> outs;
  for (std::size_t c = 0; c < channels; ++c) {
    in.emplace_back(in_place ? std::span<const double>(out[c]) : std::span<const double>(data[c]));
    outs.emplace_back(out[c]);
  }
  for (auto _ : state) {
    if (in_place) {
      state.PauseTiming();
      for (std::size_t c = 0; c < channels; ++c) std::copy(data[c].begin(), data[c].end(), out[c].begin());
      state.ResumeTiming();
    }
    if (!filtfiltChannels(sos, in, outs).ok()) state.SkipWithError("filtfilt failed");
    benchmark::DoNotOptimize(out[0].data());
  }
  state.counters["samples"] = static_cast<double>(channels * data[0].size());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(channels * data[0].size()));

  if (!g_reference_path.empty() && channels == kChannels && !in_place) {
    static bool checked = false;
    if (!checked) {
      checked = true;
      const auto reference = readChannels(g_reference_path, kChannels);
      double worst = 0.0;
      for (std::size_t c = 0; c < kChannels; ++c) {
        const auto [lo, hi] = std::minmax_element(data[c].begin(), data[c].end());
        double diff = 0.0;
        for (std::size_t i = 0; i < out[c].size(); ++i) {
          diff = std::max(diff, std::abs(out[c][i] - reference[c][i]));
        }
        worst = std::max(worst, diff / (*hi - *lo));
      }
      std::printf("max |geste - scipy| / range over %zu x %zu samples: %.3g\n", kChannels,
                  out[0].size(), worst);
    }
  }
}

// The target case: six channels together, output in separate buffers.
void BM_FiltfiltSixChannels(benchmark::State& state) { runFiltfilt(state, kChannels, false); }
// In place (what filterSession does on its copy of the session).
void BM_FiltfiltSixChannelsInPlace(benchmark::State& state) {
  runFiltfilt(state, kChannels, true);
}
// One channel alone: the recurrence is latency-bound, so this costs nearly as much as six.
void BM_FiltfiltOneChannel(benchmark::State& state) { runFiltfilt(state, 1, false); }

// Six channels one after another with the per-sample causal filter (the live path).
void BM_CausalPerSampleSixChannels(benchmark::State& state) {
  const Sos sos = reportFilter();
  const auto& data = sessionData();
  for (auto _ : state) {
    double sink = 0.0;
    for (std::size_t c = 0; c < kChannels; ++c) {
      SosFilter filter(sos);
      for (double x : data[c]) sink += filter.process(x);
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kChannels * data[0].size()));
}

void BM_DesignButterworth(benchmark::State& state) {
  ButterworthSpec spec;
  spec.type = FilterType::kBandPass;
  spec.order = static_cast<int>(state.range(0));
  spec.low_hz = 1.0;
  spec.high_hz = 20.0;
  spec.sample_rate_hz = 1000.0;
  for (auto _ : state) benchmark::DoNotOptimize(designButterworth(spec));
}

BENCHMARK(BM_FiltfiltSixChannels)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FiltfiltSixChannelsInPlace)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FiltfiltOneChannel)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CausalPerSampleSixChannels)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DesignButterworth)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--data=", 7) == 0) {
      g_data_path = argv[i] + 7;
    } else if (std::strncmp(argv[i], "--reference=", 12) == 0) {
      g_reference_path = argv[i] + 12;
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_count = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_count, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
