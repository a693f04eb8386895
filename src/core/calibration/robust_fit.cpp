#include "core/calibration/robust_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>

namespace geste::calib {

namespace {

// Scaled condition number above which no covariance is reported.
constexpr double kMaxCovarianceCondition = 1e7;

// k = (K_xx, K_xy, K_xz, K_yy, K_yz, K_zz).
void symmetricTimes(const double* k, const double d[3], double out[3]) {
  out[0] = k[0] * d[0] + k[1] * d[1] + k[2] * d[2];
  out[1] = k[1] * d[0] + k[3] * d[1] + k[4] * d[2];
  out[2] = k[2] * d[0] + k[4] * d[1] + k[5] * d[2];
}

// One residual block per sample (a robust loss applies per block), with the analytic derivatives
// of residualWithJacobian (tested against finite differences). Ceres's autodiff of the same
// residual, used before, gives the same derivatives to 1e-13 and the same fit time
// (bench_calibration BM_RobustRefine: the derivatives are not where the time goes); the
// analytic form was kept because it is one plain function a test can check, and it spares the
// file Ceres's Jet templates (compile ~13 s instead of ~15 s).
class SampleCost final : public ceres::CostFunction {
 public:
  SampleCost(const Vec3& r, double reference_norm, ModelForm form)
      : r_(r), reference_(reference_norm), form_(form) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(3);
    mutable_parameter_block_sizes()->push_back(form == ModelForm::kAxisAligned ? 3 : 6);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = residualWithJacobian(parameters[0], parameters[1], form_, r_, reference_,
                                        jacobians ? jacobians[0] : nullptr,
                                        jacobians ? jacobians[1] : nullptr);
    return std::isfinite(residuals[0]);
  }

