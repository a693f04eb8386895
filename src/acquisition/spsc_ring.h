#pragma once
// A fixed-capacity single-producer / single-consumer ring: the acquisition thread pushes, one
// consumer (live view, recorder, live pipeline) pops. No lock, no allocation after
// construction, no system call: a push or a pop is a copy into or out of a slot plus one
// acquire load and one release store.
//
// The indices run freely (64 bits never wrap in practice) and a slot is index & (capacity - 1),
// so the capacity is a power of two and full / empty are told apart without a spare slot. The
// producer owns head_, the consumer tail_; each reads the other's with acquire and publishes
// its own with release, so a slot's contents are visible before the index that hands it
// over. Each index sits on its own cache line, with a cached copy of the other's, so the two
// threads do not bounce one line between their cores on every element.
//
// A push into a full ring fails and is counted (overruns()): the producer never waits for a
// slow consumer, and the loss is never silent. Rejected: overwriting the oldest element (the
// consumer could read a slot while it is being rewritten) and a mutex + condition variable
// (a consumer holding the lock would stall the acquisition thread).

#include <atomic>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace geste::acq {

// 64 bytes on the machines Geste runs on; std::hardware_destructive_interference_size would
// change with compiler flags (GCC warns about using it in a header for that reason).
inline constexpr std::size_t kCacheLineBytes = 64;

template <typename T>
class SpscRing {
  static_assert(std::is_default_constructible_v<T>);

 public:
  // `capacity` is rounded up to a power of two (at least 2).
  explicit SpscRing(std::size_t capacity)
      : capacity_(roundUpPow2(capacity)), mask_(capacity_ - 1),
        slots_(std::make_unique<T[]>(capacity_)) {}
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t capacity() const { return capacity_; }

  // Producer side. Copies `value` in; false (and one more overrun) when the ring is full.
  bool tryPush(const T& value) {
    return tryPushWith([&value](T& slot) { slot = value; });
  }
  // Producer side. Calls fill(T& slot) on the free slot and publishes it; false (and one more
  // overrun) when the ring is full, without calling fill. The slot holds whatever it last
  // held: fill must set every field the consumer reads.
  template <typename Fill>
  bool tryPushWith(Fill&& fill) {
    const std::uint64_t head = head_.value.load(std::memory_order_relaxed);
    if (head - producer_cached_tail_ >= capacity_) {
      producer_cached_tail_ = tail_.value.load(std::memory_order_acquire);
      if (head - producer_cached_tail_ >= capacity_) {
        overruns_.value.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    std::forward<Fill>(fill)(slots_[head & mask_]);
    head_.value.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Copies the oldest element out; false when the ring is empty.
  bool tryPop(T& out) {
    return tryPopWith([&out](const T& slot) { out = slot; });
  }
  // Consumer side. Calls use(const T& slot) on the oldest element, then frees the slot; false
  // when the ring is empty (use is not called). The slot is valid only during the call.
  template <typename Use>
  bool tryPopWith(Use&& use) {
    const std::uint64_t tail = tail_.value.load(std::memory_order_relaxed);
    if (tail == consumer_cached_head_) {
      consumer_cached_head_ = head_.value.load(std::memory_order_acquire);
      if (tail == consumer_cached_head_) return false;
    }
    std::forward<Use>(use)(static_cast<const T&>(slots_[tail & mask_]));
    tail_.value.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Either side: elements waiting (a snapshot; exact only when the other side is idle).
  std::size_t size() const {
    const std::uint64_t tail = tail_.value.load(std::memory_order_acquire);
    const std::uint64_t head = head_.value.load(std::memory_order_acquire);
    return static_cast<std::size_t>(head - tail);
  }
  bool empty() const { return size() == 0; }
  // Pushes refused because the ring was full, since construction.
  std::uint64_t overruns() const { return overruns_.value.load(std::memory_order_relaxed); }
  // Elements pushed and popped since construction.
  std::uint64_t pushed() const { return head_.value.load(std::memory_order_acquire); }
  std::uint64_t popped() const { return tail_.value.load(std::memory_order_acquire); }

 private:
  struct alignas(kCacheLineBytes) PaddedIndex {
    std::atomic<std::uint64_t> value{0};
  };

  static std::size_t roundUpPow2(std::size_t n) {
    std::size_t c = 2;
    while (c < n) c <<= 1;
    return c;
  }

  const std::size_t capacity_;
  const std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  PaddedIndex head_;  // written by the producer: next slot to fill
  alignas(kCacheLineBytes) std::uint64_t producer_cached_tail_ = 0;  // producer's copy
  PaddedIndex tail_;  // written by the consumer: next slot to read
  alignas(kCacheLineBytes) std::uint64_t consumer_cached_head_ = 0;  // consumer's copy
  PaddedIndex overruns_;
};

}  // namespace geste::acq
