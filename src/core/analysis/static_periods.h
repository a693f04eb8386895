#pragma once
// Static periods: the intervals where the sensor does not move (neither translates nor turns),
// with their mean vectors — the gymnast's held positions, the still start the dynamic mode
// needs, the zero-velocity instants of the kinematics (docs/method.md §8).
//
// Detection, in two passes:
// 1. Candidates: per sample, over a centred window of window_s, the standard deviation of the
//    acceleration vector (√ of the sum of the three axis variances: it sees translation and any
//    turn that moves gravity), of |a| (translation alone), and of the field vector (the only
//    one that sees a turn about the vertical, which leaves gravity where it is). A sample whose
//    three deviations are under their thresholds is a candidate; a run of candidates is a core.
// 2. Edges: a window straddling an edge mixes still and moving samples, so the cores' ends are
//    only approximate (short of a sharp start, past a slow one). Each edge is placed again by
//    a CUSUM change-point walk from the core's interior outwards, on the per-sample deviation
//    from the interior's mean in units of its own noise (so the rule adapts to the sensor).
//    A period that then lasts less than min_duration_s is dropped; periods that grow into
//    each other are merged.
// The thresholds are in physical units. Their defaults suit the report's medallion (noise
// σ ≈ 0.02 m/s² per accelerometer axis, ≈ 0.0012 per field axis): a vector deviation of
// 0.08 m/s² is ≈ 2.4× the noise's 0.034, and 0.006 of field ≈ 2.8× its 0.0021, so noise
// alone does not break a hold, while a turn of ≈ 5–10°/s (depending on the axis) or an
// acceleration changing by ≈ 0.2 m/s² within a window is not still. A constant acceleration
// is invisible to any variance test (it does not occur for long in human motion).
// A magnetic disturbance that changes while the sensor is still also ends a period (the field
// is not static): set use_field = false to judge on the accelerometer alone.

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::analysis {

// Samples [begin, end).
struct SampleRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
};

struct StaticPeriodOptions {
  double window_s = 0.25;               // centred window of the deviations [s]
  double acc_threshold_mps2 = 0.08;     // std of the acceleration vector [m/s²]
  double acc_norm_threshold_mps2 = 0.05;  // std of |a| [m/s²]
  double field_threshold = 0.006;       // std of the field vector [field unit]
  bool use_field = true;                // false: the accelerometer alone decides
  double min_duration_s = 0.5;          // shorter periods are dropped [s]
  bool refine_edges = true;             // pass 2 (off: the cores as found)
  // The edge CUSUM (see the .cpp): a sample counts towards a departure by how much its
  // normalised squared deviation exceeds (1 + edge_drift) per axis, and the departure is
  // certain at edge_alarm per axis [-]. On Gaussian noise alone (χ² with 3 or 6 degrees of
  // freedom) the defaults raised no alarm in 2·10⁶ simulated samples, so noise does not
  // place an edge inside a hold; a motion is seen once its squared deviation exceeds about
  // edge_drift variances per axis (≈ 2.4σ in all for 6 axes).
  double edge_drift = 1.0;
  double edge_alarm = 10.0;

  bool isValid(std::string* why) const;  // finite, > 0 (thresholds may be +inf: off)
};

struct StaticPeriod {
  SampleRange samples;
  double start_s = 0.0;     // time of the first sample [s]
  double end_s = 0.0;       // time of the last sample [s]
  double duration_s = 0.0;  // end_s − start_s [s]
  Vec3 mean_acc_sensor_mps2 = Vec3::Zero();
  Vec3 mean_field_sensor_unit = Vec3::Zero();
  Vec3 std_acc_sensor_mps2 = Vec3::Zero();    // per axis, about the mean
  Vec3 std_field_sensor_unit = Vec3::Zero();  // per axis
};

// acc [m/s²] and field [field unit], sensor frame, one per sample of `time` (field may be
// empty when use_field is false). Errors: sizes differ, fewer than 3 samples, invalid
// options, a window shorter than 3 samples at the session's rate, cancelled by `progress`.
Result<std::vector<StaticPeriod>> detectStaticPeriods(std::span<const Vec3> acc_sensor_mps2,
                                                      std::span<const Vec3> field_sensor_unit,
                                                      const TimeBase& time,
                                                      const StaticPeriodOptions& options = {},
                                                      const ProgressCallback& progress = {});

// Pass 1 of detectStaticPeriods one sample at a time: whether each sample is a still
// candidate (its centred window's three deviations under their thresholds). A sample's
// verdict needs the half window after it, so it comes `delay()` samples late; finish() gives
// the last ones with the window shrunk at the end, as the batch does. detectStaticPeriods runs
// its pass 1 through this class, so the live pipeline's verdicts are the batch's bit for bit.
class StillnessDetector {
 public:
  // `half` = samples each side of the centre: llround(window_s / (2 · step)) (>= 1).
  StillnessDetector(const StaticPeriodOptions& options, std::size_t half);

  // Adds sample acc [m/s²] / field [field unit] (field ignored when use_field is off) and
  // appends to `decided` the verdicts (1 still, 0 not) that became known, in sample order.
  template <typename Out>
  void push(const Vec3& acc, const Vec3& field, Out& decided) {
    add(acc, field);
    if (added_ > half_) decided.push_back(decide(added_));
  }
  // The verdicts of the samples still pending (the last `delay()`), with the window cut at
  // the last sample. No sample may be pushed afterwards.
  template <typename Out>
  void finish(Out& decided) {
    while (decided_ < added_) decided.push_back(decide(added_));
  }
  std::size_t delay() const { return half_; }
  std::size_t decidedCount() const { return decided_; }
  static std::size_t halfWindow(double window_s, double step_s) {
    return static_cast<std::size_t>(std::llround(window_s / (2.0 * step_s)));
  }

 private:
  static constexpr int kFeatures = 7;  // acc x y z, |acc|, field x y z
  struct Moments {  // running sums about a reference (long double: see the .cpp)
    long double reference = 0.0L, sum = 0.0L, sum_sq = 0.0L;
  };
  void add(const Vec3& acc, const Vec3& field);
  unsigned char decide(std::size_t hi);  // verdict of sample decided_, window ending at hi

  StaticPeriodOptions options_;
  std::size_t half_ = 1;
  int features_ = kFeatures;
  Moments moments_[kFeatures];
  // The window's samples not yet removed: a ring of the last 2·half + 1 feature vectors.
  std::vector<std::array<double, kFeatures>> history_;
  std::size_t added_ = 0;    // samples pushed
  std::size_t removed_ = 0;  // the window starts here
  std::size_t decided_ = 0;  // verdicts given
  double acc_limit_sq_ = 0.0, norm_limit_sq_ = 0.0, field_limit_sq_ = 0.0;
};

// The periods' sample ranges, in order (what the kinematics' zero-velocity updates take).
std::vector<SampleRange> sampleRanges(std::span<const StaticPeriod> periods);

// The first period lasting at least min_duration_s, or nullptr.
const StaticPeriod* firstPeriodLasting(std::span<const StaticPeriod> periods,
                                       double min_duration_s);

}  // namespace geste::analysis
