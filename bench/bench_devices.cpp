// The device drivers' figures (docs/performance.md, "Acquisition", "Device drivers"):
//
//   bench_devices                 Google Benchmark: the U6 stream decoder, the serial frame
//                                 decoder and sequencer, CRC-16
//   bench_devices --run=u6|serial [--seconds=S] [--minutes=M] [--rate=HZ] [--paced]
//                                 end to end through the acquisition thread to one consumer
//                                 that checks every scan's index (and, for serial, its values):
//                                 scans, dropped samples (device gaps + ring overruns), CPU of
//                                 the source's thread and of the fake device, peak memory.
//
// u6: the LabJack source over the fake U6 (tests/acquisition/fake_u6.h), 7 channels on
// AIN0-AIN6; unpaced, the fake answers every read at once (faster than real time); --paced runs
// its scan clock in real time. The fake runs inside the source's reads, so its own CPU
// (modelCpuSeconds) is subtracted to give the driver's. serial: the serial source over a
// pseudo-terminal pair, a board thread writing 7-channel 16-bit frames of 10 scans, as fast as
// the pty takes them or paced at the rate. Defaults: 10 minutes at 10 kHz, unpaced.

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <sys/resource.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "../tests/acquisition/fake_u6.h"
#include "acquisition/acquisition.h"
#include "acquisition/labjack_source.h"
#include "acquisition/serial_source.h"

namespace {

using namespace geste;
using namespace geste::acq;

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

double threadCpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// ---------------------------------------------------------------------------------------------
// Micro benchmarks.

struct NullSink : labjack::StreamSink {
  std::uint64_t scans = 0;
  void onScan(std::uint64_t, const double*, float) override { ++scans; }
  void onEvent(const Event&) override {}
};

// One USB read of 5 packets (125 samples, ~18 scans of 7 channels) decoded to volts.
void BM_U6DecodeRead(benchmark::State& state) {
  std::vector<std::uint8_t> bytes(5 * 64);
  labjack::StreamDecoder d(std::vector<int>(7, 0), 25, labjack::U6Calibration::nominal());
  NullSink sink;
  std::uint8_t counter = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (int p = 0; p < 5; ++p) {
      labjack::StreamPacket sp;
      sp.samples = 25;
      sp.packet_counter = counter++;
      for (int i = 0; i < 25; ++i) sp.raw[i] = static_cast<std::uint16_t>(30000 + i * 97);
      labjack::buildStreamPacket(sp, std::span(bytes).subspan(static_cast<std::size_t>(p) * 64));
    }
    state.ResumeTiming();
    d.feed(bytes, sink, 0);
  }
  state.SetItemsProcessed(state.iterations() * 125);
  state.SetLabel("items = samples");
}
BENCHMARK(BM_U6DecodeRead);

struct NullScanSink : serial::ScanSink {
  void onScan(std::uint64_t, const double*) override {}
  void onEvent(const Event&) override {}
};

std::vector<std::uint8_t> serialFrame(std::uint32_t first, std::uint8_t scans) {
  serial::FrameHeader h;
  h.bits = 16;
  h.channels = 7;
  h.scans = scans;
  h.first_scan = first;
  h.rate_mhz = 10000000;
  h.vref_uv = 5000000;
  std::vector<std::int32_t> counts(h.values());
  for (std::uint32_t s = 0; s < scans; ++s) {
    for (std::uint32_t c = 0; c < 7; ++c) {
      counts[s * 7 + c] = static_cast<std::int32_t>(((first + s) * 7u + c * 131u) % 65536u);
    }
  }
  return serial::encodeFrame(h, counts);
}

// A frame of 10 scans x 7 channels found, checked and turned into volts.
void BM_SerialDecodeFrame(benchmark::State& state) {
  serial::FrameDecoder d;
  serial::FrameSequencer q;
  NullScanSink sink;
  serial::Frame f;
  const std::vector<int> map = {0, 1, 2, 3, 4, 5, 6};
  std::uint32_t first = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto bytes = serialFrame(first, 10);
    first += 10;
    state.ResumeTiming();
    d.push(bytes);
    while (d.next(f)) q.frame(f, map, sink, 0);
  }
  state.SetItemsProcessed(state.iterations() * 70);
  state.SetLabel("items = samples");
}
BENCHMARK(BM_SerialDecodeFrame);

void BM_Crc16(benchmark::State& state) {
  const auto bytes = serialFrame(0, 10);
  for (auto _ : state) benchmark::DoNotOptimize(serial::crc16CcittFalse(bytes));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_Crc16);

