#pragma once
// The visible stretch of a session's time axis and the arithmetic of zooming and panning it.
// Pure functions, so the interaction of every chart (wheel, drag, keys) is the same and tested
// without a window.

namespace geste::app {

struct TimeRange {
  double begin_s = 0.0;
  double end_s = 1.0;

  double spanS() const { return end_s - begin_s; }
  double centreS() const { return 0.5 * (begin_s + end_s); }
  bool isValid() const { return end_s > begin_s; }
  friend bool operator==(const TimeRange&, const TimeRange&) = default;
};

// Scales the range by `factor` (< 1 zooms in) keeping the time `anchor_s` where it is on
// screen: the fraction of the range left of the anchor is the same before and after.
TimeRange zoomedAround(TimeRange range, double anchor_s, double factor);

// Shifts the range by `delta_s` (positive: later).
TimeRange panned(TimeRange range, double delta_s);

// Fits `range` into `bounds`: no narrower than `min_span_s`, no wider than `bounds`, and moved
// (not cut) when it sticks out, so panning into an edge keeps the zoom level.
TimeRange clampedTo(TimeRange range, TimeRange bounds, double min_span_s);

// The time at horizontal pixel `x_px` of a plot whose area starts at `left_px` and is
// `width_px` wide.
double timeAtPixel(TimeRange range, double left_px, double width_px, double x_px);

// One notch of the mouse wheel zooms to this fraction of the span (forward) or out by its
// inverse: 30 minutes to 1 second in eight notches.
inline constexpr double kWheelZoomPerNotch = 0.4;

}  // namespace geste::app
