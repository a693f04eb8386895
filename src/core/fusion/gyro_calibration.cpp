#include "core/fusion/gyro_calibration.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace geste::fusion {
namespace {

// The calibrated rate M⁻¹·(raw − b) for any scalar type (forward substitution, M lower
// triangular). p = sx sy sz mxy mxz myz.
template <typename T>
void calibratedRate(const T* p, const Vec3d& raw_minus_bias, T out[3]) {
  const T r0 = T(raw_minus_bias[0]), r1 = T(raw_minus_bias[1]), r2 = T(raw_minus_bias[2]);
  out[0] = r0 / (T(1.0) + p[0]);
  out[1] = (r1 - p[3] * out[0]) / (T(1.0) + p[1]);
  out[2] = (r2 - p[4] * out[0] - p[5] * out[1]) / (T(1.0) + p[2]);
}

// One transition between two still poses: the gravity direction of pose k+1 must equal the one
// of pose k turned by the integrated calibrated rates (in sensor coordinates: ΔRᵀ·g_k).
struct TransitionMisfit {
  std::vector<Vec3d> rates_minus_bias;  // the samples of the transition
  double dt_s;
  Vec3d g_before;  // unit, sensor frame
  Vec3d g_after;

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    T q[4] = {T(1.0), T(0.0), T(0.0), T(0.0)};  // ΔR as a quaternion
    for (const Vec3d& r : rates_minus_bias) {
      T w[3];
      calibratedRate(p, r, w);
      const T n = ceres::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + T(1e-30));
      const T half = T(0.5) * n * T(dt_s);
      const T s = ceres::sin(half) / n;
      const T d[4] = {ceres::cos(half), s * w[0], s * w[1], s * w[2]};
      const T a[4] = {q[0], q[1], q[2], q[3]};
      q[0] = a[0] * d[0] - a[1] * d[1] - a[2] * d[2] - a[3] * d[3];
      q[1] = a[0] * d[1] + a[1] * d[0] + a[2] * d[3] - a[3] * d[2];
      q[2] = a[0] * d[2] - a[1] * d[3] + a[2] * d[0] + a[3] * d[1];
      q[3] = a[0] * d[3] + a[1] * d[2] - a[2] * d[1] + a[3] * d[0];
    }
    // ΔRᵀ·g_before: rotate by the conjugate.
    const T w = q[0], x = -q[1], y = -q[2], z = -q[3];
    const T v[3] = {T(g_before[0]), T(g_before[1]), T(g_before[2])};
    const T out[3] = {
        (T(1) - T(2) * y * y - T(2) * z * z) * v[0] + T(2) * (x * y - w * z) * v[1] +
            T(2) * (w * y + x * z) * v[2],
        T(2) * (w * z + x * y) * v[0] + (T(1) - T(2) * x * x - T(2) * z * z) * v[1] +
            T(2) * (y * z - w * x) * v[2],
        T(2) * (x * z - w * y) * v[0] + T(2) * (w * x + y * z) * v[1] +
            (T(1) - T(2) * x * x - T(2) * y * y) * v[2]};
    for (int i = 0; i < 3; ++i) residual[i] = out[i] - T(g_after[i]);
    return true;
  }
};

Vec3d meanUnit(const std::vector<std::array<double, 3>>& v, const analysis::SampleRange& r) {
  Vec3d m{};
  for (std::size_t i = r.begin; i < r.end; ++i) {
    for (int c = 0; c < 3; ++c) m[c] += v[i][c];
  }
  const double n = norm(m);
  for (double& c : m) c /= n;
  return m;
}

}  // namespace

Vec3d GyroCalibration::apply(const Vec3d& raw_rps) const {
  const double p[6] = {scale_error[0], scale_error[1], scale_error[2],
                       misalignment_rad[0], misalignment_rad[1], misalignment_rad[2]};
  double out[3];
  calibratedRate(p, {raw_rps[0] - bias_rps[0], raw_rps[1] - bias_rps[1], raw_rps[2] - bias_rps[2]},
                 out);
  return {out[0], out[1], out[2]};
}

bool GyroCalibration::isValid(std::string* why) const {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(bias_rps[i]) || !std::isfinite(misalignment_rad[i]) ||
        !(scale_error[i] > -0.5 && scale_error[i] < 0.5)) {
      if (why) *why = "the gyro calibration needs finite values and scale errors within ±50 %";
      return false;
    }
  }
  return true;
}

bool GyroCalibrationOptions::isValid(std::string* why) const {
  if (min_poses < 3 || !(min_still_s > 0.0)) {
    if (why) *why = "the gyro calibration needs min_poses ≥ 3 and min_still_s > 0 s";
    return false;
  }
  return true;
}

