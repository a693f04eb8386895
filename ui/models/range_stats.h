#pragma once
// Statistics of a curve over a selected time range: mean, σ, min, max, RMS, computed on every
// sample of the range at full resolution (never on the decimated points a chart draws).
// No Qt: tested against a brute-force long-double computation (tests/ui/tools_range_stats_test).
//
// σ is the population standard deviation (divisor n, numpy's std default), so that
// RMS² = mean² + σ² holds exactly for the numbers shown; MATLAB's std divides by n − 1.
//
// A range query on a one-hour 1 kHz session would scan 3.6 M samples per curve at every
// mouse move of a range drag. RangeStatsIndex keeps, per block of kBlockSamples samples, the
// block's count, mean, M2 (sum of squared deviations), min and max; a query combines the
// blocks inside the range with the pairwise update of Chan, Golub and LeVeque (stable: no
// Σx² − n·mean² cancellation, which loses a 5 V supply's 0.2 mV noise) and scans at most
// 2·kBlockSamples raw samples at the edges. Rejected: prefix sums of x and x² (O(1) queries
// but 16 bytes per sample and the cancellation above), and a scan per query (≈ 25 ms per
// update for 7 channels of a one-hour session).

#include <cstddef>
#include <span>
#include <vector>

namespace geste::app {

struct RangeStats {
  std::size_t count = 0;  // samples in the range (0: the other fields are meaningless)
  double mean = 0.0;
  double std = 0.0;  // population standard deviation (divisor n)
  double min = 0.0;
  double max = 0.0;
  double rms = 0.0;  // sqrt(mean of squares)
};

// Stats of `values` by one pass (Welford's update); the reference for edges and short ranges.
RangeStats computeRangeStats(std::span<const double> values);

class RangeStatsIndex {
 public:
  static constexpr std::size_t kBlockSamples = 1024;

  RangeStatsIndex() = default;
  // O(n). `values` must outlive the index and stay where they are.
  static RangeStatsIndex build(std::span<const double> values);

  std::size_t size() const { return values_.size(); }
  // Stats of samples [first, last) (clamped to size(); empty ranges give count 0).
  RangeStats stats(std::size_t first, std::size_t last) const;

 private:
  struct Block {
    double mean;
    double m2;
    double min;
    double max;
  };
  std::span<const double> values_;
  std::vector<Block> blocks_;  // blocks_[b] covers [b·kBlockSamples, (b + 1)·kBlockSamples)
};

}  // namespace geste::app
