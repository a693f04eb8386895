// The feedback engine: its cost per sample (whole stream, by block size) and the decision
// latency when blocks arrive at real-time pacing (docs/performance.md, "## Feedback").
//   build/bench/bench_feedback --benchmark_min_time=1
// The paced runs take as long as their stream (5 s each): they sleep between blocks as an
// acquisition thread would wait for the device.

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <thread>

#include "core/analysis/calibrated_series.h"
#include "core/feedback/engine.h"
#include "core/feedback/rules_json.h"
#include "core/sim/device.h"
#include "core/sim/simulator.h"

namespace {

using namespace geste;

struct Stream {
  std::vector<double> time;
  std::vector<Vec3> acc, field;
  double rate = 0.0;
};

const Stream& stream(double rate_hz) {
  static std::map<double, Stream> cache;
  auto it = cache.find(rate_hz);
  if (it != cache.end()) return it->second;
  sim::ScenarioOptions o;
  o.scenario = sim::Scenario::kArchery;
  o.archery.draw_jerks = 3;
  o.rate_hz = rate_hz;
  o.record_truth_samples = false;
  auto s = sim::simulate(o);
  const Calibration cal = sim::trueCalibration(s->truth.device, s->truth.gravity_mps2);
  auto c = analysis::applyCalibration(s->session, cal, SensorProfile::medallion());
  Stream st{s->session.time.materialize(), c->acc_sensor_mps2, c->field_sensor_unit, rate_hz};
  return cache.emplace(rate_hz, std::move(st)).first->second;
}

// Every preset's rules at once plus a sonification that updates every 20 ms: more work than
// any one preset, so the figures bound what a coach's rule set costs.
feedback::RuleSet heavyRules() {
  feedback::RuleSet all;
  all.front_end.protocol = feedback::LiveProtocol::kArchery;
  for (const std::string& name : feedback::builtinPresetNames()) {
    const auto preset = feedback::builtinPreset(name);
    for (const auto& r : preset->rules) all.rules.push_back(r);
  }
  auto extra = feedback::ruleSetFromJson(R"({"format": "geste-feedback-rules", "version": 1,
    "rules": [{"name": "always", "when": [{"quantity": "acc_norm_mps2", "test": "above", "threshold": 0}],
               "actions": [{"type": "sonify", "quantity": "jerk_mps3", "min_value": 0, "max_value": 50}]}]})");
  for (const auto& r : extra->rules) all.rules.push_back(r);
  return all;
}

void BM_EnginePerSample(benchmark::State& state) {
  const Stream& s = stream(1000.0);
  const auto block = static_cast<std::size_t>(state.range(0));
  feedback::StreamSetup setup;
  setup.sample_rate_hz = s.rate;
  auto engine = feedback::FeedbackEngine::create(heavyRules(), setup);
  std::vector<feedback::Decision> out;
  out.reserve(100000);
  std::size_t samples = 0;
  for (auto _ : state) {
    engine->reset();
    out.clear();
    for (std::size_t b = 0; b < s.time.size(); b += block) {
      const std::size_t n = std::min(block, s.time.size() - b);
      feedback::LiveBlock lb;
      lb.time_s = std::span<const double>(s.time).subspan(b, n);
      lb.acc_sensor_mps2 = std::span<const Vec3>(s.acc).subspan(b, n);
      lb.field_sensor_unit = std::span<const Vec3>(s.field).subspan(b, n);
      (void)engine->process(lb, &out);
    }
    samples += s.time.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(samples));
  state.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(samples), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EnginePerSample)->Arg(1)->Arg(10)->Arg(100)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

// Blocks of `block` samples at `rate` Hz, each timestamped when it "arrives" (its last
// sample's time on the wall clock), processed at once: arrival → decision and arrival → end
// of the block, p50 and p99 over 5 s of stream.
void BM_PacedLatency(benchmark::State& state) {
  const double rate = static_cast<double>(state.range(0));
  const auto block = static_cast<std::size_t>(state.range(1));
  const Stream& s = stream(rate);
  const std::size_t total = std::min<std::size_t>(s.time.size(), static_cast<std::size_t>(5 * rate));
  feedback::StreamSetup setup;
  setup.sample_rate_hz = rate;
  feedback::LatencyHistogram decisions, blocks;
  std::size_t fired = 0;
  for (auto _ : state) {
    auto engine = feedback::FeedbackEngine::create(heavyRules(), setup);
    std::vector<feedback::Decision> out;
    out.reserve(100000);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t b = 0; b < total; b += block) {
      const std::size_t n = std::min(block, total - b);
      const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(static_cast<double>(b + n) / rate));
      std::this_thread::sleep_until(due);
      feedback::LiveBlock lb;
      lb.time_s = std::span<const double>(s.time).subspan(b, n);
      lb.acc_sensor_mps2 = std::span<const Vec3>(s.acc).subspan(b, n);
      lb.field_sensor_unit = std::span<const Vec3>(s.field).subspan(b, n);
      lb.arrival_ns = engine->now();
      (void)engine->process(lb, &out);
    }
    decisions.merge(engine->decisionLatency());
    blocks.merge(engine->blockLatency());
    fired += out.size();
  }
  state.counters["decisions"] = static_cast<double>(fired);
  state.counters["decision_p50_us"] = decisions.quantileNs(0.50) / 1e3;
  state.counters["decision_p99_us"] = decisions.quantileNs(0.99) / 1e3;
  state.counters["decision_max_us"] = decisions.maxNs() / 1e3;
  state.counters["block_p50_us"] = blocks.quantileNs(0.50) / 1e3;
  state.counters["block_p99_us"] = blocks.quantileNs(0.99) / 1e3;
}
BENCHMARK(BM_PacedLatency)->Args({200, 1})->Args({200, 10})->Args({1000, 10})->Args({1000, 100})
    ->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
