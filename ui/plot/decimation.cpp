#include "ui/plot/decimation.h"

#include <algorithm>
#include <cmath>

namespace geste::app {

std::size_t firstSampleAt(const TimeBase& time, double t_s, bool strictly_after) {
  const std::size_t n = time.size();
  const auto before = [&](std::size_t i) {
    return strictly_after ? time.at(i) <= t_s : time.at(i) < t_s;
  };
  if (!time.isUniform()) {
    const auto& times = time.explicitTimesS();
    const auto it = strictly_after ? std::upper_bound(times.begin(), times.end(), t_s)
                                   : std::lower_bound(times.begin(), times.end(), t_s);
    return static_cast<std::size_t>(it - times.begin());
  }
  if (n == 0) return 0;
  // The analytic index, then nudged to agree exactly with at() despite rounding.
  const double guess = std::ceil((t_s - time.startS()) * time.rateHz().value_or(1.0));
  std::size_t i = 0;
  if (guess >= static_cast<double>(n)) {
    i = n;
  } else if (guess > 0.0) {
    i = static_cast<std::size_t>(guess);
  }
  while (i > 0 && !before(i - 1)) --i;
  while (i < n && before(i)) ++i;
  return i;
}

std::vector<std::size_t> columnBoundaries(const TimeBase& time, TimeRange visible, int columns) {
  std::vector<std::size_t> bounds;
  if (columns <= 0) return bounds;
  bounds.resize(static_cast<std::size_t>(columns) + 1);
  const double width_s = visible.spanS() / columns;
  std::size_t previous = 0;
  for (int j = 0; j < columns; ++j) {
    const std::size_t b = firstSampleAt(time, visible.begin_s + width_s * j);
    previous = std::max(previous, b);  // rounding of the edges must never reorder them
    bounds[static_cast<std::size_t>(j)] = previous;
  }
  bounds.back() = std::max(previous, firstSampleAt(time, visible.end_s, true));
  return bounds;
}

void decimate(const MinMaxPyramid& pyramid, const TimeBase& time, TimeRange visible, int columns,
              QList<QPointF>* out) {
  out->clear();
  const std::size_t n = std::min(time.size(), pyramid.size());
  if (n == 0 || columns <= 0 || !visible.isValid()) return;
  const std::span<const double> values = pyramid.values();

  const std::size_t lo = firstSampleAt(time, visible.begin_s);
  const std::size_t hi = std::min(n, firstSampleAt(time, visible.end_s, true));
  const std::size_t first = lo > 0 ? lo - 1 : 0;  // the neighbours outside the range
  const std::size_t last = std::min(n, hi + 1);
  if (first >= last) return;

  const auto raw = [&](std::size_t i) { out->append(QPointF(time.at(i), values[i])); };
  if (hi <= lo || hi - lo <= 2 * static_cast<std::size_t>(columns)) {
    out->reserve(static_cast<qsizetype>(last - first));
    for (std::size_t i = first; i < last; ++i) raw(i);
    return;
  }

  out->reserve(2 * columns + 2);
  if (first < lo) raw(first);
  const std::vector<std::size_t> bounds = columnBoundaries(time, visible, columns);
  const double width_s = visible.spanS() / columns;
  for (int j = 0; j < columns; ++j) {
    const std::size_t a = bounds[static_cast<std::size_t>(j)];
    const std::size_t b = std::min(n, bounds[static_cast<std::size_t>(j) + 1]);
    // The next column's end: its blocks arrive while this column is computed.
    if (static_cast<std::size_t>(j) + 2 < bounds.size()) pyramid.prefetch(bounds[j + 2]);
    if (a >= b) continue;  // a gap in irregular times
    const double x = visible.begin_s + width_s * (j + 0.5);
    const MinMax m = pyramid.range(a, b);
    out->append(QPointF(x, m.min_first ? m.min : m.max));
    if (b - a > 1) out->append(QPointF(x, m.min_first ? m.max : m.min));
  }
  if (hi < last) raw(hi);
}

}  // namespace geste::app
