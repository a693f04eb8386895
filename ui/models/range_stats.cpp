#include "ui/models/range_stats.h"

#include <algorithm>
#include <cmath>

namespace geste::app {

namespace {

// Running count/mean/M2/min/max, merged by Chan et al.'s pairwise formulas.
struct Accumulator {
  double n = 0.0;
  double mean = 0.0;
  double m2 = 0.0;
  double min = 0.0;
  double max = 0.0;

  void add(double x) {
    if (n == 0.0) {
      min = max = x;
    } else {
      min = std::min(min, x);
      max = std::max(max, x);
    }
    n += 1.0;
    const double delta = x - mean;
    mean += delta / n;
    m2 += delta * (x - mean);
  }

  void merge(double nb, double mean_b, double m2_b, double min_b, double max_b) {
    if (nb == 0.0) return;
    if (n == 0.0) {
      *this = {nb, mean_b, m2_b, min_b, max_b};
      return;
    }
    const double total = n + nb;
    const double delta = mean_b - mean;
    mean += delta * (nb / total);
    m2 += m2_b + delta * delta * (n * nb / total);
    n = total;
    min = std::min(min, min_b);
    max = std::max(max, max_b);
  }

  RangeStats result() const {
    RangeStats s;
    s.count = static_cast<std::size_t>(n);
    if (n == 0.0) return s;
    const double variance = std::max(0.0, m2 / n);
    s.mean = mean;
    s.std = std::sqrt(variance);
    s.min = min;
    s.max = max;
    s.rms = std::sqrt(mean * mean + variance);
    return s;
  }
};

}  // namespace

RangeStats computeRangeStats(std::span<const double> values) {
  Accumulator a;
  for (const double x : values) a.add(x);
  return a.result();
}

RangeStatsIndex RangeStatsIndex::build(std::span<const double> values) {
  RangeStatsIndex index;
  index.values_ = values;
  const std::size_t full = values.size() / kBlockSamples;
  index.blocks_.reserve(full);
  for (std::size_t b = 0; b < full; ++b) {
    // Two passes over a block in cache: the mean first, then M2 about it (exact enough that
    // the pairwise merges above are the only error that grows with the range).
    const double* p = values.data() + b * kBlockSamples;
    double sum = 0.0;
    double lo = p[0];
    double hi = p[0];
    for (std::size_t i = 0; i < kBlockSamples; ++i) {
      sum += p[i];
      lo = std::min(lo, p[i]);
      hi = std::max(hi, p[i]);
    }
    const double mean = sum / static_cast<double>(kBlockSamples);
    double m2 = 0.0;
    double correction = 0.0;
    for (std::size_t i = 0; i < kBlockSamples; ++i) {
      const double d = p[i] - mean;
      m2 += d * d;
      correction += d;
    }
    // The compensated two-pass formula: removes the rounding of the mean from M2.
    m2 -= correction * correction / static_cast<double>(kBlockSamples);
    index.blocks_.push_back({mean + correction / static_cast<double>(kBlockSamples),
                             std::max(0.0, m2), lo, hi});
  }
  return index;
}

RangeStats RangeStatsIndex::stats(std::size_t first, std::size_t last) const {
  last = std::min(last, values_.size());
  if (first >= last) return {};
  Accumulator a;
  const std::size_t first_block = (first + kBlockSamples - 1) / kBlockSamples;
  const std::size_t end_block = last / kBlockSamples;
  if (first_block >= end_block) {  // no whole block inside: scan
    for (std::size_t i = first; i < last; ++i) a.add(values_[i]);
    return a.result();
  }
  for (std::size_t i = first; i < first_block * kBlockSamples; ++i) a.add(values_[i]);
  for (std::size_t b = first_block; b < end_block && b < blocks_.size(); ++b) {
    const Block& k = blocks_[b];
    a.merge(static_cast<double>(kBlockSamples), k.mean, k.m2, k.min, k.max);
  }
  for (std::size_t i = end_block * kBlockSamples; i < last; ++i) a.add(values_[i]);
  return a.result();
}

}  // namespace geste::app
