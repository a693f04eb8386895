#pragma once
// Magnetic disturbance near metal (docs/method.md §4: "the field norm varied up to 2× near a
// weight-training bench"). A window adds a constant earth-frame perturbation ΔH under a smooth
// envelope (raised-cosine ramps in and out), so the sensed field changes both its norm and its
// dip angle. A time window was preferred to a dipole placed in space because it gives the
// tests a known interval and a known peak ratio whatever the motion; the ramps keep the field
// continuous, as when the sensor is carried towards the metal and away again.

#include <vector>

#include "core/common/math_types.h"

namespace geste::sim {

struct DisturbanceWindow {
  double start_s = 0.0;   // the perturbation starts growing [s]
  double end_s = 0.0;     // it is gone [s]
  double ramp_s = 1.0;    // raised-cosine ramp at each end [s] (cut to half the window)
  double peak_ratio = 2.0;  // |H_ref + ΔH| / |H_ref| on the plateau
  Vec3 delta_earth = Vec3::Zero();  // ΔH on the plateau, NWU, normalised field units
};

// The envelope of one window at t, in [0, 1].
double disturbanceEnvelope(const DisturbanceWindow& w, double t_s);

struct DisturbanceState {
  Vec3 delta_earth = Vec3::Zero();  // Σ envelope · ΔH
  bool active = false;              // t lies inside a window (start_s < t < end_s)
};
DisturbanceState evaluateDisturbances(const std::vector<DisturbanceWindow>& windows, double t_s);

// The perturbation along `direction` (any non-zero vector) that gives |reference + ΔH| =
// ratio · |reference|: ΔH = λ u with λ the positive root of |r + λu|² = ratio² |r|².
// Needs ratio ≥ 1 (a field can always be strengthened along any direction).
Vec3 perturbationForRatio(const Vec3& reference, const Vec3& direction, double ratio);

}  // namespace geste::sim
