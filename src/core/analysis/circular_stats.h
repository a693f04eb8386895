#pragma once
// Statistics of an angle series in degrees, taken round the circle: a still sensor upside
// down reads roll 179.99°, −179.98°, 179.97°, ... whose arithmetic mean is near 0° and σ near
// 180°, while the sensor sits at 180° ± 0.016°. Here the mean is the circular mean (the
// direction of the mean unit vector, atan2 of the mean sine and cosine) and every other
// number is about it: the deviations d = wrap(x − mean) to (−180°, 180°], their σ, min and max.
//
// The mean is undefined when the unit vectors cancel (an empty series, or angles spread evenly
// round the circle: R̄ below kMinResultantLength): the result says so (mean_defined false,
// the numbers NaN) instead of returning an arbitrary direction. R̄ is always given, so a caller
// can also tell a well-defined mean of a wide spread (R̄ = 0.05) from a concentrated one.
//
// Rejected: the "circular standard deviation" √(−2 ln R̄) of directional statistics as the σ.
// It equals the σ below for a concentrated von Mises or wrapped normal spread, but not for
// anything else, and a user comparing it with the linear σ of a pitch curve next to it would
// compare two different things; the σ of the deviations is the linear σ of the same samples
// whenever they do not cross the antipode of their mean.

#include <cstddef>
#include <limits>
#include <span>

namespace geste::analysis {

// Below this mean resultant length R̄ the mean direction is not defined [-]. The rounding of
// the sums of sines and cosines is ~1e-16 per sample, so an exactly balanced set (0°, 120°,
// 240°) gives R̄ ≈ 1e-17; a direction decided by an imbalance of 1e-9 of the samples' weight
// is rounding noise made visible, not a mean.
inline constexpr double kMinResultantLength = 1e-9;

// The mean direction of `count` angles from the sums of their sines and cosines.
struct CircularMean {
  std::size_t count = 0;
  double resultant_length = 0.0;  // R̄ = |(Σ cos, Σ sin)| / count, in [0, 1]; 0 when empty
  bool defined = false;           // count > 0 and R̄ ≥ kMinResultantLength (false for NaN sums)
  double mean_deg = std::numeric_limits<double>::quiet_NaN();  // (−180, 180]; NaN if undefined
};
CircularMean circularMeanFromSums(double sum_sin, double sum_cos, std::size_t count);

// Running count, mean, M2, min and max of deviations d [deg] about a fixed mean, merged by
// Chan, Golub and LeVeque's pairwise update (stable: no Σd² − n·mean² cancellation).
struct DeviationAccumulator {
  double n = 0.0;
  double mean = 0.0;
  double m2 = 0.0;  // Σ (d − mean)²
  double min = 0.0;
  double max = 0.0;

  void add(double deviation_deg);
  void merge(double count, double mean_deg, double m2_deg2, double min_deg, double max_deg);
};

struct CircularStats {
  std::size_t count = 0;          // samples (0: nothing else is meaningful)
  // R̄ in [0, 1]: 1 = all equal, ~0 = spread all round; NaN when a sample is not finite.
  double resultant_length = 0.0;
  // The circular mean exists. When false (no sample, or R̄ < kMinResultantLength, or a
  // non-finite sample) every angle below is NaN.
  bool mean_defined = false;
  double mean_deg = std::numeric_limits<double>::quiet_NaN();  // circular mean, (−180, 180]
  // σ of the deviations d_i = wrap(x_i − mean_deg) about the mean: √(mean of d²), population
  // (divisor n, as the linear statistics), in [0, 180].
  double std_deg = std::numeric_limits<double>::quiet_NaN();
  // The mean of the d_i [deg]. Not exactly 0: the circular mean zeroes Σ sin d, not Σ d
  // (≈ Σ d³ / 6n for a skewed spread); σ² − offset_mean² is the variance of the d_i.
  double offset_mean_deg = std::numeric_limits<double>::quiet_NaN();
  // The extreme deviations [deg], in (−180, 180]: the samples lie on the arc from
  // mean + min_offset to mean + max_offset, going the increasing way.
  double min_offset_deg = std::numeric_limits<double>::quiet_NaN();
  double max_offset_deg = std::numeric_limits<double>::quiet_NaN();
  // The same extremes as wrapped angles, (−180, 180]: the arc's ends. min_deg > max_deg when
  // the arc crosses ±180° (179.98° to −179.97° for the sensor upside down).
  double min_deg = std::numeric_limits<double>::quiet_NaN();
  double max_deg = std::numeric_limits<double>::quiet_NaN();
};

// The statistics from the mean and the deviations accumulated about it (the pieces a range
// index combines; circularStats is the one-pass form).
CircularStats circularStatsFrom(const CircularMean& mean, const DeviationAccumulator& deviations);

// Circular statistics of `angles_deg` (any real angles; they need not be wrapped). Two passes:
// the sums of sines and cosines, then the deviations. One sample: its own angle, σ 0.
CircularStats circularStats(std::span<const double> angles_deg);

}  // namespace geste::analysis
