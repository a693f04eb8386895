#include "core/fusion/vqf.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Core>
#include <Eigen/LU>

namespace geste::fusion {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

// First-order low-pass gain for a time constant: 1 − exp(−Ts/τ); τ < 0 disables (0), τ = 0
// passes through (1).
double gainFromTau(double tau_s, double ts_s) {
  if (tau_s < 0.0) return 0.0;
  if (tau_s == 0.0) return 1.0;
  return 1.0 - std::exp(-ts_s / tau_s);
}

double clip(double v, double limit) { return std::clamp(v, -limit, limit); }

double wrapPi(double a) {
  if (a > M_PI) return a - 2.0 * M_PI;
  if (a < -M_PI) return a + 2.0 * M_PI;
  return a;
}

bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

bool VqfParams::isValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  struct Named {
    const char* name;
    double value;
  };
  const Named positive[] = {
      {"tau_acc_s", tau_acc_s},
      {"bias_sigma_init_dps", bias_sigma_init_dps},
      {"bias_forgetting_time_s", bias_forgetting_time_s},
      {"bias_clip_dps", bias_clip_dps},
      {"bias_sigma_motion_dps", bias_sigma_motion_dps},
      {"bias_sigma_rest_dps", bias_sigma_rest_dps},
      {"rest_filter_tau_s", rest_filter_tau_s},
      {"rest_threshold_gyr_dps", rest_threshold_gyr_dps},
      {"rest_threshold_acc_mps2", rest_threshold_acc_mps2},
      {"mag_norm_threshold", mag_norm_threshold},
      {"mag_dip_threshold_deg", mag_dip_threshold_deg},
      {"mag_rejection_factor", mag_rejection_factor},
  };
  for (const auto& p : positive) {
    if (!finitePositive(p.value)) {
      std::ostringstream os;
      os << "VQF parameter " << p.name << " must be a finite number > 0, found " << p.value;
      return fail(os.str());
    }
  }
  const Named non_negative[] = {
      {"rest_min_s", rest_min_s},
      {"mag_current_tau_s", mag_current_tau_s},
      {"mag_new_s", mag_new_s},
      {"mag_new_first_s", mag_new_first_s},
      {"mag_new_min_gyr_dps", mag_new_min_gyr_dps},
      {"mag_min_undisturbed_s", mag_min_undisturbed_s},
      {"mag_max_rejection_s", mag_max_rejection_s},
      {"bias_vertical_forgetting_factor", bias_vertical_forgetting_factor},
  };
  for (const auto& p : non_negative) {
    if (!(std::isfinite(p.value) && p.value >= 0.0)) {
      std::ostringstream os;
      os << "VQF parameter " << p.name << " must be a finite number ≥ 0, found " << p.value;
      return fail(os.str());
    }
  }
  // τ < 0 switches the correction off (the authors' convention), so only NaN/inf are refused.
  if (!std::isfinite(tau_mag_s)) return fail("VQF parameter tau_mag_s must be finite");
  if (!std::isfinite(mag_ref_tau_s)) return fail("VQF parameter mag_ref_tau_s must be finite");
  return true;
}

bool VqfRates::isValid(std::string* why) const {
  if (finitePositive(gyr_ts_s) && finitePositive(acc_ts_s) && finitePositive(mag_ts_s)) {
    return true;
  }
  if (why) *why = "the sample intervals of the gyroscope, accelerometer and magnetometer must be > 0";
  return false;
}

Vqf::Vqf(const VqfParams& params, const VqfRates& rates) : params_(params) {
  assert(params.isValid(nullptr));
  assert(rates.isValid(nullptr));
  VqfCoefficients& c = coeffs_;
  c.rates = rates;
  c.acc_lp = LowPassCoefficients::design(params.tau_acc_s, rates.acc_ts_s);
  c.k_mag = gainFromTau(params.tau_mag_s, rates.mag_ts_s);

  // The bias estimator works in units of 0.01 °/s. Its process noise V lets σ grow from 0 to
  // 0.1 °/s in bias_forgetting_time_s; a measurement of variance p seen at every step then
  // settles, with V, at a steady-state covariance p: W = p²/V + p.
  c.bias_p0 = std::pow(params.bias_sigma_init_dps * 100.0, 2);
  c.bias_v = std::pow(0.1 * 100.0, 2) * rates.acc_ts_s / params.bias_forgetting_time_s;
  const double p_motion = std::pow(params.bias_sigma_motion_dps * 100.0, 2);
  c.bias_motion_w = p_motion * p_motion / c.bias_v + p_motion;
  c.bias_vertical_w = c.bias_motion_w / std::max(params.bias_vertical_forgetting_factor, 1e-10);
  const double p_rest = std::pow(params.bias_sigma_rest_dps * 100.0, 2);
  c.bias_rest_w = p_rest * p_rest / c.bias_v + p_rest;

  c.rest_gyr_lp = LowPassCoefficients::design(params.rest_filter_tau_s, rates.gyr_ts_s);
  c.rest_acc_lp = LowPassCoefficients::design(params.rest_filter_tau_s, rates.acc_ts_s);
  c.k_mag_ref = gainFromTau(params.mag_ref_tau_s, rates.mag_ts_s);
  if (params.mag_current_tau_s > 0.0) {
    c.mag_norm_dip_lp = LowPassCoefficients::design(params.mag_current_tau_s, rates.mag_ts_s);
  }
  reset();
}

