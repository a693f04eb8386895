#include "ui/plot/axis_ticks.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace geste::app {

namespace {

// Steps of a second and more on a clock axis: what a watch reads at a glance. Neighbours are
// at most 2× apart, so the chosen step gives 5 to 10 ticks as the round numbers do.
constexpr std::array<double, 21> kClockStepsS = {1,    2,    4,    5,    10,   15,    20,
                                                 30,   60,   120,  240,  300,  600,   900,
                                                 1200, 1800, 3600, 7200, 14400, 21600, 43200};

int decimalsOf(double interval) {
  // The fewest decimals that write every multiple of the interval exactly (2.5e-3 needs 4).
  for (int d = 0; d < 12; ++d) {
    const double scaled = interval * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return d;
  }
  return 12;
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s(text);
  if (s == "-0" || s.rfind("-0.", 0) == 0) {  // no "-0" at the origin
    bool zero = true;
    for (char c : s) zero = zero && (c == '-' || c == '0' || c == '.');
    if (zero) s.erase(0, 1);
  }
  return s;
}

std::string clockLabel(double t_s, TimeLabels labels, int second_decimals) {
  const bool negative = t_s < 0.0;
  const double scale = std::pow(10.0, second_decimals);
  const double rounded = std::round(std::abs(t_s) * scale) / scale;
  const long long whole = static_cast<long long>(std::floor(rounded + 1e-9));
  const double seconds = rounded - static_cast<double>(whole - whole % 60);
  char text[64];
  const int width = second_decimals > 0 ? 3 + second_decimals : 2;
  if (labels == TimeLabels::kHours) {
    std::snprintf(text, sizeof text, "%s%lld:%02lld:%0*.*f", negative ? "-" : "", whole / 3600,
                  (whole / 60) % 60, width, second_decimals, seconds);
  } else {
    std::snprintf(text, sizeof text, "%s%lld:%0*.*f", negative ? "-" : "", whole / 60, width,
                  second_decimals, seconds);
  }
  return text;
}

}  // namespace

TickStep roundTickStep(double min, double max, int min_ticks, int max_ticks) {
  TickStep step;
  const double span = max - min;
  if (!(span > 0.0) || !std::isfinite(span)) return step;
  (void)max_ticks;  // 1, 2, 2.5, 5: neighbours are at most 2× apart, so ≤ 2 × min_ticks ticks
  const double raw = span / std::max(1, min_ticks);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double interval = 10.0 * magnitude;
  for (double m : {5.0, 2.5, 2.0, 1.0}) {
    if (m * magnitude <= raw * (1.0 + 1e-12)) {
      interval = m * magnitude;
      break;
    }
  }
  step.interval = interval;
  step.decimals = decimalsOf(interval);
  return step;
}

std::vector<AxisTick> numberTicks(double min, double max, const TickStep& step) {
  std::vector<AxisTick> ticks;
  if (!(max > min) || !(step.interval > 0.0)) return ticks;
  const double first = std::ceil(min / step.interval - 1e-9);
  const double last = std::floor(max / step.interval + 1e-9);
  for (double k = first; k <= last && ticks.size() < 1000; k += 1.0) {
    const double value = k * step.interval;
    ticks.push_back({value, fixed(value, step.decimals)});
  }
  return ticks;
}

TimeLabels timeLabelsFor(double min_s, double max_s) {
  const double far = std::max(std::abs(min_s), std::abs(max_s));
  if (far >= 3600.0) return TimeLabels::kHours;
  if (far >= 600.0) return TimeLabels::kMinutes;
  return TimeLabels::kSeconds;
}

const char* timeUnit(TimeLabels labels) {
  switch (labels) {
    case TimeLabels::kSeconds:
      return "s";
    case TimeLabels::kMinutes:
      return "min:s";
    case TimeLabels::kHours:
      return "h:min:s";
  }
  return "s";
}

std::vector<AxisTick> timeTicks(double min_s, double max_s, int min_ticks, int max_ticks) {
  const TimeLabels labels = timeLabelsFor(min_s, max_s);
  TickStep step = roundTickStep(min_s, max_s, min_ticks, max_ticks);
  if (labels == TimeLabels::kSeconds) return numberTicks(min_s, max_s, step);
  if (step.interval >= 1.0) {
    // The largest clock step that still gives min_ticks ticks.
    const double raw = (max_s - min_s) / std::max(1, min_ticks);
    double chosen = kClockStepsS.front();
    for (double s : kClockStepsS) {
      if (s <= raw) chosen = s;
    }
    if (raw >= 2.0 * kClockStepsS.back()) chosen = std::floor(raw / 43200.0) * 43200.0;
    step = {chosen, 0};
  }
  std::vector<AxisTick> ticks = numberTicks(min_s, max_s, step);
  for (AxisTick& tick : ticks) tick.label = clockLabel(tick.value, labels, step.decimals);
  return ticks;
}

}  // namespace geste::app
