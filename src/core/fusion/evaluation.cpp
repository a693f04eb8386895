#include "core/fusion/evaluation.h"

#include <algorithm>
#include <cmath>

namespace geste::fusion {

ErrorAngles errorAngles(const Quaternion& estimate, const Quaternion& reference) {
  const Quaternion e = normalized(normalized(estimate) * normalized(reference).conjugate());
  ErrorAngles a;
  a.total_rad = 2.0 * std::acos(std::clamp(std::abs(e.w), 0.0, 1.0));
  a.heading_rad = 2.0 * std::atan(std::abs(e.z / e.w));
  a.inclination_rad = 2.0 * std::acos(std::clamp(std::sqrt(e.w * e.w + e.z * e.z), 0.0, 1.0));
  return a;
}

Result<OrientationErrors> scoreOrientation(std::span<const Quaternion> estimate,
                                           std::span<const std::array<double, 4>> reference,
                                           std::span<const std::uint8_t> scored) {
  if (estimate.size() != reference.size() || estimate.size() != scored.size()) {
    return Error::input("the estimate, the reference and the scored flags differ in length");
  }
  double total = 0.0, heading = 0.0, inclination = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    if (!scored[i]) continue;
    const auto& r = reference[i];
    if (!(std::isfinite(r[0]) && std::isfinite(r[1]) && std::isfinite(r[2]) && std::isfinite(r[3]))) {
      continue;
    }
    const ErrorAngles a = errorAngles(estimate[i], {r[0], r[1], r[2], r[3]});
    if (!std::isfinite(a.heading_rad)) continue;  // e_w = 0 exactly: numpy's NaN, skipped too
    total += a.total_rad * a.total_rad;
    heading += a.heading_rad * a.heading_rad;
    inclination += a.inclination_rad * a.inclination_rad;
    ++n;
  }
  if (n == 0) return Error::input("no scored sample has a reference orientation");
  constexpr double kDeg = 180.0 / M_PI;
  OrientationErrors out;
  out.total_rmse_deg = std::sqrt(total / n) * kDeg;
  out.heading_rmse_deg = std::sqrt(heading / n) * kDeg;
  out.inclination_rmse_deg = std::sqrt(inclination / n) * kDeg;
  out.samples = n;
  return out;
}

}  // namespace geste::fusion
