#pragma once
// A protocol's plot drawn with QPainter: time on x, the series (axis colours x red, y green,
// z blue, a single curve dark grey), shaded spans (phases), vertical marks (releases, start
// signals), a grid with round ticks and the unit in the axis title — the house style of
// the workbench's plots, without Qt Charts.

#include <QImage>
#include <QLocale>
#include <QString>
#include <QStringList>

#include "core/protocols/protocol_outcome.h"

namespace geste::report {

struct PlotLabels {
  QString title;        // translated
  QString time_axis;    // "Time (s)"
  QString value_axis;   // "m/s"
  QStringList series;   // translated series names
  QStringList spans;    // translated span labels, one per span of the plot
  QLocale locale;
};

QImage drawPlot(const protocols::Plot& plot, const PlotLabels& labels, int width_px,
                int height_px);

// Round tick positions covering [lo, hi] (about `count` of them): 1, 2 or 5 × 10^k apart.
std::vector<double> niceTicks(double lo, double hi, int count);

}  // namespace geste::report
