#pragma once
// One running acquisition: a Source read by its own thread, whose blocks and events are
// handed to each consumer (live view, recorder, live pipeline) through that consumer's own
// lock-free SPSC ring (docs/acquisition.md has the diagram).
//
//   source --read()--> [acquisition thread] --+--> ring --> consumer "recorder"
//                                             +--> ring --> consumer "live"
//                                             +--> ring --> consumer "view"
//
// The acquisition thread never waits for a consumer: a full ring refuses the block, and the
// loss is counted on that consumer (droppedBlocks/droppedSamples) and visible to it as a jump
// in Block::sequence, so a slow live view cannot make the recorder lose anything. (A source
// that loses nothing by being read late — a file, the simulator flat out — is the exception:
// Source::losesNothingWhenLate(), and the thread waits for room until a stop.) Final
// events (the end, the device lost, an error, the stop) are the exception: the thread waits
// a little (AcquisitionOptions::final_event_wait_s) for room, because a consumer must learn
// how the stream ended.
//
// Nothing crosses threads as an exception: whatever a driver throws from read() becomes a
// kError event. Consumers are added before start(); each is popped by one thread only.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "acquisition/block.h"
#include "acquisition/source.h"
#include "acquisition/spsc_ring.h"
#include "core/common/result.h"

namespace geste::acq {

enum class PacketKind : std::uint8_t { kBlock, kEvent };

// What a consumer ring carries: a block or an event, in stream order.
struct Packet {
  PacketKind kind = PacketKind::kBlock;
  Event event;  // when kind == kEvent
  Block block;  // when kind == kBlock
};

struct AcquisitionOptions {
  // Packets each consumer's ring holds (rounded up to a power of two): 1024 blocks of 2 ms
  // are 2 s of slack in real time; 1024 x 4.4 KB = 4.5 MB per consumer.
  std::size_t ring_packets = 1024;
  // Longest wait of one read(): how soon a stop request is noticed [ms].
  std::chrono::milliseconds read_timeout{20};
  // How long the acquisition thread waits for room in a full ring to hand over the final
  // event before giving up on that consumer (which then learns the end from drained()) [s].
  double final_event_wait_s = 2.0;
  // SCHED_FIFO priority of the acquisition thread (1..99), 0 = the normal scheduler. On a
  // loaded machine the normal scheduler lets a woken thread wait several ms; a real-time
  // priority needs CAP_SYS_NICE (or an rtprio limit): when refused, the thread runs normally
  // and warnings() says so.
  int realtime_priority = 0;

  bool isValid(std::string* why) const;
};

// One consumer's end of the fan-out.
class Consumer {
 public:
  explicit Consumer(std::string name, std::size_t capacity)
      : name_(std::move(name)), ring_(capacity) {}

  const std::string& name() const { return name_; }
  std::size_t capacity() const { return ring_.capacity(); }
  std::size_t waiting() const { return ring_.size(); }

  // The oldest packet, if any.
  bool tryPop(Packet& out) { return ring_.tryPop(out); }
  // use(const Packet&) on the oldest packet in place (no 4 KB copy); false when none.
  template <typename Use>
  bool tryPopWith(Use&& use) {
    return ring_.tryPopWith(std::forward<Use>(use));
  }
  // Waits up to `timeout` for a packet, polling every `poll` (a sleeping consumer costs the
  // producer nothing: no futex, no lock); false on timeout or once drained().
  template <typename Use>
  bool waitPopWith(Use&& use, std::chrono::microseconds timeout,
                   std::chrono::microseconds poll = std::chrono::microseconds(500)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (ring_.tryPopWith(use)) return true;
      if (drained()) return false;
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(poll);
    }
  }

  // Blocks (and their scans) and events the acquisition thread could not hand over because
  // this ring was full.
  std::uint64_t droppedBlocks() const { return dropped_blocks_.load(std::memory_order_relaxed); }
  std::uint64_t droppedSamples() const {
    return dropped_samples_.load(std::memory_order_relaxed);
  }
  std::uint64_t droppedEvents() const { return dropped_events_.load(std::memory_order_relaxed); }
  // The acquisition thread has finished and every packet it handed over has been popped.
  bool drained() const { return finished_.load(std::memory_order_acquire) && ring_.empty(); }

 private:
  friend class Acquisition;
  std::string name_;
  SpscRing<Packet> ring_;
  std::atomic<std::uint64_t> dropped_blocks_{0}, dropped_samples_{0}, dropped_events_{0};
  std::atomic<bool> finished_{false};
};

