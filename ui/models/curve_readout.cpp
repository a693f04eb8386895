#include "ui/models/curve_readout.h"

#include <QLocale>

#include "ui/plot/decimation.h"

namespace geste::app {

std::optional<std::size_t> nearestSample(const TimeBase& time, double t_s) {
  const std::size_t n = time.size();
  if (n == 0 || !(t_s >= time.at(0)) || !(t_s <= time.at(n - 1))) return std::nullopt;
  const std::size_t after = firstSampleAt(time, t_s);  // first at or after t
  if (after == 0) return 0;
  if (after >= n) return n - 1;
  const double later = time.at(after) - t_s;
  const double earlier = t_s - time.at(after - 1);
  return later < earlier ? after : after - 1;
}

std::pair<std::size_t, std::size_t> samplesIn(const TimeBase& time, TimeRange range) {
  const std::size_t first = firstSampleAt(time, range.begin_s);
  const std::size_t last = firstSampleAt(time, range.end_s, /*strictly_after=*/true);
  return {first, std::max(first, last)};
}

QString unitOfAxisTitle(const QString& title) {
  const QString trimmed = title.trimmed();
  if (!trimmed.endsWith(QLatin1Char(')'))) return QString();
  const qsizetype open = trimmed.lastIndexOf(QLatin1Char('('));
  if (open < 0) return QString();
  return trimmed.mid(open + 1, trimmed.size() - open - 2).trimmed();
}

QString formatReading(double value, int digits) {
  return QLocale().toString(value, 'g', digits);
}

QString formatTimeS(double t_s) { return QLocale().toString(t_s, 'f', 3); }

}  // namespace geste::app
