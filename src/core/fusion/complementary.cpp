#include "core/fusion/complementary.h"

#include <cassert>
#include <cmath>
#include <sstream>

#include "core/attitude/rotation.h"

namespace geste::fusion {
namespace {

bool unit(Vec3d* v) {
  const double n = norm(*v);
  if (!(n > 0.0)) return false;
  for (double& c : *v) c /= n;
  return true;
}

// q ← q + ½·q⊗(0, ω)·dt, renormalised (the published filters' first-order step).
void eulerStep(Quaternion* q, const Vec3d& rate_rps, double ts_s, const Quaternion& minus_step) {
  const Quaternion q_dot = (*q) * Quaternion{0.0, rate_rps[0], rate_rps[1], rate_rps[2]};
  q->w += (0.5 * q_dot.w - minus_step.w) * ts_s;
  q->x += (0.5 * q_dot.x - minus_step.x) * ts_s;
  q->y += (0.5 * q_dot.y - minus_step.y) * ts_s;
  q->z += (0.5 * q_dot.z - minus_step.z) * ts_s;
  normalize(q);
}

}  // namespace

bool MadgwickParams::isValid(std::string* why) const {
  if (std::isfinite(beta) && beta >= 0.0) return true;
  if (why) {
    std::ostringstream os;
    os << "Madgwick beta must be a finite number ≥ 0 [rad/s], found " << beta;
    *why = os.str();
  }
  return false;
}

bool MahonyParams::isValid(std::string* why) const {
  if (std::isfinite(kp) && kp >= 0.0 && std::isfinite(ki) && ki >= 0.0) return true;
  if (why) {
    std::ostringstream os;
    os << "Mahony Kp and Ki must be finite numbers ≥ 0, found Kp " << kp << ", Ki " << ki;
    *why = os.str();
  }
  return false;
}

Madgwick::Madgwick(const MadgwickParams& params, double ts_s) : params_(params), ts_s_(ts_s) {
  assert(params.isValid(nullptr) && ts_s > 0.0);
}

void Madgwick::update(const Vec3d& gyr_rps, const Vec3d& acc_mps2) {
  Quaternion& q = state_.q;
  Vec3d a = acc_mps2;
  Quaternion step{0.0, 0.0, 0.0, 0.0};
  if (unit(&a)) {
    const double q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z;
    // Misfit of the predicted gravity direction R(q)ᵀ·z and the measured one.
    const double f1 = 2.0 * (q1 * q3 - q0 * q2) - a[0];
    const double f2 = 2.0 * (q0 * q1 + q2 * q3) - a[1];
    const double f3 = 2.0 * (0.5 - q1 * q1 - q2 * q2) - a[2];
    // Jᵀ·f.
    Quaternion g{-2.0 * q2 * f1 + 2.0 * q1 * f2, 2.0 * q3 * f1 + 2.0 * q0 * f2 - 4.0 * q1 * f3,
                 -2.0 * q0 * f1 + 2.0 * q3 * f2 - 4.0 * q2 * f3, 2.0 * q1 * f1 + 2.0 * q2 * f2};
    const double n = g.norm();
    if (n > 0.0) step = {params_.beta * g.w / n, params_.beta * g.x / n, params_.beta * g.y / n,
                         params_.beta * g.z / n};
  }
  eulerStep(&q, gyr_rps, ts_s_, step);
}

void Madgwick::update(const Vec3d& gyr_rps, const Vec3d& acc_mps2, const Vec3d& mag) {
  Vec3d a = acc_mps2;
  Vec3d m = mag;
  if (!unit(&m)) {
    update(gyr_rps, acc_mps2);
    return;
  }
  Quaternion& q = state_.q;
  Quaternion step{0.0, 0.0, 0.0, 0.0};
  if (unit(&a)) {
    const double q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z;
    // The field in earth coordinates; its reference keeps the measured dip, with the
    // horizontal part on north. Madgwick's published code (the one the benchmark scored, and
    // the one x-io distributes) stores |h_xy| and h_z in the variables of 2·bx and 2·bz, so its
    // reference is half the (unit) measured field: the objective then also pulls on the field's
    // magnitude, which weights the magnetometer's gradient against gravity's. Kept as
    // published: with the "corrected" full-size reference the heading error on BROAD changes
    // by up to 0.6° (trial 11) and the published figures are no longer reproduced.
    const Vec3d h = rotate(q, m);
    const double bx = 0.5 * std::sqrt(h[0] * h[0] + h[1] * h[1]);
    const double bz = 0.5 * h[2];
    const double f1 = 2.0 * (q1 * q3 - q0 * q2) - a[0];
    const double f2 = 2.0 * (q0 * q1 + q2 * q3) - a[1];
    const double f3 = 2.0 * (0.5 - q1 * q1 - q2 * q2) - a[2];
    const double f4 = 2.0 * bx * (0.5 - q2 * q2 - q3 * q3) + 2.0 * bz * (q1 * q3 - q0 * q2) - m[0];
    const double f5 = 2.0 * bx * (q1 * q2 - q0 * q3) + 2.0 * bz * (q0 * q1 + q2 * q3) - m[1];
    const double f6 = 2.0 * bx * (q0 * q2 + q1 * q3) + 2.0 * bz * (0.5 - q1 * q1 - q2 * q2) - m[2];
    Quaternion g{
        -2.0 * q2 * f1 + 2.0 * q1 * f2 - 2.0 * bz * q2 * f4 + (-2.0 * bx * q3 + 2.0 * bz * q1) * f5 +
            2.0 * bx * q2 * f6,
        2.0 * q3 * f1 + 2.0 * q0 * f2 - 4.0 * q1 * f3 + 2.0 * bz * q3 * f4 +
            (2.0 * bx * q2 + 2.0 * bz * q0) * f5 + (2.0 * bx * q3 - 4.0 * bz * q1) * f6,
        -2.0 * q0 * f1 + 2.0 * q3 * f2 - 4.0 * q2 * f3 + (-4.0 * bx * q2 - 2.0 * bz * q0) * f4 +
            (2.0 * bx * q1 + 2.0 * bz * q3) * f5 + (2.0 * bx * q0 - 4.0 * bz * q2) * f6,
        2.0 * q1 * f1 + 2.0 * q2 * f2 + (-4.0 * bx * q3 + 2.0 * bz * q1) * f4 +
            (-2.0 * bx * q0 + 2.0 * bz * q2) * f5 + 2.0 * bx * q1 * f6};
    const double n = g.norm();
    if (n > 0.0) step = {params_.beta * g.w / n, params_.beta * g.x / n, params_.beta * g.y / n,
                         params_.beta * g.z / n};
  }
  eulerStep(&q, gyr_rps, ts_s_, step);
}

Mahony::Mahony(const MahonyParams& params, double ts_s) : params_(params), ts_s_(ts_s) {
  assert(params.isValid(nullptr) && ts_s > 0.0);
}

void Mahony::integrate(Vec3d rate_rps) { eulerStep(&state_.q, rate_rps, ts_s_, {0, 0, 0, 0}); }

void Mahony::update(const Vec3d& gyr_rps, const Vec3d& acc_mps2) {
  Vec3d a = acc_mps2;
  Vec3d rate = gyr_rps;
  if (unit(&a)) {
    // Predicted gravity direction in sensor coordinates: R(q)ᵀ·z.
    const Vec3d v = rotate(state_.q.conjugate(), {0.0, 0.0, 1.0});
    const Vec3d e = cross(a, v);
    for (int i = 0; i < 3; ++i) {
      if (params_.ki > 0.0) {
        state_.integral[i] += params_.ki * e[i] * ts_s_;
        rate[i] += state_.integral[i];
      } else {
        state_.integral[i] = 0.0;
      }
      rate[i] += params_.kp * e[i];
    }
  }
  integrate(rate);
}

void Mahony::update(const Vec3d& gyr_rps, const Vec3d& acc_mps2, const Vec3d& mag) {
  Vec3d m = mag;
  if (!unit(&m)) {
    update(gyr_rps, acc_mps2);
    return;
  }
  Vec3d a = acc_mps2;
  Vec3d rate = gyr_rps;
  if (unit(&a)) {
    const Quaternion qc = state_.q.conjugate();
    const Vec3d h = rotate(state_.q, m);
    const Vec3d b = {std::sqrt(h[0] * h[0] + h[1] * h[1]), 0.0, h[2]};
    const Vec3d v = rotate(qc, {0.0, 0.0, 1.0});
    const Vec3d w = rotate(qc, b);
    const Vec3d ea = cross(a, v);
    const Vec3d em = cross(m, w);
    for (int i = 0; i < 3; ++i) {
      const double e = ea[i] + em[i];
      if (params_.ki > 0.0) {
        state_.integral[i] += params_.ki * e * ts_s_;
        rate[i] += state_.integral[i];
      } else {
        state_.integral[i] = 0.0;
      }
      rate[i] += params_.kp * e;
    }
  }
  integrate(rate);
}

Quaternion orientationFromAccMag(const Vec3d& acc_mps2, const Vec3d& mag) {
  Vec3d z = acc_mps2;
  Vec3d y = cross(acc_mps2, mag);  // up × field = west
  if (!unit(&z) || !unit(&y)) return Quaternion::identity();
  const Vec3d x = cross(y, z);
  Mat3 c;
  c << x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2];
  return fromEigen(attitude::quaternionFromMatrix(c));
}

Quaternion orientationFromAcc(const Vec3d& acc_mps2) {
  Vec3d a = acc_mps2;
  if (!unit(&a)) return Quaternion::identity();
  // The shortest rotation taking the sensor's measured "up" a onto the earth's z.
  const double qw = std::sqrt((a[2] + 1.0) / 2.0);
  if (qw > 1e-6) return normalized({qw, 0.5 * a[1] / qw, -0.5 * a[0] / qw, 0.0});
  return {0.0, 1.0, 0.0, 0.0};
}

}  // namespace geste::fusion
