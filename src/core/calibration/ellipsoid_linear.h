#pragma once
// Linear least-squares ellipsoid fits: the starting point of the Ceres refinements, and the
// report's multiple regression itself (Eq. 6–7). The ratios r lie on
//     axis-aligned:  Σ_k S_k² (r_k − b_k)² = R²        (b = 1/O)
//     general:       (r − b)ᵀ M (r − b) = R²,  M = KᵀK  (K symmetric positive definite)
// which is linear in the coefficients of the expanded quadric. The coefficients are the
// eigenvector of the smallest eigenvalue of DᵀD (total least squares of the algebraic
// residual), computed on ratios centred and scaled to unit spread so that the quadratic and
// linear columns of D have comparable sizes (raw ratios ~0.5 ± 0.07 make DᵀD singular to
// 1e-12). Fixing one coefficient to 1 instead (the textbook "= 1" form) was rejected: it breaks
// when that coefficient's true value is small relative to the others and biases the fit.

#include <cstdint>
#include <span>

#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/model/sensor_model.h"

namespace geste::calib {

// `use`: one flag per sample (non-zero = use it); empty = every sample.
using SampleMask = std::span<const std::uint8_t>;

// Axis-aligned fit: a diagonal LinearModel (K = diag(S), b). Errors (kProcessing) when fewer
// than 10 samples are used or the samples do not lie on an ellipsoid (a coefficient of the
// wrong sign: the sensor was not turned enough).
Result<LinearModel> fitAxisAlignedLinear(std::span<const Vec3> ratios, SampleMask use,
                                         double reference_norm);

// General fit: K is the symmetric positive square root of M (the rotation that no norm fit can
// observe is fixed by symmetry, docs/calibration.md).
Result<LinearModel> fitGeneralLinear(std::span<const Vec3> ratios, SampleMask use,
                                     double reference_norm);

// The symmetric positive definite square root of a symmetric positive definite matrix
// (eigen-decomposition); nullopt when M is not positive definite.
std::optional<Mat3> symmetricSqrt(const Mat3& m);

}  // namespace geste::calib
