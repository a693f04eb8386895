#pragma once
// Dynamic mode (docs/method.md §6): the sensor accelerates, so gravity can no longer be told
// from the motion, and the rotation is constrained to one free sensor axis. A static interval
// gives M (sensor → earth) and H0 (the field, sensor frame); at each instant the magnetometer
// gives the angle θ(t) about the free axis between the projections of H0 and H(t) on the plane
// normal to it, with H(t) = R(t)·H0 (the report's Eq. 1). The sensor has turned by the inverse
// rotation, so
//     C(t) = M · R(t)ᵀ,    At(t) = C(t) · Ac(t),    at(t) = At(t) − Gt.
// The constraint is checked, not assumed: a rotation about the free axis leaves H·axis
// unchanged, so H(t)·axis − H0·axis is reported per sample and summarised.
//
// Finding the static interval and running the CLI are the callers' job; they use
// staticAttitude() (static_attitude.h) on the interval's means to build M.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/attitude/references.h"
#include "core/attitude/rotation.h"
#include "core/common/math_types.h"
#include "core/common/progress.h"
#include "core/common/result.h"

namespace geste::attitude {

enum class FreeAxis : std::uint8_t { kX, kY, kZ };

std::string_view freeAxisName(FreeAxis axis);  // "x" | "y" | "z"
Result<FreeAxis> parseFreeAxis(std::string_view name);  // usage Error otherwise
Vec3 freeAxisVector(FreeAxis axis);

// θ [rad, (−π, π]] such that R(axis, θ) turns the projection of field_static onto that of
// field_now: atan2 of (H0 × H)·axis (the sine, e.g. x0·y1 − y0·x1 for z) and of the dot
// product of the projections (the cosine, x0·x1 + y0·y1). 0 when a projection is zero.
double rotationAngleAboutAxis(FreeAxis axis, const Vec3& field_static_sensor,
                              const Vec3& field_now_sensor);
// The active rotation by angle_rad about the sensor axis (Rx, Ry or Rz).
Mat3 rotationAboutAxis(FreeAxis axis, double angle_rad);
// C(t) = M · R(axis, θ)ᵀ.
Mat3 dynamicSensorToEarth(const Mat3& static_sensor_to_earth, FreeAxis axis, double angle_rad);

struct DynamicSetup {
  Mat3 static_sensor_to_earth = Mat3::Identity();  // M, from the static interval
  Vec3 static_field_sensor_unit = Vec3::Zero();    // H0, the interval's mean field (sensor)
  FreeAxis axis = FreeAxis::kZ;                    // the one sensor axis the motion turns about
  // |H projected on the plane normal to the axis| / |H0| below which θ is undefined [ratio].
  // θ's noise grows as σ_H over this ratio: at 0.05 the report's σ_H ≈ 1.2e-3 gives ≈ 1.4°.
  double min_field_projection = 0.05;

  // M finite, H0 finite and non-zero with its projection ≥ min_field_projection · |H0|
  // (a free axis along the field has no measurable angle), the ratio in (0, 1).
  bool isValid(std::string* why) const;
};

enum class DynamicStatus : std::uint8_t {
  kOk,
  kFieldUnusable,   // H(t) not finite: θ held at its last value, deviation NaN
  kFieldAlongAxis,  // H(t)'s projection below the limit: θ held at its last value
};

// Each non-empty span must hold one element per sample; empty spans are not computed.
struct DynamicOutputs {
  std::span<double> angle_deg;              // θ(t), unwrapped over time [deg]
  std::span<Vec3> acc_earth_mps2;           // at = C(t)·Ac − Gt, NWU, gravity removed [m/s²]
  std::span<double> axial_field_deviation;  // H(t)·axis − H0·axis [field unit]
  std::span<Quat> sensor_to_earth;          // C(t)
  std::span<DynamicStatus> status;
};

struct DynamicSummary {
  std::size_t samples = 0;
  std::size_t held_samples = 0;            // status != kOk
  double static_axial_field = 0.0;         // H0·axis [field unit]
  double mean_axial_deviation = 0.0;       // over finite samples [field unit]
  double rms_axial_deviation = 0.0;        // [field unit]
  double max_abs_axial_deviation = 0.0;    // [field unit]
};

// acc [m/s²] and field [field unit], sensor frame, same length; Gt from references. Held
// samples (see DynamicStatus) still get an acceleration, computed with the held θ. The first
// samples, before any usable field, hold θ = 0 (the static pose).
Result<DynamicSummary> computeDynamicInto(std::span<const Vec3> acc_sensor_mps2,
                                          std::span<const Vec3> field_sensor_unit,
                                          const DynamicSetup& setup,
                                          const AttitudeReferences& references,
                                          const DynamicOutputs& outputs,
                                          const ProgressCallback& progress = {});

struct DynamicSeries {
  std::vector<double> angle_deg;
  std::vector<Vec3> acc_earth_mps2;
  std::vector<double> axial_field_deviation;
  std::vector<DynamicStatus> status;
  DynamicSummary summary;
};

// Angles, accelerations, deviations and statuses in fresh vectors (no quaternions).
Result<DynamicSeries> computeDynamic(std::span<const Vec3> acc_sensor_mps2,
                                     std::span<const Vec3> field_sensor_unit,
                                     const DynamicSetup& setup,
                                     const AttitudeReferences& references,
                                     const ProgressCallback& progress = {});

}  // namespace geste::attitude
