#include "core/feedback/latency.h"

#include <algorithm>
#include <cmath>

namespace geste::feedback {

void LatencyHistogram::add(std::int64_t ns) {
  if (ns < 0) ns = 0;
  std::size_t bin = 0;
  const double x = static_cast<double>(ns);
  if (x >= kFirstEdgeNs) {
    const double k = std::floor(std::log2(x / kFirstEdgeNs) * kBinsPerOctave);
    bin = static_cast<std::size_t>(std::min<double>(k + 1.0, static_cast<double>(kBins - 1)));
  }
  ++bins_[bin];
  ++count_;
  min_ = std::min(min_, ns);
  max_ = std::max(max_, ns);
  sum_ += x;
}

void LatencyHistogram::clear() { *this = LatencyHistogram{}; }

void LatencyHistogram::merge(const LatencyHistogram& other) {
  for (std::size_t i = 0; i < kBins; ++i) bins_[i] += other.bins_[i];
  count_ += other.count_;
  min_ = std::min(min_, other.min_);
  max_ = std::max(max_, other.max_);
  sum_ += other.sum_;
}

double LatencyHistogram::quantileNs(double p) const {
  if (count_ == 0) return 0.0;
  p = std::clamp(p, 0.0, 1.0);
  const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) {
      if (i == 0) return std::min(static_cast<double>(max_), kFirstEdgeNs);
      if (i == kBins - 1) return static_cast<double>(max_);  // beyond the grid
      const double lo = kFirstEdgeNs * std::exp2(static_cast<double>(i - 1) / kBinsPerOctave);
      const double hi = lo * std::exp2(1.0 / kBinsPerOctave);
      return std::clamp(std::sqrt(lo * hi), static_cast<double>(min_), static_cast<double>(max_));
    }
  }
  return static_cast<double>(max_);
}

}  // namespace geste::feedback
