#include "core/protocols/archery.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"

namespace geste::protocols {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool fail(std::string* why, const char* text) {
  if (why) *why = text;
  return false;
}
bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

// |G0|: the mean |A| over the still periods (the sensor's own gravity, calibration error
// included), else the reference.
double measuredGravity(const ProtocolSession& s) {
  double sum = 0.0;
  double count = 0.0;
  for (const analysis::StaticPeriod& p : s.still) {
    const double w = static_cast<double>(p.samples.size());
    sum += w * p.mean_acc_sensor_mps2.norm();
    count += w;
  }
  return count > 0.0 ? sum / count : s.gravityMps2();
}

// The last still period that starts before t_s and ends no earlier than t_s − max_gap_s.
const analysis::StaticPeriod* stillEndingBefore(const ProtocolSession& s, double t_s,
                                                double max_gap_s) {
  const analysis::StaticPeriod* found = nullptr;
  for (const analysis::StaticPeriod& p : s.still) {
    if (p.start_s < t_s && p.end_s >= t_s - max_gap_s) found = &p;
  }
  return found;
}

// The still period before `p` that a motion of at least min_motion_s follows: short
// motions in between (a stick-slip jerk, a fidget in the set position) are part of the
// phase, not its start.
const analysis::StaticPeriod* previousStill(const ProtocolSession& s,
                                            const analysis::StaticPeriod* p,
                                            double min_motion_s) {
  if (p == nullptr) return nullptr;
  while (p != s.still.data()) {
    const analysis::StaticPeriod* q = p - 1;
    double motion = p->start_s - q->end_s;
    // The motions between q and the period the phase ends at, stills excluded.
    for (const analysis::StaticPeriod* r = q + 1; r != p; ++r) motion -= r->duration_s;
    if (p->start_s - q->end_s >= min_motion_s && motion >= 0.5 * min_motion_s) return q;
    if (q->end_s + min_motion_s <= p->start_s) return q;
    p = q;
  }
  return nullptr;
}

const analysis::StaticPeriod* nextStillAfter(const ProtocolSession& s, double t_s) {
  for (const analysis::StaticPeriod& p : s.still) {
    if (p.start_s > t_s) return &p;
  }
  return nullptr;
}

struct Release {
  std::size_t sample = 0;
  double time_s = 0.0;
  double peak_mps2 = 0.0;
};

std::vector<Release> findReleases(const ProtocolSession& s, const std::vector<double>& dev,
                                  const ArcheryOptions& o) {
  std::vector<Release> out;
  const std::size_t n = s.size();
  const auto back_window = static_cast<std::size_t>(std::ceil(0.05 * s.sample_rate_hz));
  std::size_t i = 0;
  while (i < n) {
    if (dev[i] <= o.release_threshold_mps2) {
      ++i;
      continue;
    }
    // The onset: back from the first large sample while the acceleration vector still
    // differs from the one just before the shock by more than the onset level.
    const std::size_t base = i > back_window ? i - back_window : 0;
    const Vec3 before = s.acc_sensor_mps2[base];
    std::size_t j = i;
    while (j > base && (s.acc_sensor_mps2[j - 1] - before).norm() >= o.release_onset_mps2) --j;
    Release r;
    r.sample = j;
    r.time_s = s.time.at(j);
    const double until = s.time.at(i) + o.min_shot_interval_s;
    std::size_t k = i;
    for (; k < n && s.time.at(k) < until; ++k) {
      if (s.time.at(k) < s.time.at(i) + 0.2) r.peak_mps2 = std::max(r.peak_mps2, dev[k]);
    }
    out.push_back(r);
    i = k;
  }
  return out;
}

// |d/dt a| of the acceleration vector low-passed zero-phase at cutoff_hz [m/s³].
Result<std::vector<double>> jerkMagnitude(const ProtocolSession& s, double cutoff_hz,
                                          std::vector<Vec3>* filtered) {
  const std::size_t n = s.size();
  dsp::ButterworthSpec spec;
  spec.order = 2;
  spec.cutoff_hz = std::min(cutoff_hz, 0.45 * s.sample_rate_hz);
  spec.sample_rate_hz = s.sample_rate_hz;
  auto sos = dsp::designButterworth(spec);
  if (!sos) return sos.error();
  filtered->assign(n, Vec3::Zero());
  for (int k = 0; k < 3; ++k) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = s.acc_sensor_mps2[i][k];
    auto y = dsp::filtfilt(*sos, x);
    if (!y) return y.error();
    for (std::size_t i = 0; i < n; ++i) (*filtered)[i][k] = (*y)[i];
  }
  std::vector<double> jerk(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double dt = s.time.at(i + 1) - s.time.at(i - 1);
    jerk[i] = ((*filtered)[i + 1] - (*filtered)[i - 1]).norm() / dt;
  }
  if (n > 2) {
    jerk[0] = jerk[1];
    jerk[n - 1] = jerk[n - 2];
  }
  return jerk;
}

}  // namespace

