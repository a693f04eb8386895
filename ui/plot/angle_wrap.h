#pragma once
// A wrapped angle (roll, yaw in (−180°, 180°]) drawn as a line: where the angle passes ±180°
// the line must leave the chart at one edge and come back at the other, not cross the whole
// chart. Drawn as it is, a still sensor upside down (179.99°, −179.98°, 179.97°, ...) becomes
// a comb of vertical lines from −180° to 180°, and every pixel column whose min and max
// (decimation.h) lie on both sides of the seam becomes one too.
//
// breakAtWraps cuts the polyline into runs at each crossing of the seam: the run ends at the
// crossing on one edge (y = ±180 at the x where the line crosses it, linearly interpolated) and
// the next run starts there on the other edge. The chart draws each run as a line of its own:
// QLineSeries cannot skip a segment (it has no gaps and draws NaN points badly), so a chart
// either keeps one QLineSeries per run (same pen; the legend on the first), or paints the runs
// itself with a moveTo at each run's start. The runs are at most 1 + the crossings.
//
// Which crossings: from the decimated points of the wrapped curve (AngleSamples::kWrapped),
// two consecutive points more than 180° apart are taken to have crossed the seam the short way
// (numpy's unwrap rule: a step of exactly 180° is kept). That is right for noise at the seam
// and for any motion slower than half a turn per pixel column, but a column that holds more
// than half a turn draws the short arc instead of the long one. Exact at any zoom: decimate a
// MinMaxPyramid built over the *unwrapped* curve (pipeline::unwrapDeg of a copy: one more
// curve's memory per angle) and pass those points as AngleSamples::kUnwrapped; every crossing
// of 180° + k·360° is then a crossing of the seam, and a column holding a whole turn or more
// draws the whole height, which is what its samples cover. The same unwrapped pyramid gives an
// unwrapped display (plot its points as they are), for a yaw that turns round and round.
//
// Qt-free, so the rule is tested without a chart (tests/ui/angle_wrap_test.cpp).

#include <cstddef>
#include <span>
#include <vector>

namespace geste::app {

struct PlotPoint {
  double x = 0.0;  // time [s]
  double y = 0.0;  // angle [deg]
};

// A polyline in runs: run k is points[starts[k], starts[k + 1]) (the last one ends at
// points.size()). A run may hold a single point (a sample alone between two crossings).
struct PolylineRuns {
  std::vector<PlotPoint> points;
  std::vector<std::size_t> starts;

  std::size_t runCount() const { return starts.size(); }
  std::span<const PlotPoint> run(std::size_t k) const;
};

enum class AngleSamples {
  kWrapped,    // y in (−180, 180]: a step of more than 180° between two points is a crossing
  kUnwrapped,  // y continuous (an unwrapped curve): every crossing of 180° + k·360° is one
};

// `points` in x order (a decimated curve). The output y are wrapped to [−180, 180] (the
// crossing points sit at exactly −180 or 180). A point with a NaN y ends the run before it
// and is dropped (no line is drawn through a gap in the data).
PolylineRuns breakAtWraps(std::span<const PlotPoint> points, AngleSamples samples);

}  // namespace geste::app
