#include "core/feedback/quantity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/attitude/rotation.h"
#include "core/dsp/butterworth.h"

namespace geste::feedback {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string_view>& names() {
  static const std::vector<std::string_view> list = {
      "acc_x_mps2",       "acc_y_mps2",       "acc_z_mps2",         "acc_norm_mps2",
      "acc_deviation_mps2", "acc_earth_x_mps2", "acc_earth_y_mps2", "acc_earth_z_mps2",
      "jerk_mps3",        "roll_deg",         "pitch_deg",          "yaw_deg",
      "still",            "still_s",          "vel_earth_x_mps",    "vel_earth_y_mps",
      "vel_earth_z_mps",  "phase",            "draw_jerk_rms_mps3", "rep_count",
      "rep_mean_velocity_mps", "rep_velocity_loss_pct"};
  return list;
}

const std::vector<std::string_view>& archeryPhases() {
  static const std::vector<std::string_view> list = {"rest",   "raise",   "set",
                                                     "draw",   "anchor",  "release",
                                                     "follow-through"};
  return list;
}
const std::vector<std::string_view>& liftingPhases() {
  static const std::vector<std::string_view> list = {"rest", "concentric", "eccentric"};
  return list;
}
const std::vector<std::string_view>& phasesOf(LiveProtocol p) {
  static const std::vector<std::string_view> none = {"none"};
  switch (p) {
    case LiveProtocol::kArchery: return archeryPhases();
    case LiveProtocol::kLifting: return liftingPhases();
    case LiveProtocol::kNone: break;
  }
  return none;
}

bool fail(std::string* why, std::string text) {
  if (why) *why = std::move(text);
  return false;
}
bool positive(double x) { return std::isfinite(x) && x > 0.0; }

enum ArcheryPhase { kRest = 0, kRaise, kSet, kDraw, kAnchor, kRelease, kFollow };
enum LiftingPhase { kLiftRest = 0, kConcentric, kEccentric };

// Exact sums of the ring are recomputed this often, so rounding in the running sums cannot
// build up over an hour; by sample count, so blocks of any size give the same bits.
constexpr std::size_t kResumEvery = 4096;

}  // namespace

std::string_view quantityName(QuantityId id) {
  if (id == QuantityId::kChannel) return "channel";
  return names()[static_cast<std::size_t>(id)];
}

std::optional<QuantityId> quantityFromName(std::string_view name) {
  if (name == "channel") return QuantityId::kChannel;
  const auto& list = names();
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] == name) return static_cast<QuantityId>(i);
  }
  return std::nullopt;
}

const std::vector<std::string_view>& quantityNames() { return names(); }

std::string_view liveProtocolName(LiveProtocol p) {
  switch (p) {
    case LiveProtocol::kArchery: return "archery";
    case LiveProtocol::kLifting: return "lifting";
    case LiveProtocol::kNone: break;
  }
  return "none";
}

std::optional<LiveProtocol> liveProtocolFromName(std::string_view name) {
  if (name == "none") return LiveProtocol::kNone;
  if (name == "archery") return LiveProtocol::kArchery;
  if (name == "lifting") return LiveProtocol::kLifting;
  return std::nullopt;
}

