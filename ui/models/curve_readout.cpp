#include "ui/models/curve_readout.h"

#include <QLocale>
#include <algorithm>
#include <cmath>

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
  // No thousands separator: "1,234" would read as a decimal in half the locales.
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  if (!std::isfinite(value) || value == 0.0) return locale.toString(value, 'g', digits);
  // Fixed decimals for `digits` significant digits, trailing zeros kept: a column reads
  // −88.00 above −88.02, not −88 above −88.02, and its points line up. Very large or very
  // small values keep the exponent form.
  const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
  if (magnitude >= digits || magnitude < -4) return locale.toString(value, 'g', digits);
  return locale.toString(value, 'f', std::clamp(digits - 1 - magnitude, 0, 12));
}

QString formatTimeS(double t_s) { return QLocale().toString(t_s, 'f', 3); }

}  // namespace geste::app