// A snapshot of the acquisition thread's counters.
struct AcquisitionStats {
  std::uint64_t blocks = 0;    // blocks read from the source
  std::uint64_t samples = 0;   // scans read
  std::uint64_t events = 0;    // events from the source
  std::uint64_t device_gaps = 0;         // jumps in the device's sample index
  std::uint64_t device_gap_samples = 0;  // samples those jumps skipped
  std::uint64_t next_sample_index = 0;   // one past the last scan read
  double thread_cpu_s = 0.0;   // CPU time of the acquisition thread [s]
  bool running = false;
};

class Acquisition {
 public:
  // Opens and configures `source`. Errors: the options, the source's own (open, configure).
  static Result<std::unique_ptr<Acquisition>> open(std::unique_ptr<Source> source,
                                                   const AcquisitionConfig& config,
                                                   const AcquisitionOptions& options = {});
  // The same with the configuration made once the source is open (a replay knows its
  // channels and rate only then): make_config(source) is called between open() and
  // configure(); start from source.defaultConfig() and change what the user asked.
  using ConfigMaker = std::function<Result<AcquisitionConfig>(const Source& source)>;
  static Result<std::unique_ptr<Acquisition>> open(std::unique_ptr<Source> source,
                                                   const ConfigMaker& make_config,
                                                   const AcquisitionOptions& options = {});
  ~Acquisition();  // stops, joins and closes the source
  Acquisition(const Acquisition&) = delete;
  Acquisition& operator=(const Acquisition&) = delete;

  // Adds a consumer (before start(); the reference stays valid for the Acquisition's life).
  Consumer& addConsumer(std::string name);

  // Starts the source and the acquisition thread; startUtc() is taken just before the
  // source's start(), so sample 0 is at startUtc() to within the start call's latency.
  Status start();
  // Asks the thread to stop after the read in progress (at most read_timeout); returns at
  // once. The consumers then receive a kStopped event (unless the stream ended before).
  void requestStop();
  // Waits for the thread to finish (after requestStop() or a final event).
  void join();
  bool running() const { return running_.load(std::memory_order_acquire); }

  const AppliedConfig& applied() const { return applied_; }
  const DeviceInfo& device() const { return device_; }
  std::string sourceKind() const { return source_->kind(); }
  std::chrono::system_clock::time_point startUtc() const { return start_utc_; }
  std::int64_t startSteadyNs() const { return start_steady_ns_; }
  // From the control thread (the one that calls join()).
  AcquisitionStats stats() const;
  // The event that ended the stream (kStopped after requestStop()); empty while running.
  std::optional<Event> finalEvent() const;
  // What the user should know about the run itself (a refused real-time priority); read
  // after join().
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  Acquisition(std::unique_ptr<Source> source, const AcquisitionOptions& options);
  void run();
  void fanOutBlock(const Block& block);
  void fanOutEvent(const Event& event);
  bool pushFinal(Consumer& consumer, const Event& event);

  std::unique_ptr<Source> source_;
  AcquisitionOptions options_;
  AppliedConfig applied_;
  DeviceInfo device_;
  std::vector<std::unique_ptr<Consumer>> consumers_;
  std::thread thread_;
  std::thread::native_handle_type native_thread_{};  // for its CPU clock while it runs
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> running_{false};
  bool started_ = false;
  bool wait_for_room_ = false;  // Source::losesNothingWhenLate()
  std::chrono::system_clock::time_point start_utc_{};
  std::int64_t start_steady_ns_ = 0;
  // Written by the acquisition thread, read by stats() from any thread.
  std::atomic<std::uint64_t> blocks_{0}, samples_{0}, events_{0};
  std::atomic<std::uint64_t> device_gaps_{0}, device_gap_samples_{0}, next_index_{0};
  std::atomic<double> final_cpu_s_{0.0};
  std::atomic<bool> has_final_{false};
  Event final_event_;  // written before has_final_ (release), read after it (acquire)
  std::vector<std::string> warnings_;  // written by the thread, read after join()
  std::uint64_t sequence_ = 0;  // acquisition thread only
  Block block_;                 // acquisition thread only
  Event event_;                 // acquisition thread only
};

// Host monotonic time [ns] (std::chrono::steady_clock), the clock of Block::host_receive_ns.
std::int64_t steadyNowNs();

// Puts the calling thread under SCHED_FIFO at `priority` (1..99); the reason when refused.
Status setRealtimePriority(int priority);

}  // namespace geste::acq
