#pragma once
// The Ceres refinement of an ellipsoid fit (axis-aligned: the report's Eq. 6–7; symmetric 3×3:
// the full model), with a robust loss, the parameter covariance and the condition number.
//
// The residual of sample i is the first-order geometric distance of r_i to the ellipsoid in
// ratio space (Sampson's approximation):
//     e_i = (|A_i| − R) / |∇_r |A_i||,   A_i = K (r_i − b)
// Why not the algebraic residual |A|² − R² that the linear start minimises: it equals
// (|A| − R)(|A| + R), so a sample outside the ellipsoid weighs more than one inside at the same
// distance, and the fit shrinks towards the far points; its gradient also grows with the
// axis's gain, so a channel with a larger S pulls harder. e_i instead is a distance in the
// units the noise is in (V/Vcc): with the same Gaussian noise on every channel, minimising
// Σ e_i² is the maximum-likelihood fit to first order, and the inverse Gauss-Newton Hessian
// scaled by the residual variance is the parameter covariance that Cramér-Rao predicts
// (cramer_rao.h). The exact orthogonal distance (a root of a sextic per sample) was rejected:
// it differs from e_i by O(noise²/radius), i.e. 1e-7 of the ratio here, for 10× the cost.
// The ceres headers stay in the .cpp (their compile time, and glog's macros).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration_options.h"
#include "core/calibration/ellipsoid_linear.h"

namespace geste::calib {

enum class ModelForm {
  kAxisAligned,  // parameters b_x b_y b_z S_x S_y S_z          (K = diag(S))
  kSymmetric,    // parameters b_x b_y b_z K_xx K_xy K_xz K_yy K_yz K_zz  (K = Kᵀ)
};

// Names of the parameter vector, in the covariance's order: "b_x", ..., "S_x", ... or "K_xy".
std::vector<std::string> parameterNames(ModelForm form);

struct RobustFit {
  LinearModel model;
  ModelForm form = ModelForm::kAxisAligned;
  // Covariance of the parameter vector (parameterNames order), in the parameters' units, with
  // the residual variance estimated from the inliers; empty when the problem is singular.
  Eigen::MatrixXd covariance;
  double residual_sigma_ratio = 0.0;  // σ̂ of e over the inliers [V/Vcc]
  double loss_scale_ratio = 0.0;      // scale of the robust loss in the last pass [V/Vcc]
  // Condition number of the Jacobian at the solution, columns scaled to unit norm: ~1 when
  // every parameter is seen independently, huge when two trade off (half a sphere: b_z vs S_z).
  double condition_number = 0.0;
  std::size_t used = 0;     // samples in the fit
  std::size_t inliers = 0;  // within covariance_inlier_sigmas of the surface
  int iterations = 0;       // Levenberg-Marquardt iterations, all passes
};

// Refines `start` on the used samples; `with_covariance` false skips the covariance and the
// condition number (a selection round needs only the model). `robust_passes`: each pass takes
// the loss's scale from the residuals at its start, so a second pass corrects a start pulled
// by outliers; one pass suffices from a start that is already a robust fit. Errors
// (kProcessing) when too few samples are used or the solver fails (non-finite cost).
Result<RobustFit> refineFit(std::span<const Vec3> ratios, SampleMask use,
                            const LinearModel& start, double reference_norm, ModelForm form,
                            const RobustOptions& options, bool with_covariance = true,
                            int robust_passes = 2);

// e for one sample under `model` (see above) [V/Vcc].
double normalisedResidual(const LinearModel& model, const Vec3& ratio, double reference_norm);

// e and its derivatives for the raw parameter arrays the fit optimises: b (3) and k — S (3) for
// the axis-aligned form, (K_xx, K_xy, K_xz, K_yy, K_yz, K_zz) for the symmetric one. The
// jacobians may be null.
double residualWithJacobian(const double* b, const double* k, ModelForm form, const Vec3& ratio,
                            double reference_norm, double* jacobian_b, double* jacobian_k);

// 1.4826 × the median absolute value of e over the used samples: the robust σ [V/Vcc].
double robustResidualSigma(std::span<const Vec3> ratios, SampleMask use,
                           const LinearModel& model, double reference_norm);

}  // namespace geste::calib
