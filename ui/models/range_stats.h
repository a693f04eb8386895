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
//
// Angle curves wrapped to (−180°, 180°] (roll and yaw) are summarised round the circle
// (core/analysis/circular_stats.h): a still sensor upside down reads 179.99°, −179.98°, ...,
// whose linear mean is near 0° and σ near 180°. Built with CurveScale::kWrappedAngleDeg, the
// index also keeps prefix sums of the sines and cosines per block (long double: a one-hour
// session's sums lose nothing a range's mean needs), so the circular mean of any range costs
// its two edges and one subtraction. The deviations about that mean, d = wrap(x − mean), are
// exact too: each block keeps the count, mean, M2, min and max of its samples' deviations
// e = wrap(x − r) about its own circular mean r, and for a range mean μ every sample of the
// block deviates by e + δ with δ = wrap(r − μ) as long as no e + δ leaves (−180, 180]; a block
// that does (its samples reach the antipode of μ) is scanned instead. So a query scans at most
// two edges plus the blocks that touch the antipode of the range's mean: none for a
// concentrated curve, every block (one scan, O(n)) at worst, for a curve that turns round and
// round, whose mean says little anyway. Rejected: a bound on the error instead of the exact
// deviations (a σ the user reads off must be the σ of the samples), and sorting each block's
// deviations (exact in O(log) per block but 24 bytes per sample).

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/analysis/circular_stats.h"

namespace geste::app {

// How a curve's values are summarised.
enum class CurveScale {
  kLinear,           // numbers on a line: arithmetic mean, σ, min, max
  kWrappedAngleDeg,  // an angle in degrees wrapped to (−180, 180] (roll, yaw): circular
};

// The scale of a processing result's curve from its column name (pipeline::exportTable's):
// kWrappedAngleDeg for roll_deg and yaw_deg (the static mode's wrapped angles), kLinear for
// every other one — pitch_deg stays in [−90, 90] and theta_deg is unwrapped, so their linear
// statistics are the right ones.
CurveScale curveScaleOfColumn(std::string_view column);

struct RangeStats {
  std::size_t count = 0;  // samples in the range (0: the other fields are meaningless)
  double mean = 0.0;
  double std = 0.0;  // population standard deviation (divisor n)
  double min = 0.0;
  double max = 0.0;
  double rms = 0.0;  // sqrt(mean of squares)

  // kWrappedAngleDeg: the circular statistics, and the fields above hold them in the same
  // places: mean = the circular mean, std = σ of the deviations about it, min and max =
  // mean + the smallest and largest deviation, so that min ≤ mean ≤ max always holds and
  // max − min is the width of the samples' arc (an upside-down sensor: 179.95° to 180.04°, which
  // may leave (−180, 180] by less than 180°; circular->min_deg/max_deg are the wrapped ends).
  // rms stays the RMS of the values, their RMS distance from 0°. When the circular mean is
  // undefined (circular->mean_defined false: the angles cancel out) mean, std, min and max
  // are NaN: show "undefined", never a number.
  std::optional<analysis::CircularStats> circular;
};

// Stats of `values` by one pass (Welford's update); the reference for edges and short ranges.
// kWrappedAngleDeg adds the circular statistics (analysis::circularStats, two passes).
RangeStats computeRangeStats(std::span<const double> values,
                             CurveScale scale = CurveScale::kLinear);

class RangeStatsIndex {
 public:
  static constexpr std::size_t kBlockSamples = 1024;

  RangeStatsIndex() = default;
  // O(n). `values` must outlive the index and stay where they are. `scale` says whether they
  // are an angle wrapped to (−180, 180] in degrees (the caller knows: roll_deg and yaw_deg
  // are, pitch_deg, theta_deg and every raw channel are not).
  static RangeStatsIndex build(std::span<const double> values,
                               CurveScale scale = CurveScale::kLinear);

  std::size_t size() const { return values_.size(); }
  CurveScale scale() const { return scale_; }
  // Stats of samples [first, last) (clamped to size(); empty ranges give count 0).
  RangeStats stats(std::size_t first, std::size_t last) const;

 private:
  struct Block {
    double mean;
    double m2;
    double min;
    double max;
  };
  // A block's angles as deviations e = wrap(x − reference) about its own circular mean (its
  // first sample when the block's mean is undefined).
  struct AngleBlock {
    double reference_deg;
    double mean;  // of e
    double m2;    // Σ (e − mean)²
    double min;
    double max;
  };
  analysis::CircularStats angleStats(std::size_t first, std::size_t last) const;

  std::span<const double> values_;
  CurveScale scale_ = CurveScale::kLinear;
  std::vector<Block> blocks_;  // blocks_[b] covers [b·kBlockSamples, (b + 1)·kBlockSamples)
  // kWrappedAngleDeg only: angle_blocks_[b] as blocks_[b]; prefix_*_[b] the sums of sin and
  // cos over the blocks before b (blocks_.size() + 1 entries); prefix_bad_[b] the blocks
  // before b holding a non-finite sample (whose sines count as 0: a range holding one has no
  // mean, the others are not touched).
  std::vector<AngleBlock> angle_blocks_;
  std::vector<long double> prefix_sin_, prefix_cos_;
  std::vector<std::size_t> prefix_bad_;
};

}  // namespace geste::app
