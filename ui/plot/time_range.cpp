#include "ui/plot/time_range.h"

#include <algorithm>
#include <cmath>

namespace geste::app {

TimeRange zoomedAround(TimeRange range, double anchor_s, double factor) {
  return {anchor_s - (anchor_s - range.begin_s) * factor,
          anchor_s + (range.end_s - anchor_s) * factor};
}

TimeRange panned(TimeRange range, double delta_s) {
  return {range.begin_s + delta_s, range.end_s + delta_s};
}

TimeRange clampedTo(TimeRange range, TimeRange bounds, double min_span_s) {
  const double bounds_span = bounds.spanS();
  double span = range.spanS();
  double begin = range.begin_s;
  if (!std::isfinite(span) || !std::isfinite(begin) || span < min_span_s) {
    // Too narrow (or nonsense): widen to the minimum around the same centre.
    const double centre = std::isfinite(range.centreS()) ? range.centreS() : bounds.centreS();
    span = min_span_s;
    begin = centre - 0.5 * span;
  }
  if (span >= bounds_span) return bounds;
  begin = std::clamp(begin, bounds.begin_s, bounds.end_s - span);
  return {begin, begin + span};
}

double timeAtPixel(TimeRange range, double left_px, double width_px, double x_px) {
  if (width_px <= 0.0) return range.begin_s;
  return range.begin_s + (x_px - left_px) / width_px * range.spanS();
}

}  // namespace geste::app