 private:
  Vec3 r_;
  double reference_;
  ModelForm form_;
};

bool used(SampleMask use, std::size_t i) { return use.empty() || use[i] != 0; }

struct Parameters {
  double b[3];
  double k[6];  // axis-aligned: S in k[0..2]
};

Parameters toParameters(const LinearModel& m, ModelForm form) {
  Parameters p{};
  for (int i = 0; i < 3; ++i) p.b[i] = m.b[i];
  if (form == ModelForm::kAxisAligned) {
    for (int i = 0; i < 3; ++i) p.k[i] = m.K(i, i);
  } else {
    const Mat3 s = 0.5 * (m.K + m.K.transpose());
    const double k[6] = {s(0, 0), s(0, 1), s(0, 2), s(1, 1), s(1, 2), s(2, 2)};
    std::copy(k, k + 6, p.k);
  }
  return p;
}

LinearModel toModel(const Parameters& p, ModelForm form) {
  LinearModel m;
  m.b = Vec3(p.b[0], p.b[1], p.b[2]);
  if (form == ModelForm::kAxisAligned) {
    m.K = Vec3(p.k[0], p.k[1], p.k[2]).asDiagonal();
  } else {
    m.K << p.k[0], p.k[1], p.k[2], p.k[1], p.k[3], p.k[4], p.k[2], p.k[4], p.k[5];
  }
  return m;
}

int blockSize(ModelForm form) { return form == ModelForm::kAxisAligned ? 3 : 6; }

// One residual block per sample (indices of the samples kept in `rows`).
void addResiduals(ceres::Problem& problem, std::span<const Vec3> ratios,
                  const std::vector<std::size_t>& rows, double reference_norm, ModelForm form,
                  ceres::LossFunction* loss, Parameters& p) {
  for (std::size_t i : rows) {
    ceres::CostFunction* cost = new SampleCost(ratios[i], reference_norm, form);
    problem.AddResidualBlock(cost, loss, p.b, p.k);
  }
}

ceres::Problem::Options problemOptions() {
  ceres::Problem::Options o;
  o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return o;
}

std::unique_ptr<ceres::LossFunction> makeLoss(LossKind kind, double scale) {
  switch (kind) {
    case LossKind::kNone: return nullptr;
    case LossKind::kHuber: return std::make_unique<ceres::HuberLoss>(scale);
    case LossKind::kCauchy: return std::make_unique<ceres::CauchyLoss>(scale);
  }
  return nullptr;
}

// Condition number of the Jacobian (columns scaled to unit norm) of `problem` at its state.
double scaledCondition(ceres::Problem& problem, int parameters) {
  ceres::CRSMatrix crs;
  ceres::Problem::EvaluateOptions eo;
  if (!problem.Evaluate(eo, nullptr, nullptr, nullptr, &crs)) {
    return std::numeric_limits<double>::infinity();
  }
  Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(parameters, parameters);
  Eigen::VectorXd row(parameters);
  for (int r = 0; r < crs.num_rows; ++r) {
    row.setZero();
    for (int j = crs.rows[r]; j < crs.rows[r + 1]; ++j) row[crs.cols[j]] = crs.values[j];
    jtj.selfadjointView<Eigen::Lower>().rankUpdate(row);
  }
  jtj = jtj.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd d = jtj.diagonal().cwiseSqrt();
  if (!(d.minCoeff() > 0.0)) return std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd scaled = d.cwiseInverse().asDiagonal() * jtj * d.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled, Eigen::EigenvaluesOnly);
  const double lo = eig.eigenvalues().minCoeff();
  const double hi = eig.eigenvalues().maxCoeff();
  if (!(lo > 0.0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(hi / lo);
}

}  // namespace

double residualWithJacobian(const double* b, const double* k, ModelForm form, const Vec3& ratio,
                            double reference_norm, double* jacobian_b, double* jacobian_k) {
  const double R = reference_norm;
  const double d[3] = {ratio[0] - b[0], ratio[1] - b[1], ratio[2] - b[2]};
  if (form == ModelForm::kAxisAligned) {
    // a = S∘d, n = |a|, q = Σ S²a² = |∇_r n|² n², e = (n − R) n / √q.
    double a[3], n2 = 0.0, q = 0.0;
    for (int i = 0; i < 3; ++i) {
      a[i] = k[i] * d[i];
      n2 += a[i] * a[i];
      q += k[i] * k[i] * a[i] * a[i];
    }
    const double n = std::sqrt(n2), g = std::sqrt(q);
    const double e = (n - R) * n / g;
    if (jacobian_b || jacobian_k) {
      // ∂e = (2n − R)/g ∂n − e/(2q) ∂q.
      const double cn = (2.0 * n - R) / g, cq = e / (2.0 * q);
      for (int i = 0; i < 3; ++i) {
        const double s2 = k[i] * k[i];
        if (jacobian_b) jacobian_b[i] = cn * (-k[i] * a[i] / n) - cq * (-2.0 * s2 * s2 * d[i]);
        if (jacobian_k) {
          jacobian_k[i] = cn * (a[i] * d[i] / n) - cq * (4.0 * s2 * k[i] * d[i] * d[i]);
        }
      }
    }
    return e;
  }
  // K symmetric: a = K d, c = K a, n = |a|, q = |c|², e = (n − R) n / √q.
  double a[3], c[3], kc[3];
  symmetricTimes(k, d, a);
  symmetricTimes(k, a, c);
  symmetricTimes(k, c, kc);
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double q = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  const double g = std::sqrt(q);
  const double e = (n - R) * n / g;
  const double cn = (2.0 * n - R) / g, cq = e / (2.0 * q);
  if (jacobian_b) {
    // ∂n/∂b = −K a / n = −c / n;  ∂q/∂b = −2 K² c = −2 K (K c).
    double kkc[3];
    symmetricTimes(k, kc, kkc);
    for (int i = 0; i < 3; ++i) jacobian_b[i] = cn * (-c[i] / n) - cq * (-2.0 * kkc[i]);
  }
  if (jacobian_k) {
    // For the basis matrix E of parameter p (e_i e_iᵀ, or e_i e_jᵀ + e_j e_iᵀ):
    // ∂n = aᵀ E d / n, ∂q = 2 (cᵀ E a + (K c)ᵀ E d).
    static constexpr int kPairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    for (int p = 0; p < 6; ++p) {
      const int i = kPairs[p][0], j = kPairs[p][1];
      auto form_e = [i, j](const double* u, const double* v) {
        return i == j ? u[i] * v[i] : u[i] * v[j] + u[j] * v[i];
      };
      jacobian_k[p] = cn * (form_e(a, d) / n) - cq * 2.0 * (form_e(c, a) + form_e(kc, d));
    }
  }
  return e;
}

std::vector<std::string> parameterNames(ModelForm form) {
  if (form == ModelForm::kAxisAligned) return {"b_x", "b_y", "b_z", "S_x", "S_y", "S_z"};
  return {"b_x", "b_y", "b_z", "K_xx", "K_xy", "K_xz", "K_yy", "K_yz", "K_zz"};
}

double normalisedResidual(const LinearModel& model, const Vec3& ratio, double reference_norm) {
  const Vec3 a = model.K * (ratio - model.b);
  const double n = a.norm();
  const double g = (model.K.transpose() * a).norm();
  return g > 0.0 ? (n - reference_norm) * n / g : 0.0;
}

double robustResidualSigma(std::span<const Vec3> ratios, SampleMask use,
                           const LinearModel& model, double reference_norm) {
  std::vector<double> abs_e;
  abs_e.reserve(ratios.size());
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (used(use, i)) abs_e.push_back(std::abs(normalisedResidual(model, ratios[i], reference_norm)));
  }
  if (abs_e.empty()) return 0.0;
  auto mid = abs_e.begin() + static_cast<std::ptrdiff_t>(abs_e.size() / 2);
  std::nth_element(abs_e.begin(), mid, abs_e.end());
  return 1.4826 * *mid;
}

