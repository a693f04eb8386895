#include "core/sim/disturbance.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace geste::sim {

double disturbanceEnvelope(const DisturbanceWindow& w, double t_s) {
  if (!(t_s > w.start_s && t_s < w.end_s)) return 0.0;
  const double ramp = std::min(w.ramp_s, 0.5 * (w.end_s - w.start_s));
  if (ramp <= 0.0) return 1.0;
  const double from_edge = std::min(t_s - w.start_s, w.end_s - t_s);
  if (from_edge >= ramp) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * from_edge / ramp));
}

DisturbanceState evaluateDisturbances(const std::vector<DisturbanceWindow>& windows,
                                      double t_s) {
  DisturbanceState s;
  for (const DisturbanceWindow& w : windows) {
    const double e = disturbanceEnvelope(w, t_s);
    if (t_s > w.start_s && t_s < w.end_s) s.active = true;
    s.delta_earth += e * w.delta_earth;
  }
  return s;
}

Vec3 perturbationForRatio(const Vec3& reference, const Vec3& direction, double ratio) {
  assert(ratio >= 1.0 && direction.norm() > 0.0);
  const Vec3 u = direction.normalized();
  const double r2 = reference.squaredNorm();
  const double b = reference.dot(u);
  // λ² + 2bλ + r²(1 − ratio²) = 0; the constant term is ≤ 0, so a root ≥ 0 exists.
  const double lambda = -b + std::sqrt(b * b + r2 * (ratio * ratio - 1.0));
  return lambda * u;
}

}  // namespace geste::sim