void Vqf::reset() {
  state_ = VqfState{};
  state_.bias_p = {coeffs_.bias_p0, 0, 0, 0, coeffs_.bias_p0, 0, 0, 0, coeffs_.bias_p0};
  state_.mag_reject_s = params_.mag_max_rejection_s;
}

void Vqf::update(const Vec3d& gyr_rps, const Vec3d& acc_mps2) {
  updateGyr(gyr_rps);
  updateAcc(acc_mps2);
}

void Vqf::update(const Vec3d& gyr_rps, const Vec3d& acc_mps2, const Vec3d& mag) {
  updateGyr(gyr_rps);
  updateAcc(acc_mps2);
  updateMag(mag);
}

void Vqf::updateGyr(const Vec3d& gyr_rps) {
  VqfState& s = state_;
  if (params_.rest_bias_estimation || params_.mag_disturbance_rejection) {
    const Vec3d lp = lowPassStep(coeffs_.rest_gyr_lp, &s.rest_gyr_lp, gyr_rps);
    const Vec3d dev = {gyr_rps[0] - lp[0], gyr_rps[1] - lp[1], gyr_rps[2] - lp[2]};
    const double sq = dot(dev, dev);
    const double clip_rps = params_.bias_clip_dps * kRadPerDeg;
    const double th = params_.rest_threshold_gyr_dps * kRadPerDeg;
    const double max_abs = std::max({std::abs(lp[0]), std::abs(lp[1]), std::abs(lp[2])});
    // A rate above the bias clip is motion even if steady (a turntable is not at rest).
    if (sq >= th * th || max_abs > clip_rps) {
      s.rest_time_s = 0.0;
      s.rest_detected = false;
    }
    s.rest_last_gyr_lp = lp;
    s.rest_last_squared_deviation[0] = sq;
  }
  const Vec3d rate = {gyr_rps[0] - s.bias_rps[0], gyr_rps[1] - s.bias_rps[1],
                      gyr_rps[2] - s.bias_rps[2]};
  const double n = norm(rate);
  if (n > std::numeric_limits<double>::epsilon()) {
    s.gyr_quat = s.gyr_quat * fromRotationVector(rate, coeffs_.rates.gyr_ts_s);
    normalize(&s.gyr_quat);
  }
}

