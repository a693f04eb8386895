#include "core/protocols/phase_runs.h"

#include <algorithm>
#include <cmath>

namespace geste::protocols {
namespace {

int signOf(double x) { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }

// The time where the line through (t0, v0), (t1, v1) crosses 0; t0 when it does not.
double crossing(double t0, double v0, double t1, double v1) {
  const double dv = v1 - v0;
  if (dv == 0.0 || signOf(v0) == signOf(v1)) return v0 == 0.0 ? t0 : t1;
  return t0 + (t1 - t0) * (-v0 / dv);
}

}  // namespace

std::vector<PhaseRun> significantRuns(std::span<const double> v, const TimeBase& time,
                                      const PhaseRunOptions& options) {
  const std::size_t n = v.size();
  std::vector<PhaseRun> raw;
  std::size_t i = 0;
  while (i < n) {
    const int s = signOf(v[i]);
    if (s == 0) {
      ++i;
      continue;
    }
    PhaseRun run;
    run.sign = s;
    run.first = i;
    double travel = 0.0;
    while (i < n && signOf(v[i]) == s) {
      if (std::abs(v[i]) > run.peak_abs) {
        run.peak_abs = std::abs(v[i]);
        run.peak_sample = i;
      }
      if (i > run.first) travel += 0.5 * (v[i] + v[i - 1]) * (time.at(i) - time.at(i - 1));
      ++i;
    }
    run.last = i - 1;
    run.start_s = run.first > 0 ? crossing(time.at(run.first - 1), v[run.first - 1],
                                           time.at(run.first), v[run.first])
                                : time.at(run.first);
    run.end_s = run.last + 1 < n ? crossing(time.at(run.last), v[run.last], time.at(run.last + 1),
                                            v[run.last + 1])
                                 : time.at(run.last);
    run.travel_abs = std::abs(travel);
    raw.push_back(run);
  }
  std::vector<PhaseRun> out;
  for (const PhaseRun& r : raw) {
    if (r.peak_abs < options.min_peak_abs || r.travel_abs < options.min_travel_abs) continue;
    if (!out.empty() && out.back().sign == r.sign) {
      // Only noise since the previous significant run of this sign, unless a still
      // stretch (exact zeros) separates them.
      bool still_between = false;
      for (std::size_t k = out.back().last + 1; k < r.first; ++k) {
        if (v[k] == 0.0) {
          still_between = true;
          break;
        }
      }
      if (!still_between) {
        PhaseRun& m = out.back();
        if (r.peak_abs > m.peak_abs) {
          m.peak_abs = r.peak_abs;
          m.peak_sample = r.peak_sample;
        }
        m.travel_abs += r.travel_abs;
        m.last = r.last;
        m.end_s = r.end_s;
        continue;
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace geste::protocols
