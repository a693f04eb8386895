#include "core/protocols/lifting.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/kinematics.h"
#include "core/protocols/phase_runs.h"

namespace geste::protocols {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool fail(std::string* why, const char* text) {
  if (why) *why = text;
  return false;
}

// The bottom turnarounds between an eccentric phase and the next concentric one when no
// still period separates them (touch-and-go reps): the sample where the velocity crosses 0.
std::vector<std::size_t> turnaroundSamples(const std::vector<PhaseRun>& runs,
                                           std::span<const double> v) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
    if (runs[k].sign >= 0 || runs[k + 1].sign <= 0) continue;
    bool still_between = false;
    std::size_t best = runs[k].last;
    double best_abs = std::abs(v[best]);
    for (std::size_t i = runs[k].last; i <= runs[k + 1].first; ++i) {
      if (v[i] == 0.0 && i > runs[k].last && i < runs[k + 1].first) still_between = true;
      if (std::abs(v[i]) < best_abs) {
        best_abs = std::abs(v[i]);
        best = i;
      }
    }
    if (!still_between) out.push_back(best);
  }
  return out;
}

std::vector<analysis::SampleRange> withTurnarounds(std::vector<analysis::SampleRange> ranges,
                                                   const std::vector<std::size_t>& samples) {
  for (std::size_t s : samples) {
    const bool inside = std::any_of(ranges.begin(), ranges.end(), [s](const auto& r) {
      return s + 1 >= r.begin && s <= r.end;  // in a range or touching it
    });
    if (!inside) ranges.push_back({s, s + 1});
  }
  std::sort(ranges.begin(), ranges.end(),
            [](const auto& a, const auto& b) { return a.begin < b.begin; });
  return ranges;
}

struct Along {
  std::vector<double> v, p, a;
};

Along project(const analysis::KinematicsResult& kin, std::span<const Vec3> acc, const Vec3& u) {
  Along out;
  const std::size_t n = acc.size();
  out.v.resize(n);
  out.p.resize(n);
  out.a.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.v[i] = u.dot(kin.velocity_mps[i]);
    out.p[i] = u.dot(kin.position_m[i]);
    out.a[i] = u.dot(acc[i]);
  }
  return out;
}

double driftAt(const analysis::KinematicsResult& kin, std::size_t sample) {
  for (const analysis::ZuptSegment& s : kin.segments) {
    if (s.from_sample <= sample && sample <= s.to_sample) {
      return s.closed ? s.residual_drift_mps2.norm() : kNaN;
    }
  }
  return 0.0;
}

}  // namespace

bool LiftingOptions::isValid(std::string* why) const {
  if (mass_kg && !(std::isfinite(*mass_kg) && *mass_kg > 0.0)) {
    return fail(why, "the mass must be a finite number above 0 kg");
  }
  if (guide_sensor_axis && (*guide_sensor_axis < 0 || *guide_sensor_axis > 2)) {
    return fail(why, "the guide axis must be x, y or z");
  }
  if (!(min_reference_still_s > 0.0) || !std::isfinite(min_reference_still_s)) {
    return fail(why, "the reference still period must last more than 0 s");
  }
  if (!(min_peak_velocity_mps >= 0.0) || !(min_range_m >= 0.0) ||
      !std::isfinite(min_peak_velocity_mps) || !std::isfinite(min_range_m)) {
    return fail(why, "the rep thresholds must be finite and >= 0");
  }
  return true;
}

