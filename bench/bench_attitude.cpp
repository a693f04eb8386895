// Attitude throughput: per-sample TRIAD, Wahba (closed form and, for comparison, Markley's
// SVD), the Euler/quaternion conversions, and the whole batches the CLI runs. The CLI budget is
// ≥ 1.2 M samples per second for everything (read, convert, attitude, write), so the attitude
// should take a small fraction of 830 ns per sample. Figures: docs/performance.md, "## Attitude".

#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "core/attitude/dynamic_mode.h"
#include "core/attitude/static_batch.h"

namespace {

using namespace geste;
using namespace geste::attitude;

struct Samples {
  std::vector<Vec3> acc, field;
};

// Random poses with the report's noise (0.0196 m/s², 0.0012 field units).
Samples makeSamples(std::size_t n) {
  std::mt19937 prng(42);
  std::normal_distribution<double> unit(0.0, 1.0);
  const AttitudeReferences refs = AttitudeReferences::reportDefaults();
  Samples s;
  s.acc.reserve(n);
  s.field.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3 c =
        Quat(unit(prng), unit(prng), unit(prng), unit(prng)).normalized().toRotationMatrix();
    s.acc.push_back(c.transpose() * refs.gravity_earth_mps2 +
                    0.0196 * Vec3(unit(prng), unit(prng), unit(prng)));
    s.field.push_back(c.transpose() * refs.field_earth_unit +
                      0.0012 * Vec3(unit(prng), unit(prng), unit(prng)));
  }
  return s;
}

const Samples& samples() {
  static const Samples s = makeSamples(1 << 16);
  return s;
}

void solverBenchmark(benchmark::State& state, StaticMethod method) {
  const Samples& s = samples();
  const auto solver = StaticSolver::create(AttitudeReferences::reportDefaults(), method);
  std::size_t i = 0;
  for (auto _ : state) {
    Mat3 c;
    benchmark::DoNotOptimize(solver->solve(s.acc[i], s.field[i], &c));
    benchmark::DoNotOptimize(c);
    i = (i + 1) & (s.acc.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_TriadPerSample(benchmark::State& state) { solverBenchmark(state, StaticMethod::kTriad); }
void BM_WahbaClosedFormPerSample(benchmark::State& state) {
  solverBenchmark(state, StaticMethod::kWahba);
}
void BM_RawReportMatrixPerSample(benchmark::State& state) {
  solverBenchmark(state, StaticMethod::kRawReport);
}

void BM_WahbaSvdPerSample(benchmark::State& state) {
  const Samples& s = samples();
  const AttitudeReferences refs = AttitudeReferences::reportDefaults();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::array<WahbaObservation, 2> obs = {
        WahbaObservation{s.acc[i], refs.gravity_earth_mps2, 2.5e5},
        WahbaObservation{s.field[i], refs.field_earth_unit, 6.9e5}};
    auto c = wahbaSvd(obs);
    benchmark::DoNotOptimize(c);
    i = (i + 1) & (s.acc.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EulerAndQuaternionFromMatrix(benchmark::State& state) {
  const Samples& s = samples();
  const auto solver = StaticSolver::create(AttitudeReferences::reportDefaults(), StaticMethod::kTriad);
  std::vector<Mat3> m(s.acc.size());
  for (std::size_t k = 0; k < m.size(); ++k) (void)solver->solve(s.acc[k], s.field[k], &m[k]);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(eulerFromMatrix(m[i]));
    benchmark::DoNotOptimize(quaternionFromMatrix(m[i]));
    i = (i + 1) & (m.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

// The whole static batch: attitude, Euler, quaternion and confidence for 1 M samples.
void staticBatchBenchmark(benchmark::State& state, StaticMethod method) {
  const std::size_t n = 1 << 20;
  static const Samples big = makeSamples(n);
  std::vector<EulerZyxDeg> euler(n);
  std::vector<Quat> quat(n);
  std::vector<SampleQuality> quality(n);
  std::vector<PairStatus> status(n);
  StaticBatchOptions options;
  options.method = method;
  const AttitudeReferences refs = AttitudeReferences::reportDefaults();
  for (auto _ : state) {
    auto r = computeStaticAttitudeInto(big.acc, big.field, refs, options,
                                       StaticBatchOutputs{euler, quat, quality, status});
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}
void BM_StaticBatchTriad(benchmark::State& state) {
  staticBatchBenchmark(state, StaticMethod::kTriad);
}
void BM_StaticBatchWahba(benchmark::State& state) {
  staticBatchBenchmark(state, StaticMethod::kWahba);
}

void BM_DynamicBatch(benchmark::State& state) {
  const std::size_t n = 1 << 20;
  static const Samples big = makeSamples(n);  // not a constrained motion: cost does not care
  DynamicSetup setup;
  setup.static_field_sensor_unit = big.field[0];
  setup.axis = FreeAxis::kZ;
  std::vector<double> angle(n), deviation(n);
  std::vector<Vec3> acc(n);
  std::vector<DynamicStatus> status(n);
  const AttitudeReferences refs = AttitudeReferences::reportDefaults();
  for (auto _ : state) {
    auto r = computeDynamicInto(big.acc, big.field, setup, refs,
                                DynamicOutputs{angle, acc, deviation, {}, status});
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}

BENCHMARK(BM_TriadPerSample);
BENCHMARK(BM_WahbaClosedFormPerSample);
BENCHMARK(BM_RawReportMatrixPerSample);
BENCHMARK(BM_WahbaSvdPerSample);
BENCHMARK(BM_EulerAndQuaternionFromMatrix);
BENCHMARK(BM_StaticBatchTriad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StaticBatchWahba)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DynamicBatch)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
