// Calibration benchmarks, and the accuracy report of docs/accuracy.md.
//
//   bench_calibration [--benchmark_* flags]      timings (Google Benchmark) of each step on a
//                                                simulated 75 s tumble at 200 Hz (15 000 samples)
//   bench_calibration --accuracy-report [--runs N] [--devices M]
//                                                markdown tables on stdout: the report's
//                                                repeatability table redone on N calibrations of
//                                                one simulated device, the efficiency against
//                                                the Cramér-Rao bound, the accuracy over M random
//                                                devices per method, and the verdicts
//
// Simulations use the full measurement chain (200 Hz bandwidth, noise, 16-bit ADC, tremor).

#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <algorithm>
#include <Eigen/SVD>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/calibration/calibrate.h"
#include "core/calibration/coverage.h"
#include "core/calibration/cramer_rao.h"
#include "core/calibration/ellipsoid_linear.h"
#include "core/calibration/robust_fit.h"
#include "core/calibration/sample_selection.h"
#include "core/sim/simulator.h"

namespace {

using namespace geste;
using namespace geste::calib;

sim::ScenarioOptions tumbleOptions(std::uint64_t seed, std::uint64_t device_seed) {
  sim::ScenarioOptions o;
  o.scenario = sim::Scenario::kCalibration;
  o.seed = seed;
  o.device_seed = device_seed;
  o.duration_s = 75.0;
  return o;
}

const sim::SimulatedSession& benchSession() {
  static const sim::SimulatedSession s = [] {
    sim::ScenarioOptions o = tumbleOptions(1, 7);
    o.record_truth_samples = false;
    return std::move(*sim::simulate(o));
  }();
  return s;
}

const RatioSeries& benchRatios() {
  static const RatioSeries r =
      *ratiosFromSession(benchSession().session, SensorProfile::medallion(), true, true);
  return r;
}

void BM_LinearStartAxisAligned(benchmark::State& state) {
  const auto& r = benchRatios().accelerometer;
  for (auto _ : state) benchmark::DoNotOptimize(fitAxisAlignedLinear(r, {}, 9.81));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r.size()));
}
BENCHMARK(BM_LinearStartAxisAligned)->Unit(benchmark::kMillisecond);

void BM_RobustRefine(benchmark::State& state) {
  const auto& r = benchRatios().accelerometer;
  const LinearModel start = *fitAxisAlignedLinear(r, {}, 9.81);
  const bool covariance = state.range(0) != 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        refineFit(r, {}, start, 9.81, ModelForm::kAxisAligned, {}, covariance));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r.size()));
}
BENCHMARK(BM_RobustRefine)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_QuasiStaticSelection(benchmark::State& state) {
  const auto& r = benchRatios().accelerometer;
  const LinearModel model = *fitAxisAlignedLinear(r, {}, 9.81);
  for (auto _ : state) benchmark::DoNotOptimize(selectQuasiStatic(r, model, 9.81, 200.0, {}));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r.size()));
}
BENCHMARK(BM_QuasiStaticSelection)->Unit(benchmark::kMillisecond);

void BM_Coverage(benchmark::State& state) {
  const auto& r = benchRatios().accelerometer;
  const LinearModel model = *fitAxisAlignedLinear(r, {}, 9.81);
  std::vector<Vec3> v(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) v[i] = model.K * (r[i] - model.b);
  for (auto _ : state) {
    benchmark::DoNotOptimize(computeCoverage(v, {}, 0.005, QualityOptions{}, {}));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r.size()));
}
BENCHMARK(BM_Coverage)->Unit(benchmark::kMillisecond);

