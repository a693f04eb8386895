#include "core/protocols/cyclic.h"

#include <cmath>

namespace geste::protocols {

bool CyclicOptions::isValid(std::string* why) const {
  if (start_marker_s && !std::isfinite(*start_marker_s)) {
    if (why) *why = "the start marker must be a finite time";
    return false;
  }
  return cadence.isValid(why) && onset.isValid(why);
}

Result<CyclicResult> analyzeCyclic(const ProtocolSession& s, const CyclicOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("cyclic: " + why);
  CyclicResult out;
  const std::size_t n = s.size();
  std::size_t from = 0, to = n;
  if (s.still.size() >= 1 && s.still.front().samples.begin == 0) from = s.still.front().samples.end;
  if (s.still.size() >= 2 && s.still.back().samples.end == n) to = s.still.back().samples.begin;
  if (to <= from + 3) {
    from = 0;
    to = n;
  }
  out.motion_start_s = s.time.at(from);
  out.motion_end_s = s.time.at(to - 1);
  const std::vector<double> x = analysis::cadenceSignal(
      std::span<const Vec3>(s.acc_sensor_mps2).subspan(from, to - from), options.signal);
  auto c = analysis::analyzeCadence(x, s.sample_rate_hz, options.cadence);
  if (!c) return c.error();
  out.cadence_hz = c->cycle_frequency_hz;
  out.dominant_frequency_hz = c->dominant_frequency_hz;
  out.mean_cycle_s = c->mean_cycle_s;
  out.std_cycle_s = c->std_cycle_s;
  out.rejected_cycles = c->rejected_cycles;
  // cycle_starts_s are the crossings; the counted durations are those between consecutive
  // crossings that were not rejected.
  const double t0 = s.time.at(from);
  const double period = c->mean_cycle_s > 0.0 ? c->mean_cycle_s : c->autocorrelation_period_s;
  for (std::size_t k = 0; k + 1 < c->cycle_starts_s.size(); ++k) {
    const double d = c->cycle_starts_s[k + 1] - c->cycle_starts_s[k];
    if (options.cadence.max_cycle_deviation > 0.0 &&
        std::abs(d - period) > options.cadence.max_cycle_deviation * period) {
      continue;
    }
    Cycle cycle;
    cycle.number = static_cast<int>(out.cycles.size()) + 1;
    cycle.start_s = t0 + c->cycle_starts_s[k];
    cycle.duration_s = d;
    cycle.cadence_hz = 1.0 / d;
    out.cycles.push_back(cycle);
  }
  if (options.start_marker_s) {
    const double marker = *options.start_marker_s;
    const std::size_t m = sampleAtOrAfter(s.time, marker);
    const std::size_t base =
        sampleAtOrAfter(s.time, marker - options.onset.baseline_s);
    if (m >= n || m < 2 || m - base < 2) {
      return Error::input("cyclic: the start marker " + std::to_string(marker) +
                          " s needs " + std::to_string(options.onset.baseline_s) +
                          " s of recording before it and must be inside the session");
    }
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = base; i < m; ++i) mean += s.acc_sensor_mps2[i];
    mean /= static_cast<double>(m - base);
    std::vector<double> dev(n);
    for (std::size_t i = 0; i < n; ++i) dev[i] = (s.acc_sensor_mps2[i] - mean).norm();
    analysis::OnsetOptions onset = options.onset;
    onset.direction = analysis::OnsetDirection::kAbove;
    auto found = analysis::detectOnset(dev, s.time, marker, onset);
    if (!found) return found.error();
    Reaction r;
    r.marker_s = marker;
    if (*found) {
      r.onset_s = (*found)->time_s;
      r.reaction_time_s = (*found)->reaction_time_s;
      r.baseline_sigma_mps2 = (*found)->baseline_sigma;
    } else {
      out.warnings.push_back("no motion after the start marker");
    }
    out.reaction = r;
  }
  return out;
}

}  // namespace geste::protocols
