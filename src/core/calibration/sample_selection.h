#pragma once
// Which samples a fit may use. The accelerometer's samples must be quasi-static (the only
// acceleration is gravity: a hand that shakes or bumps adds a parasitic acceleration); the
// magnetometer's must see the undisturbed earth field (no metal passing by). Both tests look
// at the norm of the calibrated vector under a preliminary fit, because a rotation — the very
// thing a calibration tumble is made of — leaves it unchanged:
//   - local variance: the std of |A| over a sliding window, against the session's own median
//     (noise and tremor), clamped to absolute bounds: shaking, bumps, a hand not at rest;
//   - norm deviation: the low-passed |A| (|H|) off the reference by more than a tolerance: a
//     sustained acceleration (a walk, a lift), or a disturbed field.
// Every rejected stretch is widened by a guard time. Testing the raw channels' variance
// instead was rejected: it flags every turn of the tumble and keeps a sensor carried at a
// steady acceleration.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/calibration/calibration_options.h"
#include "core/common/math_types.h"
#include "core/model/sensor_model.h"

namespace geste::calib {

// A stretch of samples [begin, end).
struct SampleRun {
  std::size_t begin = 0;
  std::size_t end = 0;
};

struct Selection {
  std::vector<std::uint8_t> use;     // one flag per sample, 1 = used
  std::size_t used = 0;
  std::size_t rejected_motion = 0;   // local-variance test (accelerometer only)
  std::size_t rejected_norm = 0;     // norm deviation: parasitic acceleration / disturbed field
  std::vector<SampleRun> rejected_runs;  // every rejected stretch, in order
  double motion_threshold = 0.0;     // std of |A| above which a window is moving [unit of R]
};

// Quasi-static samples of the accelerometer under `model` (ratios → m/s²).
Selection selectQuasiStatic(std::span<const Vec3> ratios, const LinearModel& model,
                            double reference_norm, double rate_hz,
                            const SelectionOptions& options);

// Field samples that see the undisturbed field (norm test only: a magnetometer may turn fast).
Selection rejectFieldOutliers(std::span<const Vec3> ratios, const LinearModel& model,
                              double reference_norm, double rate_hz,
                              const SelectionOptions& options);

// Stretches of at least `min_s` where the accelerometer (under `model`) is still: the RMS over
// the three axes of the per-axis std in a `window_s` window stays below `still_fraction` × R.
// A still sensor sees a constant field; metal moving nearby changes it (quality.h).
std::vector<SampleRun> stillRuns(std::span<const Vec3> ratios, const LinearModel& model,
                                 double reference_norm, double rate_hz, double window_s,
                                 double still_fraction, double min_s);

// Helpers shared with the quality checks.
// |K (r − b)| per sample.
std::vector<double> norms(std::span<const Vec3> ratios, const LinearModel& model);
// Zero-phase Butterworth low-pass (order 2) of a series; the series itself when it is too
// short for the filter's padding or the cut-off is at or above Nyquist.
std::vector<double> lowpassed(std::span<const double> x, double cutoff_hz, double rate_hz);

}  // namespace geste::calib