Result<GyroCalibrationReport> calibrateGyro(const ImuSeries& imu,
                                            std::span<const analysis::SampleRange> still,
                                            const GyroCalibrationOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  const std::size_t n = imu.size();
  if (imu.gyr_rps.size() != n || imu.acc_mps2.size() != n || !(imu.sample_rate_hz > 0.0)) {
    return Error::input("the gyroscope and accelerometer series differ in length, or no rate");
  }
  std::vector<analysis::SampleRange> poses;
  for (const auto& r : still) {
    if (r.end <= n && r.begin < r.end &&
        static_cast<double>(r.size()) / imu.sample_rate_hz >= options.min_still_s) {
      poses.push_back(r);
    }
  }
  if (poses.empty()) {
    std::ostringstream os;
    os << "no still period of at least " << options.min_still_s
       << " s: the gyro bias needs the sensor at rest for a moment";
    return Error::processing(os.str());
  }

  GyroCalibrationReport report;
  report.still_periods = poses.size();
  // The bias from the periods' cores: a detected period's edges may hold the slow ends of the
  // motions before and after it (a turn starting at 0.5 °/s is "still" to the accelerometer).
  const auto trim = static_cast<std::size_t>(options.edge_trim_s * imu.sample_rate_hz);
  for (auto& r : poses) {
    if (r.size() > 4 * trim) r = {r.begin + trim, r.end - trim};
  }
  Vec3d sum{}, sum_sq{};
  for (const auto& r : poses) {
    for (std::size_t i = r.begin; i < r.end; ++i) {
      for (int c = 0; c < 3; ++c) {
        sum[c] += imu.gyr_rps[i][c];
        sum_sq[c] += imu.gyr_rps[i][c] * imu.gyr_rps[i][c];
      }
    }
    report.still_samples += r.size();
  }
  const double m = static_cast<double>(report.still_samples);
  double var_max = 0.0;
  for (int c = 0; c < 3; ++c) {
    report.calibration.bias_rps[c] = sum[c] / m;
    var_max = std::max(var_max, std::max(0.0, sum_sq[c] / m - (sum[c] / m) * (sum[c] / m)));
  }
  report.bias_sigma_rps = std::sqrt(var_max / m);

  if (!options.estimate_scale || poses.size() < options.min_poses) return report;

  double p[6] = {0, 0, 0, 0, 0, 0};
  ceres::Problem problem;
  const double dt = 1.0 / imu.sample_rate_hz;
  const Vec3d& b = report.calibration.bias_rps;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    auto* f = new TransitionMisfit;
    f->dt_s = dt;
    f->g_before = meanUnit(imu.acc_mps2, poses[k]);
    f->g_after = meanUnit(imu.acc_mps2, poses[k + 1]);
    // The rates from the last core sample of pose k to the first of pose k+1 (sample i's rate
    // turns the sensor from t(i−1) to t(i)): the trimmed cores keep the slow ends of the turn
    // inside the integral, which an untrimmed period would cut off (a 0.15 % scale bias).
    for (std::size_t i = poses[k].end; i <= poses[k + 1].begin && i < n; ++i) {
      f->rates_minus_bias.push_back(
          {imu.gyr_rps[i][0] - b[0], imu.gyr_rps[i][1] - b[1], imu.gyr_rps[i][2] - b[2]});
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TransitionMisfit, 3, 6>(f), nullptr, p);
  }
  ceres::Solver::Options solver;
  solver.max_num_iterations = 50;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    return Error::processing("the gyro scale/misalignment fit did not converge: " +
                             summary.message);
  }
  report.calibration.scale_error = {p[0], p[1], p[2]};
  report.calibration.misalignment_rad = {p[3], p[4], p[5]};
  if (!report.calibration.isValid(&why)) {
    return Error::processing("the gyro scale/misalignment fit gave implausible values (" + why +
                             "): are the poses really still?");
  }
  report.scale_estimated = true;
  const double residuals = static_cast<double>(problem.NumResiduals()) / 3.0;
  report.rms_gravity_misfit_rad = std::sqrt(2.0 * summary.final_cost / residuals);
  return report;
}

std::vector<analysis::SampleRange> detectStillPeriods(const ImuSeries& imu,
                                                      const VqfParams& params) {
  const std::size_t n = imu.size();
  std::vector<analysis::SampleRange> out;
  if (n == 0 || !(imu.sample_rate_hz > 0.0)) return out;
  const double ts = 1.0 / imu.sample_rate_hz;
  const LowPassCoefficients c = LowPassCoefficients::design(params.rest_filter_tau_s, ts);
  LowPassState<3> gyr_lp, acc_lp;
  const double th_gyr = params.rest_threshold_gyr_dps * M_PI / 180.0;
  const double th_acc = params.rest_threshold_acc_mps2;
  const double clip = params.bias_clip_dps * M_PI / 180.0;
  const auto min_samples = static_cast<std::size_t>(std::ceil(params.rest_min_s / ts));
  std::size_t run_begin = 0;
  bool in_run = false;
  for (std::size_t i = 0; i <= n; ++i) {
    bool still = false;
    if (i < n) {
      const Vec3d& g = imu.gyr_rps[i];
      const Vec3d& a = imu.acc_mps2[i];
      const Vec3d gl = lowPassStep(c, &gyr_lp, g);
      const Vec3d al = lowPassStep(c, &acc_lp, a);
      const Vec3d dg = {g[0] - gl[0], g[1] - gl[1], g[2] - gl[2]};
      const Vec3d da = {a[0] - al[0], a[1] - al[1], a[2] - al[2]};
      still = dot(dg, dg) < th_gyr * th_gyr && dot(da, da) < th_acc * th_acc &&
              std::max({std::abs(gl[0]), std::abs(gl[1]), std::abs(gl[2])}) <= clip;
    }
    if (still && !in_run) {
      run_begin = i;
      in_run = true;
    } else if (!still && in_run) {
      if (i - run_begin >= min_samples) out.push_back({run_begin, i});
      in_run = false;
    }
  }
  return out;
}

ImuSeries applyGyroCalibration(const ImuSeries& imu, const GyroCalibration& calibration) {
  ImuSeries out = imu;
  for (auto& g : out.gyr_rps) g = calibration.apply(g);
  return out;
}

}  // namespace geste::fusion