// ---------------------------------------------------------------------------------------------
// End to end.

struct RunOptions {
  std::string source = "u6";
  double seconds = 600.0;
  double rate_hz = 10000.0;
  bool paced = false;
};

// A board on a pty master: frames of 10 scans, as fast as the pty takes them or paced.
class PtyBoard {
 public:
  PtyBoard(double rate_hz, bool paced, std::uint64_t scans)
      : rate_hz_(rate_hz), paced_(paced), scans_(scans) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    ::grantpt(master_);
    ::unlockpt(master_);
    path_ = ::ptsname(master_);
    slave_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY);
    termios t{};
    ::tcgetattr(slave_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
  }
  ~PtyBoard() {
    quit_ = true;
    go_ = true;
    if (thread_.joinable()) thread_.join();
    ::close(master_);
    ::close(slave_);
  }
  const std::string& path() const { return path_; }
  // Hello frames until go(), then `scans` scans from counter 0, then stops.
  void start() {
    thread_ = std::thread([this] {
      while (!go_) {
        writeAll(serialFrame(4000000000u, 10));
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      quiet_ = true;
      while (!released_ && !quit_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      const double cpu0 = threadCpuNow();
      const auto t0 = std::chrono::steady_clock::now();
      for (std::uint64_t s = 0; s < scans_ && !quit_; s += 10) {
        if (paced_) {
          const auto due = t0 + std::chrono::duration<double>(static_cast<double>(s + 10) / rate_hz_);
          std::this_thread::sleep_until(due);
        }
        writeAll(serialFrame(static_cast<std::uint32_t>(s), 10));
      }
      cpu_s_ = threadCpuNow() - cpu0;
    });
  }
  void quietDown() {
    go_ = true;
    while (!quiet_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  void release() { released_ = true; }
  double cpuSeconds() const { return cpu_s_; }

 private:
  void writeAll(const std::vector<std::uint8_t>& bytes) {
    std::size_t at = 0;
    while (at < bytes.size() && !quit_) {
      const ssize_t n = ::write(master_, bytes.data() + at, bytes.size() - at);
      if (n > 0) {
        at += static_cast<std::size_t>(n);
      } else {
        pollfd p{master_, POLLOUT, 0};
        ::poll(&p, 1, 10);
      }
    }
  }
  double rate_hz_;
  bool paced_;
  std::uint64_t scans_;
  int master_ = -1, slave_ = -1;
  std::string path_;
  std::thread thread_;
  std::atomic<bool> go_{false}, quiet_{false}, released_{false}, quit_{false};
  std::atomic<double> cpu_s_{0.0};
};

int runEndToEnd(const RunOptions& ro) {
  const auto scans_wanted = static_cast<std::uint64_t>(std::llround(ro.seconds * ro.rate_hz));
  std::shared_ptr<testing::FakeU6> fake;
  std::unique_ptr<PtyBoard> board;
  std::unique_ptr<Source> source;
  AcquisitionConfig config = AcquisitionConfig::medallion(ro.rate_hz);
  if (ro.source == "u6") {
    testing::FakeU6Options fo;
    fo.paced = ro.paced;
    fo.record_truth = false;
    fake = std::make_shared<testing::FakeU6>(fo);
    auto bus = std::make_shared<testing::FakeUsbBus>();
    bus->u6.push_back(fake);
    source = std::make_unique<LabJackSource>(bus, LabJackSourceOptions{});
  } else {
    board = std::make_unique<PtyBoard>(ro.rate_hz, ro.paced, scans_wanted);
    board->start();
    SerialSourceOptions so;
    so.port = board->path();
    auto s = std::make_unique<SerialSource>(so);
    if (Status ok = s->open(); !ok) {
      std::fprintf(stderr, "bench_devices: %s\n", ok.error().message.c_str());
      return 1;
    }
    config = s->defaultConfig();
    source = std::move(s);
  }
  AcquisitionOptions ao;
  auto a = Acquisition::open(std::move(source), config, ao);
  if (!a) {
    std::fprintf(stderr, "bench_devices: %s\n", a.error().message.c_str());
    return 1;
  }
  Consumer& consumer = (*a)->addConsumer("check");
  if (board) board->quietDown();
  const auto wall0 = std::chrono::steady_clock::now();
  if (Status ok = (*a)->start(); !ok) {
    std::fprintf(stderr, "bench_devices: %s\n", ok.error().message.c_str());
    return 1;
  }
  if (board) board->release();
  std::uint64_t scans = 0, next = 0, discontinuities = 0, wrong_values = 0, events = 0;
  std::int64_t worst_latency_ns = 0;
  bool stopped = false;
  std::optional<Event> final;
  const double consumer_cpu0 = threadCpuNow();
  while (!final) {
    consumer.waitPopWith(
        [&](const Packet& p) {
          if (p.kind == PacketKind::kEvent) {
            if (isFinal(p.event.kind)) {
              final = p.event;
            } else {
              ++events;
            }
            return;
          }
          const Block& b = p.block;
          if (b.first_sample_index != next) ++discontinuities;
          next = b.endSampleIndex();
          if (board) {
            const double vpc = 5.0 / 65536.0;
            for (std::uint32_t s = 0; s < b.scans; ++s) {
              const auto counter = static_cast<std::uint32_t>(b.first_sample_index + s);
              const double expect = static_cast<double>((counter * 7u + 3u * 131u) % 65536u) * vpc;
              if (b.at(s, 3) != expect) ++wrong_values;
            }
          }
          scans += b.scans;
          worst_latency_ns = std::max(worst_latency_ns, steadyNowNs() - b.host_receive_ns);
        },
        std::chrono::milliseconds(20));
    if (!stopped && scans >= scans_wanted) {
      (*a)->requestStop();
      stopped = true;
    }
    if (consumer.drained() && !final) final = (*a)->finalEvent();
  }
  (*a)->join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double consumer_cpu = threadCpuNow() - consumer_cpu0;
  const AcquisitionStats st = (*a)->stats();
  const double device_cpu = fake ? fake->modelCpuSeconds() : board->cpuSeconds();
  const double data_s = static_cast<double>(scans) / ro.rate_hz;
  std::printf("source %s, 7 channels at %.0f Hz, %s: %.1f s of data in %.1f s wall (%.1fx)\n",
              ro.source.c_str(), ro.rate_hz, ro.paced ? "paced" : "as fast as it goes", data_s,
              wall, data_s / wall);
  std::printf("  scans %llu, dropped samples %llu (device gaps %llu, ring overruns %llu), "
              "discontinuities %llu, wrong values %llu, events %llu, end: %s\n",
              static_cast<unsigned long long>(scans),
              static_cast<unsigned long long>(st.device_gap_samples + consumer.droppedSamples()),
              static_cast<unsigned long long>(st.device_gap_samples),
              static_cast<unsigned long long>(consumer.droppedSamples()),
              static_cast<unsigned long long>(discontinuities),
              static_cast<unsigned long long>(wrong_values),
              static_cast<unsigned long long>(events), std::string(eventKindName(final->kind)).c_str());
  const double driver_cpu = st.thread_cpu_s - (fake ? device_cpu : 0.0);
  std::printf("  CPU: source thread %.2f s (%.1f %% of the data's duration)%s, fake device %.2f s, "
              "consumer %.2f s\n",
              st.thread_cpu_s, 100.0 * st.thread_cpu_s / data_s,
              fake ? (" = driver " + std::to_string(driver_cpu).substr(0, 5) + " s + fake").c_str() : "",
              device_cpu, consumer_cpu);
  std::printf("  driver CPU per second of data: %.2f ms; worst block latency to the consumer %.2f "
              "ms; peak RSS %.1f MB\n",
              1000.0 * driver_cpu / data_s, 1e-6 * static_cast<double>(worst_latency_ns),
              peakRssMb());
  return (st.device_gap_samples + consumer.droppedSamples() == 0 && wrong_values == 0) ? 0 : 1;
}

bool flagValue(const char* arg, const char* name, double* v) {
  const std::size_t n = std::strlen(name);
  if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
  *v = std::atof(arg + n + 1);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bool run = false;
  RunOptions ro;
  for (int i = 1; i < argc; ++i) {
    double v = 0.0;
    if (std::strncmp(argv[i], "--run=", 6) == 0) {
      run = true;
      ro.source = argv[i] + 6;
    } else if (flagValue(argv[i], "--minutes", &v)) {
      ro.seconds = 60.0 * v;
    } else if (flagValue(argv[i], "--seconds", &v)) {
      ro.seconds = v;
    } else if (flagValue(argv[i], "--rate", &v)) {
      ro.rate_hz = v;
    } else if (std::strcmp(argv[i], "--paced") == 0) {
      ro.paced = true;
    }
  }
  if (run) {
    if (ro.source != "u6" && ro.source != "serial") {
      std::fprintf(stderr, "bench_devices: --run=u6 or --run=serial\n");
      return 2;
    }
    return runEndToEnd(ro);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
