#pragma once
// The stretches of a processing result that the plots shade (docs/workbench.md: "what is uncertain looks
// uncertain"): the still periods the pipeline found, and the runs of samples it flagged as
// moving, magnetically disturbed, unconstrained (dynamic mode) or without an attitude. Computed
// once per result on the worker thread; a chart then only draws the spans it can see.

#include <cstdint>
#include <span>
#include <vector>

#include "ui/plot/time_range.h"
#include "core/analysis/static_periods.h"
#include "core/model/session.h"
#include "core/pipeline/processing_result.h"

namespace geste::app {

// What a shaded span means. Bits, so a chart can say which kinds it shows.
enum class SpanKind : std::uint8_t {
  kStill = 1 << 0,          // a still period (static_periods; fusion: kFlagRest)
  kMoving = 1 << 1,         // kFlagMoving: |G| off g, the static angles are not valid there
  kDisturbed = 1 << 2,      // kFlagDisturbed: the field is off (metal nearby)
  kUnconstrained = 1 << 3,  // kFlagUnconstrained: the motion left the free axis
  kNoAttitude = 1 << 4,     // kFlagNoAttitude: the value is interpolated or held
};
inline constexpr SpanKind kAllSpanKinds[] = {SpanKind::kStill, SpanKind::kMoving,
                                             SpanKind::kDisturbed, SpanKind::kUnconstrained,
                                             SpanKind::kNoAttitude};
constexpr unsigned spanBit(SpanKind kind) { return static_cast<unsigned>(kind); }

// Time spans [begin_s, end_s] of one kind, in time order, not overlapping.
struct SpanSet {
  SpanKind kind = SpanKind::kStill;
  std::vector<TimeRange> spans;
};

// A run of samples [first, last] covers [t(first) − h, t(last) + h] with h half the mean
// sample step: one flagged sample is a sliver one sample wide, and two runs separated by one
// unflagged sample stay apart.
std::vector<TimeRange> flagSpans(std::span<const std::uint8_t> flags, std::uint8_t mask,
                                 const TimeBase& time);

// The still periods as drawn: from the time of their first sample to that of their last.
std::vector<TimeRange> stillSpans(std::span<const analysis::StaticPeriod> periods);

// Every kind the result has at least one span of, kStill first.
std::vector<SpanSet> resultSpans(const pipeline::ProcessingResult& result);

// The spans of `spans` (sorted, disjoint) that overlap `visible`, as a [first, last) index range.
std::pair<std::size_t, std::size_t> visibleSpans(std::span<const TimeRange> spans,
                                                 TimeRange visible);

}  // namespace geste::app
