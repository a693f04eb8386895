#pragma once
// Magnetic disturbance flags per sample: near metal (a weight-training bench, docs/method.md §4 and §8)
// the field's norm changes (up to 2× in the report) and so does its angle to gravity. Both are
// compared with the site's references: |Ht| and the dip = angle(Gt, Ht) (26° for the medallion's
// −B in Paris, 154° for a +B sensor: derived from the vectors, never hard-coded).
//
// The dip needs gravity: while the sensor accelerates, the measured G is not gravity and its
// angle to H means nothing (a 2.5 m/s² sideways push tilts G by 14°), so the dip is judged only
// on steady samples: |G| within moving_threshold_mps2 of |Gt| (which misses sideways pushes:
// they change |G| only to second order) and the acceleration's standard deviation over
// steady_window_s below steady_threshold_mps2 (which catches them, human pushes being
// anything but constant). The norm is judged everywhere. G and H are smoothed first
// (centred moving average of smoothing_s) so the per-sample noise (0.13° of dip, 0.2 % of norm
// for the report's medallion) is far below the thresholds. A field merely turned about the
// vertical is invisible to both checks (no single-sample test can see it).
//
// Intervals: runs of flagged samples, joined across gaps shorter than merge_gap_s, then runs
// shorter than min_interval_s dropped — for the summary; the per-sample flags are unchanged.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/attitude/references.h"
#include "core/common/math_types.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::analysis {

struct DisturbanceOptions {
  // | |H| / |Ht| − 1 | above this is flagged [%]. The report's noise is ≈ 0.2 % per sample, a
  // good calibration leaves 1–2 %, metal gives tens of % (the report: up to 100 %).
  double norm_threshold_pct = 5.0;
  // | dip − dip_ref | above this is flagged [deg]. Noise ≈ 0.13° per sample, a calibration's
  // axis errors and the report's rounded 64° a few tenths; 3° as the attitude's confidence flag.
  double dip_threshold_deg = 3.0;
  // The dip is judged only where | |G| − |Gt| | is below this [m/s²] (12σ of the report's
  // noise, as the attitude's moving flag) ...
  double moving_threshold_mps2 = 0.25;
  // ... and where the std of the acceleration vector over a centred steady_window_s is below
  // this [m/s²] (≈ 2× the report's noise of 0.034 over 3 axes).
  double steady_threshold_mps2 = 0.08;
  double steady_window_s = 1.0;  // [s]
  double smoothing_s = 0.1;       // centred moving average of G and H [s]; 0 = none
  double min_interval_s = 0.2;    // shorter flagged runs are left out of the intervals [s]
  double merge_gap_s = 0.5;       // flagged runs closer than this are one interval [s]

  bool isValid(std::string* why) const;
};

// Bits of DisturbanceSeries::flags.
inline constexpr std::uint8_t kNormFlag = 1;     // field norm beyond its threshold
inline constexpr std::uint8_t kDipFlag = 2;      // dip beyond its threshold
inline constexpr std::uint8_t kDipUnjudged = 4;  // moving: the dip was not judged

struct DisturbanceInterval {
  std::size_t begin = 0, end = 0;  // samples [begin, end)
  double start_s = 0.0;            // first sample's time [s]
  double end_s = 0.0;              // last sample's time [s]
  double max_norm_ratio = 1.0;     // max |H| / |Ht| inside (smoothed) [-]
  double min_norm_ratio = 1.0;     // min |H| / |Ht| inside [-]
  double max_abs_dip_error_deg = 0.0;  // over judged samples inside [deg]
};

struct DisturbanceSeries {
  std::vector<double> norm_ratio;     // |H| / |Ht| (smoothed) [-]
  std::vector<double> dip_error_deg;  // angle(G, H) − dip_ref (smoothed); NaN when unjudged
  std::vector<std::uint8_t> flags;    // kNormFlag | kDipFlag | kDipUnjudged
  std::vector<DisturbanceInterval> intervals;
  double reference_dip_deg = 0.0;
  std::size_t flagged_samples = 0;    // flags & (kNormFlag | kDipFlag)
  double fraction_flagged = 0.0;      // flagged_samples / samples

  bool disturbed(std::size_t i) const { return (flags[i] & (kNormFlag | kDipFlag)) != 0; }
};

// acc [m/s²] and field [field unit], sensor frame, one per sample of `time`. Errors: sizes
// differ, invalid options or references, cancelled.
Result<DisturbanceSeries> flagDisturbances(std::span<const Vec3> acc_sensor_mps2,
                                           std::span<const Vec3> field_sensor_unit,
                                           const TimeBase& time,
                                           const attitude::AttitudeReferences& references,
                                           const DisturbanceOptions& options = {},
                                           const ProgressCallback& progress = {});

}  // namespace geste::analysis