Result<LiftingResult> analyzeLifting(const ProtocolSession& session,
                                     const LiftingOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("lifting: " + why);
  const analysis::StaticPeriod* ref =
      analysis::firstPeriodLasting(session.still, options.min_reference_still_s);
  if (ref == nullptr) {
    return Error::processing(
        "lifting: no still period of " + std::to_string(options.min_reference_still_s) +
        " s in the session: hold the bar still for a second before the set, so its attitude "
        "and the gravity can be measured");
  }
  auto attitude = stillAttitude(*ref, session.references);
  if (!attitude) return attitude.error();
  const Mat3& c = *attitude;

  LiftingResult out;
  out.mass_kg = options.mass_kg;
  out.reference_gravity_mps2 = ref->mean_acc_sensor_mps2.norm();
  out.reference_start_s = ref->start_s;
  out.reference_end_s = ref->end_s;
  if (options.guide_sensor_axis) {
    Vec3 u = c.col(*options.guide_sensor_axis);
    if (u.z() < 0.0) u = -u;
    if (u.z() < 0.5) {
      out.warnings.push_back("the guide axis is more than 60 degrees from the vertical: "
                             "'concentric' is the motion towards its upper end");
    }
    out.guide_earth = u;
  }
  const Vec3& u = out.guide_earth;

  const std::size_t n = session.size();
  std::vector<Vec3> acc(n);
  const Vec3 g0(0.0, 0.0, out.reference_gravity_mps2);
  for (std::size_t i = 0; i < n; ++i) acc[i] = c * session.acc_sensor_mps2[i] - g0;

  analysis::KinematicsOptions kin_options;
  kin_options.zero_velocity_updates = true;
  const std::vector<analysis::SampleRange> still = analysis::sampleRanges(session.still);
  auto kin = analysis::integrateKinematics(acc, session.sample_rate_hz, still, kin_options);
  if (!kin) return kin.error();
  const PhaseRunOptions run_options{options.min_peak_velocity_mps, options.min_range_m};
  Along along = project(*kin, acc, u);
  std::vector<PhaseRun> runs = significantRuns(along.v, session.time, run_options);

  // Second pass: a zero-velocity update at every bottom turnaround between two reps that
  // follow each other without a pause.
  const std::vector<std::size_t> turns = turnaroundSamples(runs, along.v);
  if (!turns.empty()) {
    kin = analysis::integrateKinematics(acc, session.sample_rate_hz,
                                        withTurnarounds(still, turns), kin_options);
    if (!kin) return kin.error();
    along = project(*kin, acc, u);
    runs = significantRuns(along.v, session.time, run_options);
  }

  const double g = out.reference_gravity_mps2 * u.z();  // gravity's component along the guide
  std::vector<double> power, force;
  if (options.mass_kg) {
    power.resize(n);
    force.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      force[i] = *options.mass_kg * (along.a[i] + g);
      power[i] = force[i] * along.v[i];
    }
  }

  // Pairing: a set that starts going down (bench press, squat: lowering first) pairs each
  // concentric phase with the eccentric one before it; otherwise with the one after it.
  const bool lowering_first = !runs.empty() && runs.front().sign < 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const PhaseRun& cr = runs[k];
    if (cr.sign <= 0) continue;
    LiftingRep rep;
    rep.number = static_cast<int>(out.reps.size()) + 1;
    rep.start_s = cr.start_s;
    rep.end_s = cr.end_s;
    rep.concentric_s = cr.end_s - cr.start_s;
    rep.peak_velocity_mps = cr.peak_abs;
    double sum_v = 0.0, sum_p = 0.0, peak_p = -std::numeric_limits<double>::infinity();
    double peak_f = -std::numeric_limits<double>::infinity();
    for (std::size_t i = cr.first; i <= cr.last; ++i) {
      sum_v += along.v[i];
      if (!power.empty()) {
        sum_p += power[i];
        peak_p = std::max(peak_p, power[i]);
        peak_f = std::max(peak_f, force[i]);
      }
    }
    const double count = static_cast<double>(cr.last - cr.first + 1);
    rep.mean_velocity_mps = sum_v / count;
    rep.range_m = along.p[cr.last] - along.p[cr.first > 0 ? cr.first - 1 : 0];
    rep.mean_power_W = power.empty() ? kNaN : sum_p / count;
    rep.peak_power_W = power.empty() ? kNaN : peak_p;
    rep.peak_force_N = power.empty() ? kNaN : peak_f;
    rep.residual_drift_mps2 = driftAt(*kin, cr.first);

    const PhaseRun* ecc = nullptr;
    if (lowering_first) {
      if (k > 0 && runs[k - 1].sign < 0) ecc = &runs[k - 1];
    } else if (k + 1 < runs.size() && runs[k + 1].sign < 0) {
      ecc = &runs[k + 1];
    }
    if (ecc != nullptr) {
      rep.eccentric_start_s = ecc->start_s;
      rep.eccentric_end_s = ecc->end_s;
      rep.eccentric_s = ecc->end_s - ecc->start_s;
      rep.eccentric_peak_velocity_mps = ecc->peak_abs;
      double sum = 0.0;
      for (std::size_t i = ecc->first; i <= ecc->last; ++i) sum -= along.v[i];
      rep.eccentric_mean_velocity_mps = sum / static_cast<double>(ecc->last - ecc->first + 1);
      rep.eccentric_range_m =
          along.p[ecc->first > 0 ? ecc->first - 1 : 0] - along.p[ecc->last];
      rep.time_under_tension_s = rep.concentric_s + rep.eccentric_s;
    } else {
      rep.eccentric_start_s = rep.eccentric_end_s = rep.eccentric_s = kNaN;
      rep.eccentric_peak_velocity_mps = rep.eccentric_mean_velocity_mps = kNaN;
      rep.eccentric_range_m = kNaN;
      rep.time_under_tension_s = rep.concentric_s;
    }
    out.reps.push_back(rep);
  }

  LiftingSet& set = out.set;
  set.reps = static_cast<int>(out.reps.size());
  if (!out.reps.empty()) {
    double best_mean = 0.0, best_peak = 0.0, sum_v = 0.0, sum_p = 0.0, tut = 0.0;
    for (const LiftingRep& r : out.reps) {
      best_mean = std::max(best_mean, r.mean_velocity_mps);
      best_peak = std::max(best_peak, r.peak_velocity_mps);
      sum_v += r.mean_velocity_mps;
      sum_p += r.mean_power_W;
      tut += r.time_under_tension_s;
    }
    const LiftingRep& last = out.reps.back();
    set.best_mean_velocity_mps = best_mean;
    set.last_mean_velocity_mps = last.mean_velocity_mps;
    set.velocity_loss_pct = 100.0 * (best_mean - last.mean_velocity_mps) / best_mean;
    set.peak_velocity_loss_pct = 100.0 * (best_peak - last.peak_velocity_mps) / best_peak;
    const double reps = static_cast<double>(out.reps.size());
    set.mean_velocity_mps = sum_v / reps;
    set.mean_power_W = options.mass_kg ? sum_p / reps : kNaN;
    set.time_under_tension_s = tut;
  } else {
    out.warnings.push_back("no rep found: no upward motion of at least " +
                           std::to_string(options.min_range_m) + " m");
    set.mean_power_W = kNaN;
  }
  if (!options.mass_kg) out.warnings.push_back("no mass given: no force or power (give {mass_kg KG})");
  out.velocity_mps = std::move(along.v);
  out.position_m = std::move(along.p);
  out.acceleration_mps2 = std::move(along.a);
  out.power_W = std::move(power);
  return out;
}

}  // namespace geste::protocols
