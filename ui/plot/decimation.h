#pragma once
// What a line series draws for a time range and a pixel width: at most two points per pixel
// column (the column's min and max, in time order), computed from the channel's MinMaxPyramid
// in O(columns · log n), never by scanning the samples. When the range holds few samples
// (≤ 2 per column) they are drawn as they are, at their own times.

#include <QList>
#include <QPointF>
#include <cstddef>
#include <vector>

#include "ui/plot/min_max_pyramid.h"
#include "ui/plot/time_range.h"
#include "core/model/session.h"

namespace geste::app {

// Index of the first sample at or after `t_s` (size() when none); `strictly_after` gives the
// first sample after `t_s` instead. Exact with respect to TimeBase::at().
std::size_t firstSampleAt(const TimeBase& time, double t_s, bool strictly_after = false);

// Sample-index boundaries of `columns` equal pixel columns over `visible`: column j holds the
// samples [b[j], b[j + 1]) whose times lie in [begin + j·w, begin + (j + 1)·w) (the last
// column includes its end). Returns columns + 1 boundaries.
std::vector<std::size_t> columnBoundaries(const TimeBase& time, TimeRange visible, int columns);

// The points to draw for one channel, replacing *out. The samples just outside `visible` are
// included (at their own times) so the line runs to the edges of the plot.
void decimate(const MinMaxPyramid& pyramid, const TimeBase& time, TimeRange visible, int columns,
              QList<QPointF>* out);

}  // namespace geste::app
