#pragma once
// The unit quaternion of the fusion filters: a plain (w, x, y, z) of doubles, so the inner loops
// (millions of samples a second) stay free of any library's expression machinery.
//
// Conventions, as everywhere in Geste (docs/method.md): Hamilton's product, the quaternion maps
// sensor → earth, v_earth = q · v_sensor · q*, the earth frame is NWU (x magnetic north, y west,
// z up). attitude::Quat (Eigen) is the same rotation with the same component meanings;
// toEigen / fromEigen convert.

#include <array>
#include <cmath>

#include <Eigen/Geometry>

namespace geste::fusion {

using Vec3d = std::array<double, 3>;

struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  static constexpr Quaternion identity() { return {1.0, 0.0, 0.0, 0.0}; }
  constexpr Quaternion conjugate() const { return {w, -x, -y, -z}; }
  double norm() const { return std::sqrt(w * w + x * x + y * y + z * z); }
};

// a ⊗ b (Hamilton): rotating by b, then by a.
constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Divides by the norm; the zero quaternion is left as it is (callers never produce one from
// unit inputs, and a NaN would poison every later sample).
inline void normalize(Quaternion* q) {
  const double n = q->norm();
  if (n > 0.0) {
    const double inv = 1.0 / n;
    q->w *= inv;
    q->x *= inv;
    q->y *= inv;
    q->z *= inv;
  }
}

inline Quaternion normalized(Quaternion q) {
  normalize(&q);
  return q;
}

// q · v · q* without building the products (the rotation matrix of q times v).
constexpr Vec3d rotate(const Quaternion& q, const Vec3d& v) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {(1 - 2 * y * y - 2 * z * z) * v[0] + 2 * (x * y - w * z) * v[1] +
              2 * (w * y + x * z) * v[2],
          2 * (w * z + x * y) * v[0] + (1 - 2 * x * x - 2 * z * z) * v[1] +
              2 * (y * z - w * x) * v[2],
          2 * (x * z - w * y) * v[0] + 2 * (w * x + y * z) * v[1] +
              (1 - 2 * x * x - 2 * y * y) * v[2]};
}

// Rotation by angle_rad about a unit axis.
inline Quaternion fromAxisAngle(const Vec3d& unit_axis, double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return {std::cos(0.5 * angle_rad), s * unit_axis[0], s * unit_axis[1], s * unit_axis[2]};
}

// Rotation about the earth's vertical (z) by angle_rad, applied on the earth side: Rz(a) ⊗ q.
inline Quaternion rotateHeading(const Quaternion& q, double angle_rad) {
  const double c = std::cos(0.5 * angle_rad);
  const double s = std::sin(0.5 * angle_rad);
  return {c * q.w - s * q.z, c * q.x - s * q.y, c * q.y + s * q.x, c * q.z + s * q.w};
}

// The rotation vector's exponential: exp(½ · ω·dt) for a body rate ω [rad/s] held for dt [s].
// Exact for a constant rate (the strapdown integration step); the identity below the
// smallest representable rate.
inline Quaternion fromRotationVector(const Vec3d& rate_rps, double dt_s) {
  const double n = std::sqrt(rate_rps[0] * rate_rps[0] + rate_rps[1] * rate_rps[1] +
                             rate_rps[2] * rate_rps[2]);
  if (!(n > 0.0)) return Quaternion::identity();
  const double half = 0.5 * n * dt_s;
  const double s = std::sin(half) / n;
  return {std::cos(half), s * rate_rps[0], s * rate_rps[1], s * rate_rps[2]};
}

// Same sign as `reference` (q and −q are one rotation): for averaging and for continuity.
inline Quaternion alignedWith(const Quaternion& q, const Quaternion& reference) {
  const double dot = q.w * reference.w + q.x * reference.x + q.y * reference.y + q.z * reference.z;
  return dot < 0.0 ? Quaternion{-q.w, -q.x, -q.y, -q.z} : q;
}

// w ≥ 0, the form every Geste output uses.
inline Quaternion positiveW(const Quaternion& q) {
  return q.w < 0.0 ? Quaternion{-q.w, -q.x, -q.y, -q.z} : q;
}

// Earth frames. Geste's is NWU (x north, y west, z up); the BROAD benchmark's is ENU with y
// magnetic north. The same physical vector has v_enu = Rz(+90°) · v_nwu (north (1,0,0) in NWU
// is (0,1,0) in ENU), so a sensor → NWU quaternion becomes sensor → ENU by Rz(+90°) ⊗ q.
inline Quaternion nwuToEnu(const Quaternion& q_nwu) { return rotateHeading(q_nwu, 0.5 * M_PI); }
inline Quaternion enuToNwu(const Quaternion& q_enu) { return rotateHeading(q_enu, -0.5 * M_PI); }

inline Eigen::Quaterniond toEigen(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
inline Quaternion fromEigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

inline double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace geste::fusion
