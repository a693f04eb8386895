#include "core/model/sensor_model.h"

#include <Eigen/LU>
#include <cmath>
#include <string>

namespace geste {

bool DiagonalModel::isValid(std::string* why) const {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(O[k]) || !std::isfinite(S[k])) {
      if (why) *why = "O and S must be finite numbers";
      return false;
    }
    if (O[k] == 0.0 || S[k] == 0.0) {
      if (why) *why = "O and S must be non-zero (axis " + std::string(1, "xyz"[k]) + ")";
      return false;
    }
  }
  return true;
}

bool LinearModel::isValid(std::string* why) const {
  if (!K.allFinite() || !b.allFinite()) {
    if (why) *why = "K and b must hold finite numbers";
    return false;
  }
  // Relative determinant: a K whose rows are nearly dependent cannot be inverted with any
  // useful precision, so it is refused rather than producing wild voltages.
  const double scale = K.rowwise().norm().prod();
  if (scale == 0.0 || std::abs(K.determinant()) <= 1e-12 * scale) {
    if (why) *why = "K must be invertible";
    return false;
  }
  return true;
}

bool LinearModel::isDiagonal() const {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (r != c && K(r, c) != 0.0) return false;
    }
  }
  return true;
}

Vec3 LinearModel::voltsFromPhysical(const Vec3& physical, double vcc_V) const {
  return vcc_V * (K.partialPivLu().solve(physical) + b);
}

LinearModel toLinear(const DiagonalModel& diagonal) {
  LinearModel linear;
  linear.K = diagonal.S.asDiagonal();
  linear.b = diagonal.O.cwiseInverse();
  return linear;
}

Result<DiagonalModel> toDiagonal(const LinearModel& linear) {
  if (!linear.isDiagonal()) {
    return Error::processing(
        "the calibration has cross-axis terms (K is not diagonal): it has no Eq. 3 O/S form");
  }
  if ((linear.b.array() == 0.0).any()) {
    return Error::processing("the calibration's b has a zero entry: O = 1/b is not finite");
  }
  DiagonalModel diagonal;
  diagonal.S = linear.K.diagonal();
  diagonal.O = linear.b.cwiseInverse();
  return diagonal;
}

}  // namespace geste
