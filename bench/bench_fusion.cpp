// Orientation fusion benchmarks (docs/performance.md, "## Orientation fusion"). The target: the
// VQF filter at ≥ 2 M samples/s on one core, and ≥ 50× the Python reference of the same filter
// (bench/fusion/vqf_reference.py; bench/fusion/vqf_vs_python.sh runs both and prints the ratio).
// The data: BROAD trial 09 (fast rotations with breaks, 30 097 samples at 285.7 Hz,
// tests/data/broad/), the recording the filter is scored on, replayed as many times as the
// benchmark needs.
//
//   BM_VqfUpdate/9D|6D   the filter's update loop alone (what a live stream costs per sample)
//   BM_Estimate/...      estimateOrientation: the loop plus the per-sample outputs (quaternion,
//                        bias, flags), for every filter, and the forward-backward vqf-offline

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/fusion/orientation_filter.h"
#include "core/fusion/vqf.h"
#include "core/io/hdf5/broad_reader.h"

namespace {

using namespace geste;
using namespace geste::fusion;

const ImuSeries& trial() {
  static const ImuSeries imu = [] {
    auto t = io::readBroadTrial(std::string(GESTE_TEST_DATA_DIR) +
                                "/broad/09_undisturbed_fast_rotation_with_breaks_B.hdf5");
    if (!t) {
      std::fprintf(stderr, "bench_fusion: %s\n", t.error().toString().c_str());
      std::exit(1);
    }
    return t->imu;
  }();
  return imu;
}

void BM_VqfUpdate(benchmark::State& state) {
  const bool nine_d = state.range(0) == 9;
  const ImuSeries& imu = trial();
  const std::size_t n = imu.size();
  Vqf vqf(VqfParams{}, VqfRates::uniform(imu.sample_rate_hz));
  double sink = 0.0;
  for (auto _ : state) {
    vqf.reset();
    for (std::size_t i = 0; i < n; ++i) {
      if (nine_d) {
        vqf.update(imu.gyr_rps[i], imu.acc_mps2[i], imu.mag[i]);
      } else {
        vqf.update(imu.gyr_rps[i], imu.acc_mps2[i]);
      }
    }
    sink += nine_d ? vqf.quat9d().w : vqf.quat6d().w;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.SetLabel(nine_d ? "9D, samples/s = items/s" : "6D, samples/s = items/s");
}
BENCHMARK(BM_VqfUpdate)->Arg(9)->Arg(6)->Unit(benchmark::kMillisecond);

void BM_Estimate(benchmark::State& state) {
  FusionOptions options;
  options.filter = static_cast<FilterKind>(state.range(0));
  options.use_magnetometer = state.range(1) == 9;
  const ImuSeries& imu = trial();
  for (auto _ : state) {
    auto r = estimateOrientation(imu, options);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * imu.size()));
  state.SetLabel(std::string(filterName(options.filter)) + (options.use_magnetometer ? " 9D" : " 6D"));
}
BENCHMARK(BM_Estimate)
    ->Args({static_cast<int>(FilterKind::kVqf), 9})
    ->Args({static_cast<int>(FilterKind::kVqf), 6})
    ->Args({static_cast<int>(FilterKind::kVqfOffline), 9})
    ->Args({static_cast<int>(FilterKind::kMadgwick), 9})
    ->Args({static_cast<int>(FilterKind::kMahony), 9})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
