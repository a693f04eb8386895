#include "core/calibration/cramer_rao.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace geste::calib {

namespace {

// ∇_θ g and |∇_r g| at one true point, g = |K (r − b)| − R.
struct Gradients {
  Eigen::VectorXd theta;
  double r_norm = 0.0;
};

Gradients gradients(const Vec3& r, const LinearModel& m, ModelForm form) {
  const Vec3 d = r - m.b;
  const Vec3 a = m.K * d;
  const double n = a.norm();
  const Vec3 grad_r = m.K.transpose() * a / n;
  Gradients g;
  g.r_norm = grad_r.norm();
  if (form == ModelForm::kAxisAligned) {
    g.theta.resize(6);
    for (int k = 0; k < 3; ++k) {
      g.theta[k] = -m.K(k, k) * a[k] / n;  // ∂|A|/∂b_k
      g.theta[3 + k] = a[k] * d[k] / n;     // ∂|A|/∂S_k
    }
    return g;
  }
  g.theta.resize(9);
  g.theta.head<3>() = -grad_r;
  // K = Kᵀ: an off-diagonal parameter sits at (i, j) and (j, i).
  const int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int p = 0; p < 6; ++p) {
    const int i = pairs[p][0], j = pairs[p][1];
    g.theta[3 + p] = (i == j ? a[i] * d[i] : a[i] * d[j] + a[j] * d[i]) / n;
  }
  return g;
}

}  // namespace

Eigen::MatrixXd fisherInformation(std::span<const Vec3> true_ratios, const LinearModel& truth,
                                  ModelForm form, double sigma_ratio) {
  const int np = form == ModelForm::kAxisAligned ? 6 : 9;
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(np, np);
  const double s2 = sigma_ratio * sigma_ratio;
  for (const Vec3& r : true_ratios) {
    const Gradients g = gradients(r, truth, form);
    if (!(g.r_norm > 0.0)) continue;
    info.selfadjointView<Eigen::Lower>().rankUpdate(g.theta, 1.0 / (s2 * g.r_norm * g.r_norm));
  }
  return info.selfadjointView<Eigen::Lower>();
}

std::optional<Eigen::MatrixXd> cramerRaoBound(std::span<const Vec3> true_ratios,
                                              const LinearModel& truth, ModelForm form,
                                              double sigma_ratio) {
  const Eigen::MatrixXd info =
      fisherInformation(true_ratios, truth, form, sigma_ratio);
  // Scale-invariant singularity test (the parameters differ by 3 orders of magnitude).
  const Eigen::VectorXd d = info.diagonal().cwiseSqrt();
  if (!(d.minCoeff() > 0.0)) return std::nullopt;
  const Eigen::MatrixXd scaled = d.cwiseInverse().asDiagonal() * info * d.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  if (!(eig.eigenvalues().minCoeff() > 1e-12 * eig.eigenvalues().maxCoeff())) return std::nullopt;
  const Eigen::MatrixXd inv_scaled = eig.eigenvectors() *
                                     eig.eigenvalues().cwiseInverse().asDiagonal() *
                                     eig.eigenvectors().transpose();
  return Eigen::MatrixXd(d.cwiseInverse().asDiagonal() * inv_scaled * d.cwiseInverse().asDiagonal());
}

double ratioNoiseSigma(double channel_noise_V, double lsb_V, double vcc_V, double ratio) {
  // r = (ρ Vcc + n + q_V) / (Vcc + q_Vcc) ≈ ρ + (n + q_V − ρ q_Vcc) / Vcc.
  const double q2 = lsb_V * lsb_V / 12.0;
  const double v = channel_noise_V * channel_noise_V + q2 * (1.0 + ratio * ratio);
  return std::sqrt(v) / vcc_V;
}

Eq3Sigma eq3Sigma(const Eigen::MatrixXd& covariance, const Vec3& b) {
  Eq3Sigma s;
  if (covariance.rows() < 6) return s;
  for (int k = 0; k < 3; ++k) {
    s.O[k] = std::sqrt(covariance(k, k)) / (b[k] * b[k]);
    s.S[k] = std::sqrt(covariance(3 + k, 3 + k));
  }
  return s;
}

}  // namespace geste::calib
