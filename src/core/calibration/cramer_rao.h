#pragma once
// The Cramér-Rao bound of a norm calibration: the smallest covariance any unbiased estimator of
// the parameters can reach for a given set of true ratio points and a given noise.
//
// Model: r_i = r°_i + ε_i, ε_i ~ N(0, σ² I) independent per channel and sample (σ in V/Vcc),
// where the true points r°_i lie on the surface g(r°, θ) = |K (r° − b)| − R = 0 and their
// directions are unknown nuisance parameters. To first order in σ (Kanatani's KCR bound for
// geometric fitting, the errors-in-variables form of Cramér-Rao), eliminating the nuisance
// directions leaves the Fisher information
//     I(θ) = Σ_i ∇_θ g_i ∇_θ g_iᵀ / (σ² |∇_r g_i|²)
// evaluated at the true θ and the true points; the bound is I⁻¹. It is the information of the
// normalised residual robust_fit.h minimises, which is why that fit can reach it.

#include <optional>
#include <span>

#include <Eigen/Core>

#include "core/calibration/robust_fit.h"

namespace geste::calib {

// Fisher information of θ (robust_fit.h's parameter order for `form`) from the true points.
Eigen::MatrixXd fisherInformation(std::span<const Vec3> true_ratios, const LinearModel& truth,
                                  ModelForm form, double sigma_ratio);

// I⁻¹, or nullopt when I is singular (the points do not determine θ).
std::optional<Eigen::MatrixXd> cramerRaoBound(std::span<const Vec3> true_ratios,
                                              const LinearModel& truth, ModelForm form,
                                              double sigma_ratio);

// Standard deviation of a ratio channel r = V/Vcc when both V and Vcc are read by the same ADC:
// V carries white noise σ_V and both carry rounding to the code (uniform, lsb/√12); the supply's
// own noise cancels (the sensor is ratiometric) [V/Vcc].
double ratioNoiseSigma(double channel_noise_V, double lsb_V, double vcc_V, double ratio);

// σ of the Eq. 3 parameters from a covariance of (b, S) (axis-aligned order): σ_O = σ_b / b²
// (O = 1/b, first order), σ_S from the diagonal.
struct Eq3Sigma {
  Vec3 O = Vec3::Zero();
  Vec3 S = Vec3::Zero();
};
Eq3Sigma eq3Sigma(const Eigen::MatrixXd& covariance, const Vec3& b);

}  // namespace geste::calib
