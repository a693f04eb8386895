#pragma once
// Where the ticks of a plot axis go and what their labels say: round numbers (1, 2, 2.5 or
// 5 × 10^k) with 5 to 10 ticks across the visible span whatever the zoom, and, on a time axis
// past ten minutes, clock labels (m:ss, h:mm:ss) on round clock steps (5 s, 15 s, 30 s, 1 min,
// 5 min, …) rather than "1234.5". Pure functions (no Qt widgets), tested without a window.

#include <string>
#include <vector>

namespace geste::app {

inline constexpr int kMinTicks = 5;
inline constexpr int kMaxTicks = 10;

struct AxisTick {
  double value = 0.0;
  std::string label;  // in the C locale ('.' decimals); the view localises it
};

// The step and decimals of round ticks over [min, max]: the largest of 1, 2, 2.5, 5 × 10^k
// that still gives at least `min_ticks` ticks, and at most `max_ticks`.
struct TickStep {
  double interval = 1.0;
  int decimals = 0;  // of the labels
};
TickStep roundTickStep(double min, double max, int min_ticks = kMinTicks,
                       int max_ticks = kMaxTicks);

// The ticks in [min, max] at multiples of `step`.
std::vector<AxisTick> numberTicks(double min, double max, const TickStep& step);

// How a time axis writes its labels.
enum class TimeLabels { kSeconds, kMinutes, kHours };
// Seconds until the view reaches 10 min, then m:ss, then h:mm:ss from 1 h.
TimeLabels timeLabelsFor(double min_s, double max_s);
// The axis title's unit: "s", "min:s", "h:min:s".
const char* timeUnit(TimeLabels labels);

// Ticks of a time axis over [min_s, max_s]: numberTicks in seconds, or clock steps with
// "12:05" / "1:02:30" labels (seconds with decimals when the step is under a second).
std::vector<AxisTick> timeTicks(double min_s, double max_s, int min_ticks = kMinTicks,
                                int max_ticks = kMaxTicks);

}  // namespace geste::app
