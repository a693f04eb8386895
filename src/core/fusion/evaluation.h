#pragma once
// Orientation error against a reference, scored the way the BROAD benchmark scores (its paper
// and example code): with q_est and q_ref unit quaternions mapping sensor → the same earth frame
// (z up), the error in the earth frame is e = q_est ⊗ q_ref⁻¹;
//   total error       2·acos(|e_w|)             (the whole rotation angle),
//   heading error     2·atan(|e_z / e_w|)       (the part about the vertical),
//   inclination error 2·acos(√(e_w² + e_z²))   (the rest, independent of the heading);
// each an RMSE in degrees over the samples marked as scored whose reference exists (a NaN
// reference sample is left out, as numpy's nanmean does). No alignment is fitted: an estimate
// in NWU is turned into the benchmark's ENU by nwuToEnu and nothing else.
// A 6D estimate (heading arbitrary) is judged on inclination only.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/result.h"
#include "core/fusion/quaternion.h"

namespace geste::fusion {

struct OrientationErrors {
  double total_rmse_deg = 0.0;
  double heading_rmse_deg = 0.0;
  double inclination_rmse_deg = 0.0;
  std::size_t samples = 0;  // scored samples (marked and with a reference)
};

// The three error angles [rad] of one sample.
struct ErrorAngles {
  double total_rad = 0.0;
  double heading_rad = 0.0;
  double inclination_rad = 0.0;
};
ErrorAngles errorAngles(const Quaternion& estimate, const Quaternion& reference);

// `estimate` and `reference` in the same earth frame, `scored` 1 for the samples to score; all
// the same length. Errors: lengths differ, no scored sample with a reference.
Result<OrientationErrors> scoreOrientation(std::span<const Quaternion> estimate,
                                           std::span<const std::array<double, 4>> reference,
                                           std::span<const std::uint8_t> scored);

}  // namespace geste::fusion
