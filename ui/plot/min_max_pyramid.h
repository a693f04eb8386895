#pragma once
// A min/max pyramid over one channel, so a plot can draw any time range of a long session at
// a cost that depends on its pixel width, not on the number of samples (a 1-hour
// 1 kHz session stays fluid). Each level holds the min and max of aligned blocks of samples,
// 8, 32, 128, ... (×4 per level); a range query combines O(log n) blocks plus a few raw
// samples at the edges.
//
// Levels start at blocks of kBaseBlock (8) samples, not 2: the lowest levels would cost more
// memory than the whole rest of the pyramid, while scanning at most 7 raw samples at each
// edge of a query costs nothing visible. A fan-out of 4 rather than 2 halves the levels a
// query visits, each a likely cache miss on a long session (queries are memory-bound), for
// at most 3 blocks per level, which sit side by side in memory. The pyramid is about
// 0.35 × the memory of the channel it indexes.
//
// A rejected alternative: LTTB ("largest triangle three buckets") downsampling. It looks
// smooth but can drop a spike, and a coach looking for the peak of a draw must see it; min/max
// per pixel column is exact for what a pixel can show.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/progress.h"

namespace geste::app {

// The extremes of a range of samples. `min_first` says whether the (first) minimum comes
// before or at the (first) maximum in time, so a plot can draw them in time order.
struct MinMax {
  double min = 0.0;
  double max = 0.0;
  bool min_first = true;
};

class MinMaxPyramid {
 public:
  static constexpr std::size_t kBaseShift = 3;    // level 0 blocks are 2^3 samples
  static constexpr std::size_t kFanoutShift = 2;  // each level groups 2^2 blocks of the one below
  static constexpr std::size_t kBaseBlock = std::size_t{1} << kBaseShift;
  static constexpr std::size_t kFanout = std::size_t{1} << kFanoutShift;

  MinMaxPyramid() = default;

  // Builds the pyramid over `values`, which must outlive it and stay where they are (the
  // pyramid refers to them for the edges of queries). O(n) time. `progress` is called per
  // level; returning false stops the build and returns an empty pyramid (isCancelled()).
  static MinMaxPyramid build(std::span<const double> values, const ProgressCallback& progress = {});

  std::size_t size() const { return values_.size(); }
  std::span<const double> values() const { return values_; }
  bool isCancelled() const { return cancelled_; }

  // Min and max of samples [first, last), first < last <= size(). Ties resolve to the first
  // occurrence (the same answer as a left-to-right scan).
  MinMax range(std::size_t first, std::size_t last) const;

  // Asks the cache for the blocks a query ending or starting at sample `pos` will read.
  // decimate() calls it a column ahead: the levels of a long channel are each a cache miss
  // otherwise, taken one after the other, and that wait is most of a query's time.
  void prefetch(std::size_t pos) const {
    if (pos < values_.size()) __builtin_prefetch(&values_[pos]);
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const std::size_t b = pos >> (kBaseShift + kFanoutShift * i);
      if (b >= levels_[i].blocks.size()) break;
      __builtin_prefetch(&levels_[i].blocks[b]);
      __builtin_prefetch(&levels_[i].min_first[b]);
    }
  }

  // Bytes held by the pyramid itself (not the values it indexes).
  std::size_t memoryBytes() const;
  std::size_t levelCount() const { return levels_.size(); }

 private:
  struct Block {
    double min;
    double max;
  };
  struct Level {
    std::vector<Block> blocks;            // block b covers samples [b·size, (b + 1)·size)
    std::vector<std::uint8_t> min_first;  // one flag per block (vector<bool> is slower)
  };

  std::span<const double> values_;
  // levels_[i] has blocks of 2^(kBaseShift + kFanoutShift·i) samples.
  std::vector<Level> levels_;
  bool cancelled_ = false;
};

}  // namespace geste::app