Result<RobustFit> refineFit(std::span<const Vec3> ratios, SampleMask use,
                            const LinearModel& start, double reference_norm, ModelForm form,
                            const RobustOptions& options, bool with_covariance,
                            int robust_passes) {
  if (!use.empty() && use.size() != ratios.size()) {
    return Error::processing("the sample mask does not match the samples");
  }
  std::vector<std::size_t> rows;
  rows.reserve(ratios.size());
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (used(use, i)) rows.push_back(i);
  }
  const int np = 3 + blockSize(form);
  if (rows.size() < static_cast<std::size_t>(np) + 4) {
    return Error::processing("only " + std::to_string(rows.size()) +
                             " usable samples: too few to fit the calibration");
  }
  RobustFit fit;
  fit.form = form;
  fit.used = rows.size();
  Parameters p = toParameters(start, form);

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-13;
  solver.gradient_tolerance = 1e-16;
  solver.parameter_tolerance = 1e-13;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  solver.num_threads = 1;

  const int passes = options.loss == LossKind::kNone ? 1 : std::max(1, robust_passes);
  for (int pass = 0; pass < passes; ++pass) {
    const double sigma = robustResidualSigma(ratios, use, toModel(p, form), reference_norm);
    fit.loss_scale_ratio = options.scale_sigmas * std::max(sigma, 1e-12);
    std::unique_ptr<ceres::LossFunction> loss = makeLoss(options.loss, fit.loss_scale_ratio);
    ceres::Problem problem(problemOptions());
    addResiduals(problem, ratios, rows, reference_norm, form, loss.get(), p);
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    fit.iterations += static_cast<int>(summary.iterations.size());
    if (summary.termination_type == ceres::FAILURE || !std::isfinite(summary.final_cost)) {
      return Error::processing("the calibration fit did not converge (" +
                               summary.message + ")");
    }
  }
  fit.model = toModel(p, form);
  if (!fit.model.isValid(nullptr)) {
    return Error::processing("the calibration fit ended on a singular model");
  }
  if (!with_covariance) return fit;

  // Covariance without the loss, on the inliers: for Gaussian noise that is the plain
  // least-squares covariance σ̂² (JᵀJ)⁻¹; the loss's down-weighting of a few far samples must
  // not be mistaken for information.
  const double sigma = robustResidualSigma(ratios, use, fit.model, reference_norm);
  const double bound = options.covariance_inlier_sigmas * std::max(sigma, 1e-15);
  std::vector<std::size_t> inliers;
  double sum2 = 0.0;
  for (std::size_t i : rows) {
    const double e = normalisedResidual(fit.model, ratios[i], reference_norm);
    if (std::abs(e) <= bound) {
      inliers.push_back(i);
      sum2 += e * e;
    }
  }
  fit.inliers = inliers.size();
  if (inliers.size() <= static_cast<std::size_t>(np)) {
    fit.condition_number = std::numeric_limits<double>::infinity();
    return fit;
  }
  fit.residual_sigma_ratio = std::sqrt(sum2 / static_cast<double>(inliers.size() - np));
  ceres::Problem problem(problemOptions());
  addResiduals(problem, ratios, inliers, reference_norm, form, nullptr, p);
  fit.condition_number = scaledCondition(problem, np);

  // Ceres judges rank on the unscaled JᵀJ, whose columns differ by the parameters' units (b ~
  // 0.5, S ~ 140): a well-posed fit can sit at 1e-15 of its reciprocal condition. The scaled
  // condition number decides instead (beyond 1e7 the σ would mean nothing), and Ceres is told
  // not to refuse on its own count.
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.min_reciprocal_condition_number = 1e-300;
  co.num_threads = 1;
  ceres::Covariance covariance(co);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {p.b, p.b}, {p.b, p.k}, {p.k, p.k}};
  if (fit.condition_number < kMaxCovarianceCondition && covariance.Compute(blocks, &problem)) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(np, np);
    if (covariance.GetCovarianceMatrix({p.b, p.k}, c.data())) {
      fit.covariance = c * (fit.residual_sigma_ratio * fit.residual_sigma_ratio);
    }
  }
  return fit;
}

}  // namespace geste::calib
