#pragma once
// The report's extremum method (Eq. 4–5), in the ratio space r = V/Vcc:
//     O_k = 2 / (r_max + r_min),   S_k = 2 R / (r_max − r_min)
// (R = g for the accelerometer, 1 for the field), over the samples the selection kept, after a
// zero-phase Butterworth low-pass that removes the micro-accelerations (and noise) that would
// otherwise set the extremes. Its error is set by how close the tumble came to each ±axis: a
// closest approach of δ shrinks that extreme by 1 − cos δ, which no amount of data averages out
// (docs/calibration.md); the ellipsoid fit does not have that floor.

#include <array>
#include <span>
#include <vector>

#include "core/calibration/calibration_options.h"
#include "core/calibration/ellipsoid_linear.h"
#include "core/common/result.h"

namespace geste::calib {

struct ExtremumFit {
  DiagonalModel eq3;
  Vec3 ratio_max = Vec3::Zero();  // extreme ratios found (after the low-pass) [V/Vcc]
  Vec3 ratio_min = Vec3::Zero();
  std::array<std::size_t, 3> index_max{};  // sample index of each extreme
  std::array<std::size_t, 3> index_min{};
};

// `ratios` are used as given (filter them first with lowpassRatios). Errors (kProcessing) when
// no sample is used or a channel never changes.
Result<ExtremumFit> fitExtremum(std::span<const Vec3> ratios, SampleMask use,
                                double reference_norm);

// The three channels low-passed (zero phase) as ExtremumOptions says; unchanged when the
// series is shorter than the filter's padding. Errors for a cut-off at or above Nyquist.
Result<std::vector<Vec3>> lowpassRatios(std::span<const Vec3> ratios, double rate_hz, int order,
                                        double cutoff_hz);

}  // namespace geste::calib
