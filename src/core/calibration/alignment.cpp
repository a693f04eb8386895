#include "core/calibration/alignment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace geste::calib {

namespace {

struct DipResidual {
  DipResidual(const Vec3& a, const Vec3& h) : a_(a), h_(h) {}
  template <typename T>
  bool operator()(const T* angle_axis, const T* cos_dip, T* residual) const {
    const T h[3] = {T(h_[0]), T(h_[1]), T(h_[2])};
    T rh[3];
    ceres::AngleAxisRotatePoint(angle_axis, h, rh);
    residual[0] = T(a_[0]) * rh[0] + T(a_[1]) * rh[1] + T(a_[2]) * rh[2] - cos_dip[0];
    return true;
  }
  Vec3 a_, h_;  // unit vectors
};

// At most this many samples, evenly spread: 3 rotation parameters are determined to ~0.01°
// by a few thousand samples of a tumble.
constexpr std::size_t kMaxSamples = 5000;

double median(std::vector<double> v) {
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

Result<FrameAlignment> alignFieldFrame(std::span<const Vec3> acc_ratios,
                                       const LinearModel& acc_model,
                                       std::span<const std::uint8_t> acc_use,
                                       std::span<const Vec3> mag_ratios,
                                       const LinearModel& mag_model,
                                       std::span<const std::uint8_t> mag_use,
                                       const RobustOptions& options) {
  const std::size_t n = std::min(acc_ratios.size(), mag_ratios.size());
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < n; ++i) {
    if (!acc_use.empty() && !acc_use[i]) continue;
    if (!mag_use.empty() && !mag_use[i]) continue;
    rows.push_back(i);
  }
  if (rows.size() < 20) {
    return Error::processing("too few samples where both sensors are usable to align their frames");
  }
  const std::size_t stride = (rows.size() + kMaxSamples - 1) / kMaxSamples;
  std::vector<Vec3> a, h;
  std::vector<double> dots;
  for (std::size_t j = 0; j < rows.size(); j += stride) {
    const std::size_t i = rows[j];
    const Vec3 va = acc_model.K * (acc_ratios[i] - acc_model.b);
    const Vec3 vh = mag_model.K * (mag_ratios[i] - mag_model.b);
    if (!(va.norm() > 0.0) || !(vh.norm() > 0.0)) continue;
    a.push_back(va.normalized());
    h.push_back(vh.normalized());
    dots.push_back(a.back().dot(h.back()));
  }
  double angle_axis[3] = {0.0, 0.0, 0.0};
  double cos_dip = median(dots);
  std::vector<double> dev(dots.size());
  for (std::size_t i = 0; i < dots.size(); ++i) dev[i] = std::abs(dots[i] - cos_dip);
  const double scale = options.scale_sigmas * std::max(1.4826 * median(dev), 1e-9);

  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::unique_ptr<ceres::LossFunction> loss;
  if (options.loss == LossKind::kCauchy) loss = std::make_unique<ceres::CauchyLoss>(scale);
  if (options.loss == LossKind::kHuber) loss = std::make_unique<ceres::HuberLoss>(scale);
  for (std::size_t i = 0; i < a.size(); ++i) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DipResidual, 1, 3, 1>(
                                 new DipResidual(a[i], h[i])),
                             loss.get(), angle_axis, &cos_dip);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (summary.termination_type == ceres::FAILURE || !std::isfinite(summary.final_cost)) {
    return Error::processing("aligning the field frame on gravity failed (" + summary.message + ")");
  }
  FrameAlignment out;
  double r[9];
  ceres::AngleAxisToRotationMatrix(angle_axis, r);  // column-major
  out.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::ColMajor>>(r);
  out.angle_deg = Vec3(angle_axis[0], angle_axis[1], angle_axis[2]).norm() * kDegPerRad;
  out.dip_angle_deg = std::acos(std::clamp(cos_dip, -1.0, 1.0)) * kDegPerRad;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double e = a[i].dot(out.rotation * h[i]) - cos_dip;
    sum2 += e * e;
  }
  out.residual_rms = std::sqrt(sum2 / static_cast<double>(a.size()));
  out.used = a.size();
  return out;
}

}  // namespace geste::calib
