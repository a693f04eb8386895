#include "acquisition/acquisition.h"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <cerrno>
#include <cstring>

#include <cassert>
#include <cmath>
#include <exception>

namespace geste::acq {
namespace {

double threadCpuSeconds(pthread_t thread) {
  clockid_t clock;
  if (pthread_getcpuclockid(thread, &clock) != 0) return 0.0;
  timespec ts{};
  if (clock_gettime(clock, &ts) != 0) return 0.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Status setRealtimePriority(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (e != 0) {
    return Error::io("", "real-time priority " + std::to_string(priority) + " refused (" +
                             std::strerror(e) +
                             "): it needs CAP_SYS_NICE or an rtprio limit in "
                             "/etc/security/limits.conf");
  }
  return {};
}

bool AcquisitionOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (ring_packets < 2 || ring_packets > (1u << 16)) {
    return fail("the consumer ring must hold 2 to 65536 packets");
  }
  if (read_timeout.count() <= 0 || read_timeout.count() > 1000) {
    return fail("the read timeout must be 1 to 1000 ms");
  }
  if (!std::isfinite(final_event_wait_s) || final_event_wait_s < 0.0) {
    return fail("the final-event wait must be a finite number of seconds >= 0");
  }
  if (realtime_priority < 0 || realtime_priority > 99) {
    return fail("the real-time priority must be 0 (off) or 1..99");
  }
  return true;
}

Acquisition::Acquisition(std::unique_ptr<Source> source, const AcquisitionOptions& options)
    : source_(std::move(source)), options_(options) {}

Result<std::unique_ptr<Acquisition>> Acquisition::open(std::unique_ptr<Source> source,
                                                       const AcquisitionConfig& config,
                                                       const AcquisitionOptions& options) {
  return open(
      std::move(source),
      [&config](const Source&) -> Result<AcquisitionConfig> { return config; }, options);
}

Result<std::unique_ptr<Acquisition>> Acquisition::open(std::unique_ptr<Source> source,
                                                       const ConfigMaker& make_config,
                                                       const AcquisitionOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  std::unique_ptr<Acquisition> a(new Acquisition(std::move(source), options));
  if (Status s = a->source_->open(); !s) {
    a->source_->close();
    return s.error();
  }
  auto config = make_config(*a->source_);
  if (!config) return config.error();
  if (!config->isValid(&why)) return Error::usage(why);
  auto applied = a->source_->configure(*config);
  if (!applied) return applied.error();  // the destructor closes the source
  a->applied_ = std::move(*applied);
  a->device_ = a->source_->device();
  a->wait_for_room_ = a->source_->losesNothingWhenLate();
  return a;
}

Acquisition::~Acquisition() {
  requestStop();
  join();
  source_->close();
}

Consumer& Acquisition::addConsumer(std::string name) {
  assert(!started_ && "consumers are added before start()");
  consumers_.push_back(std::make_unique<Consumer>(std::move(name), options_.ring_packets));
  return *consumers_.back();
}

Status Acquisition::start() {
  assert(!started_);
  start_utc_ = std::chrono::system_clock::now();
  start_steady_ns_ = steadyNowNs();
  if (Status s = source_->start(); !s) return s;
  started_ = true;
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
  native_thread_ = thread_.native_handle();
  return {};
}

void Acquisition::requestStop() { stop_requested_.store(true, std::memory_order_release); }

void Acquisition::join() {
  if (thread_.joinable()) thread_.join();
}

AcquisitionStats Acquisition::stats() const {
  AcquisitionStats s;
  s.blocks = blocks_.load(std::memory_order_relaxed);
  s.samples = samples_.load(std::memory_order_relaxed);
  s.events = events_.load(std::memory_order_relaxed);
  s.device_gaps = device_gaps_.load(std::memory_order_relaxed);
  s.device_gap_samples = device_gap_samples_.load(std::memory_order_relaxed);
  s.next_sample_index = next_index_.load(std::memory_order_relaxed);
  s.running = running();
  // While the thread runs its clock is read directly; once it has ended, the value it left.
  s.thread_cpu_s = s.running ? threadCpuSeconds(native_thread_)
                            : final_cpu_s_.load(std::memory_order_relaxed);
  return s;
}

std::optional<Event> Acquisition::finalEvent() const {
  if (!has_final_.load(std::memory_order_acquire)) return std::nullopt;
  return final_event_;
}

void Acquisition::fanOutBlock(const Block& block) {
  for (auto& c : consumers_) {
    auto fill = [&block](Packet& p) {
      p.kind = PacketKind::kBlock;
      p.block.copyFrom(block);
    };
    bool pushed = c->ring_.tryPushWith(fill);
    // A source that loses nothing by waiting (a file, the simulator flat out) waits for the
    // consumer instead of dropping, until a stop is requested.
    while (!pushed && wait_for_room_ && !stop_requested_.load(std::memory_order_acquire)) {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      pushed = c->ring_.tryPushWith(fill);
    }
    if (!pushed) {
      c->dropped_blocks_.fetch_add(1, std::memory_order_relaxed);
      c->dropped_samples_.fetch_add(block.scans, std::memory_order_relaxed);
    }
  }
}

void Acquisition::fanOutEvent(const Event& event) {
  for (auto& c : consumers_) {
    const bool pushed = c->ring_.tryPushWith([&event](Packet& p) {
      p.kind = PacketKind::kEvent;
      p.event = event;
    });
    if (!pushed) c->dropped_events_.fetch_add(1, std::memory_order_relaxed);
  }
}

bool Acquisition::pushFinal(Consumer& c, const Event& event) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(options_.final_event_wait_s);
  for (;;) {
    if (c.ring_.tryPushWith([&event](Packet& p) {
          p.kind = PacketKind::kEvent;
          p.event = event;
        })) {
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      c.dropped_events_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void Acquisition::run() {
  if (options_.realtime_priority > 0) {
    if (Status s = setRealtimePriority(options_.realtime_priority); !s) {
      warnings_.push_back("acquisition thread: " + s.error().message);
    }
  }
  const std::size_t channels = applied_.requested.channels.size();
  std::uint64_t expected_index = 0;
  std::optional<Event> final;
  auto fail = [&](std::string_view message) {
    Event e = Event::make(EventKind::kError, expected_index, message);
    e.host_time_ns = steadyNowNs();
    final = e;
  };
  while (!final && !stop_requested_.load(std::memory_order_acquire)) {
    ReadStatus status = ReadStatus::kTimeout;
    try {
      status = source_->read(block_, event_, options_.read_timeout);
    } catch (const std::exception& e) {
      fail(std::string("the source failed: ") + e.what());
      break;
    } catch (...) {
      fail("the source failed with an unknown exception");
      break;
    }
    if (status == ReadStatus::kTimeout) continue;
    if (status == ReadStatus::kEvent) {
      events_.fetch_add(1, std::memory_order_relaxed);
      if (event_.host_time_ns == 0) event_.host_time_ns = steadyNowNs();
      if (isFinal(event_.kind)) {
        final = event_;
        break;
      }
      fanOutEvent(event_);
      continue;
    }
    // A block: the interface's promises are checked here once, so no consumer has to.
    if (block_.channels != channels || block_.scans == 0 ||
        block_.values() > kBlockCapacityValues) {
      fail("the source delivered a malformed block (" + std::to_string(block_.scans) +
           " scans of " + std::to_string(block_.channels) + " channels, expected " +
           std::to_string(channels) + " channels)");
      break;
    }
    if (block_.first_sample_index < expected_index) {
      fail("the source's sample index went back from " + std::to_string(expected_index) +
           " to " + std::to_string(block_.first_sample_index));
      break;
    }
    if (block_.first_sample_index > expected_index) {
      device_gaps_.fetch_add(1, std::memory_order_relaxed);
      device_gap_samples_.fetch_add(block_.first_sample_index - expected_index,
                                    std::memory_order_relaxed);
    }
    if (block_.host_receive_ns == 0) block_.host_receive_ns = steadyNowNs();
    block_.sequence = sequence_++;
    expected_index = block_.endSampleIndex();
    fanOutBlock(block_);
    blocks_.fetch_add(1, std::memory_order_relaxed);
    samples_.fetch_add(block_.scans, std::memory_order_relaxed);
    next_index_.store(expected_index, std::memory_order_relaxed);
  }
  // Stopped on request: the device stops; a final event from the source has stopped already,
  // but stop() is valid then too (the interface says so) and releases its stream.
  if (!final) {
    Event e = Event::make(EventKind::kStopped, expected_index, "stopped on request");
    e.host_time_ns = steadyNowNs();
    final = e;
  }
  try {
    (void)source_->stop();
  } catch (...) {
    // A driver that throws from stop() has nothing more to give; the end is already known.
  }
  final_event_ = *final;
  has_final_.store(true, std::memory_order_release);
  for (auto& c : consumers_) pushFinal(*c, *final);
  final_cpu_s_.store(threadCpuSeconds(pthread_self()), std::memory_order_relaxed);
  for (auto& c : consumers_) c->finished_.store(true, std::memory_order_release);
  running_.store(false, std::memory_order_release);
}

}  // namespace geste::acq
