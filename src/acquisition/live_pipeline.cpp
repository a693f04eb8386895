#include "acquisition/live_pipeline.h"

#include <time.h>

#include <algorithm>
#include <cmath>

namespace geste::acq {

void LatencyHistogram::add(double seconds) {
  const double bin = std::max(0.0, seconds) / kBinSeconds;
  const std::size_t i = std::min<std::size_t>(kBins - 1, static_cast<std::size_t>(bin));
  bins_[i].fetch_add(1, std::memory_order_relaxed);
  count_.fetch_add(1, std::memory_order_relaxed);
}

double LatencyHistogram::quantile(double q) const {
  std::uint64_t total = 0;
  for (const auto& b : bins_) total += b.load(std::memory_order_relaxed);
  if (total == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * total));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i].load(std::memory_order_relaxed);
    if (seen >= std::max<std::uint64_t>(rank, 1)) return static_cast<double>(i + 1) * kBinSeconds;
  }
  return static_cast<double>(kBins) * kBinSeconds;
}

double LatencyHistogram::maxSeconds() const {
  for (std::size_t i = kBins; i-- > 0;) {
    if (bins_[i].load(std::memory_order_relaxed) != 0) {
      return static_cast<double>(i + 1) * kBinSeconds;
    }
  }
  return 0.0;
}

LivePipeline::LivePipeline(Consumer& consumer, pipeline::LiveStatic processor,
                           const LivePipelineOptions& options)
    : consumer_(&consumer), processor_(std::move(processor)), samples_(options.sample_ring),
      still_(options.still_ring), rate_hz_(processor_->rateHz()), poll_(options.poll),
      realtime_priority_(options.realtime_priority) {}

Result<std::unique_ptr<LivePipeline>> LivePipeline::create(Acquisition& acquisition,
                                                           const LivePipelineOptions& options) {
  const AppliedConfig& applied = acquisition.applied();
  const std::vector<std::string> names = applied.requested.channelNames();
  const std::vector<std::string> units(names.size(), "V");
  auto processor = pipeline::LiveStatic::create(options.processing, names, units, applied.rate_hz);
  if (!processor) return processor.error();
  Consumer& consumer = acquisition.addConsumer("live-pipeline");
  return std::unique_ptr<LivePipeline>(
      new LivePipeline(consumer, std::move(*processor), options));
}

LivePipeline::~LivePipeline() {
  stop();
  join();
}

void LivePipeline::start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
}

void LivePipeline::stop() { stop_.store(true, std::memory_order_release); }

void LivePipeline::join() {
  if (thread_.joinable()) thread_.join();
}

void LivePipeline::run() {
  if (realtime_priority_ > 0) {
    if (Status s = setRealtimePriority(realtime_priority_); !s) priority_refused_ = s.error();
  }
  pipeline::LiveOutputs out;
  out.samples.reserve(Block::maxScans(1));
  bool ended = false;
  while (!ended && !stop_.load(std::memory_order_acquire)) {
    const bool got = consumer_->waitPopWith(
        [&](const Packet& p) {
          if (p.kind == PacketKind::kEvent) {
            ended = isFinal(p.event.kind);
            return;
          }
          const Block& b = p.block;
          out.clear();
          processor_->process(std::span<const double>(b.volts.data(), b.values()), b.channels,
                              b.first_sample_index, out);
          for (const pipeline::LiveSample& s : out.samples) samples_.tryPush(s);
          for (const pipeline::StillVerdict& v : out.still) still_.tryPush(v);
          // The block's attitudes are in the view's ring now: that is "available".
          const double waited = 1e-9 * static_cast<double>(steadyNowNs() - b.host_receive_ns);
          latency_.add(waited);
          sample_latency_.add(waited + static_cast<double>(b.scans - 1) / rate_hz_);
          processed_.fetch_add(b.scans, std::memory_order_relaxed);
        },
        std::chrono::milliseconds(100), poll_);
    if (!got && consumer_->drained()) ended = true;
  }
  out.clear();
  processor_->finish(out);
  for (const pipeline::StillVerdict& v : out.still) still_.tryPush(v);
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  thread_cpu_s_.store(static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec),
                      std::memory_order_relaxed);
}

}  // namespace geste::acq
