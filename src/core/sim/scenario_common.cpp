#include <cmath>

#include "core/sim/scenario_builders.h"

namespace geste::sim {

Quat quatFromPose(const Pose& pose) {
  return quatFromEulerDeg(pose.roll_deg, pose.pitch_deg, pose.yaw_deg);
}

std::vector<AxisFactor> makeAngularTremor(Rng& rng, double amplitude_deg, double f_lo_hz,
                                          double f_hi_hz) {
  std::vector<AxisFactor> factors;
  if (amplitude_deg <= 0.0) return factors;
  for (int k = 0; k < 3; ++k) {
    AxisFactor f{Vec3::Unit(k), ScalarProfile(0.0)};
    const double share = rng.uniform(0.3, 0.7);
    const double scale = amplitude_deg * kRadPerDeg * rng.uniform(0.6, 1.0);
    f.angle_rad.addSine(scale * share, rng.uniform(f_lo_hz, f_hi_hz), rng.uniform(0, 2 * kPi));
    f.angle_rad.addSine(scale * (1.0 - share), rng.uniform(f_lo_hz, f_hi_hz),
                        rng.uniform(0, 2 * kPi));
    factors.push_back(std::move(f));
  }
  return factors;
}

void addTranslationalTremor(TranslationPath& path, Rng& rng, double amplitude_mps2,
                            double f_lo_hz, double f_hi_hz) {
  if (amplitude_mps2 <= 0.0) return;
  for (int k = 0; k < 3; ++k) {
    const double share = rng.uniform(0.3, 0.7);
    const double scale = amplitude_mps2 * rng.uniform(0.6, 1.0);
    path.addAccelOscillation(Vec3::Unit(k) * (scale * share), rng.uniform(f_lo_hz, f_hi_hz),
                             rng.uniform(0, 2 * kPi));
    path.addAccelOscillation(Vec3::Unit(k) * (scale * (1.0 - share)),
                             rng.uniform(f_lo_hz, f_hi_hz), rng.uniform(0, 2 * kPi));
  }
}

std::vector<AxisAngleRate> tremorFactors(const std::vector<AxisFactor>& tremor, double t_s) {
  std::vector<AxisAngleRate> out;
  out.reserve(tremor.size());
  for (const AxisFactor& f : tremor) {
    const ScalarState s = f.angle_rad.at(t_s);
    out.push_back({f.axis_unit, s.value, s.rate});
  }
  return out;
}

std::function<Attitude(double)> withTremor(std::function<Attitude(double)> base,
                                           std::vector<AxisFactor> tremor) {
  if (tremor.empty()) return base;
  return [base = std::move(base), tremor = std::move(tremor)](double t) {
    return compose(base(t), evaluateAxisChain(tremor, t));
  };
}

DisturbanceWindow makeDisturbanceWindow(double start_s, double end_s, double ramp_s,
                                        double peak_ratio, const Vec3& field_reference_earth,
                                        Rng& rng) {
  const Vec3 ref_unit = field_reference_earth.normalized();
  Vec3 dir;
  // Rejection sampling of a uniform direction (normalised Gaussian triple).
  do {
    dir = Vec3(rng.normal(), rng.normal(), rng.normal());
  } while (dir.norm() < 1e-6 || std::abs(dir.normalized().dot(ref_unit)) > 0.7);
  DisturbanceWindow w;
  w.start_s = start_s;
  w.end_s = end_s;
  w.ramp_s = ramp_s;
  w.peak_ratio = peak_ratio;
  w.delta_earth = perturbationForRatio(field_reference_earth, dir, peak_ratio);
  return w;
}

KeyframePath layoutPoses(Trajectory& trajectory, const std::vector<Pose>& poses, double hold_s,
                         double turn_s) {
  KeyframePath path(quatFromPose(poses.front()));
  double t = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    trajectory.holds.push_back({t, t + hold_s, path.endAttitude()});
    addPhase(trajectory, "hold-" + n, t, t + hold_s);
    t += hold_s;
    path.holdUntil(t);
    if (i + 1 < poses.size()) {
      path.turnTo(quatFromPose(poses[i + 1]), turn_s);
      addPhase(trajectory, "turn-" + n, t, t + turn_s);
      t += turn_s;
    }
  }
  trajectory.natural_duration_s = t;
  return path;
}

}  // namespace geste::sim