void Vqf::updateAcc(const Vec3d& acc_mps2) {
  if (acc_mps2[0] == 0.0 && acc_mps2[1] == 0.0 && acc_mps2[2] == 0.0) return;
  VqfState& s = state_;
  const double ts = coeffs_.rates.acc_ts_s;

  if (params_.rest_bias_estimation) {
    const Vec3d lp = lowPassStep(coeffs_.rest_acc_lp, &s.rest_acc_lp, acc_mps2);
    const Vec3d dev = {acc_mps2[0] - lp[0], acc_mps2[1] - lp[1], acc_mps2[2] - lp[2]};
    const double sq = dot(dev, dev);
    if (sq >= params_.rest_threshold_acc_mps2 * params_.rest_threshold_acc_mps2) {
      s.rest_time_s = 0.0;
      s.rest_detected = false;
    } else {
      s.rest_time_s += ts;
      if (s.rest_time_s >= params_.rest_min_s) s.rest_detected = true;
    }
    s.rest_last_acc_lp = lp;
    s.rest_last_squared_deviation[1] = sq;
  }

  // Low-pass in the almost-inertial frame, then into I' and onto the vertical.
  s.last_acc_lp_inertial = lowPassStep(coeffs_.acc_lp, &s.acc_lp, rotate(s.gyr_quat, acc_mps2));
  Vec3d acc_earth = rotate(s.acc_quat, s.last_acc_lp_inertial);
  const double acc_norm = norm(acc_earth);
  if (acc_norm > 0.0) {
    for (double& v : acc_earth) v /= acc_norm;
  }
  // The shortest rotation taking acc_earth onto +z.
  const double qw = std::sqrt((acc_earth[2] + 1.0) / 2.0);
  Quaternion correction =
      qw > 1e-6 ? Quaternion{qw, 0.5 * acc_earth[1] / qw, -0.5 * acc_earth[0] / qw, 0.0}
                : Quaternion{0.0, 1.0, 0.0, 0.0};
  s.acc_quat = correction * s.acc_quat;
  normalize(&s.acc_quat);

  if (!(params_.motion_bias_estimation || params_.rest_bias_estimation)) return;

  const double clip_rps = params_.bias_clip_dps * kRadPerDeg;
  const Vec3d& b = s.bias_rps;
  const Quaternion q = quat6d();
  // Rotation matrix of the 6D quaternion (sensor → I'), row-major.
  std::array<double, 9> r = {
      1 - 2 * q.y * q.y - 2 * q.z * q.z, 2 * (q.y * q.x - q.w * q.z), 2 * (q.w * q.y + q.z * q.x),
      2 * (q.w * q.z + q.y * q.x), 1 - 2 * q.x * q.x - 2 * q.z * q.z, 2 * (q.y * q.z - q.x * q.w),
      2 * (q.z * q.x - q.w * q.y), 2 * (q.w * q.x + q.z * q.y), 1 - 2 * q.x * q.x - 2 * q.y * q.y};
  std::array<double, 2> rb = {r[0] * b[0] + r[1] * b[1] + r[2] * b[2],
                              r[3] * b[0] + r[4] * b[1] + r[5] * b[2]};
  // Filtered with the same low-pass as the acceleration, so the motion update compares
  // quantities with the same delay.
  r = lowPassStep(coeffs_.acc_lp, &s.motion_bias_r_lp, r);
  rb = lowPassStep(coeffs_.acc_lp, &s.motion_bias_b_lp, rb);

  Eigen::Matrix3d h;  // measurement matrix
  Eigen::Vector3d e;  // innovation [rad/s]
  Eigen::Vector3d w;  // measurement variance (diagonal)
  bool have_update = false;
  if (s.rest_detected && params_.rest_bias_estimation) {
    e << s.rest_last_gyr_lp[0] - b[0], s.rest_last_gyr_lp[1] - b[1], s.rest_last_gyr_lp[2] - b[2];
    h.setIdentity();
    w.setConstant(coeffs_.bias_rest_w);
    have_update = true;
  } else if (params_.motion_bias_estimation) {
    // The inclination correction of this step, as an angular rate about the horizontal axes,
    // is what a bias would have produced: e = correction rate + R̄·b̄ − R̄·b.
    e << -acc_earth[1] / ts + rb[0] - r[0] * b[0] - r[1] * b[1] - r[2] * b[2],
        acc_earth[0] / ts + rb[1] - r[3] * b[0] - r[4] * b[1] - r[5] * b[2],
        -r[6] * b[0] - r[7] * b[1] - r[8] * b[2];
    h << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
    w << coeffs_.bias_motion_w, coeffs_.bias_motion_w, coeffs_.bias_vertical_w;
    have_update = true;
  }

  // P = P + V, also without a measurement, up to the initial uncertainty.
  for (int i = 0; i < 3; ++i) {
    if (s.bias_p[4 * i] < coeffs_.bias_p0) s.bias_p[4 * i] += coeffs_.bias_v;
  }
  if (!have_update) return;

  // e is clipped too: it bounds the harm of the first, large inclination corrections.
  for (int i = 0; i < 3; ++i) e[i] = clip(e[i], clip_rps);
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> p(s.bias_p.data());
  const Eigen::Matrix3d pht = p * h.transpose();
  Eigen::Matrix3d innovation_cov = h * pht;
  innovation_cov.diagonal() += w;
  const Eigen::Matrix3d k = pht * innovation_cov.inverse();
  const Eigen::Vector3d db = k * e;
  const Eigen::Matrix3d p_new = p - k * h * p;
  p = p_new;
  for (int i = 0; i < 3; ++i) s.bias_rps[i] = clip(s.bias_rps[i] + db[i], clip_rps);
}