std::optional<int> phaseCode(LiveProtocol p, std::string_view name) {
  const auto& list = phasesOf(p);
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::string_view phaseName(LiveProtocol p, int code) {
  const auto& list = phasesOf(p);
  if (code < 0 || static_cast<std::size_t>(code) >= list.size()) return {};
  return list[static_cast<std::size_t>(code)];
}

bool FrontEndOptions::isValid(std::string* why) const {
  for (double x : {still_window_s, still_acc_threshold_mps2, still_field_threshold,
                   still_dip_tolerance_deg, still_gravity_tolerance_mps2,
                   jerk_lowpass_hz, angle_lowpass_hz, release_threshold_mps2, still_confirm_s,
                   smoothness_window_s, release_phase_s, phase_speed_mps, rep_min_peak_mps}) {
    if (!positive(x)) {
      return fail(why, "front_end: every duration, threshold and cut-off must be a finite "
                       "number above 0");
    }
  }
  if (still_window_s > 10.0 || smoothness_window_s > 30.0 || still_confirm_s > 30.0) {
    return fail(why, "front_end: windows are at most 10 s (still) and 30 s (smoothness)");
  }
  if (lowpass_order < 1 || lowpass_order > 4) {
    return fail(why, "front_end: lowpass_order must be 1..4");
  }
  return true;
}

bool StreamSetup::isValid(std::string* why) const {
  if (!positive(sample_rate_hz) || sample_rate_hz > 1e5) {
    return fail(why, "the stream's sample rate must be in (0, 100000] Hz");
  }
  return references.isValid(why);
}

Result<LiveFrontEnd> LiveFrontEnd::create(const FrontEndOptions& options,
                                          const StreamSetup& setup) {
  std::string why;
  if (!options.isValid(&why) || !setup.isValid(&why)) return Error::usage(why);
  LiveFrontEnd fe;
  fe.options_ = options;
  fe.setup_ = setup;
  auto solver = attitude::StaticSolver::create(setup.references, attitude::StaticMethod::kTriad);
  if (!solver) return solver.error();
  fe.solver_ = *solver;
  fe.gravity_mps2_ = setup.references.gravity_earth_mps2.norm();
  fe.reference_dip_deg_ = setup.references.dipAngleDeg();
  auto design = [&](double cutoff_hz) -> Result<dsp::Sos> {
    dsp::ButterworthSpec spec;
    spec.order = options.lowpass_order;
    spec.cutoff_hz = std::min(cutoff_hz, 0.45 * setup.sample_rate_hz);
    spec.sample_rate_hz = setup.sample_rate_hz;
    return dsp::designButterworth(spec);
  };
  auto jerk_sos = design(options.jerk_lowpass_hz);
  if (!jerk_sos) return jerk_sos.error();
  auto angle_sos = design(options.angle_lowpass_hz);
  if (!angle_sos) return angle_sos.error();
  for (int k = 0; k < 3; ++k) {
    fe.jerk_lp_[k] = dsp::SosFilter(*jerk_sos);
    fe.angle_acc_lp_[k] = dsp::SosFilter(*angle_sos);
    fe.angle_field_lp_[k] = dsp::SosFilter(*angle_sos);
  }
  fe.window_ = std::max<std::size_t>(
      3, static_cast<std::size_t>(std::lround(options.still_window_s * setup.sample_rate_hz)));
  const double history_s =
      options.smoothness_window_s + options.still_window_s + options.still_confirm_s + 0.5;
  fe.reference_ring_.assign(
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.15 * setup.sample_rate_hz))),
      Reference{Mat3::Identity(), 0.0});
  fe.jerk2_ring_.assign(static_cast<std::size_t>(std::ceil(history_s * setup.sample_rate_hz)) + 2,
                        0.0);
  fe.reset();
  return fe;
}

void LiveFrontEnd::reset() {
  for (int k = 0; k < 3; ++k) {
    jerk_lp_[k].reset();
    angle_acc_lp_[k].reset();
    angle_field_lp_[k].reset();
  }
  filters_primed_ = false;
  last_filtered_acc_ = Vec3::Zero();
  last_time_s_ = 0.0;
  samples_ = 0;
  acc_ring_.assign(window_, Vec3::Zero());
  field_ring_.assign(window_, Vec3::Zero());
  ring_pos_ = ring_fill_ = 0;
  acc_sum_ = acc_sq_ = field_sum_ = field_sq_ = Vec3::Zero();
  still_ = false;
  still_since_s_ = 0.0;
  still_since_sample_ = 0;
  reference_pos_ = reference_fill_ = 0;
  have_attitude_ = false;
  sensor_to_earth_ = Mat3::Identity();
  reference_gravity_mps2_ = 0.0;
  last_acc_earth_ = Vec3::Zero();
  velocity_ = Vec3::Zero();
  std::fill(jerk2_ring_.begin(), jerk2_ring_.end(), 0.0);
  jerk2_pos_ = 0;
  phase_ = 0;
  phase_since_s_ = 0.0;
  conc_sum_v_ = conc_peak_v_ = 0.0;
  conc_count_ = 0;
  best_rep_velocity_ = 0.0;
  values_ = QuantityValues{};
  values_[QuantityId::kDrawJerkRms] = kNaN;
  values_[QuantityId::kRepMeanVelocity] = kNaN;
  values_[QuantityId::kRepVelocityLoss] = kNaN;
}

