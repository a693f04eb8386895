// Analysis throughput on a 1 M-sample session (83 min at 200 Hz, 17 min at 1 kHz): applying the
// calibration, static periods, disturbance flags, Eq. 8–9 uncertainty, the kinematics with
// zero-velocity updates, Welch + cadence. Against the CLI's budget of ≥ 1.2 M samples per second
// for a whole command, each should take a fraction of 830 ns per sample.
// Figures: docs/performance.md, "## Analysis".

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/analysis/cadence.h"
#include "core/analysis/calibrated_series.h"
#include "core/analysis/disturbance.h"
#include "core/analysis/kinematics.h"
#include "core/analysis/static_periods.h"
#include "core/analysis/uncertainty.h"

namespace {

using namespace geste;
using namespace geste::analysis;

constexpr std::size_t kSamples = 1'000'000;
constexpr double kRate = 200.0;

// Holds of 4 s and 1 s pushes of 0.5 m/s² along x (a sine, so the velocity returns to 0),
// flat sensor, the report's noise.
struct Fixture {
  std::vector<Vec3> acc, field, acc_earth;
  TimeBase time = TimeBase::uniform(kRate, 0.0, kSamples);
  std::vector<SampleRange> still;
  Session session;
  Calibration calibration;

  Fixture() {
    std::mt19937 prng(42);
    std::normal_distribution<double> unit(0.0, 1.0);
    const Vec3 g(0, 0, 9.81), h(-0.438, 0.0, 0.899);
    acc.reserve(kSamples);
    field.reserve(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i) {
      const double t = static_cast<double>(i) / kRate;
      const double phase = std::fmod(t, 5.0);
      const double push = phase >= 4.0 ? 0.5 * std::sin(2 * kPi * (phase - 4.0)) : 0.0;
      acc.push_back(g + Vec3(push, 0, 0) + 0.0196 * Vec3(unit(prng), unit(prng), unit(prng)));
      field.push_back(h + 0.0012 * Vec3(unit(prng), unit(prng), unit(prng)));
      acc_earth.push_back(acc.back() - g);
    }
    for (std::size_t start = 0; start + 800 <= kSamples; start += 1000) {
      still.push_back({start, start + 800});
    }
    DiagonalModel a, m;
    a.O = Vec3(2.04626, 2.00455, 1.93976);
    a.S = Vec3(140.283, 139.404, 134.795);
    m.O = Vec3(2.74272, 1.65162, 2.26297);
    m.S = Vec3(6.2254, 6.2128, 5.9850);
    calibration.accelerometer = SensorCalibration{toLinear(a), a, 9.81,
        CalibrationMethod::kEllipsoid, {}, {}};
    calibration.magnetometer = SensorCalibration{toLinear(m), m, 1.0,
        CalibrationMethod::kEllipsoid, {}, {}};
    session.time = time;
    const char* names[] = {"ax", "ay", "az", "hx", "hy", "hz", "vcc"};
    for (const char* name : names) session.channels.push_back({name, "V", name, {}});
    for (auto& c : session.channels) c.values.resize(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i) {
      const double vcc = 5.0 + 0.0002 * unit(prng);
      const Vec3 va = calibration.accelerometer->model.voltsFromPhysical(acc[i], vcc);
      const Vec3 vh = calibration.magnetometer->model.voltsFromPhysical(field[i], vcc);
      for (int k = 0; k < 3; ++k) {
        session.channels[k].values[i] = va[k];
        session.channels[3 + k].values[i] = vh[k];
      }
      session.channels[6].values[i] = vcc;
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void setItems(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kSamples));
}

void BM_ApplyCalibration(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    auto s = applyCalibration(f.session, f.calibration, SensorProfile::medallion());
    benchmark::DoNotOptimize(s);
  }
  setItems(state);
}

void BM_StaticPeriods(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    auto p = detectStaticPeriods(f.acc, f.field, f.time);
    benchmark::DoNotOptimize(p);
  }
  setItems(state);
}

void BM_Disturbance(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto refs = attitude::AttitudeReferences::reportDefaults();
  for (auto _ : state) {
    auto d = flagDisturbances(f.acc, f.field, f.time, refs);
    benchmark::DoNotOptimize(d);
  }
  setItems(state);
}

void BM_Uncertainty(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    auto u = computeUncertainty(f.session, f.calibration, SensorProfile::medallion());
    benchmark::DoNotOptimize(u);
  }
  setItems(state);
}

void BM_Kinematics(benchmark::State& state) {
  const Fixture& f = fixture();
  KinematicsOptions options;
  options.rule = state.range(0) == 0 ? IntegrationRule::kTrapezoid : IntegrationRule::kSimpson;
  options.mass_kg = 40.0;
  for (auto _ : state) {
    auto k = integrateKinematics(f.acc_earth, kRate, f.still, options);
    benchmark::DoNotOptimize(k);
  }
  setItems(state);
}

void BM_Cadence(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto x = cadenceSignal(f.acc, CadenceSignal::kPrincipalAxis);
  for (auto _ : state) {
    auto c = analyzeCadence(x, kRate);
    benchmark::DoNotOptimize(c);
  }
  setItems(state);
}

BENCHMARK(BM_ApplyCalibration)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StaticPeriods)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Disturbance)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Uncertainty)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Kinematics)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cadence)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
