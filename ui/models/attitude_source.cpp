#include "ui/models/attitude_source.h"

#include <cmath>

#include "ui/models/curve_readout.h"
#include "core/common/math_types.h"

namespace geste::app {

AttitudeAt attitudeFromResult(std::shared_ptr<const pipeline::ProcessingResult> result) {
  if (!result) return {};
  const std::size_t n = result->time.size();
  if (n == 0 || result->q_w.size() != n || result->q_x.size() != n || result->q_y.size() != n ||
      result->q_z.size() != n) {
    return {};
  }
  return [result](double t_s) -> std::optional<Attitude> {
    const auto i = nearestSample(result->time, t_s);
    if (!i) return std::nullopt;
    if (*i < result->flags.size() &&
        (result->flags[*i] & pipeline::kFlagNoAttitude) != 0) {
      return std::nullopt;
    }
    const Attitude q{result->q_w[*i], result->q_x[*i], result->q_y[*i], result->q_z[*i]};
    if (!std::isfinite(q.w + q.x + q.y + q.z)) return std::nullopt;
    return q;
  };
}

Attitude attitudeFromEulerDeg(double roll_deg, double pitch_deg, double yaw_deg) {
  const double r = 0.5 * roll_deg / kDegPerRad;
  const double p = 0.5 * pitch_deg / kDegPerRad;
  const double y = 0.5 * yaw_deg / kDegPerRad;
  const double cr = std::cos(r), sr = std::sin(r);
  const double cp = std::cos(p), sp = std::sin(p);
  const double cy = std::cos(y), sy = std::sin(y);
  // q = qz(yaw) · qy(pitch) · qx(roll)
  Attitude q{cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr,
             cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr};
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  return q;
}

}  // namespace geste::app