void LiveFrontEnd::stepStill(const Vec3& acc, const Vec3& field) {
  if (ring_fill_ == window_) {
    const Vec3& a0 = acc_ring_[ring_pos_];
    const Vec3& h0 = field_ring_[ring_pos_];
    acc_sum_ -= a0;
    acc_sq_ -= a0.cwiseProduct(a0);
    field_sum_ -= h0;
    field_sq_ -= h0.cwiseProduct(h0);
  } else {
    ++ring_fill_;
  }
  acc_ring_[ring_pos_] = acc;
  field_ring_[ring_pos_] = field;
  ring_pos_ = (ring_pos_ + 1) % window_;
  acc_sum_ += acc;
  acc_sq_ += acc.cwiseProduct(acc);
  field_sum_ += field;
  field_sq_ += field.cwiseProduct(field);
  if (samples_ % kResumEvery == 0) {
    acc_sum_ = acc_sq_ = field_sum_ = field_sq_ = Vec3::Zero();
    for (std::size_t i = 0; i < ring_fill_; ++i) {
      acc_sum_ += acc_ring_[i];
      acc_sq_ += acc_ring_[i].cwiseProduct(acc_ring_[i]);
      field_sum_ += field_ring_[i];
      field_sq_ += field_ring_[i].cwiseProduct(field_ring_[i]);
    }
  }
}

