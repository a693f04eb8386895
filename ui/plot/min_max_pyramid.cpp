#include "ui/plot/min_max_pyramid.h"

#include <algorithm>
#include <bit>
#include <cassert>

namespace geste::app {

MinMaxPyramid MinMaxPyramid::build(std::span<const double> values,
                                   const ProgressCallback& progress) {
  MinMaxPyramid pyramid;
  pyramid.values_ = values;
  const std::size_t n = values.size();
  const std::size_t base_blocks = n / kBaseBlock;
  if (base_blocks == 0) return pyramid;

  // Level 0 from the raw samples; the first occurrence wins ties, as in a scan.
  Level base;
  base.blocks.resize(base_blocks);
  base.min_first.resize(base_blocks);
  for (std::size_t b = 0; b < base_blocks; ++b) {
    const double* v = values.data() + b * kBaseBlock;
    std::size_t arg_min = 0;
    std::size_t arg_max = 0;
    for (std::size_t i = 1; i < kBaseBlock; ++i) {
      if (v[i] < v[arg_min]) arg_min = i;
      if (v[i] > v[arg_max]) arg_max = i;
    }
    base.blocks[b] = {v[arg_min], v[arg_max]};
    base.min_first[b] = arg_min <= arg_max ? 1 : 0;
  }
  pyramid.levels_.push_back(std::move(base));

  // Each higher level folds kFanout blocks of the one below, left to right; trailing blocks
  // that do not fill a group are left out (queries only take whole blocks inside [0, n)).
  const double level_count =
      1.0 + static_cast<double>(std::bit_width(base_blocks)) / static_cast<double>(kFanoutShift);
  while (pyramid.levels_.back().blocks.size() >= kFanout) {
    if (!reportProgress(progress, static_cast<double>(pyramid.levels_.size()) / level_count)) {
      MinMaxPyramid cancelled;
      cancelled.cancelled_ = true;
      return cancelled;
    }
    const Level& below = pyramid.levels_.back();
    Level up;
    const std::size_t count = below.blocks.size() / kFanout;
    up.blocks.resize(count);
    up.min_first.resize(count);
    for (std::size_t b = 0; b < count; ++b) {
      const std::size_t first_child = b * kFanout;
      Block acc = below.blocks[first_child];
      std::size_t min_child = 0;
      std::size_t max_child = 0;
      for (std::size_t c = 1; c < kFanout; ++c) {
        const Block& child = below.blocks[first_child + c];
        if (child.min < acc.min) {
          acc.min = child.min;
          min_child = c;
        }
        if (child.max > acc.max) {
          acc.max = child.max;
          max_child = c;
        }
      }
      up.blocks[b] = acc;
      const bool min_first = min_child == max_child ? below.min_first[first_child + min_child] != 0
                                                    : min_child < max_child;
      up.min_first[b] = min_first ? 1 : 0;
    }
    pyramid.levels_.push_back(std::move(up));
  }
  (void)reportProgress(progress, 1.0);
  return pyramid;
}

MinMax MinMaxPyramid::range(std::size_t first, std::size_t last) const {
  assert(first < last && last <= values_.size());
  // Pieces (raw samples or whole blocks) are taken left to right and numbered; the extremes
  // remember the piece they came from, which orders them unless both come from one block.
  MinMax out{values_[first], values_[first], true};
  std::size_t min_piece = 0;
  std::size_t max_piece = 0;
  bool min_piece_min_first = true;
  std::size_t piece = 1;
  const std::size_t top = levels_.empty() ? 0 : levels_.size() - 1;

  std::size_t pos = first + 1;
  while (pos < last) {
    const std::size_t remaining = last - pos;
    double piece_min;
    double piece_max;
    bool piece_min_first = true;
    if (levels_.empty() || pos % kBaseBlock != 0 || remaining < kBaseBlock) {
      piece_min = piece_max = values_[pos];
      ++pos;
    } else {
      // The largest block that starts at pos (aligned) and ends inside the range.
      const std::size_t aligned = pos == 0 ? 64 : static_cast<std::size_t>(std::countr_zero(pos));
      const std::size_t fits = static_cast<std::size_t>(std::bit_width(remaining)) - 1;
      const std::size_t i = std::min((std::min(aligned, fits) - kBaseShift) / kFanoutShift, top);
      const std::size_t shift = kBaseShift + kFanoutShift * i;
      const Level& level = levels_[i];
      const std::size_t b = pos >> shift;
      piece_min = level.blocks[b].min;
      piece_max = level.blocks[b].max;
      piece_min_first = level.min_first[b] != 0;
      pos += std::size_t{1} << shift;
    }
    if (piece_min < out.min) {
      out.min = piece_min;
      min_piece = piece;
      min_piece_min_first = piece_min_first;
    }
    if (piece_max > out.max) {
      out.max = piece_max;
      max_piece = piece;
    }
    ++piece;
  }
  out.min_first = min_piece == max_piece ? min_piece_min_first : min_piece < max_piece;
  return out;
}

std::size_t MinMaxPyramid::memoryBytes() const {
  std::size_t bytes = levels_.capacity() * sizeof(Level);
  for (const Level& level : levels_) {
    bytes += level.blocks.capacity() * sizeof(Block) + level.min_first.capacity();
  }
  return bytes;
}

}  // namespace geste::app
