#include "core/attitude/rotation.h"

#include <cmath>

namespace geste::attitude {

void sinCosDeg(double angle_deg, double* sin_out, double* cos_out) {
  int quadrant = 0;
  // remquo is exact: r = angle − 90·n with |r| ≤ 45, and n's low bits give the quadrant.
  const double r = std::remquo(angle_deg, 90.0, &quadrant) * kRadPerDeg;
  const double s = std::sin(r);
  const double c = std::cos(r);
  double so = 0.0;
  double co = 0.0;
  switch (static_cast<unsigned>(quadrant) & 3u) {
    case 0: so = s;  co = c;  break;
    case 1: so = c;  co = -s; break;
    case 2: so = -s; co = -c; break;
    default: so = -c; co = s; break;
  }
  // + 0.0 turns −0 into +0, so that atan2 downstream never sees a signed zero it did not earn.
  *sin_out = so + 0.0;
  *cos_out = co + 0.0;
}

double wrapDeg180(double angle_deg) {
  const double r = std::remainder(angle_deg, 360.0);  // exact, in [−180, 180]
  return r <= -180.0 ? r + 360.0 : r;
}

namespace {
// Degrees of an atan2 result: atan2 is in [−π, π] (−π only for a −0 argument) and π·kDegPerRad
// rounds to exactly 180, so only −180 needs folding; cheaper than the general wrapDeg180.
double atan2Deg(double y, double x) {
  const double d = std::atan2(y, x) * kDegPerRad;
  return d <= -180.0 ? d + 360.0 : d;
}
}  // namespace

Mat3 rotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}

Mat3 rotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}

Mat3 rotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

Mat3 matrixFromEuler(const EulerZyxDeg& e) {
  double sr, cr, sp, cp, sy, cy;
  sinCosDeg(e.roll_deg, &sr, &cr);
  sinCosDeg(e.pitch_deg, &sp, &cp);
  sinCosDeg(e.yaw_deg, &sy, &cy);
  // Rz(yaw) · Ry(pitch) · Rx(roll), multiplied out.
  Mat3 m;
  m << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp,     cp * sr,                cp * cr;
  return m;
}

EulerZyxDeg eulerFromMatrix(const Mat3& c) {
  EulerZyxDeg e;
  // cos(pitch) from the last row rather than asin(−C20): asin loses half the digits near ±90°.
  // sqrt rather than hypot: the entries of a rotation are ≤ 1, nothing can overflow, and hypot's
  // care costs more than the rest of the function.
  const double cos_pitch = std::sqrt(c(2, 1) * c(2, 1) + c(2, 2) * c(2, 2));
  if (cos_pitch <= kGimbalLockCosine) {
    // Only yaw ∓ roll is defined; with roll = 0 both signs of pitch give
    // C01 = −sin(yaw), C11 = cos(yaw).
    e.roll_deg = 0.0;
    e.pitch_deg = c(2, 0) < 0.0 ? 90.0 : -90.0;
    e.yaw_deg = atan2Deg(-c(0, 1), c(1, 1));
    return e;
  }
  e.roll_deg = atan2Deg(c(2, 1), c(2, 2));
  e.pitch_deg = atan2Deg(-c(2, 0), cos_pitch);
  // Yaw from the entries that stay O(1) near the gimbal lock, *given* the roll just found
  // (Day, "Extracting Euler angles from a rotation matrix"): the triple then reproduces the
  // matrix even where roll itself is ill-conditioned. atan2(C10, C00) was rejected: both
  // entries vanish with cos(pitch). sin and cos of the roll are the normalised last-row
  // entries, which is what atan2 took them for.
  const double sr = c(2, 1) / cos_pitch, cr = c(2, 2) / cos_pitch;
  e.yaw_deg = atan2Deg(sr * c(0, 2) - cr * c(0, 1), cr * c(1, 1) - sr * c(1, 2));
  return e;
}

Quat quaternionFromMatrix(const Mat3& m) {
  Quat q(m);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Mat3 matrixFromQuaternion(const Quat& q) { return q.normalized().toRotationMatrix(); }

Quat quaternionFromEuler(const EulerZyxDeg& e) {
  double sr, cr, sp, cp, sy, cy;
  sinCosDeg(0.5 * e.roll_deg, &sr, &cr);
  sinCosDeg(0.5 * e.pitch_deg, &sp, &cp);
  sinCosDeg(0.5 * e.yaw_deg, &sy, &cy);
  // q = qz(yaw) ⊗ qy(pitch) ⊗ qx(roll), multiplied out.
  Quat q(cy * cp * cr + sy * sp * sr,
         cy * cp * sr - sy * sp * cr,
         cy * sp * cr + sy * cp * sr,
         sy * cp * cr - cy * sp * sr);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

EulerZyxDeg eulerFromQuaternion(const Quat& q) { return eulerFromMatrix(matrixFromQuaternion(q)); }

Vec3 rotationVector(const Mat3& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

}  // namespace geste::attitude
