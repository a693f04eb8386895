#pragma once
// Vector and matrix types of the core. Frames and units go in the variable names
// (acc_sensor_mps2, field_earth_unit, ...), per the house style.

#include <Eigen/Core>

namespace geste {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

enum class Frame { kSensor, kEarthNWU };

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;
// The report's gravity constant [m/s²]; a site's normal gravity replaces it when given.
inline constexpr double kSeedGravity_mps2 = 9.81;
// The report's magnetic inclination for Paris [deg].
inline constexpr double kSeedInclination_deg = 64.0;

}  // namespace geste
