// The acquisition path's figures (docs/performance.md, "Acquisition"):
//
//   bench_acquisition                          Google Benchmark: the SPSC ring, a block's
//                                              fan-out copy, LiveStatic per block, the recorder
//   bench_acquisition --run [--minutes=M] [--seconds=S] [--speed=X] [--rate=HZ] [--block-ms=B]
//                           [--poll-us=P] [--realtime=PRIORITY]
//                                              end to end: the simulator (7 channels) through
//                                              the acquisition thread to three consumers — the
//                                              recorder writing NI text to /tmp, the live
//                                              pipeline (causal 2 Hz low-pass) with a view
//                                              popping its samples, and a raw-curve view — then
//                                              dropped samples per consumer, CPU per thread,
//                                              peak memory and the latencies.
//
// --speed 1 is the paced (real-time) case; --speed 10 runs 10 minutes of data in about one.
// Defaults: 10 minutes at 10 kHz, speed 10, blocks of 2 ms (AcquisitionConfig's default).

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>

#include "acquisition/acquisition.h"
#include "acquisition/live_pipeline.h"
#include "acquisition/recorder.h"
#include "acquisition/simulator_source.h"
#include "acquisition/spsc_ring.h"
#include "core/pipeline/live_static.h"
#include "core/sim/device.h"

