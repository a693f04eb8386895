#include "ui/plot/result_spans.h"

#include <algorithm>

namespace geste::app {

std::vector<TimeRange> flagSpans(std::span<const std::uint8_t> flags, std::uint8_t mask,
                                 const TimeBase& time) {
  std::vector<TimeRange> spans;
  const std::size_t n = std::min(flags.size(), time.size());
  const double half_step = 0.5 * time.meanStepS();
  std::size_t i = 0;
  while (i < n) {
    if ((flags[i] & mask) == 0) {
      ++i;
      continue;
    }
    const std::size_t first = i;
    while (i < n && (flags[i] & mask) != 0) ++i;
    spans.push_back({time.at(first) - half_step, time.at(i - 1) + half_step});
  }
  return spans;
}

std::vector<TimeRange> stillSpans(std::span<const analysis::StaticPeriod> periods) {
  std::vector<TimeRange> spans;
  spans.reserve(periods.size());
  for (const analysis::StaticPeriod& p : periods) spans.push_back({p.start_s, p.end_s});
  std::sort(spans.begin(), spans.end(),
            [](const TimeRange& a, const TimeRange& b) { return a.begin_s < b.begin_s; });
  return spans;
}

std::vector<SpanSet> resultSpans(const pipeline::ProcessingResult& result) {
  std::vector<SpanSet> sets;
  if (!result.static_periods.empty()) {
    sets.push_back({SpanKind::kStill, stillSpans(result.static_periods)});
  } else if (result.mode == pipeline::Mode::kFusion) {
    // The fusion's still periods are the filter's rest detection.
    std::vector<TimeRange> rest = flagSpans(result.flags, pipeline::kFlagRest, result.time);
    if (!rest.empty()) sets.push_back({SpanKind::kStill, std::move(rest)});
  }
  const std::pair<SpanKind, std::uint8_t> flagged[] = {
      {SpanKind::kMoving, pipeline::kFlagMoving},
      {SpanKind::kDisturbed, pipeline::kFlagDisturbed},
      {SpanKind::kUnconstrained, pipeline::kFlagUnconstrained},
      {SpanKind::kNoAttitude, pipeline::kFlagNoAttitude},
  };
  for (const auto& [kind, mask] : flagged) {
    std::vector<TimeRange> spans = flagSpans(result.flags, mask, result.time);
    if (!spans.empty()) sets.push_back({kind, std::move(spans)});
  }
  return sets;
}

std::pair<std::size_t, std::size_t> visibleSpans(std::span<const TimeRange> spans,
                                                 TimeRange visible) {
  // Sorted and disjoint: both their begins and their ends increase.
  const auto first = std::lower_bound(
      spans.begin(), spans.end(), visible.begin_s,
      [](const TimeRange& span, double t) { return span.end_s < t; });
  const auto last = std::upper_bound(
      first, spans.end(), visible.end_s,
      [](double t, const TimeRange& span) { return t < span.begin_s; });
  return {static_cast<std::size_t>(first - spans.begin()),
          static_cast<std::size_t>(last - spans.begin())};
}

}  // namespace geste::app
