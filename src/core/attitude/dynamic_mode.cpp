#include "core/attitude/dynamic_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace geste::attitude {

namespace {

constexpr std::size_t kProgressBlock = 1 << 16;

// The free axis k and the two plane components (i, j) in cyclic order, so that a positive
// rotation about k turns i toward j.
struct AxisIndices {
  int k, i, j;
};
AxisIndices indices(FreeAxis axis) {
  const int k = static_cast<int>(axis);
  return {k, (k + 1) % 3, (k + 2) % 3};
}

template <typename T>
bool sizeFits(std::span<T> s, std::size_t n) {
  return s.empty() || s.size() == n;
}

}  // namespace

std::string_view freeAxisName(FreeAxis axis) {
  switch (axis) {
    case FreeAxis::kX: return "x";
    case FreeAxis::kY: return "y";
    case FreeAxis::kZ: return "z";
  }
  return "?";
}

Result<FreeAxis> parseFreeAxis(std::string_view name) {
  for (FreeAxis a : {FreeAxis::kX, FreeAxis::kY, FreeAxis::kZ}) {
    if (name == freeAxisName(a)) return a;
  }
  return Error::usage("unknown free axis '" + std::string(name) + "'; expected x, y or z");
}

Vec3 freeAxisVector(FreeAxis axis) { return Vec3::Unit(static_cast<int>(axis)); }

double rotationAngleAboutAxis(FreeAxis axis, const Vec3& h0, const Vec3& h) {
  const AxisIndices a = indices(axis);
  // Only the plane components enter: the axial one is what the rotation cannot change.
  const double sine = h0[a.i] * h[a.j] - h0[a.j] * h[a.i];
  const double cosine = h0[a.i] * h[a.i] + h0[a.j] * h[a.j];
  return std::atan2(sine, cosine);
}

Mat3 rotationAboutAxis(FreeAxis axis, double angle_rad) {
  switch (axis) {
    case FreeAxis::kX: return rotationX(angle_rad);
    case FreeAxis::kY: return rotationY(angle_rad);
    case FreeAxis::kZ: return rotationZ(angle_rad);
  }
  return Mat3::Identity();
}

Mat3 dynamicSensorToEarth(const Mat3& m, FreeAxis axis, double angle_rad) {
  return m * rotationAboutAxis(axis, angle_rad).transpose();
}

bool DynamicSetup::isValid(std::string* why) const {
  auto fail = [why](std::string text) {
    if (why) *why = std::move(text);
    return false;
  };
  if (!static_sensor_to_earth.allFinite()) return fail("the static attitude M is not finite");
  if (!std::isfinite(min_field_projection) || !(min_field_projection > 0.0) ||
      !(min_field_projection < 1.0)) {
    return fail("the minimum field projection must be a ratio in (0, 1)");
  }
  const double n0 = static_field_sensor_unit.norm();
  if (!std::isfinite(n0) || !(n0 > 0.0)) return fail("the static field H0 is zero or not finite");
  const AxisIndices a = indices(axis);
  const double projection =
      std::hypot(static_field_sensor_unit[a.i], static_field_sensor_unit[a.j]) / n0;
  if (!(projection >= min_field_projection)) {
    return fail("the field is almost along the free axis " + std::string(freeAxisName(axis)) +
                " (its projection on the plane normal to it is " + std::to_string(projection) +
                " of |H0|): the rotation about that axis cannot be measured");
  }
  return true;
}