bool ArcheryOptions::isValid(std::string* why) const {
  if (!positiveFinite(release_threshold_mps2) || !positiveFinite(release_onset_mps2) ||
      release_onset_mps2 >= release_threshold_mps2) {
    return fail(why, "the release thresholds must be > 0, the onset below the threshold");
  }
  if (!positiveFinite(min_shot_interval_s) || !(max_anchor_gap_s >= 0.0) ||
      !positiveFinite(smoothness_window_s) || !positiveFinite(jerk_lowpass_hz) ||
      !positiveFinite(max_smooth_jerk_rms_mps3)) {
    return fail(why, "the archery durations and thresholds must be finite and > 0");
  }
  return true;
}

Result<ArcheryResult> analyzeArchery(const ProtocolSession& s, const ArcheryOptions& o) {
  std::string why;
  if (!o.isValid(&why)) return Error::usage("archery: " + why);
  ArcheryResult out;
  out.gravity_mps2 = measuredGravity(s);
  const std::size_t n = s.size();
  out.acc_deviation_mps2.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.acc_deviation_mps2[i] = std::abs(s.acc_sensor_mps2[i].norm() - out.gravity_mps2);
  }
  std::vector<Vec3> filtered;
  auto jerk = jerkMagnitude(s, o.jerk_lowpass_hz, &filtered);
  if (!jerk) return jerk.error();
  out.jerk_mps3 = std::move(*jerk);

  for (const Release& r : findReleases(s, out.acc_deviation_mps2, o)) {
    ArcheryShot shot;
    shot.number = static_cast<int>(out.shots.size()) + 1;
    shot.release_s = r.time_s;
    shot.release_peak_mps2 = r.peak_mps2;
    const analysis::StaticPeriod* hold = stillEndingBefore(s, r.time_s, o.max_anchor_gap_s);
    const analysis::StaticPeriod* set = previousStill(s, hold, o.min_phase_motion_s);
    const analysis::StaticPeriod* rest = previousStill(s, set, o.min_phase_motion_s);
    shot.anchor_s = hold ? hold->start_s : kNaN;
    shot.holding_s = shot.release_s - shot.anchor_s;
    shot.draw_start_s = set ? set->end_s : kNaN;
    shot.draw_s = shot.anchor_s - shot.draw_start_s;
    shot.raise_start_s = rest ? rest->end_s : kNaN;
    const analysis::StaticPeriod* after = nextStillAfter(s, r.time_s);
    shot.follow_through_end_s = after ? after->start_s : kNaN;
    shot.follow_through_s = shot.follow_through_end_s - shot.release_s;
    if (!hold) {
      out.warnings.push_back("shot " + std::to_string(shot.number) +
                             ": no still holding before the release, so no anchor and no "
                             "smoothness");
      shot.smoothness = shot.jerk_rms_mps3 = shot.acc_rms_mps2 = kNaN;
      shot.smooth = false;
    } else {
      const double from = std::max(shot.anchor_s - o.smoothness_window_s,
                                   std::isnan(shot.draw_start_s) ? -1e300 : shot.draw_start_s);
      const std::size_t a = sampleAtOrAfter(s.time, from);
      const std::size_t b = std::min(hold->samples.begin + 1, n);
      double j2 = 0.0;
      Vec3 mean = Vec3::Zero();
      for (std::size_t i = a; i < b; ++i) {
        j2 += out.jerk_mps3[i] * out.jerk_mps3[i];
        mean += filtered[i];
      }
      const double count = static_cast<double>(std::max<std::size_t>(1, b - a));
      mean /= count;
      double a2 = 0.0;
      for (std::size_t i = a; i < b; ++i) a2 += (filtered[i] - mean).squaredNorm();
      shot.jerk_rms_mps3 = std::sqrt(j2 / count);
      shot.acc_rms_mps2 = std::sqrt(a2 / count);
      shot.smoothness = shot.jerk_rms_mps3;
      shot.smooth = shot.jerk_rms_mps3 <= o.max_smooth_jerk_rms_mps3;
    }
    shot.differential_draw_rms_mps2 = shot.differential_holding_rms_mps2 = kNaN;
    out.shots.push_back(shot);
  }
  if (out.shots.empty()) {
    out.warnings.push_back("no release found: no shock above " +
                           std::to_string(o.release_threshold_mps2) + " m/s²");
  }
  return out;
}