namespace {

using namespace geste;
using namespace geste::acq;

double threadCpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

pipeline::ProcessingOptions liveOptions() {
  pipeline::ProcessingOptions o;
  o.calibration = sim::trueCalibration(sim::drawDevice({}, 1, 5.0), 9.81);
  o.filter.lowpass_hz = 2.0;
  o.filter.zero_phase = false;
  o.threads = 1;
  return o;
}

// ---------------------------------------------------------------------------------------------
// Micro benchmarks.

void BM_RingPushPop(benchmark::State& state) {
  SpscRing<std::uint64_t> ring(1024);
  std::uint64_t v = 0, out = 0;
  for (auto _ : state) {
    ring.tryPush(v++);
    ring.tryPop(out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RingPushPop);

// One 7-channel block of 10 scans (1 ms at 10 kHz) into a ring slot and out again.
void BM_BlockThroughRing(benchmark::State& state) {
  SpscRing<Packet> ring(64);
  Block b;
  b.channels = 7;
  b.scans = static_cast<std::uint32_t>(state.range(0));
  for (std::size_t i = 0; i < b.values(); ++i) b.volts[i] = 0.001 * static_cast<double>(i);
  double sum = 0.0;
  for (auto _ : state) {
    ring.tryPushWith([&](Packet& p) {
      p.kind = PacketKind::kBlock;
      p.block.copyFrom(b);
    });
    ring.tryPopWith([&](const Packet& p) { sum += p.block.volts[0]; });
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_BlockThroughRing)->Arg(10)->Arg(20)->Arg(73);

void BM_LiveStaticPerBlock(benchmark::State& state) {
  const std::vector<std::string> names = {"ax", "ay", "az", "hx", "hy", "hz", "vcc"};
  auto live = pipeline::LiveStatic::create(liveOptions(), names, std::vector<std::string>(7, "V"),
                                           10000.0);
  if (!live) {
    state.SkipWithError(live.error().toString().c_str());
    return;
  }
  SimulatorSourceOptions so;
  so.speed = 0.0;
  SimulatorSource source(so);
  (void)source.open();
  (void)source.configure(AcquisitionConfig::medallion(10000.0));
  (void)source.start();
  Block b;
  Event e;
  while (source.read(b, e, std::chrono::milliseconds(10)) != ReadStatus::kBlock) {
  }
  pipeline::LiveOutputs out;
  std::uint64_t index = 0;
  for (auto _ : state) {
    out.clear();
    live->process(std::span<const double>(b.volts.data(), b.values()), 7, index, out);
    index += b.scans;
  }
  state.SetItemsProcessed(state.iterations() * b.scans);
}
BENCHMARK(BM_LiveStaticPerBlock);

void BM_RecorderAppend(benchmark::State& state) {
  const std::string path = "/tmp/bench_recorder_" + std::to_string(::getpid()) + ".txt";
  RecordingInfo info;
  info.source = "bench";
  info.channels = {"ax", "ay", "az", "hx", "hy", "hz", "vcc"};
  info.rate_hz = 10000.0;
  info.start_utc = std::chrono::system_clock::now();
  auto r = Recorder::create(path, info, {});
  if (!r) {
    state.SkipWithError(r.error().toString().c_str());
    return;
  }
  Block b;
  b.channels = 7;
  b.scans = 50;
  for (std::size_t i = 0; i < b.values(); ++i) b.volts[i] = 2.5 + 0.0001 * static_cast<double>(i);
  std::uint64_t seq = 0;
  for (auto _ : state) {
    b.sequence = seq;
    b.first_sample_index = seq * 50;
    ++seq;
    (void)(*r)->append(b);
    (void)(*r)->tick();
  }
  (void)(*r)->finish(EndReason::kStopped);
  state.SetItemsProcessed(state.iterations() * 50);
  std::filesystem::remove(path);
  std::filesystem::remove(sidecarPathFor(path));
}
BENCHMARK(BM_RecorderAppend);

// ---------------------------------------------------------------------------------------------
// End to end.

struct RunOptions {
  double seconds = 600.0;  // of data
  double speed = 10.0;
  double rate_hz = 10000.0;
  double block_ms = 2.0;
  double poll_us = 200.0;
  int realtime = 0;  // SCHED_FIFO priority of the source and pipeline threads
};

int runEndToEnd(const RunOptions& ro) {
  SimulatorSourceOptions so;
  so.scenario.scenario = sim::Scenario::kStatic;
  so.speed = ro.speed;
  AcquisitionConfig config = AcquisitionConfig::medallion(ro.rate_hz);
  config.block_period_s = ro.block_ms * 1e-3;
  AcquisitionOptions ao;  // the defaults: 1024 packets per consumer
  ao.realtime_priority = ro.realtime;
  auto opened = Acquisition::open(std::make_unique<SimulatorSource>(so), config, ao);
  if (!opened) {
    std::fprintf(stderr, "%s\n", opened.error().toString().c_str());
    return 1;
  }
  Acquisition& a = **opened;
  Consumer& rec_ring = a.addConsumer("recorder");
  Consumer& view_ring = a.addConsumer("view");
  LivePipelineOptions lo;
  lo.processing = liveOptions();
  lo.poll = std::chrono::microseconds(static_cast<long>(ro.poll_us));
  lo.realtime_priority = ro.realtime;
  auto live = LivePipeline::create(a, lo);
  if (!live) {
    std::fprintf(stderr, "%s\n", live.error().toString().c_str());
    return 1;
  }
  const std::string path = "/tmp/bench_acquisition_" + std::to_string(::getpid()) + ".txt";
  const std::uint64_t end_index = static_cast<std::uint64_t>(ro.seconds * ro.rate_hz);

  (*live)->start();
  const auto wall0 = std::chrono::steady_clock::now();
  if (Status s = a.start(); !s) {
    std::fprintf(stderr, "%s\n", s.error().toString().c_str());
    return 1;
  }
  RecordingInfo info;
  info.source = "simulator:static";
  info.device = a.device();
  info.channels = a.applied().requested.channelNames();
  info.rate_hz = a.applied().rate_hz;
  info.start_utc = a.startUtc();
  RecorderOptions rop;
  rop.end_sample_index = end_index;
  auto recorder = Recorder::create(path, info, rop);
  if (!recorder) {
    std::fprintf(stderr, "%s\n", recorder.error().toString().c_str());
    return 1;
  }

  std::atomic<double> recorder_cpu{0.0}, view_cpu{0.0}, live_view_cpu{0.0};
  std::thread rec_thread([&] {  // what geste record's main thread does
    bool done = false;
    while (!done) {
      rec_ring.waitPopWith(
          [&](const Packet& p) {
            if (p.kind == PacketKind::kBlock) {
              (void)(*recorder)->append(p.block);
            } else if (isFinal(p.event.kind)) {
              done = true;
            }
          },
          std::chrono::milliseconds(20));
      (void)(*recorder)->tick();
      if ((*recorder)->complete()) a.requestStop();
      if (rec_ring.drained()) done = true;
    }
    (void)(*recorder)->finish(EndReason::kDuration);
    recorder_cpu = threadCpuNow();
  });
  std::uint64_t raw_scans = 0;
  std::thread view_thread([&] {  // a raw-curve view: pops and takes the last scan
    double last = 0.0;
    bool done = false;
    while (!done) {
      const bool got = view_ring.waitPopWith(
          [&](const Packet& p) {
            if (p.kind == PacketKind::kBlock) {
              raw_scans += p.block.scans;
              last = p.block.volts[p.block.values() - 1];
            } else if (isFinal(p.event.kind)) {
              done = true;
            }
          },
          std::chrono::milliseconds(20));
      if (!got && view_ring.drained()) done = true;
    }
    benchmark::DoNotOptimize(last);
    view_cpu = threadCpuNow();
  });
  std::uint64_t live_samples = 0;
  std::atomic<bool> live_done{false};
  std::thread live_view([&] {  // the live view popping the pipeline's samples
    pipeline::LiveSample s;
    while (!live_done.load()) {
      bool any = false;
      while ((*live)->samples().tryPop(s)) {
        ++live_samples;
        any = true;
      }
      if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    while ((*live)->samples().tryPop(s)) ++live_samples;
    live_view_cpu = threadCpuNow();
  });
  rec_thread.join();
  a.join();
  view_thread.join();
  (*live)->join();
  live_done = true;
  live_view.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  const AcquisitionStats st = a.stats();
  const double data_s = static_cast<double>(st.samples) / ro.rate_hz;
  const auto& lat = (*live)->latency();
  const auto& oldest = (*live)->sampleLatency();
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path, ec);
  std::printf("simulator static, 7 channels at %.0f Hz, speed %.3g, blocks of %.3g ms, "
              "pipeline poll %.0f us\n",
              ro.rate_hz, ro.speed, ro.block_ms, ro.poll_us);
  std::printf("data %.1f s (%llu samples) in %.1f s wall (%.2fx real time)\n", data_s,
              static_cast<unsigned long long>(st.samples), wall, data_s / wall);
  std::printf("recorded %llu samples (%.1f MB NI text), dropped: recorder %llu, live pipeline "
              "%llu, raw view %llu; device gaps %llu; live view ring overruns %llu; "
              "raw view scans %llu, live view samples %llu\n",
              static_cast<unsigned long long>((*recorder)->samples()),
              static_cast<double>(file_bytes) / 1e6,
              static_cast<unsigned long long>(rec_ring.droppedSamples()),
              static_cast<unsigned long long>((*live)->droppedBlocks()),
              static_cast<unsigned long long>(view_ring.droppedSamples()),
              static_cast<unsigned long long>(st.device_gap_samples),
              static_cast<unsigned long long>((*live)->viewOverruns()),
              static_cast<unsigned long long>(raw_scans),
              static_cast<unsigned long long>(live_samples));
  std::printf("CPU [s] (%% of one core over the wall time): source thread %.2f (%.1f%%), "
              "recorder %.2f (%.1f%%), live pipeline %.2f (%.1f%%), raw view %.2f, live view "
              "%.2f\n",
              st.thread_cpu_s, 100 * st.thread_cpu_s / wall, recorder_cpu.load(),
              100 * recorder_cpu.load() / wall, (*live)->threadCpuS(),
              100 * (*live)->threadCpuS() / wall, view_cpu.load(), live_view_cpu.load());
  std::printf("peak RSS %.1f MB\n", peakRssMb());
  if (ro.realtime > 0) {
    const bool refused = !a.warnings().empty() || (*live)->priorityRefused().has_value();
    std::printf("real-time priority %d (SCHED_FIFO) for the source and pipeline threads: %s\n",
                ro.realtime, refused ? "refused" : "granted");
  }
  std::printf("block arrival -> attitude in the view's ring [ms]: p50 %.3f, p99 %.3f, max %.3f "
              "(%llu blocks)\n",
              1e3 * lat.quantile(0.5), 1e3 * lat.quantile(0.99), 1e3 * lat.maxSeconds(),
              static_cast<unsigned long long>(lat.count()));
  std::printf("oldest sample of a block -> its attitude [ms]: p50 %.3f, p99 %.3f, max %.3f\n",
              1e3 * oldest.quantile(0.5), 1e3 * oldest.quantile(0.99), 1e3 * oldest.maxSeconds());
  std::filesystem::remove(path);
  std::filesystem::remove(sidecarPathFor(path));
  return 0;
}

bool flagValue(const char* arg, const char* name, double* out) {
  const std::size_t n = std::strlen(name);
  if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
  *out = std::atof(arg + n + 1);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bool run = false;
  RunOptions ro;
  for (int i = 1; i < argc; ++i) {
    double v = 0.0;
    if (std::strcmp(argv[i], "--run") == 0) {
      run = true;
    } else if (flagValue(argv[i], "--minutes", &v)) {
      ro.seconds = 60.0 * v;
    } else if (flagValue(argv[i], "--seconds", &v)) {
      ro.seconds = v;
    } else if (flagValue(argv[i], "--speed", &v)) {
      ro.speed = v;
    } else if (flagValue(argv[i], "--rate", &v)) {
      ro.rate_hz = v;
    } else if (flagValue(argv[i], "--block-ms", &v)) {
      ro.block_ms = v;
    } else if (flagValue(argv[i], "--poll-us", &v)) {
      ro.poll_us = v;
    } else if (flagValue(argv[i], "--realtime", &v)) {
      ro.realtime = static_cast<int>(v);
    }
  }
  if (run) return runEndToEnd(ro);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
