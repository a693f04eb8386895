#pragma once
// Two recordings on one time base: e.g. the medallion on the archer's wrist and the one on the
// bow, subtracted sample by sample to get the string's motion (the report, docs/method.md §8). Each series is
// linearly interpolated (numpy.interp) onto a uniform grid that covers their overlap.
//
// Edges: the common base covers only the overlap [max(start_a, start_b), min(end_a, end_b)].
// Nothing is extrapolated: samples of either series outside the overlap are dropped. The grid
// starts exactly at the overlap's start, t_k = t0 + k / rate, and ends at the last t_k not after
// the overlap's end (1e-9 of a step of slack for rounding), so the end itself is a sample only
// when the overlap is a whole number of steps. Series that do not overlap, or overlap for less
// than one step, are an error. Rejected: padding with end values, which would invent data.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::dsp {

// One series: sample times and any number of value channels of the same length.
struct SeriesView {
  std::span<const double> times_s;               // strictly increasing [s]
  std::vector<std::span<const double>> channels;  // each times_s.size() values
  // The series' rate [Hz] when known exactly (a uniform session); nullopt = from the times,
  // (n − 1) / (t_last − t_first).
  std::optional<double> rate_hz;
  std::string name;  // for messages ("wrist.txt", "series a")
};

struct CommonTimeBaseOptions {
  // Rate of the common base [Hz]; nullopt = the faster of the two series (no information of
  // the faster one is lost by decimation; the slower one is interpolated).
  std::optional<double> rate_hz;
  // Refuse a grid larger than this [samples] (a typo like 1e9 Hz would fill the memory).
  std::size_t max_samples = 200'000'000;

  bool isValid(std::string* why) const;
};

struct CommonTimeBase {
  double rate_hz = 0.0;
  double start_s = 0.0;
  std::vector<double> times_s;                // t0 + k / rate_hz
  std::vector<std::vector<double>> a_values;  // series a's channels on times_s
  std::vector<std::vector<double>> b_values;  // series b's channels on times_s
};

Result<CommonTimeBase> resampleToCommonTimeBase(const SeriesView& a, const SeriesView& b,
                                                const CommonTimeBaseOptions& options = {});

// The same for two sessions: both come back on the same uniform time base, with their channel
// names, units and metadata, and a warning saying what was done.
Result<std::pair<Session, Session>> resampleSessions(const Session& a, const Session& b,
                                                     const CommonTimeBaseOptions& options = {});

// numpy.interp(x, xp, fp) for increasing `x` and strictly increasing `xp`, with x inside
// [xp.front(), xp.back()]: slope · (x − xp[j]) + fp[j] on the bracketing interval.
std::vector<double> interpolateLinear(std::span<const double> x, std::span<const double> xp,
                                      std::span<const double> fp);

}  // namespace geste::dsp
