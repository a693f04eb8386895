#pragma once
// Real-time pacing of the sources that make their own samples (simulator, replay): sample n
// is due at start + n / (rate · speed) on the steady clock, so the stream keeps the device's
// cadence on average however long each block takes to make; speed 0 = as fast as possible.

#include <chrono>
#include <cstdint>
#include <thread>

#include "acquisition/acquisition.h"

namespace geste::acq {

class Pacer {
 public:
  void start(double rate_hz, double speed) {
    rate_hz_ = rate_hz;
    speed_ = speed;
    start_ns_ = steadyNowNs();
  }
  // Waits until the scan before `end_index` is due, but at most `timeout`: true when it is
  // due (the caller makes the block), false when the timeout came first.
  bool waitFor(std::uint64_t end_index, std::chrono::milliseconds timeout) const {
    if (speed_ <= 0.0) return true;
    const double due_s = static_cast<double>(end_index) / (rate_hz_ * speed_);
    const std::int64_t due_ns = start_ns_ + static_cast<std::int64_t>(due_s * 1e9);
    const std::int64_t now = steadyNowNs();
    const std::int64_t limit = now + std::chrono::nanoseconds(timeout).count();
    if (due_ns > limit) {
      std::this_thread::sleep_for(timeout);
      return false;
    }
    if (due_ns > now) std::this_thread::sleep_for(std::chrono::nanoseconds(due_ns - now));
    return true;
  }

 private:
  double rate_hz_ = 1.0;
  double speed_ = 1.0;
  std::int64_t start_ns_ = 0;
};

}  // namespace geste::acq