void Vqf::updateMag(const Vec3d& mag) {
  if (mag[0] == 0.0 && mag[1] == 0.0 && mag[2] == 0.0) return;
  VqfState& s = state_;
  const double ts = coeffs_.rates.mag_ts_s;
  const Vec3d mag_earth = rotate(quat6d(), mag);

  if (params_.mag_disturbance_rejection) {
    std::array<double, 2> nd;
    nd[0] = norm(mag_earth);
    nd[1] = -std::asin(mag_earth[2] / nd[0]);
    if (params_.mag_current_tau_s > 0.0) {
      nd = lowPassStep(coeffs_.mag_norm_dip_lp, &s.mag_norm_dip_lp, nd);
    }
    s.mag_norm_dip = nd;
    const double dip_th = params_.mag_dip_threshold_deg * kRadPerDeg;

    // Disturbance detection against the accepted reference.
    if (std::abs(nd[0] - s.mag_ref_norm) < params_.mag_norm_threshold * s.mag_ref_norm &&
        std::abs(nd[1] - s.mag_ref_dip_rad) < dip_th) {
      s.mag_undisturbed_s += ts;
      if (s.mag_undisturbed_s >= params_.mag_min_undisturbed_s) {
        s.mag_disturbed = false;
        s.mag_ref_norm += coeffs_.k_mag_ref * (nd[0] - s.mag_ref_norm);
        s.mag_ref_dip_rad += coeffs_.k_mag_ref * (nd[1] - s.mag_ref_dip_rad);
      }
    } else {
      s.mag_undisturbed_s = 0.0;
      s.mag_disturbed = true;
    }

    // A new, steady field becomes the reference after enough motion in it (a heading can only
    // be trusted to a field seen from several directions).
    if (std::abs(nd[0] - s.mag_candidate_norm) < params_.mag_norm_threshold * s.mag_candidate_norm &&
        std::abs(nd[1] - s.mag_candidate_dip_rad) < dip_th) {
      if (norm(s.rest_last_gyr_lp) >= params_.mag_new_min_gyr_dps * kRadPerDeg) {
        s.mag_candidate_s += ts;
      }
      s.mag_candidate_norm += coeffs_.k_mag_ref * (nd[0] - s.mag_candidate_norm);
      s.mag_candidate_dip_rad += coeffs_.k_mag_ref * (nd[1] - s.mag_candidate_dip_rad);
      if (s.mag_disturbed &&
          (s.mag_candidate_s >= params_.mag_new_s ||
           (s.mag_ref_norm == 0.0 && s.mag_candidate_s >= params_.mag_new_first_s))) {
        s.mag_ref_norm = s.mag_candidate_norm;
        s.mag_ref_dip_rad = s.mag_candidate_dip_rad;
        s.mag_disturbed = false;
        s.mag_undisturbed_s = params_.mag_min_undisturbed_s;
      }
    } else {
      s.mag_candidate_s = 0.0;
      s.mag_candidate_norm = nd[0];
      s.mag_candidate_dip_rad = nd[1];
    }
  }

  // NWU: the heading that puts the horizontal field on +x is −atan2(my, mx).
  s.last_mag_disagreement_rad = wrapPi(-std::atan2(mag_earth[1], mag_earth[0]) - s.delta_rad);

  double k = coeffs_.k_mag;
  if (params_.mag_disturbance_rejection) {
    if (s.mag_disturbed) {
      if (s.mag_reject_s <= params_.mag_max_rejection_s) {
        s.mag_reject_s += ts;
        k = 0.0;
      } else {
        k /= params_.mag_rejection_factor;
      }
    } else {
      s.mag_reject_s = std::max(s.mag_reject_s - params_.mag_rejection_factor * ts, 0.0);
    }
  }
  // Fast start: the gain is at least 1/N for the N-th sample (the running mean of the first
  // headings) until 1/N falls below the nominal gain's time scale.
  if (s.k_mag_init != 0.0) {
    if (k < s.k_mag_init) k = s.k_mag_init;
    s.k_mag_init = s.k_mag_init / (s.k_mag_init + 1.0);
    if (s.k_mag_init * params_.tau_mag_s < ts) s.k_mag_init = 0.0;
  }
  s.delta_rad = wrapPi(s.delta_rad + k * s.last_mag_disagreement_rad);
}

double Vqf::biasSigmaRps() const {
  const auto& p = state_.bias_p;
  double row_max = 0.0;
  for (int i = 0; i < 3; ++i) {
    row_max = std::max(row_max,
                       std::abs(p[3 * i]) + std::abs(p[3 * i + 1]) + std::abs(p[3 * i + 2]));
  }
  return std::sqrt(std::min(row_max, coeffs_.bias_p0)) / 100.0 * kRadPerDeg;
}

void Vqf::setBias(const Vec3d& bias_rps, double sigma_rps) {
  state_.bias_rps = bias_rps;
  if (sigma_rps > 0.0) {
    const double p = std::pow(sigma_rps / kRadPerDeg * 100.0, 2);
    state_.bias_p = {p, 0, 0, 0, p, 0, 0, 0, p};
  }
}

}  // namespace geste::fusion
