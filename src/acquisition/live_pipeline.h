#pragma once
// The live pipeline consumer: its own thread pops the acquisition's blocks from its ring and
// runs pipeline::LiveStatic on them (the core's static mode, incrementally: calibration,
// attitude, causal filter, still verdicts), then hands each sample's outputs to the live
// view through a second SPSC ring. The latency from a block's arrival on the host
// (Block::host_receive_ns) to its samples' attitude being available is measured per block.
//
//   acquisition thread --ring--> [live pipeline thread] --ring of LiveSample--> live view
//
// A view that does not keep up loses samples of its own ring (counted), never the pipeline's
// state: the filters always see every sample the acquisition delivered.

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "acquisition/acquisition.h"
#include "acquisition/spsc_ring.h"
#include "core/pipeline/live_static.h"
#include "core/pipeline/processing_options.h"

namespace geste::acq {

struct LivePipelineOptions {
  pipeline::ProcessingOptions processing;  // static mode; filters causal (zero_phase = false)
  std::size_t sample_ring = 1 << 16;       // LiveSample slots for the view (6.5 s at 10 kHz)
  std::size_t still_ring = 1 << 14;        // StillVerdict slots
  // How often the waiting pipeline thread looks at its ring: a sample waits half of it on
  // average; 200 µs costs ≈ 1 % of a core in wake-ups [µs].
  std::chrono::microseconds poll{200};
  // SCHED_FIFO priority of the pipeline thread, 0 = normal (AcquisitionOptions says why).
  int realtime_priority = 0;
};

// Block latencies in 10 µs bins up to 100 ms (longer ones in the last bin), counted with
// relaxed atomics so any thread may read a snapshot while the pipeline runs.
class LatencyHistogram {
 public:
  static constexpr std::size_t kBins = 10000;
  static constexpr double kBinSeconds = 10e-6;
  void add(double seconds);
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
  // The q-quantile (0..1) [s], the upper edge of its bin; 0 with no sample.
  double quantile(double q) const;
  double maxSeconds() const;

 private:
  std::array<std::atomic<std::uint32_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0};
};

class LivePipeline {
 public:
  // Adds the pipeline's consumer to `acquisition` (before its start()). The channels come
  // from the acquisition's configuration (volts). Errors: LiveStatic::create's.
  static Result<std::unique_ptr<LivePipeline>> create(Acquisition& acquisition,
                                                      const LivePipelineOptions& options);
  ~LivePipeline();  // stops and joins

  // Starts the pipeline thread (after or before the acquisition's start()).
  void start();
  // The thread ends once the acquisition has ended and its ring is drained; stop() makes it
  // end at once.
  void stop();
  void join();

  // The view's side: per-sample outputs and still verdicts, in order.
  SpscRing<pipeline::LiveSample>& samples() { return samples_; }
  SpscRing<pipeline::StillVerdict>& still() { return still_; }
  // Per block: from its arrival on the host (its last scan) to its attitudes in the view's
  // ring — the software's latency.
  const LatencyHistogram& latency() const { return latency_; }
  // Per block: from its *first* scan, taken (scans − 1) / rate before the last by the
  // device's clock, to its attitude — what the oldest sample of each block waits, the block
  // period included.
  const LatencyHistogram& sampleLatency() const { return sample_latency_; }
  // CPU time of the pipeline thread [s] (once it has ended; 0 before).
  double threadCpuS() const { return thread_cpu_s_.load(std::memory_order_relaxed); }
  // Samples processed, and those the view's ring refused.
  std::uint64_t processed() const { return processed_.load(std::memory_order_relaxed); }
  std::uint64_t viewOverruns() const { return samples_.overruns(); }
  // Blocks the pipeline's own ring lost (the pipeline did not keep up).
  std::uint64_t droppedBlocks() const { return consumer_->droppedBlocks(); }
  const pipeline::LiveStatic& processor() const { return *processor_; }
  // Why the real-time priority was refused, if it was (after join()).
  const std::optional<Error>& priorityRefused() const { return priority_refused_; }

 private:
  LivePipeline(Consumer& consumer, pipeline::LiveStatic processor,
               const LivePipelineOptions& options);
  void run();

  Consumer* consumer_;
  std::optional<pipeline::LiveStatic> processor_;
  SpscRing<pipeline::LiveSample> samples_;
  SpscRing<pipeline::StillVerdict> still_;
  LatencyHistogram latency_;
  LatencyHistogram sample_latency_;
  double rate_hz_ = 0.0;
  std::chrono::microseconds poll_{200};
  int realtime_priority_ = 0;
  std::optional<Error> priority_refused_;  // written by the thread, read after join()
  std::atomic<double> thread_cpu_s_{0.0};
  std::atomic<std::uint64_t> processed_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace geste::acq