void LiveFrontEnd::step(double time_s, const Vec3& acc, const Vec3& field) {
  ++samples_;
  const double nominal_dt = 1.0 / setup_.sample_rate_hz;
  double dt = time_s - last_time_s_;
  if (samples_ == 1 || !(dt > 0.0)) dt = nominal_dt;
  QuantityValues& v = values_;

  // Low-passes, primed on the first sample so they start without a transient.
  if (!filters_primed_) {
    for (int k = 0; k < 3; ++k) {
      jerk_lp_[k].resetToSteadyState(acc[k]);
      angle_acc_lp_[k].resetToSteadyState(acc[k]);
      angle_field_lp_[k].resetToSteadyState(field[k]);
    }
    filters_primed_ = true;
  }
  Vec3 f_acc, g_lp, h_lp;
  for (int k = 0; k < 3; ++k) {
    f_acc[k] = jerk_lp_[k].process(acc[k]);
    g_lp[k] = angle_acc_lp_[k].process(acc[k]);
    h_lp[k] = angle_field_lp_[k].process(field[k]);
  }
  const double jerk = samples_ == 1 ? 0.0 : (f_acc - last_filtered_acc_).norm() / dt;
  last_filtered_acc_ = f_acc;
  v[QuantityId::kJerk] = jerk;
  jerk2_ring_[jerk2_pos_] = jerk * jerk;
  jerk2_pos_ = (jerk2_pos_ + 1) % jerk2_ring_.size();

  v[QuantityId::kAccX] = acc.x();
  v[QuantityId::kAccY] = acc.y();
  v[QuantityId::kAccZ] = acc.z();
  const double norm = acc.norm();
  v[QuantityId::kAccNorm] = norm;
  v[QuantityId::kAccDeviation] =
      std::abs(norm - (have_attitude_ ? reference_gravity_mps2_ : gravity_mps2_));

  Mat3 c;
  if (solver_->solve(g_lp, h_lp, &c) == attitude::PairStatus::kOk) {
    const attitude::EulerZyxDeg e = attitude::eulerFromMatrix(c);
    v[QuantityId::kRoll] = e.roll_deg;
    v[QuantityId::kPitch] = e.pitch_deg;
    v[QuantityId::kYaw] = e.yaw_deg;
  } else {
    v[QuantityId::kRoll] = v[QuantityId::kPitch] = v[QuantityId::kYaw] = kNaN;
  }

  // Still: the trailing window's deviations under the thresholds.
  stepStill(acc, field);
  bool still = false;
  if (ring_fill_ == window_) {
    const double n = static_cast<double>(window_);
    const Vec3 acc_mean = acc_sum_ / n;
    const Vec3 field_mean = field_sum_ / n;
    const double acc_var = (acc_sq_ / n - acc_mean.cwiseProduct(acc_mean)).cwiseMax(0.0).sum();
    const double field_var =
        (field_sq_ / n - field_mean.cwiseProduct(field_mean)).cwiseMax(0.0).sum();
    still = std::sqrt(acc_var) < options_.still_acc_threshold_mps2 &&
            std::abs(acc_mean.norm() - gravity_mps2_) < options_.still_gravity_tolerance_mps2;
    if (still && options_.still_uses_field) {
      const double dip_deg =
          std::atan2(acc_mean.cross(field_mean).norm(), acc_mean.dot(field_mean)) * kDegPerRad;
      still = std::sqrt(field_var) < options_.still_field_threshold &&
              std::abs(dip_deg - reference_dip_deg_) < options_.still_dip_tolerance_deg;
    }
    if (still) {
      Mat3 ref;
      if (solver_->solve(acc_mean, field_mean, &ref) == attitude::PairStatus::kOk) {
        reference_ring_[reference_pos_] = {ref, acc_mean.norm()};
        reference_pos_ = (reference_pos_ + 1) % reference_ring_.size();
        reference_fill_ = std::min(reference_fill_ + 1, reference_ring_.size());
        // The oldest kept: reference_ring_.size() − 1 samples ago once the ring is full.
        const Reference& oldest =
            reference_ring_[reference_fill_ < reference_ring_.size() ? 0 : reference_pos_];
        sensor_to_earth_ = oldest.sensor_to_earth;
        reference_gravity_mps2_ = oldest.gravity_mps2;
        have_attitude_ = true;
      }
    }
  }
  const bool was_still = still_;
  if (still && !still_) {
    still_since_s_ = time_s - static_cast<double>(window_ - 1) * nominal_dt;
    still_since_sample_ = samples_ >= window_ ? samples_ - window_ : 0;  // 0-based index
  }
  still_ = still;
  v[QuantityId::kStill] = still ? 1.0 : 0.0;
  v[QuantityId::kStillDuration] = still ? time_s - still_since_s_ : 0.0;

  // Earth frame and velocity (reset to 0 while still: the live zero-velocity update).
  if (have_attitude_) {
    const Vec3 a = sensor_to_earth_ * acc - Vec3(0.0, 0.0, reference_gravity_mps2_);
    if (still) {
      velocity_ = Vec3::Zero();
    } else if (was_still) {
      // The trailing window sees a smooth start only once the motion is under way: the
      // velocity starts from the integral over the whole window (its first samples are
      // still, so this adds the motion's first tenth of a second, not noise).
      velocity_ = Vec3::Zero();
      Vec3 previous = Vec3::Zero();
      for (std::size_t k = 0; k < ring_fill_; ++k) {
        const Vec3& ak = acc_ring_[(ring_pos_ + k) % window_];
        const Vec3 ek = sensor_to_earth_ * ak - Vec3(0.0, 0.0, reference_gravity_mps2_);
        if (k > 0) velocity_ += 0.5 * (ek + previous) * nominal_dt;
        previous = ek;
      }
    } else {
      velocity_ += 0.5 * (a + last_acc_earth_) * dt;
    }
    last_acc_earth_ = a;
    v[QuantityId::kAccEarthX] = a.x();
    v[QuantityId::kAccEarthY] = a.y();
    v[QuantityId::kAccEarthZ] = a.z();
    v[QuantityId::kVelEarthX] = velocity_.x();
    v[QuantityId::kVelEarthY] = velocity_.y();
    v[QuantityId::kVelEarthZ] = velocity_.z();
  } else {
    for (QuantityId id : {QuantityId::kAccEarthX, QuantityId::kAccEarthY, QuantityId::kAccEarthZ,
                          QuantityId::kVelEarthX, QuantityId::kVelEarthY, QuantityId::kVelEarthZ}) {
      v[id] = kNaN;
    }
  }

  switch (options_.protocol) {
    case LiveProtocol::kArchery: stepArcheryPhase(time_s); break;
    case LiveProtocol::kLifting: stepLiftingPhase(); break;
    case LiveProtocol::kNone: break;
  }
  v[QuantityId::kPhase] = phase_;
  last_time_s_ = time_s;
}