// The whole of `geste calibrate` minus reading the file: both sensors, selection rounds,
// final fit with covariance, coverage, checks, verdict.
void BM_CalibrateSession(benchmark::State& state) {
  CalibrationOptions options;
  options.method = static_cast<Method>(state.range(0));
  state.SetLabel(std::string(toString(options.method)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(calibrateSession(benchSession().session, options));
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(benchSession().session.rows()));
}
BENCHMARK(BM_CalibrateSession)
    ->Arg(static_cast<int>(Method::kExtremum))
    ->Arg(static_cast<int>(Method::kEllipsoid))
    ->Arg(static_cast<int>(Method::kFull))
    ->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------------------------
// The accuracy report.

constexpr std::array<const char*, 6> kNames = {"Sx", "Sy", "Sz", "Ox", "Oy", "Oz"};
// docs/method.md §4, mean / σ over the report's 10 calibrations.
struct ReportRow {
  const char* sensor;
  const char* method;
  std::array<double, 6> mean, sigma;
};
const ReportRow kReport[] = {
    {"mag", "extremum", {6.1587, 6.1043, 5.8872, 2.73695, 1.65243, 2.2606},
     {0.0608, 0.1315, 0.0999, 0.01049, 0.00797, 0.00812}},
    {"mag", "regression", {6.2254, 6.2128, 5.9850, 2.74272, 1.65162, 2.26297},
     {0.0403, 0.0591, 0.0761, 0.00355, 0.00137, 0.00206}},
    {"acc", "extremum", {138.510, 135.849, 131.067, 2.04563, 2.00622, 1.93783},
     {0.988, 2.737, 1.512, 0.00219, 0.00316, 0.00481}},
    {"acc", "regression", {140.283, 139.404, 134.795, 2.04626, 2.00455, 1.93976},
     {0.569, 0.277, 0.233, 0.00094, 0.00053, 0.00028}},
};

std::array<double, 6> eq3Of(const SensorReport& r) {
  std::array<double, 6> p{};
  for (int k = 0; k < 3; ++k) {
    p[k] = r.calibration.eq3->S[k];
    p[3 + k] = r.calibration.eq3->O[k];
  }
  return p;
}

struct Stats {
  std::array<double, 6> mean{}, sd{};
};
Stats statsOf(const std::vector<std::array<double, 6>>& v) {
  Stats s;
  for (const auto& p : v) {
    for (int k = 0; k < 6; ++k) s.mean[k] += p[k] / v.size();
  }
  for (const auto& p : v) {
    for (int k = 0; k < 6; ++k) s.sd[k] += (p[k] - s.mean[k]) * (p[k] - s.mean[k]);
  }
  for (double& x : s.sd) x = std::sqrt(x / (v.size() - 1));
  return s;
}

// The Cramér-Rao σ of (b, S) for the samples the fit used: the true directions put on the
// ideal surface (tremor is not part of the sensor noise model), ratio noise from the chain.
std::array<double, 6> crbSigma(const sim::SimulatedSession& s, const SensorReport& r) {
  const bool acc = r.kind == SensorKind::kAccelerometer;
  const sim::SensorTruth& truth = acc ? s.truth.device.accelerometer : s.truth.device.magnetometer;
  const double R = acc ? s.truth.gravity_mps2 : 1.0;
  const Mat3 inverse = truth.model.K.inverse();
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < s.truth.series.size(); ++i) {
    if (!r.use.empty() && !r.use[i]) continue;
    const sim::TruthSample& t = s.truth.series[i];
    const Vec3 d = acc ? t.specific_force_sensor_mps2 : t.field_sensor;
    points.push_back(inverse * (R * d.normalized()) + truth.model.b);
  }
  const sim::ChainOptions& c = s.truth.chain;
  const double sigma = ratioNoiseSigma(acc ? c.accel_noise_V : c.field_noise_V, c.lsbV(),
                                       c.vcc_nominal_V, truth.model.b.mean());
  const auto crb = cramerRaoBound(points, truth.model, ModelForm::kAxisAligned, sigma);
  const Eq3Sigma e = eq3Sigma(*crb, truth.model.b);
  return {e.S[0], e.S[1], e.S[2], e.O[0], e.O[1], e.O[2]};
}

