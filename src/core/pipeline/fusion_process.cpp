// The fusion mode (Mode::kFusion): free 3-D orientation from the gyroscope, the accelerometer
// and (9D) the field, through the same fusion::estimateOrientation as `geste orientation` and
// `geste evaluate`; then the earth-frame acceleration, and on request velocity and position with
// zero-velocity updates at the still periods.

#include <algorithm>
#include <cmath>

#include "core/analysis/kinematics.h"
#include "core/attitude/rotation.h"
#include "core/fusion/gyro_calibration.h"
#include "core/fusion/imu_from_session.h"
#include "core/fusion/orientation_filter.h"
#include "core/pipeline/steps.h"

namespace geste::pipeline::detail {
namespace {

constexpr double kCalibrationShare = 0.1;
constexpr double kFilterShare = 0.8;

// ax ay az straight from the channels (a session without field channels: the generic profile),
// in m/s² from their unit.
Result<std::vector<fusion::Vec3d>> rawAcceleration(const Session& session,
                                                   const FusionModeOptions& f) {
  const Channel* a[3] = {session.find("ax"), session.find("ay"), session.find("az")};
  if (!a[0] || !a[1] || !a[2]) {
    return sessionError(session, ErrorKind::kInput,
                        "the fusion needs the accelerometer channels ax ay az");
  }
  std::string unit = f.units.acc_unit.empty() ? a[0]->unit : f.units.acc_unit;
  auto scale = fusion::accelerationScale(unit.empty() ? "m/s^2" : unit);
  if (!scale) return sessionError(session, ErrorKind::kInput, scale.error().message);
  std::vector<fusion::Vec3d> out(session.rows());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {a[0]->values[i] * *scale, a[1]->values[i] * *scale, a[2]->values[i] * *scale};
  }
  return out;
}

}  // namespace