Result<DynamicSummary> computeDynamicInto(std::span<const Vec3> acc, std::span<const Vec3> field,
                                          const DynamicSetup& setup,
                                          const AttitudeReferences& references,
                                          const DynamicOutputs& out,
                                          const ProgressCallback& progress) {
  const std::size_t n = acc.size();
  if (field.size() != n) {
    return Error::processing("the acceleration has " + std::to_string(n) +
                             " samples but the field has " + std::to_string(field.size()));
  }
  if (!sizeFits(out.angle_deg, n) || !sizeFits(out.acc_earth_mps2, n) ||
      !sizeFits(out.axial_field_deviation, n) || !sizeFits(out.sensor_to_earth, n) ||
      !sizeFits(out.status, n)) {
    return Error::processing("an output buffer does not have one element per sample (" +
                             std::to_string(n) + ")");
  }
  std::string why;
  if (!setup.isValid(&why)) return Error::input(why);
  if (!references.isValid(&why)) return Error::input(why);

  const AxisIndices ax = indices(setup.axis);
  const Mat3& m = setup.static_sensor_to_earth;
  const Vec3& h0 = setup.static_field_sensor_unit;
  const Vec3& gt = references.gravity_earth_mps2;
  const double min_projection = setup.min_field_projection * h0.norm();
  const double min_projection_sq = min_projection * min_projection;

  DynamicSummary summary;
  summary.samples = n;
  summary.static_axial_field = h0[ax.k];
  double sum = 0.0, sum_sq = 0.0;
  std::size_t finite_count = 0;
  double theta = 0.0;  // unwrapped [rad]; 0 is the static pose

  for (std::size_t begin = 0; begin < n; begin += kProgressBlock) {
    if (!reportProgress(progress, static_cast<double>(begin) / static_cast<double>(n))) {
      return Error::cancelled();
    }
    const std::size_t end = std::min(n, begin + kProgressBlock);
    for (std::size_t t = begin; t < end; ++t) {
      const Vec3& h = field[t];
      DynamicStatus status = DynamicStatus::kOk;
      double deviation = std::numeric_limits<double>::quiet_NaN();
      if (!h.allFinite()) {
        status = DynamicStatus::kFieldUnusable;
      } else {
        deviation = h[ax.k] - h0[ax.k];
        sum += deviation;
        sum_sq += deviation * deviation;
        summary.max_abs_axial_deviation =
            std::max(summary.max_abs_axial_deviation, std::abs(deviation));
        ++finite_count;
        if (!(h[ax.i] * h[ax.i] + h[ax.j] * h[ax.j] >= min_projection_sq)) {
          status = DynamicStatus::kFieldAlongAxis;
        } else {
          // Unwrap against the previous angle itself, not the previous raw angle: the raw
          // angle is exact in (−π, π], so this never accumulates rounding.
          const double raw = rotationAngleAboutAxis(setup.axis, h0, h);
          theta += std::remainder(raw - theta, 2.0 * kPi);
        }
      }
      if (status != DynamicStatus::kOk) ++summary.held_samples;

      if (!out.acc_earth_mps2.empty()) {
        // R(θ)ᵀ · Ac by its two plane components (cheaper than forming C(t)), then M.
        const double c = std::cos(theta), s = std::sin(theta);
        Vec3 turned = acc[t];
        turned[ax.i] = c * acc[t][ax.i] + s * acc[t][ax.j];
        turned[ax.j] = -s * acc[t][ax.i] + c * acc[t][ax.j];
        out.acc_earth_mps2[t] = m * turned - gt;
      }
      if (!out.angle_deg.empty()) out.angle_deg[t] = theta * kDegPerRad;
      if (!out.axial_field_deviation.empty()) out.axial_field_deviation[t] = deviation;
      if (!out.sensor_to_earth.empty()) {
        out.sensor_to_earth[t] = quaternionFromMatrix(dynamicSensorToEarth(m, setup.axis, theta));
      }
      if (!out.status.empty()) out.status[t] = status;
    }
  }
  if (finite_count > 0) {
    summary.mean_axial_deviation = sum / static_cast<double>(finite_count);
    summary.rms_axial_deviation = std::sqrt(sum_sq / static_cast<double>(finite_count));
  }
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return summary;
}

Result<DynamicSeries> computeDynamic(std::span<const Vec3> acc, std::span<const Vec3> field,
                                     const DynamicSetup& setup,
                                     const AttitudeReferences& references,
                                     const ProgressCallback& progress) {
  if (field.size() != acc.size()) {
    return Error::processing("the acceleration has " + std::to_string(acc.size()) +
                             " samples but the field has " + std::to_string(field.size()));
  }
  DynamicSeries series;
  const std::size_t n = acc.size();
  series.angle_deg.resize(n);
  series.acc_earth_mps2.resize(n);
  series.axial_field_deviation.resize(n);
  series.status.resize(n);
  auto summary = computeDynamicInto(
      acc, field, setup, references,
      DynamicOutputs{series.angle_deg, series.acc_earth_mps2, series.axial_field_deviation, {},
                     series.status},
      progress);
  if (!summary.ok()) return summary.error();
  series.summary = *summary;
  return series;
}

}  // namespace geste::attitude
