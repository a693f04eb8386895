#include "ui/models/range_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/attitude/rotation.h"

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

// The linear statistics with the circular ones put in their place (range_stats.h).
RangeStats withCircular(RangeStats s, const analysis::CircularStats& c) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  s.circular = c;
  if (s.count == 0) return s;
  s.mean = c.mean_defined ? c.mean_deg : kNaN;
  s.std = c.mean_defined ? c.std_deg : kNaN;
  s.min = c.mean_defined ? c.mean_deg + c.min_offset_deg : kNaN;
  s.max = c.mean_defined ? c.mean_deg + c.max_offset_deg : kNaN;
  return s;
}

void addSinCos(double x, long double& sum_sin, long double& sum_cos) {
  double s = 0.0;
  double c = 0.0;
  attitude::sinCosDeg(x, &s, &c);
  sum_sin += s;
  sum_cos += c;
}

}  // namespace

CurveScale curveScaleOfColumn(std::string_view column) {
  return column == "roll_deg" || column == "yaw_deg" ? CurveScale::kWrappedAngleDeg
                                                     : CurveScale::kLinear;
}

RangeStats computeRangeStats(std::span<const double> values, CurveScale scale) {
  Accumulator a;
  for (const double x : values) a.add(x);
  if (scale == CurveScale::kLinear) return a.result();
  return withCircular(a.result(), analysis::circularStats(values));
}

RangeStatsIndex RangeStatsIndex::build(std::span<const double> values, CurveScale scale) {
  RangeStatsIndex index;
  index.values_ = values;
  index.scale_ = scale;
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
  if (scale == CurveScale::kWrappedAngleDeg) {
    index.angle_blocks_.reserve(full);
    index.prefix_sin_.assign(full + 1, 0.0L);
    index.prefix_cos_.assign(full + 1, 0.0L);
    index.prefix_bad_.assign(full + 1, 0);
    for (std::size_t b = 0; b < full; ++b) {
      const std::span<const double> block = values.subspan(b * kBlockSamples, kBlockSamples);
      long double sum_sin = 0.0L;
      long double sum_cos = 0.0L;
      bool finite = true;
      for (const double x : block) {
        finite = finite && std::isfinite(x);
        addSinCos(x, sum_sin, sum_cos);
      }
      const analysis::CircularMean m = analysis::circularMeanFromSums(
          static_cast<double>(sum_sin), static_cast<double>(sum_cos), kBlockSamples);
      const double reference = m.defined ? m.mean_deg : block[0];
      analysis::DeviationAccumulator e;
      for (const double x : block) e.add(attitude::wrapDeg180(x - reference));
      index.angle_blocks_.push_back({reference, e.mean, e.m2, e.min, e.max});
      index.prefix_sin_[b + 1] = index.prefix_sin_[b] + (finite ? sum_sin : 0.0L);
      index.prefix_cos_[b + 1] = index.prefix_cos_[b] + (finite ? sum_cos : 0.0L);
      index.prefix_bad_[b + 1] = index.prefix_bad_[b] + (finite ? 0 : 1);
    }
  }
  return index;
}

analysis::CircularStats RangeStatsIndex::angleStats(std::size_t first, std::size_t last) const {
  const std::size_t first_block = (first + kBlockSamples - 1) / kBlockSamples;
  const std::size_t end_block = std::min(last / kBlockSamples, angle_blocks_.size());
  if (first_block >= end_block) {
    return analysis::circularStats(values_.subspan(first, last - first));
  }
  const std::size_t head_end = first_block * kBlockSamples;
  const std::size_t tail_begin = end_block * kBlockSamples;
  if (prefix_bad_[end_block] != prefix_bad_[first_block]) {  // as circularStats would say
    analysis::CircularMean none;
    none.count = last - first;
    none.resultant_length = std::numeric_limits<double>::quiet_NaN();
    return analysis::circularStatsFrom(none, {});
  }
  long double sum_sin = prefix_sin_[end_block] - prefix_sin_[first_block];
  long double sum_cos = prefix_cos_[end_block] - prefix_cos_[first_block];
  for (std::size_t i = first; i < head_end; ++i) addSinCos(values_[i], sum_sin, sum_cos);
  for (std::size_t i = tail_begin; i < last; ++i) addSinCos(values_[i], sum_sin, sum_cos);
  const analysis::CircularMean mean = analysis::circularMeanFromSums(
      static_cast<double>(sum_sin), static_cast<double>(sum_cos), last - first);
  analysis::DeviationAccumulator d;
  if (!mean.defined) return analysis::circularStatsFrom(mean, d);
  const double mu = mean.mean_deg;
  const auto scan = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = a; i < b; ++i) d.add(attitude::wrapDeg180(values_[i] - mu));
  };
  scan(first, head_end);
  for (std::size_t b = first_block; b < end_block; ++b) {
    const AngleBlock& k = angle_blocks_[b];
    const double delta = attitude::wrapDeg180(k.reference_deg - mu);
    if (k.min + delta > -180.0 && k.max + delta <= 180.0) {
      d.merge(static_cast<double>(kBlockSamples), k.mean + delta, k.m2, k.min + delta,
              k.max + delta);
    } else {  // the block reaches the antipode of the mean: its deviations wrap differently
      scan(b * kBlockSamples, (b + 1) * kBlockSamples);
    }
  }
  scan(tail_begin, last);
  return analysis::circularStatsFrom(mean, d);
}

RangeStats RangeStatsIndex::stats(std::size_t first, std::size_t last) const {
  last = std::min(last, values_.size());
  if (first >= last) return {};
  Accumulator a;
  const std::size_t first_block = (first + kBlockSamples - 1) / kBlockSamples;
  const std::size_t end_block = last / kBlockSamples;
  if (first_block >= end_block) {  // no whole block inside: scan
    for (std::size_t i = first; i < last; ++i) a.add(values_[i]);
  } else {
    for (std::size_t i = first; i < first_block * kBlockSamples; ++i) a.add(values_[i]);
    for (std::size_t b = first_block; b < end_block && b < blocks_.size(); ++b) {
      const Block& k = blocks_[b];
      a.merge(static_cast<double>(kBlockSamples), k.mean, k.m2, k.min, k.max);
    }
    for (std::size_t i = end_block * kBlockSamples; i < last; ++i) a.add(values_[i]);
  }
  if (scale_ == CurveScale::kLinear) return a.result();
  return withCircular(a.result(), angleStats(first, last));
}

}  // namespace geste::app