Status runFusion(const Session& session, const analysis::CalibratedSeries* series,
                 const ProcessingOptions& o, ProcessingResult& r, const ProgressCallback& progress) {
  const FusionModeOptions& f = o.fusion;
  const std::size_t n = session.rows();
  const Channel* g[3] = {session.find("gx"), session.find("gy"), session.find("gz")};
  if (!g[0] || !g[1] || !g[2]) {
    std::string names;
    for (const auto& c : session.channels) names += (names.empty() ? "" : " ") + c.name;
    return sessionError(session, ErrorKind::kInput,
                        "the fusion needs the gyroscope channels gx gy gz; found " + names +
                            " (name the columns with {columns LIST}, e.g. time,ax,ay,az,gx,gy,"
                            "gz,hx,hy,hz)");
  }
  for (const Channel* c : g) {
    if (c->values.size() != n) {
      return sessionError(session, ErrorKind::kInput,
                          "channel " + c->name + " has " + std::to_string(c->values.size()) +
                              " values for " + std::to_string(n) + " rows");
    }
  }
  const std::string gyr_unit = f.units.gyr_unit.empty() ? g[0]->unit : f.units.gyr_unit;
  auto gyr_scale = fusion::rateScale(gyr_unit.empty() ? "rad/s" : gyr_unit);
  if (!gyr_scale) return sessionError(session, ErrorKind::kInput, gyr_scale.error().message);

  ImuSeries imu;
  imu.source_path = session.source_path;
  imu.sample_rate_hz = r.sample_rate_hz;
  imu.time_s = session.time.materialize();
  imu.gyr_rps.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    imu.gyr_rps[i] = {g[0]->values[i] * *gyr_scale, g[1]->values[i] * *gyr_scale,
                      g[2]->values[i] * *gyr_scale};
  }
  if (series) {
    imu.acc_mps2.resize(n);
    imu.mag.resize(n);
    // The filters take the field itself (+B, pointing north and down here): the medallion's
    // channels report −B (docs/method.md), which would turn the heading by 180°.
    const double polarity = o.profile.field_polarity == FieldPolarity::kMinusB ? -1.0 : 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& a = series->acc_sensor_mps2[i];
      const Vec3 h = polarity * series->field_sensor_unit[i];
      imu.acc_mps2[i] = {a.x(), a.y(), a.z()};
      imu.mag[i] = {h.x(), h.y(), h.z()};
    }
  } else {
    auto acc = rawAcceleration(session, f);
    if (!acc) return acc.error();
    imu.acc_mps2 = std::move(*acc);
  }
  if (f.filter.use_magnetometer && !imu.hasMagnetometer()) {
    return sessionError(session, ErrorKind::kInput,
                        "the session has no field channels hx hy hz: use the 6D fusion (--6d)");
  }

  // The still periods (VQF's rest criteria): the gyro bias, the sensor's g and the ZUPT.
  const std::vector<analysis::SampleRange> still = fusion::detectStillPeriods(imu, f.filter.vqf);
  if (f.gyro_calibration_values) {
    fusion::GyroCalibrationReport given;
    given.calibration = *f.gyro_calibration_values;
    r.gyro_calibration = given;
  } else if (f.gyro_calibration != GyroCalibrationMode::kNone) {
    fusion::GyroCalibrationOptions c;
    c.estimate_scale = f.gyro_calibration == GyroCalibrationMode::kFull;
    auto report = fusion::calibrateGyro(imu, still, c);
    if (report) {
      r.gyro_calibration = *report;
      if (c.estimate_scale && !report->scale_estimated) {
        r.warnings.push_back("gyro scale and misalignment not estimated: " +
                             std::to_string(report->still_periods) + " still poses, " +
                             std::to_string(c.min_poses) + " needed; only the bias is removed");
      }
    } else if (report.error().kind == ErrorKind::kProcessing) {
      r.warnings.push_back("gyro bias not estimated (" + report.error().message +
                           "): the filter estimates it on its own");
    } else {
      return report.error();
    }
  }
  if (r.gyro_calibration) imu = fusion::applyGyroCalibration(imu, r.gyro_calibration->calibration);
  if (!reportProgress(progress, kCalibrationShare)) return Error::cancelled();

  auto estimate = fusion::estimateOrientation(
      imu, f.filter, subProgress(progress, kCalibrationShare, kFilterShare));
  if (!estimate) {
    Error e = estimate.error();
    if (e.kind != ErrorKind::kCancelled && e.file.empty()) e.file = session.source_path;
    return e;
  }

  for (auto* v : {&r.q_w, &r.q_x, &r.q_y, &r.q_z, &r.roll_deg, &r.pitch_deg, &r.yaw_deg,
                  &r.gyro_bias_x_rps, &r.gyro_bias_y_rps, &r.gyro_bias_z_rps,
                  &r.acc_earth_x_mps2, &r.acc_earth_y_mps2, &r.acc_earth_z_mps2}) {
    allocateCurve(*v, n);
  }
  if (o.contents.calibrated) {
    for (auto* v : {&r.gyr_x_rps, &r.gyr_y_rps, &r.gyr_z_rps}) allocateCurve(*v, n);
  }
  // The sensor's own g: the mean |a| over the still periods (a calibrated accelerometer reads
  // the local gravity, which the nominal 9.81 misses by up to 0.03 m/s²; the difference would
  // integrate into a vertical drift). The references' g without a still period.
  double g_sum = 0.0;
  std::size_t g_count = 0;
  for (const auto& p : still) {
    for (std::size_t i = p.begin; i < p.end; ++i) {
      g_sum += fusion::norm(imu.acc_mps2[i]);
      ++g_count;
    }
  }
  const double gravity_mps2 =
      g_count > 0 ? g_sum / g_count : r.attitude_references.gravity_earth_mps2.norm();
  r.flags.assign(n, 0);
  std::vector<Vec3> acc_earth(n);
  for (std::size_t i = 0; i < n; ++i) {
    const fusion::Quaternion& q = estimate->quaternion[i];
    r.q_w[i] = q.w;
    r.q_x[i] = q.x;
    r.q_y[i] = q.y;
    r.q_z[i] = q.z;
    const auto e = attitude::eulerFromQuaternion(fusion::toEigen(q));
    r.roll_deg[i] = e.roll_deg;
    r.pitch_deg[i] = e.pitch_deg;
    r.yaw_deg[i] = e.yaw_deg;
    const fusion::Vec3d& b = estimate->gyro_bias_rps[i];
    r.gyro_bias_x_rps[i] = b[0];
    r.gyro_bias_y_rps[i] = b[1];
    r.gyro_bias_z_rps[i] = b[2];
    if (o.contents.calibrated) {
      r.gyr_x_rps[i] = imu.gyr_rps[i][0];
      r.gyr_y_rps[i] = imu.gyr_rps[i][1];
      r.gyr_z_rps[i] = imu.gyr_rps[i][2];
    }
    const fusion::Vec3d a = fusion::rotate(q, imu.acc_mps2[i]);
    acc_earth[i] = Vec3(a[0], a[1], a[2] - gravity_mps2);
    r.acc_earth_x_mps2[i] = acc_earth[i].x();
    r.acc_earth_y_mps2[i] = acc_earth[i].y();
    r.acc_earth_z_mps2[i] = acc_earth[i].z();
    if (estimate->rest[i]) r.flags[i] |= kFlagRest;
    if (estimate->mag_disturbed[i]) r.flags[i] |= kFlagDisturbed;
  }
  if (!f.filter.use_magnetometer) {
    r.warnings.push_back("6D fusion (no magnetometer): the heading (yaw) is the gyroscope's own, "
                         "relative to the start and drifting slowly; roll and pitch are absolute");
  }

  if (f.kinematics) {
    analysis::KinematicsOptions k = o.kinematics;
    k.zero_velocity_updates = f.zero_velocity_updates;
    k.mass_kg.reset();
    k.gravity_earth_mps2 = Vec3(0.0, 0.0, gravity_mps2);
    fusion::VqfParams stops = f.filter.vqf;
    stops.rest_min_s = f.zupt_min_still_s;
    const std::vector<analysis::SampleRange> zupt = fusion::detectStillPeriods(imu, stops);
    auto out = analysis::integrateKinematics(acc_earth, r.sample_rate_hz, zupt, k);
    if (!out) {
      Error e = out.error();
      e.file = session.source_path;
      return e;
    }
    for (auto* v : {&r.vel_x_mps, &r.vel_y_mps, &r.vel_z_mps, &r.pos_x_m, &r.pos_y_m, &r.pos_z_m}) {
      allocateCurve(*v, n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      r.vel_x_mps[i] = out->velocity_mps[i].x();
      r.vel_y_mps[i] = out->velocity_mps[i].y();
      r.vel_z_mps[i] = out->velocity_mps[i].z();
      r.pos_x_m[i] = out->position_m[i].x();
      r.pos_y_m[i] = out->position_m[i].y();
      r.pos_z_m[i] = out->position_m[i].z();
    }
    r.zupt_segments = std::move(out->segments);
    r.summary.max_residual_drift_mps2 = out->max_residual_drift_mps2;
    if (zupt.empty() && f.zero_velocity_updates) {
      r.warnings.push_back("no still period: velocity and position are not corrected by "
                           "zero-velocity updates and drift");
    }
  }
  return {};
}

}  // namespace geste::pipeline::detail
