// The SPSC ring: capacity, order, full/empty, overrun counting, in-place push/pop, and a
// two-thread stress test whose consumer checks every element (value and running checksum)
// while the producer counts what a stalled consumer made it drop. Run under TSan in a
// throwaway build (docs/acquisition.md says how).

#include "acquisition/spsc_ring.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <random>
#include <thread>

namespace geste::acq {
namespace {

TEST(SpscRing, CapacityIsRoundedUpToAPowerOfTwo) {
  EXPECT_EQ(SpscRing<int>(0).capacity(), 2u);
  EXPECT_EQ(SpscRing<int>(2).capacity(), 2u);
  EXPECT_EQ(SpscRing<int>(3).capacity(), 4u);
  EXPECT_EQ(SpscRing<int>(1000).capacity(), 1024u);
  EXPECT_EQ(SpscRing<int>(1024).capacity(), 1024u);
}

TEST(SpscRing, FifoFullEmptyAndOverruns) {
  SpscRing<int> ring(4);
  int out = -1;
  EXPECT_TRUE(ring.empty());
  EXPECT_FALSE(ring.tryPop(out));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.tryPush(i));
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_FALSE(ring.tryPush(99));  // full: refused and counted
  EXPECT_FALSE(ring.tryPush(98));
  EXPECT_EQ(ring.overruns(), 2u);
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.tryPop(out));
    EXPECT_EQ(out, i);  // the refused values never appear
  }
  EXPECT_FALSE(ring.tryPop(out));
  EXPECT_EQ(ring.pushed(), 4u);
  EXPECT_EQ(ring.popped(), 4u);
}

TEST(SpscRing, WrapsAroundManyTimesInOrder) {
  SpscRing<std::uint64_t> ring(8);
  std::mt19937 prng(42);
  std::uint64_t next_in = 0, next_out = 0;
  for (int round = 0; round < 10000; ++round) {
    const int pushes = static_cast<int>(prng() % 9);
    for (int k = 0; k < pushes; ++k) {
      if (ring.tryPush(next_in)) ++next_in;
    }
    const int pops = static_cast<int>(prng() % 9);
    for (int k = 0; k < pops; ++k) {
      std::uint64_t v = 0;
      if (!ring.tryPop(v)) break;
      ASSERT_EQ(v, next_out);
      ++next_out;
    }
    ASSERT_LE(ring.size(), ring.capacity());
  }
  EXPECT_GT(next_out, 10000u);
}

TEST(SpscRing, PushWithAndPopWithWorkInPlace) {
  struct Big {
    std::uint64_t id = 0;
    double payload[64] = {};
  };
  SpscRing<Big> ring(2);
  EXPECT_TRUE(ring.tryPushWith([](Big& b) {
    b.id = 7;
    b.payload[63] = 1.5;
  }));
  bool called = false;
  EXPECT_TRUE(ring.tryPopWith([&](const Big& b) {
    called = true;
    EXPECT_EQ(b.id, 7u);
    EXPECT_EQ(b.payload[63], 1.5);
  }));
  EXPECT_TRUE(called);
  called = false;
  EXPECT_FALSE(ring.tryPopWith([&](const Big&) { called = true; }));
  EXPECT_FALSE(called);  // empty: the callback is not run
  ASSERT_TRUE(ring.tryPushWith([](Big& b) { b.id = 1; }));
  ASSERT_TRUE(ring.tryPushWith([](Big& b) { b.id = 2; }));
  EXPECT_FALSE(ring.tryPushWith([&](Big&) { called = true; }));
  EXPECT_FALSE(called);  // full: the fill is not run
  EXPECT_EQ(ring.overruns(), 1u);
}

// An element whose fields must stay consistent: a torn read (a slot read while rewritten, or
// before its contents are visible) breaks the relation between them.
struct Stamped {
  std::uint64_t seq = 0;
  std::uint64_t data[6] = {};
  std::uint64_t check = 0;  // seq ^ data[0..5]
};

Stamped make(std::uint64_t seq) {
  Stamped s;
  s.seq = seq;
  s.check = seq;
  for (int k = 0; k < 6; ++k) {
    s.data[k] = seq * 2654435761u + static_cast<std::uint64_t>(k);
    s.check ^= s.data[k];
  }
  return s;
}

TEST(SpscRing, TwoThreadStressEveryElementArrivesIntactAndInOrder) {
  constexpr std::uint64_t kCount = 1'000'000;
  SpscRing<Stamped> ring(1024);
  std::atomic<bool> failed{false};
  std::uint64_t producer_sum = 0, consumer_sum = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      const Stamped s = make(i);
      while (!ring.tryPush(s)) std::this_thread::yield();  // a lossless producer for this test
      producer_sum += s.check;
    }
  });
  std::thread consumer([&] {
    std::uint64_t expected = 0;
    Stamped s;
    while (expected < kCount) {
      if (!ring.tryPop(s)) {
        std::this_thread::yield();
        continue;
      }
      std::uint64_t check = s.seq;
      for (int k = 0; k < 6; ++k) check ^= s.data[k];
      if (s.seq != expected || check != s.check) failed = true;
      consumer_sum += s.check;
      ++expected;
    }
  });
  producer.join();
  consumer.join();
  EXPECT_FALSE(failed.load());
  EXPECT_EQ(producer_sum, consumer_sum);
  // The retries of the lossless producer were counted as overruns: each refused push is one.
  EXPECT_EQ(ring.pushed(), kCount);
  EXPECT_EQ(ring.popped(), kCount);
}

TEST(SpscRing, AStalledConsumerMakesOverrunsThatAreCountedExactly) {
  constexpr std::uint64_t kCount = 200'000;
  SpscRing<Stamped> ring(256);
  std::atomic<bool> failed{false};
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> attempts{0};
  std::uint64_t refused = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      if (!ring.tryPush(make(i))) ++refused;  // never waits: what a full ring refuses is lost
      attempts.store(i + 1, std::memory_order_release);
    }
    done = true;
  });
  std::uint64_t received = 0;
  std::thread consumer([&] {
    std::mt19937 prng(42);
    std::uint64_t last = 0;
    bool first = true;
    Stamped s;
    // The consumer starts late (the producer has tried 1000 pushes into 256 slots), so at
    // least 744 pushes are refused whatever the scheduling; its random stalls add more.
    while (attempts.load(std::memory_order_acquire) < 1000) std::this_thread::yield();
    for (;;) {
      if (!ring.tryPop(s)) {
        if (done.load() && ring.empty()) break;
        std::this_thread::yield();
        continue;
      }
      std::uint64_t check = s.seq;
      for (int k = 0; k < 6; ++k) check ^= s.data[k];
      if (check != s.check || (!first && s.seq <= last)) failed = true;  // intact, increasing
      first = false;
      last = s.seq;
      ++received;
      if (prng() % 512 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));  // stalls
    }
  });
  producer.join();
  consumer.join();
  EXPECT_FALSE(failed.load());
  EXPECT_EQ(received + refused, kCount);  // nothing lost silently
  EXPECT_EQ(ring.overruns(), refused);
  EXPECT_GE(refused, 744u);
}

}  // namespace
}  // namespace geste::acq
