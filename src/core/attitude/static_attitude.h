#pragma once
// Static mode (inclinometer, docs/method.md §5): the sensor → earth rotation from one
// accelerometer sample Gc (only gravity acting) and one magnetometer sample Hc.
//
// Three constructions, selectable:
// - kRawReport: the report's M = Mt · Mc⁻¹ with Mc = [Gc Hc Gc×Hc], Mt = [Gt Ht Gt×Ht].
//   Exact when |Gc| = |Gt|, |Hc| = |Ht| and the dip matches; otherwise M is NOT orthogonal
//   (it also absorbs the norm and dip errors as scale and shear). Kept for comparison only.
// - kTriad: a proper rotation that matches the measured gravity direction exactly and uses the
//   field only for the heading about it. Fast and robust; the default.
// - kWahba: the weighted least-squares optimum of Wahba's problem, min Σ wᵢ |r̂ᵢ − C b̂ᵢ|² with
//   wᵢ = 1/σᵢ², solved for two vectors in closed form (exactly the SVD optimum of Markley's
//   method, without an SVD per sample); wahbaSvd() is the general N-vector SVD solution.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/attitude/references.h"
#include "core/common/math_types.h"
#include "core/common/result.h"

namespace geste::attitude {

enum class StaticMethod : std::uint8_t { kRawReport, kTriad, kWahba };

// "raw" | "triad" | "wahba".
std::string_view staticMethodName(StaticMethod method);
// The inverse of staticMethodName; a usage Error naming the choices otherwise.
Result<StaticMethod> parseStaticMethod(std::string_view name);

// Why a (G, H) pair gives no attitude; kOk when it does.
enum class PairStatus : std::uint8_t {
  kOk,
  kGravityUnusable,  // |G| ≤ 1e-6 |Gt| or not finite
  kFieldUnusable,    // |H| ≤ 1e-6 |Ht| or not finite
  kParallel,         // sin(angle(G, H)) < kMinPairSine: the heading is undefined
};
// A sentence for an Error or a log line.
std::string_view describePairStatus(PairStatus status);

// Below this sine of the angle between G and H the pair is refused as parallel. It is only the
// numerical limit; physically implausible dips are flagged far earlier by the confidence check.
inline constexpr double kMinPairSine = 1e-6;

// Angular noise of each measured direction [rad]; Wahba's weights are 1/σ². The defaults are
// the report's static noise (docs/method.md §1): 0.7 mV on the accelerometer at Vcc/S ≈ 5/140 V per
// m/s² is σ_G ≈ 0.0196 m/s², i.e. 0.0196 / 9.81 ≈ 2.0e-3 rad; 1 mV on the magnetometer at
// Vcc/S ≈ 5/6.1 V per field unit is σ_H ≈ 1.2e-3, i.e. 1.2e-3 rad for |H| = 1.
struct ObservationNoise {
  double gravity_sigma_rad = 2.0e-3;  // σ of the measured gravity direction [rad]
  double field_sigma_rad = 1.2e-3;    // σ of the measured field direction [rad]
  bool isValid(std::string* why) const;  // both finite and > 0
};

// Per-sample solver with everything that depends only on the references precomputed, so a
// batch pays for the reference triad once. Copyable, immutable, allocation-free solve().
class StaticSolver {
 public:
  static Result<StaticSolver> create(const AttitudeReferences& references, StaticMethod method,
                                     const ObservationNoise& noise = {});

  // The sensor → earth matrix for one sample (acc [m/s²], field [field unit], sensor frame).
  // *sensor_to_earth is written only when the status is kOk.
  PairStatus solve(const Vec3& acc_sensor_mps2, const Vec3& field_sensor_unit,
                   Mat3* sensor_to_earth) const;

  StaticMethod method() const { return method_; }

 private:
  StaticSolver() = default;
  PairStatus check(const Vec3& g, const Vec3& h, Vec3* g_cross_h) const;

  StaticMethod method_ = StaticMethod::kTriad;
  Mat3 earth_triad_ = Mat3::Identity();  // columns r̂_G, n̂ = r̂_G×r̂_H/|..|, r̂_G×n̂
  Mat3 raw_mt_ = Mat3::Identity();       // the report's Mt = [Gt Ht Gt×Ht]
  double field_ref_r1_ = 1.0;            // r̂_H in the earth triad's plane: r̂_H·r̂1, r̂_H·r̂3
  double field_ref_r3_ = 0.0;
  double weight_gravity_ = 0.5;          // Wahba weights, normalised to sum 1
  double weight_field_ = 0.5;
  double min_gravity_norm_ = 0.0;        // below: "zero" [m/s²]
  double min_field_norm_ = 0.0;          // [field unit]
};

// One-shot forms of the three constructions; an Error says why a pair is unusable.
Result<Mat3> reportRawMatrix(const Vec3& acc_sensor_mps2, const Vec3& field_sensor_unit,
                             const AttitudeReferences& references);
Result<Mat3> triadAttitude(const Vec3& acc_sensor_mps2, const Vec3& field_sensor_unit,
                           const AttitudeReferences& references);
Result<Mat3> wahbaAttitude(const Vec3& acc_sensor_mps2, const Vec3& field_sensor_unit,
                           const AttitudeReferences& references,
                           const ObservationNoise& noise = {});

// M for a static interval, from its mean acceleration and mean field (sensor frame): the
// starting attitude of the dynamic mode.
Result<Mat3> staticAttitude(const Vec3& acc_mean_sensor_mps2, const Vec3& field_mean_sensor_unit,
                            const AttitudeReferences& references, StaticMethod method,
                            const ObservationNoise& noise = {});

// One direction seen in both frames, with its Wahba weight (1/σ² [rad⁻²], any common scale).
// The vectors need not be unit: they are normalised.
struct WahbaObservation {
  Vec3 sensor;
  Vec3 earth;
  double weight = 1.0;
};

// Markley's SVD solution of Wahba's problem for any number of observations:
// B = Σ wᵢ r̂ᵢ b̂ᵢᵀ = U S Vᵀ, C = U diag(1, 1, det U · det V) Vᵀ. Refuses zero or non-finite
// vectors, non-positive weights, and sets that do not fix the attitude (all parallel).
Result<Mat3> wahbaSvd(std::span<const WahbaObservation> observations);

}  // namespace geste::attitude