void repeatabilityReport(int runs) {
  std::printf("### Repeatability: %d calibrations of one simulated device\n\n", runs);
  std::printf("75 s tumbles at 200 Hz (device seed 7, trajectory and noise seeds 1..%d), full "
              "chain. Mean / standard deviation, as the report's table; the report's σ and the "
              "ratio report σ / our σ beside.\n\n", runs);
  std::vector<std::array<double, 6>> values[2][2];  // [sensor][method]
  std::vector<std::array<double, 6>> sigmas[2], crbs[2];
  sim::DeviceTruth device;
  // CPU time as well as wall: the machine is shared, and wall time counts the others' work.
  double cpu_s[2] = {}, wall_s[2] = {};
  for (int seed = 1; seed <= runs; ++seed) {
    sim::ScenarioOptions o = tumbleOptions(seed, 7);
    auto s = sim::simulate(o);
    device = s->truth.device;
    for (int m = 0; m < 2; ++m) {
      CalibrationOptions options;
      options.method = m == 0 ? Method::kExtremum : Method::kEllipsoid;
      const std::clock_t cpu0 = std::clock();
      const auto wall0 = std::chrono::steady_clock::now();
      auto r = calibrateSession(s->session, options);
      cpu_s[m] += static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      wall_s[m] += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      for (int k = 0; k < 2; ++k) {
        const SensorReport& sr = k == 0 ? *r->magnetometer : *r->accelerometer;
        values[k][m].push_back(eq3Of(sr));
        if (m == 1) {
          sigmas[k].push_back({sr.sigma_eq3->S[0], sr.sigma_eq3->S[1], sr.sigma_eq3->S[2],
                               sr.sigma_eq3->O[0], sr.sigma_eq3->O[1], sr.sigma_eq3->O[2]});
          crbs[k].push_back(crbSigma(*s, sr));
        }
      }
    }
  }
  std::printf("| sensor | method | | Sx | Sy | Sz | Ox | Oy | Oz |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < 2; ++k) {
    const sim::SensorTruth& t = k == 0 ? device.magnetometer : device.accelerometer;
    std::printf("| %s | truth | |", k == 0 ? "mag" : "acc");
    for (int j = 0; j < 3; ++j) std::printf(" %.5g |", t.eq3->S[j]);
    for (int j = 0; j < 3; ++j) std::printf(" %.6g |", t.eq3->O[j]);
    std::printf("\n");
    for (int m = 0; m < 2; ++m) {
      const Stats st = statsOf(values[k][m]);
      const ReportRow& rep = kReport[2 * k + m];
      const char* name = m == 0 ? "extremum" : "ellipsoid";
      std::printf("| %s | %s | mean |", rep.sensor, name);
      for (int j = 0; j < 6; ++j) std::printf(" %.6g |", st.mean[j]);
      std::printf("\n| | | σ |");
      for (int j = 0; j < 6; ++j) std::printf(" %.2g |", st.sd[j]);
      std::printf("\n| | | report σ (%s) |", rep.method);
      for (int j = 0; j < 6; ++j) std::printf(" %.3g |", rep.sigma[j]);
      std::printf("\n| | | report σ / σ |");
      for (int j = 0; j < 6; ++j) std::printf(" **%.0f×** |", rep.sigma[j] / st.sd[j]);
      std::printf("\n");
    }
  }
  std::printf("\nFit time per session (`calibrateSession`, both sensors, 15 000 samples), mean "
              "over the %d runs: extremum %.0f ms CPU (%.0f ms wall), ellipsoid %.0f ms CPU "
              "(%.0f ms wall).\n", runs, 1e3 * cpu_s[0] / runs, 1e3 * wall_s[0] / runs,
              1e3 * cpu_s[1] / runs, 1e3 * wall_s[1] / runs);
  std::printf("\n### Efficiency of the ellipsoid fit against the Cramér-Rao bound\n\n");
  std::printf("σ_CRB: the bound for the samples each fit used, the sensor noise model of the "
              "chain (0.7 / 1 mV and the ADC's rounding on V and Vcc); mean over the %d runs. "
              "Efficiency = σ over the runs / σ_CRB (1 = the bound); Ceres σ / σ_CRB = the "
              "fits' own σ against the bound.\n\n", runs);
  std::printf("| sensor | | Sx | Sy | Sz | Ox | Oy | Oz |\n|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < 2; ++k) {
    const Stats st = statsOf(values[k][1]);
    std::array<double, 6> crb{}, ceres{};
    for (std::size_t i = 0; i < crbs[k].size(); ++i) {
      for (int j = 0; j < 6; ++j) {
        crb[j] += crbs[k][i][j] / crbs[k].size();
        ceres[j] += sigmas[k][i][j] / sigmas[k].size();
      }
    }
    const char* sensor = k == 0 ? "mag" : "acc";
    std::printf("| %s | σ_CRB |", sensor);
    for (int j = 0; j < 6; ++j) std::printf(" %.2g |", crb[j]);
    std::printf("\n| | σ over the runs |");
    for (int j = 0; j < 6; ++j) std::printf(" %.2g |", st.sd[j]);
    std::printf("\n| | efficiency σ / σ_CRB |");
    for (int j = 0; j < 6; ++j) std::printf(" %.2f |", st.sd[j] / crb[j]);
    std::printf("\n| | Ceres σ / σ_CRB |");
    for (int j = 0; j < 6; ++j) std::printf(" %.2f |", ceres[j] / crb[j]);
    std::printf("\n| | Ceres σ / σ over the runs |");
    for (int j = 0; j < 6; ++j) std::printf(" %.2f |", ceres[j] / st.sd[j]);
    std::printf("\n");
  }
  std::printf("\n");
}

