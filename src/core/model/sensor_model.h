#pragma once
// The sensor's transfer function, voltages <-> physical units.
//
// The report's Eq. 3, per channel k, ratiometric with the supply Vcc:
//     A_k = (V_k - Vcc / O_k) / (Vcc / S_k)
// i.e. Vcc/O_k is the zero-level voltage and Vcc/S_k the volts per unit. Its generalisation,
// the full linear model (scale, cross-axis misalignment, soft iron):
//     A = K * (V / Vcc - b)
// The diagonal case is K = diag(S), b = 1/O, the same numbers as Eq. 3.

#include <optional>

#include "core/common/math_types.h"
#include "core/common/result.h"

namespace geste {

// Eq. 3 parameters for one 3-axis sensor (x, y, z): O and S are dimensionless ratios
// (S in units per ratio of Vcc: m/s² per (V/Vcc) for the accelerometer).
struct DiagonalModel {
  Vec3 O = Vec3::Constant(2.0);    // Vcc / zero-level voltage
  Vec3 S = Vec3::Constant(1.0);    // physical units per (V/Vcc)
  bool isValid(std::string* why) const;  // finite, O != 0, S != 0
};

// A = K (V/Vcc - b): K [physical unit per (V/Vcc)], b [dimensionless, V/Vcc at zero input].
struct LinearModel {
  Mat3 K = Mat3::Identity();
  Vec3 b = Vec3::Zero();

  bool isValid(std::string* why) const;  // finite, K invertible (well conditioned enough)
  bool isDiagonal() const;               // off-diagonal entries exactly zero

  // Physical reading (m/s², or field units) from the channel voltages and the supply [V].
  Vec3 physicalFromVolts(const Vec3& volts, double vcc_V) const {
    return K * (volts / vcc_V - b);
  }
  // The inverse: the voltages a physical input gives at supply vcc_V.
  Vec3 voltsFromPhysical(const Vec3& physical, double vcc_V) const;
};

LinearModel toLinear(const DiagonalModel& diagonal);
// Only a diagonal K has Eq. 3 parameters; otherwise an Error that says so.
Result<DiagonalModel> toDiagonal(const LinearModel& linear);

}  // namespace geste