namespace {

// dev(t) of a session by linear interpolation (0 outside it).
double interpolate(const ProtocolSession& s, const std::vector<double>& v, double t_s) {
  const std::size_t n = s.size();
  const std::size_t k = sampleAtOrAfter(s.time, t_s);
  if (k == 0 || k >= n) return 0.0;
  const double t0 = s.time.at(k - 1), t1 = s.time.at(k);
  const double w = (t_s - t0) / (t1 - t0);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

Vec3 interpolate(const ProtocolSession& s, const std::vector<Vec3>& v, double t_s, bool* inside) {
  const std::size_t n = s.size();
  const std::size_t k = sampleAtOrAfter(s.time, t_s);
  *inside = k > 0 && k < n;
  if (!*inside) return Vec3::Zero();
  const double t0 = s.time.at(k - 1), t1 = s.time.at(k);
  const double w = (t_s - t0) / (t1 - t0);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

// The offset τ maximising Σ dev_w(t) · dev_b(t + τ) over ±0.15 s around the wrist's release,
// searched within ±search_s of the first guess in steps of a tenth of a sample.
double refineOffset(const ProtocolSession& w, const std::vector<double>& dw,
                    const ProtocolSession& b, const std::vector<double>& db, double release_s,
                    double guess_s) {
  const double step = 0.1 / w.sample_rate_hz;
  const double search = 2.0 / w.sample_rate_hz;
  const std::size_t from = sampleAtOrAfter(w.time, release_s - 0.05);
  const std::size_t to = std::min(w.size(), sampleAtOrAfter(w.time, release_s + 0.15));
  double best = guess_s, best_score = -1.0;
  for (double tau = guess_s - search; tau <= guess_s + search + 1e-12; tau += step) {
    double score = 0.0;
    for (std::size_t i = from; i < to; ++i) score += dw[i] * interpolate(b, db, w.time.at(i) + tau);
    if (score > best_score) {
      best_score = score;
      best = tau;
    }
  }
  return best;
}

std::vector<Vec3> earthMotion(const ProtocolSession& s, const Mat3& c, double g) {
  std::vector<Vec3> out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) out[i] = c * s.acc_sensor_mps2[i] - Vec3(0, 0, g);
  return out;
}

}  // namespace

Result<ArcheryPairResult> analyzeArcheryPair(const ProtocolSession& wrist,
                                             const ProtocolSession& bow,
                                             const ArcheryOptions& o) {
  auto w = analyzeArchery(wrist, o);
  if (!w) return w.error();
  auto b = analyzeArchery(bow, o);
  if (!b) return b.error();
  if (w->shots.empty() || b->shots.empty()) {
    return Error::processing(std::string("archery pair: no release found in the ") +
                             (w->shots.empty() ? "wrist" : "bow") +
                             " session, so the two clocks cannot be aligned");
  }
  ArcheryPairResult out;
  // First guess: the releases' difference, the pair that agrees with most others.
  const double guess = b->shots.front().release_s - w->shots.front().release_s;
  std::vector<std::pair<std::size_t, std::size_t>> matched;
  for (std::size_t i = 0; i < w->shots.size(); ++i) {
    for (std::size_t k = 0; k < b->shots.size(); ++k) {
      if (std::abs(b->shots[k].release_s - w->shots[i].release_s - guess) < 1.0) {
        matched.push_back({i, k});
        break;
      }
    }
  }
  double sum = 0.0;
  for (auto [i, k] : matched) {
    const double first = b->shots[k].release_s - w->shots[i].release_s;
    const double tau = refineOffset(wrist, w->acc_deviation_mps2, bow, b->acc_deviation_mps2,
                                    w->shots[i].release_s, first);
    out.offset_per_shot_s.push_back(tau);
    sum += tau;
  }
  out.clock_offset_s = sum / static_cast<double>(matched.size());

  const std::size_t n = wrist.size();
  out.differential_earth_mps2.assign(n, Vec3::Constant(kNaN));
  const double gw = w->gravity_mps2, gb = b->gravity_mps2;
  for (auto [i, k] : matched) {
    ArcheryShot& shot = w->shots[i];
    const analysis::StaticPeriod* hw = stillEndingBefore(wrist, shot.release_s, o.max_anchor_gap_s);
    const analysis::StaticPeriod* hb =
        stillEndingBefore(bow, b->shots[k].release_s, o.max_anchor_gap_s);
    if (!hw || !hb) {
      out.warnings.push_back("shot " + std::to_string(shot.number) +
                             ": no holding on both sensors, no differential");
      continue;
    }
    auto cw = stillAttitude(*hw, wrist.references);
    auto cb = stillAttitude(*hb, bow.references);
    if (!cw || !cb) continue;
    const std::vector<Vec3> aw = earthMotion(wrist, *cw, gw);
    const std::vector<Vec3> ab = earthMotion(bow, *cb, gb);
    const double from_s = std::isnan(shot.draw_start_s) ? shot.anchor_s : shot.draw_start_s;
    const std::size_t from = sampleAtOrAfter(wrist.time, from_s);
    const std::size_t to = std::min(n, sampleAtOrAfter(wrist.time, shot.release_s));
    double d2 = 0.0, h2 = 0.0, dn = 0.0, hn = 0.0;
    const double judged_from = shot.anchor_s - o.smoothness_window_s;
    for (std::size_t j = from; j < to; ++j) {
      bool inside = false;
      const double t = wrist.time.at(j);
      const Vec3 bj = interpolate(bow, ab, t + out.clock_offset_s, &inside);
      if (!inside) continue;
      const Vec3 d = aw[j] - bj;
      out.differential_earth_mps2[j] = d;
      if (t >= judged_from && t <= shot.anchor_s) {
        d2 += d.squaredNorm();
        dn += 1.0;
      }
      if (t >= shot.anchor_s) {
        h2 += d.squaredNorm();
        hn += 1.0;
      }
    }
    shot.differential_draw_rms_mps2 = dn > 0 ? std::sqrt(d2 / dn) : kNaN;
    shot.differential_holding_rms_mps2 = hn > 0 ? std::sqrt(h2 / hn) : kNaN;
  }
  if (matched.size() < w->shots.size()) {
    out.warnings.push_back(std::to_string(w->shots.size() - matched.size()) +
                           " wrist shot(s) have no bow release within 1 s");
  }
  out.wrist = std::move(*w);
  out.bow = std::move(*b);
  return out;
}

}  // namespace geste::protocols