void randomDevicesReport(int devices) {
  std::printf("### Accuracy over %d random devices\n\n", devices);
  std::printf("Each device drawn around the report's means (±8 %% on S, ±4 %% on O, "
              "std::mt19937(42)), one 75 s tumble each, full chain. Largest |error| over the "
              "devices and the three axes, %% of the true value.\n\n");
  std::mt19937 prng(42);
  double worst[2][2][2] = {};  // [method][sensor][O, S]
  double full_k[2] = {}, full_b[2] = {};
  // The extremum's floor on the magnetometer, set by how close the tumble came to each ±axis
  // (docs/calibration.md): with hi, lo the max and min of the true unit field along an axis,
  // r = b + u / S gives S / S_true = 2 / (hi − lo) and O / O_true = 1 / (1 + (hi + lo) / 2Sb).
  double floor_worst = 0.0, floor_gap = 0.0, approach_min_deg = 180.0, approach_max_deg = 0.0;
  double floor_o_worst = 0.0, floor_o_gap = 0.0;
  std::size_t verdict_good[3] = {};
  for (int i = 0; i < devices; ++i) {
    sim::ScenarioOptions o = tumbleOptions(1000 + i, 2000 + i);
    std::uniform_real_distribution<double> s(-0.08, 0.08), so(-0.04, 0.04);
    for (int k = 0; k < 3; ++k) {
      o.device.accel_S_centre[k] *= 1 + s(prng);
      o.device.accel_O_centre[k] *= 1 + so(prng);
      o.device.field_S_centre[k] *= 1 + s(prng);
      o.device.field_O_centre[k] *= 1 + so(prng);
    }
    auto sess = sim::simulate(o);
    for (int m = 0; m < 2; ++m) {
      CalibrationOptions options;
      options.method = m == 0 ? Method::kExtremum : Method::kEllipsoid;
      auto r = calibrateSession(sess->session, options);
      verdict_good[m] += r->verdict == Verdict::kGood;
      if (m == 0) {
        Vec3 hi = Vec3::Constant(-2.0), lo = Vec3::Constant(2.0);
        for (const sim::TruthSample& t : sess->truth.series) {
          hi = hi.cwiseMax(t.field_sensor.normalized());
          lo = lo.cwiseMin(t.field_sensor.normalized());
        }
        const DiagonalModel& fit = *r->magnetometer->calibration.eq3;
        const DiagonalModel& truth = *sess->truth.device.magnetometer.eq3;
        for (int j = 0; j < 3; ++j) {
          const double floor_S = 2.0 / (hi[j] - lo[j]);
          floor_worst = std::max(floor_worst, 100 * std::abs(floor_S - 1));
          floor_gap = std::max(floor_gap, 100 * std::abs(fit.S[j] / truth.S[j] - floor_S));
          const double floor_O = 1.0 / (1.0 + (hi[j] + lo[j]) * truth.O[j] / (2.0 * truth.S[j]));
          floor_o_worst = std::max(floor_o_worst, 100 * std::abs(floor_O - 1));
          floor_o_gap = std::max(floor_o_gap, 100 * std::abs(fit.O[j] / truth.O[j] - floor_O));
          for (double c : {hi[j], -lo[j]}) {
            const double deg = std::acos(std::clamp(c, -1.0, 1.0)) * kDegPerRad;
            approach_min_deg = std::min(approach_min_deg, deg);
            approach_max_deg = std::max(approach_max_deg, deg);
          }
        }
      }
      for (int k = 0; k < 2; ++k) {
        const SensorReport& sr = k == 0 ? *r->accelerometer : *r->magnetometer;
        const sim::SensorTruth& t =
            k == 0 ? sess->truth.device.accelerometer : sess->truth.device.magnetometer;
        for (int j = 0; j < 3; ++j) {
          worst[m][k][0] = std::max(worst[m][k][0],
                                    100 * std::abs(sr.calibration.eq3->O[j] / t.eq3->O[j] - 1));
          worst[m][k][1] = std::max(worst[m][k][1],
                                    100 * std::abs(sr.calibration.eq3->S[j] / t.eq3->S[j] - 1));
        }
      }
    }
    // The same device with 2° misalignment and 1 % cross-axis: the full model.
    o.device.full_model = true;
    auto fs = sim::simulate(o);
    CalibrationOptions full;
    full.method = Method::kFull;
    auto fr = calibrateSession(fs->session, full);
    verdict_good[2] += fr->verdict == Verdict::kGood;
    const Mat3& ka = fr->accelerometer->calibration.model.K;
    const Mat3& ta = fs->truth.device.accelerometer.model.K;
    Eigen::JacobiSVD<Mat3> svd(ta * ka.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Mat3 q = svd.matrixU() * svd.matrixV().transpose();
    for (int k = 0; k < 2; ++k) {
      const LinearModel& fit = k == 0 ? fr->accelerometer->calibration.model
                                      : fr->magnetometer->calibration.model;
      const LinearModel& t = k == 0 ? fs->truth.device.accelerometer.model
                                    : fs->truth.device.magnetometer.model;
      full_k[k] = std::max(full_k[k], 100 * (q * fit.K - t.K).norm() / t.K.norm());
      full_b[k] = std::max(full_b[k], 100 * (fit.b - t.b).cwiseQuotient(t.b).cwiseAbs().maxCoeff());
    }
  }
  std::printf("| method | sensor | worst O error | worst S error | target (O / S) "
              "| verdict good |\n|---|---|---|---|---|---|\n");
  for (int m = 1; m >= 0; --m) {
    for (int k = 0; k < 2; ++k) {
      std::printf("| %s | %s | %.4f %% | %.4f %% | %s | %zu / %d |\n",
                  m == 0 ? "extremum" : "ellipsoid", k == 0 ? "acc" : "mag", worst[m][k][0],
                  worst[m][k][1], m == 0 ? "0.3 % / 1 %" : "0.02 % / 0.1 %", verdict_good[m],
                  devices);
    }
  }
  std::printf("\nThe magnetometer's extremum against its floor: the tumbles came within %.1f° to "
              "%.1f° of each ±axis of the field, which alone puts S off by up to %.2f %% and O "
              "by up to %.2f %% (S / S_true = 2 / (hi − lo), O / O_true = 1 / (1 + (hi + lo) / "
              "2Sb), hi and lo the extremes of the true unit field along the axis); the fitted S "
              "is within %.3f %% and O within %.3f %% of that floor on every device and axis.\n",
              approach_min_deg, approach_max_deg, floor_worst, floor_o_worst, floor_gap,
              floor_o_gap);
  std::printf("\nFull model (the same devices with misalignment 2° and cross-axis 1 %%): "
              "largest ‖Q·K̂ − K‖/‖K‖ after the accelerometer's best rotation Q (one Q for both "
              "sensors), and largest |b error|:\n\n| sensor | worst K error | worst b error | "
              "verdict good |\n|---|---|---|---|\n");
  for (int k = 0; k < 2; ++k) {
    std::printf("| %s | %.4f %% | %.5f %% | %zu / %d |\n", k == 0 ? "acc" : "mag", full_k[k],
                full_b[k], verdict_good[2], devices);
  }
  std::printf("\n");
}

void verdictsReport() {
  std::printf("### Verdicts\n\n| session | verdict | reasons (first two) | metal reason |\n"
              "|---|---|---|---|\n");
  struct Item {
    const char* name;
    sim::ScenarioOptions options;
  };
  std::vector<Item> items;
  sim::ScenarioOptions base = tumbleOptions(5, 7);
  base.record_truth_samples = false;
  items.push_back({"calibration tumble", base});
  sim::ScenarioOptions hemi = base;
  hemi.calibration.hemisphere = true;
  items.push_back({"tumble over half the sphere", hemi});
  sim::ScenarioOptions passing = base;
  passing.extra_disturbances.push_back({30.0, 34.0, 1.6, 1.0});
  items.push_back({"tumble, metal passing by for 4 s (1.6×)", passing});
  sim::ScenarioOptions disturbed = base;
  disturbed.scenario = sim::Scenario::kDisturbed;
  disturbed.duration_s.reset();
  items.push_back({"`disturbed` (holds near metal, up to 2×)", disturbed});
  for (const Item& item : items) {
    auto s = sim::simulate(item.options);
    auto r = calibrateSession(s->session, CalibrationOptions{});
    std::string reasons, metal;
    for (std::size_t i = 0; i < r->reasons.size() && i < 2; ++i) {
      reasons += (i ? "; " : "") + r->reasons[i];
    }
    for (const std::string& reason : r->reasons) {
      if (metal.empty() && reason.find("metal") != std::string::npos) metal = reason;
    }
    std::printf("| %s | %s | %s | %s |\n", item.name, std::string(toString(r->verdict)).c_str(),
                reasons.empty() ? "—" : reasons.c_str(), metal.empty() ? "—" : metal.c_str());
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 10, devices = 20;
  bool report = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--accuracy-report") == 0) report = true;
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) runs = std::atoi(argv[++i]);
    if (std::strcmp(argv[i], "--devices") == 0 && i + 1 < argc) devices = std::atoi(argv[++i]);
  }
  if (report) {
    repeatabilityReport(std::max(runs, 3));
    randomDevicesReport(std::max(devices, 1));
    verdictsReport();
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
