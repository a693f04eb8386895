#include "ui/plot/angle_wrap.h"

#include <cmath>

namespace geste::app {
namespace {

// The turn k of an unwrapped angle u: u − 360·k in (−180, 180].
double turnOf(double u) {
  double k = std::ceil((u - 180.0) / 360.0);
  // The division rounds: put u − 360·k back inside (−180, 180].
  if (u - 360.0 * k > 180.0) k += 1.0;
  if (u - 360.0 * k <= -180.0) k -= 1.0;
  return k;
}

// numpy.unwrap's step: a step of more than 180° in magnitude is brought back by whole turns;
// exactly ±180° is kept.
double unwrapStep(double d) {
  if (std::abs(d) <= 180.0) return d;
  double m = std::fmod(d + 180.0, 360.0);
  if (m < 0.0) m += 360.0;
  double dd = m - 180.0;
  if (dd == -180.0 && d > 0.0) dd = 180.0;
  return dd;
}

class Builder {
 public:
  explicit Builder(PolylineRuns* out) : out_(out) {}

  void startRun() { open_ = false; }
  void add(double x, double y) {
    if (!open_) {
      out_->starts.push_back(out_->points.size());
      open_ = true;
    } else if (const PlotPoint& last = out_->points.back(); last.x == x && last.y == y) {
      return;  // a crossing at a point itself: no zero-length step
    }
    out_->points.push_back({x, y});
  }

 private:
  PolylineRuns* out_;
  bool open_ = false;
};

}  // namespace

std::span<const PlotPoint> PolylineRuns::run(std::size_t k) const {
  const std::size_t end = k + 1 < starts.size() ? starts[k + 1] : points.size();
  return std::span(points).subspan(starts[k], end - starts[k]);
}

PolylineRuns breakAtWraps(std::span<const PlotPoint> points, AngleSamples samples) {
  PolylineRuns out;
  out.points.reserve(points.size() + points.size() / 8 + 2);
  Builder line(&out);
  bool have_previous = false;
  double previous_x = 0.0;
  double previous_y = 0.0;  // as given
  double previous_u = 0.0;  // unwrapped
  double previous_k = 0.0;  // its turn
  for (const PlotPoint& p : points) {
    if (std::isnan(p.y)) {
      have_previous = false;
      line.startRun();
      continue;
    }
    const double u = samples == AngleSamples::kUnwrapped || !have_previous
                         ? p.y
                         : previous_u + unwrapStep(p.y - previous_y);
    const double k = turnOf(u);
    if (have_previous && k != previous_k) {
      // Each boundary 180° + j·360° between the two points, in the order the line meets them.
      const bool up = k > previous_k;
      const double du = u - previous_u;
      for (double j = up ? previous_k : previous_k - 1.0; up ? j < k : j >= k;
           j += up ? 1.0 : -1.0) {
        const double boundary = 180.0 + 360.0 * j;
        const double t = du != 0.0 ? (boundary - previous_u) / du : 0.0;
        const double x = previous_x + t * (p.x - previous_x);
        line.add(x, up ? 180.0 : -180.0);
        line.startRun();
        line.add(x, up ? -180.0 : 180.0);
      }
    }
    line.add(p.x, u - 360.0 * k);
    have_previous = true;
    previous_x = p.x;
    previous_y = p.y;
    previous_u = u;
    previous_k = k;
  }
  return out;
}

}  // namespace geste::app
