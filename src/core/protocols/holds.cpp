#include "core/protocols/holds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace geste::protocols {
namespace {

double angleDeg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDegPerRad;
}

// The edge refined as holds.h says, or nullopt. `outward` is +1 for the end (later samples),
// −1 for the start.
std::optional<double> refinedEdge(const ProtocolSession& s, const analysis::StaticPeriod& p,
                                  int outward) {
  const std::size_t n = s.size();
  const Vec3 g = p.mean_acc_sensor_mps2, h = p.mean_field_sensor_unit;
  auto theta = [&](std::size_t i) {
    // A 5-sample centred mean of the larger of the two angles.
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = (i >= 2 ? i - 2 : 0); k <= std::min(n - 1, i + 2); ++k) {
      sum += std::max(angleDeg(s.acc_sensor_mps2[k], g), angleDeg(s.field_sensor_unit[k], h));
      ++count;
    }
    return sum / count;
  };
  // The hold's own noise level, from its interior.
  const std::size_t trim = p.samples.size() / 4;
  double mean = 0.0, sq = 0.0, count = 0.0;
  for (std::size_t i = p.samples.begin + trim; i < p.samples.end - trim; ++i) {
    const double t = theta(i);
    mean += t;
    sq += t * t;
    count += 1.0;
  }
  if (count < 10.0) return std::nullopt;
  mean /= count;
  const double sigma = std::sqrt(std::max(0.0, sq / count - mean * mean));
  const double level = mean + 4.0 * sigma;
  const std::size_t max_walk = static_cast<std::size_t>(std::ceil(1.0 * s.sample_rate_hz));
  // Walk outward from a quarter of the period inside the edge, collecting (t, θ) from the
  // first crossing of `level` to the first of 8·level.
  std::size_t i = outward > 0 ? p.samples.end - 1 - trim : p.samples.begin + trim;
  std::vector<std::pair<double, double>> onset;  // (t, cube root of θ − noise mean)
  double first_crossing = 0.0;
  for (std::size_t step = 0; step < max_walk + trim; ++step) {
    const double t = theta(i);
    if (t > 8.0 * level) break;
    if (t > level || !onset.empty()) {
      if (onset.empty()) first_crossing = s.time.at(i);
      onset.push_back({s.time.at(i), std::cbrt(std::max(0.0, t - mean))});
    }
    if (outward > 0) {
      if (i + 1 >= n) return std::nullopt;
      ++i;
    } else {
      if (i == 0) return std::nullopt;
      --i;
    }
  }
  if (onset.size() < 4) return std::nullopt;
  // A limb starting from rest with a continuous acceleration turns as c·(t − t0)³: the cube
  // root is a line in t, whose zero is t0 (least squares).
  double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
  for (const auto& [t, y] : onset) {
    st += t;
    sy += y;
    stt += t * t;
    sty += t * y;
  }
  const double m = static_cast<double>(onset.size());
  const double slope = (m * sty - st * sy) / (m * stt - st * st);
  if (!(std::abs(slope) > 0.0)) return std::nullopt;
  const double intercept = (sy - slope * st) / m;
  const double t0 = -intercept / slope;
  if (!std::isfinite(t0) || std::abs(t0 - first_crossing) > 0.15) return std::nullopt;
  // The detector is late on a smooth move, never early: the edge may move into the period by
  // up to 0.12 s, not out of it (beyond 20 ms of rounding).
  const double inward = outward > 0 ? p.end_s - t0 : t0 - p.start_s;
  if (inward < -0.02 || inward > 0.12) return std::nullopt;
  return t0;
}

}  // namespace

bool HoldsOptions::isValid(std::string* why) const {
  if (!(min_hold_s >= 0.0) || !std::isfinite(min_hold_s)) {
    if (why) *why = "the minimum hold must be a finite number of seconds >= 0";
    return false;
  }
  return true;
}

Result<HoldsResult> analyzeHolds(const ProtocolSession& session, const HoldsOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("holds: " + why);
  HoldsResult out;
  out.min_hold_s = options.min_hold_s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const analysis::StaticPeriod& p : session.still) {
    Hold h;
    h.number = static_cast<int>(out.holds.size()) + 1;
    h.start_s = p.start_s;
    h.end_s = p.end_s;
    if (options.refine_edges) {
      // The session's own ends are not moves.
      if (p.samples.begin > 0) h.start_s = refinedEdge(session, p, -1).value_or(p.start_s);
      if (p.samples.end < session.size()) h.end_s = refinedEdge(session, p, +1).value_or(p.end_s);
    }
    h.duration_s = h.end_s - h.start_s;
    if (auto c = stillAttitude(p, session.references)) {
      const Vec3 e = eulerDeg(*c);
      h.roll_deg = e.x();
      h.pitch_deg = e.y();
      h.yaw_deg = e.z();
    } else {
      h.roll_deg = h.pitch_deg = h.yaw_deg = nan;
      out.warnings.push_back("hold " + std::to_string(h.number) +
                             ": no attitude (gravity and field parallel)");
    }
    h.meets_minimum = h.duration_s >= options.min_hold_s;
    h.steadiness_mps2 = p.std_acc_sensor_mps2.norm();
    out.counted += h.meets_minimum ? 1 : 0;
    out.total_hold_s += h.duration_s;
    out.longest_hold_s = std::max(out.longest_hold_s, h.duration_s);
    out.holds.push_back(h);
  }
  if (out.holds.empty()) out.warnings.push_back("no hold: the sensor never stayed still 0.5 s");
  return out;
}

}  // namespace geste::protocols