void LiveFrontEnd::stepArcheryPhase(double time_s) {
  QuantityValues& v = values_;
  const bool confirmed_still = still_ && v[QuantityId::kStillDuration] >= options_.still_confirm_s;
  auto enter = [&](int phase) {
    phase_ = phase;
    phase_since_s_ = time_s;
  };
  if (phase_ != kRelease && phase_ != kFollow &&
      v[QuantityId::kAccDeviation] > options_.release_threshold_mps2) {
    enter(kRelease);
    return;
  }
  switch (phase_) {
    case kRest:
      if (!still_ && samples_ > window_) enter(kRaise);
      break;
    case kRaise:
      if (confirmed_still) enter(kSet);
      break;
    case kSet:
      if (!still_) enter(kDraw);
      break;
    case kDraw:
      if (confirmed_still) {
        // The end of the draw: the window before the still stretch began.
        const std::size_t ring = jerk2_ring_.size();
        const std::size_t now = samples_ - 1;  // this sample's 0-based index
        const auto w = static_cast<std::size_t>(
            std::lround(options_.smoothness_window_s * setup_.sample_rate_hz));
        const std::size_t end = still_since_sample_;
        const std::size_t begin = end > w ? end - w : 0;
        double sum = 0.0;
        std::size_t count = 0;
        for (std::size_t k = begin; k < end; ++k) {
          if (now - k >= ring - 1) continue;  // older than the history kept
          const std::size_t slot = (jerk2_pos_ + ring - 1 - (now - k)) % ring;
          sum += jerk2_ring_[slot];
          ++count;
        }
        v[QuantityId::kDrawJerkRms] = count > 0 ? std::sqrt(sum / count) : kNaN;
        enter(kAnchor);
      }
      break;
    case kAnchor:
      if (!still_) enter(kDraw);  // a let-down or more draw
      break;
    case kRelease:
      if (time_s - phase_since_s_ >= options_.release_phase_s) enter(kFollow);
      break;
    case kFollow:
      if (confirmed_still) enter(kRest);
      break;
    default: break;
  }
}

void LiveFrontEnd::stepLiftingPhase() {
  QuantityValues& v = values_;
  const double vz = v[QuantityId::kVelEarthZ];
  if (std::isnan(vz)) return;
  auto closeConcentric = [&] {
    if (conc_count_ > 0 && conc_peak_v_ >= options_.rep_min_peak_mps) {
      const double mean = conc_sum_v_ / static_cast<double>(conc_count_);
      v[QuantityId::kRepCount] += 1.0;
      v[QuantityId::kRepMeanVelocity] = mean;
      best_rep_velocity_ = std::max(best_rep_velocity_, mean);
      v[QuantityId::kRepVelocityLoss] = 100.0 * (best_rep_velocity_ - mean) / best_rep_velocity_;
    }
    conc_sum_v_ = conc_peak_v_ = 0.0;
    conc_count_ = 0;
  };
  switch (phase_) {
    case kLiftRest:
      if (!still_ && vz > options_.phase_speed_mps) phase_ = kConcentric;
      if (!still_ && vz < -options_.phase_speed_mps) phase_ = kEccentric;
      break;
    case kConcentric:
      if (still_ || vz < -options_.phase_speed_mps) {
        closeConcentric();
        phase_ = still_ ? kLiftRest : kEccentric;
      }
      break;
    case kEccentric:
      if (still_) phase_ = kLiftRest;
      else if (vz > options_.phase_speed_mps) phase_ = kConcentric;
      break;
    default: break;
  }
  if (phase_ == kConcentric) {
    conc_sum_v_ += vz;
    conc_peak_v_ = std::max(conc_peak_v_, vz);
    ++conc_count_;
  }
}

}  // namespace geste::feedback
