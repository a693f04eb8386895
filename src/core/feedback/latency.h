#pragma once
// Latency figures without allocating in the live path: a histogram of durations on a
// geometric grid (8 bins per octave, so a percentile is known to ±4.5 %), from 64 ns up to
// about 70 s, plus the exact count, minimum, maximum and mean. A sorted buffer of every
// value was rejected: an hour of 1 kHz blocks is 3.6 million values, and sorting them in the
// acquisition thread is what a latency measurement must not do.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace geste::feedback {

class LatencyHistogram {
 public:
  static constexpr int kBinsPerOctave = 8;
  static constexpr int kOctaves = 30;
  static constexpr double kFirstEdgeNs = 64.0;

  void add(std::int64_t ns);
  void clear();
  std::uint64_t count() const { return count_; }
  // The p-quantile (0..1) [ns]: the geometric middle of the bin holding it (the exact value
  // when it is the minimum or the maximum); 0 when empty.
  double quantileNs(double p) const;
  double minNs() const { return count_ ? static_cast<double>(min_) : 0.0; }
  double maxNs() const { return count_ ? static_cast<double>(max_) : 0.0; }
  double meanNs() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  void merge(const LatencyHistogram& other);

 private:
  static constexpr std::size_t kBins = kBinsPerOctave * kOctaves + 2;  // + under, + over
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t max_ = std::numeric_limits<std::int64_t>::min();
  double sum_ = 0.0;
};

}  // namespace geste::feedback
