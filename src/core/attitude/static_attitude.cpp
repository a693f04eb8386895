#include "core/attitude/static_attitude.h"

#include <Eigen/LU>  // 3×3 inverse and determinant
#include <Eigen/SVD>
#include <cmath>

namespace geste::attitude {

std::string_view staticMethodName(StaticMethod method) {
  switch (method) {
    case StaticMethod::kRawReport: return "raw";
    case StaticMethod::kTriad: return "triad";
    case StaticMethod::kWahba: return "wahba";
  }
  return "?";
}

Result<StaticMethod> parseStaticMethod(std::string_view name) {
  for (StaticMethod m : {StaticMethod::kRawReport, StaticMethod::kTriad, StaticMethod::kWahba}) {
    if (name == staticMethodName(m)) return m;
  }
  return Error::usage("unknown attitude method '" + std::string(name) +
                      "'; expected triad, wahba or raw");
}

std::string_view describePairStatus(PairStatus status) {
  switch (status) {
    case PairStatus::kOk: return "ok";
    case PairStatus::kGravityUnusable:
      return "the acceleration is zero or not finite: there is no gravity direction";
    case PairStatus::kFieldUnusable:
      return "the magnetic field is zero or not finite: there is no heading";
    case PairStatus::kParallel:
      return "gravity and field are parallel: the heading about them is undefined";
  }
  return "?";
}

bool ObservationNoise::isValid(std::string* why) const {
  if (std::isfinite(gravity_sigma_rad) && gravity_sigma_rad > 0.0 &&
      std::isfinite(field_sigma_rad) && field_sigma_rad > 0.0) {
    return true;
  }
  if (why) *why = "the gravity and field direction noise (sigma) must be finite and > 0 rad";
  return false;
}

namespace {

Mat3 triadFrame(const Vec3& first_unit, const Vec3& normal_unit) {
  Mat3 t;
  t.col(0) = first_unit;
  t.col(1) = normal_unit;
  t.col(2) = first_unit.cross(normal_unit);
  return t;
}

}  // namespace

Result<StaticSolver> StaticSolver::create(const AttitudeReferences& references,
                                          StaticMethod method, const ObservationNoise& noise) {
  std::string why;
  if (!references.isValid(&why)) return Error::input(why);
  if (!noise.isValid(&why)) return Error::input(why);
  StaticSolver s;
  s.method_ = method;
  const Vec3& gt = references.gravity_earth_mps2;
  const Vec3& ht = references.field_earth_unit;
  const Vec3 gt_unit = gt.normalized();
  s.earth_triad_ = triadFrame(gt_unit, gt.cross(ht).normalized());
  const Vec3 ht_unit = ht.normalized();
  s.field_ref_r1_ = ht_unit.dot(s.earth_triad_.col(0));
  s.field_ref_r3_ = ht_unit.dot(s.earth_triad_.col(2));
  s.raw_mt_.col(0) = gt;
  s.raw_mt_.col(1) = ht;
  s.raw_mt_.col(2) = gt.cross(ht);
  const double wg = 1.0 / (noise.gravity_sigma_rad * noise.gravity_sigma_rad);
  const double wh = 1.0 / (noise.field_sigma_rad * noise.field_sigma_rad);
  s.weight_gravity_ = wg / (wg + wh);
  s.weight_field_ = wh / (wg + wh);
  s.min_gravity_norm_ = 1e-6 * gt.norm();
  s.min_field_norm_ = 1e-6 * ht.norm();
  return s;
}

PairStatus StaticSolver::check(const Vec3& g, const Vec3& h, Vec3* g_cross_h) const {
  const double ng = g.norm();
  const double nh = h.norm();
  // Written as !(x > limit) so that NaN is refused too.
  if (!(ng > min_gravity_norm_) || !std::isfinite(ng)) return PairStatus::kGravityUnusable;
  if (!(nh > min_field_norm_) || !std::isfinite(nh)) return PairStatus::kFieldUnusable;
  *g_cross_h = g.cross(h);
  if (!(g_cross_h->norm() >= kMinPairSine * ng * nh)) return PairStatus::kParallel;
  return PairStatus::kOk;
}

PairStatus StaticSolver::solve(const Vec3& g, const Vec3& h, Mat3* sensor_to_earth) const {
  Vec3 g_cross_h;
  const PairStatus status = check(g, h, &g_cross_h);
  if (status != PairStatus::kOk) return status;

  if (method_ == StaticMethod::kRawReport) {
    Mat3 mc;
    mc.col(0) = g;
    mc.col(1) = h;
    mc.col(2) = g_cross_h;
    *sensor_to_earth = raw_mt_ * mc.inverse();
    return PairStatus::kOk;
  }

  // TRIAD trusts gravity first: C maps the measured gravity direction exactly onto Gt and uses
  // the field only for the rotation about the vertical. Not because the accelerometer is less
  // noisy (at the report's noise the field direction is the more precise, 1.2e-3 vs 2e-3 rad) but
  // because its errors are the benign ones: at rest gravity is the same everywhere up to a known
  // constant, while the field is bent by nearby metal (up to 2× near a weight bench, §4),
  // soft iron and a wrong site inclination. Field-first would let any of these tilt roll and
  // pitch, which are what an inclinometer is read for; gravity-first confines them to yaw.
  const Mat3 sensor_triad = triadFrame(g.normalized(), g_cross_h.normalized());
  if (method_ == StaticMethod::kTriad) {
    *sensor_to_earth = earth_triad_ * sensor_triad.transpose();
    return PairStatus::kOk;
  }

  // Wahba, two vectors, closed form. The optimum maps the measured normal n̂_b = Ĝ×Ĥ/|..| onto
  // the reference normal n̂_r (B = Σ wᵢ r̂ᵢ b̂ᵢᵀ has n̂_b and n̂_r as its zero singular pair and its
  // in-plane part has positive determinant, so the det-corrected SVD solution does), hence it is
  // the TRIAD solution followed by the in-plane rotation R(φ) about n̂_r that maximises
  //   w_G r̂_G·R(φ)r̂_G + w_H r̂_H·R(φ)b̂_H'  =  A cos φ + B sin φ,   b̂_H' = C_triad Ĥ,
  // i.e. cos φ = A/√(A²+B²), sin φ = B/√(A²+B²): no iteration, no SVD, no trigonometry. This
  // was preferred to Davenport's q-method / ESOQ / FOAM, which solve the general N-vector
  // problem by an eigenvalue or characteristic-polynomial iteration; for N = 2 they reach this
  // same optimum (the tests check it against a long-double SVD and an independent q-method).
  //
  // Everything is done in the in-plane bases (r̂1 = r̂_G, r̂3 = r̂_G × n̂_r) and (b̂1, b̂3):
  // b̂_H' = β1 r̂1 + β3 r̂3 with βk = b̂k·Ĥ, r̂_H = ρ1 r̂1 + ρ3 r̂3, and n̂×r̂1 = −r̂3, n̂×r̂3 = r̂1, so
  //   A = w_G + w_H (ρ1 β1 + ρ3 β3),   B = w_H (ρ1 β3 − ρ3 β1),
  // and R(φ) turns the earth triad into [c r̂1 − s r̂3, n̂_r, s r̂1 + c r̂3].
  const double inv_h = 1.0 / h.norm();
  const double beta1 = sensor_triad.col(0).dot(h) * inv_h;
  const double beta3 = sensor_triad.col(2).dot(h) * inv_h;
  const double a =
      weight_gravity_ + weight_field_ * (field_ref_r1_ * beta1 + field_ref_r3_ * beta3);
  const double b = weight_field_ * (field_ref_r1_ * beta3 - field_ref_r3_ * beta1);
  // |a|, |b| ≤ 1 (normalised weights): sqrt cannot overflow. len > 0 because both planes have
  // the same orientation (b̂_H' is never opposite r̂_H).
  const double len = std::sqrt(a * a + b * b);
  const double c = a / len;
  const double s = b / len;
  Mat3 turned;
  turned.col(0) = c * earth_triad_.col(0) - s * earth_triad_.col(2);
  turned.col(1) = earth_triad_.col(1);
  turned.col(2) = s * earth_triad_.col(0) + c * earth_triad_.col(2);
  *sensor_to_earth = turned * sensor_triad.transpose();
  return PairStatus::kOk;
}

namespace {

Result<Mat3> solveOnce(const Vec3& g, const Vec3& h, const AttitudeReferences& references,
                       StaticMethod method, const ObservationNoise& noise) {
  auto solver = StaticSolver::create(references, method, noise);
  if (!solver.ok()) return solver.error();
  Mat3 c;
  const PairStatus status = solver->solve(g, h, &c);
  if (status != PairStatus::kOk) return Error::processing(std::string(describePairStatus(status)));
  return c;
}

}  // namespace

Result<Mat3> reportRawMatrix(const Vec3& g, const Vec3& h, const AttitudeReferences& references) {
  return solveOnce(g, h, references, StaticMethod::kRawReport, {});
}

Result<Mat3> triadAttitude(const Vec3& g, const Vec3& h, const AttitudeReferences& references) {
  return solveOnce(g, h, references, StaticMethod::kTriad, {});
}

Result<Mat3> wahbaAttitude(const Vec3& g, const Vec3& h, const AttitudeReferences& references,
                           const ObservationNoise& noise) {
  return solveOnce(g, h, references, StaticMethod::kWahba, noise);
}

Result<Mat3> staticAttitude(const Vec3& g, const Vec3& h, const AttitudeReferences& references,
                            StaticMethod method, const ObservationNoise& noise) {
  return solveOnce(g, h, references, method, noise);
}

Result<Mat3> wahbaSvd(std::span<const WahbaObservation> observations) {
  Mat3 b = Mat3::Zero();
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const WahbaObservation& o = observations[i];
    const double ns = o.sensor.norm();
    const double ne = o.earth.norm();
    if (!std::isfinite(ns) || !std::isfinite(ne) || !(ns > 0.0) || !(ne > 0.0)) {
      return Error::processing("Wahba observation " + std::to_string(i + 1) +
                               ": a vector is zero or not finite");
    }
    if (!std::isfinite(o.weight) || !(o.weight > 0.0)) {
      return Error::processing("Wahba observation " + std::to_string(i + 1) +
                               ": the weight must be finite and > 0");
    }
    b += o.weight * (o.earth / ne) * (o.sensor / ns).transpose();
  }
  const Eigen::JacobiSVD<Mat3> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3& u = svd.matrixU();
  const Mat3& v = svd.matrixV();
  const double d = u.determinant() * v.determinant() < 0.0 ? -1.0 : 1.0;
  const Vec3 s = svd.singularValues();
  // Markley: the optimum is unique iff s2 + d·s3 > 0; with fewer than two independent
  // directions it is not (a rotation about the common direction is free).
  if (!(s(1) + d * s(2) > 1e-12 * s(0))) {
    return Error::processing(
        "the observations do not fix the attitude: fewer than two independent directions");
  }
  return Mat3(u * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * v.transpose());
}

}  // namespace geste::attitude
