#pragma once
// Rotations of the attitude module and their three faces: the 3×3 matrix, the unit
// quaternion and the Z-Y-X Euler angles (docs/method.md §2, docs/cli.md "Euler angles").
//
// Conventions, everywhere in Geste:
// - C maps sensor → earth (NWU: x north, y west, z up): v_earth = C · v_sensor.
// - Rotations are active and right-handed: Rz(a) turns the x axis toward y by a.
// - Euler Z-Y-X: C = Rz(yaw) · Ry(pitch) · Rx(roll); roll about x, pitch about y, yaw about z;
//   degrees; roll and yaw in (−180, 180], pitch in [−90, 90].
// - Quaternions are Hamilton's (w, x, y, z) with C = R(q) (Eigen's convention), unit norm,
//   returned with w ≥ 0 (q and −q are the same rotation).
// - Gimbal lock: when cos(pitch) is below kGimbalLockCosine the matrix only fixes yaw − roll
//   (pitch = +90°) or yaw + roll (pitch = −90°); the convention is then roll = 0, pitch = ±90°
//   exactly and the whole rotation about the vertical in yaw. Away from it roll and yaw are
//   read so that the matrix is reproduced even when they are ill-conditioned (Day's method).

#include <Eigen/Geometry>

#include "core/common/math_types.h"

namespace geste::attitude {

using Quat = Eigen::Quaterniond;

// Below this cos(pitch) (pitch within ~6e-12° of ±90°) the roll is unobservable at double
// precision and set to 0. Forcing roll = 0 moves the matrix by at most 2 · kGimbalLockCosine,
// so the round trip stays within 1e-12; a larger neighbourhood (1e-6, say) would break it.
inline constexpr double kGimbalLockCosine = 1e-13;

struct EulerZyxDeg {
  double roll_deg = 0.0;   // about the sensor x axis, (−180, 180]
  double pitch_deg = 0.0;  // about y, [−90, 90]
  double yaw_deg = 0.0;    // about the earth z (up) axis, from north toward west, (−180, 180]
};

// sin and cos of an angle in degrees, exact at multiples of 90° (cos 90° is 0, not 6e-17),
// so a pose built from "pitch = 90" really is at the gimbal lock. The argument is reduced
// exactly (remquo) before converting to radians.
void sinCosDeg(double angle_deg, double* sin_out, double* cos_out);

// The same angle in (−180, 180]: 180 stays 180 and −180 becomes 180.
double wrapDeg180(double angle_deg);

// Elementary active rotations by an angle [rad].
Mat3 rotationX(double angle_rad);
Mat3 rotationY(double angle_rad);
Mat3 rotationZ(double angle_rad);

Mat3 matrixFromEuler(const EulerZyxDeg& euler);
// For a rotation matrix (orthonormal, det +1). A nearly orthonormal matrix (the report's raw
// M) gives angles read from its entries, which is what the report did.
EulerZyxDeg eulerFromMatrix(const Mat3& sensor_to_earth);

// Unit quaternion with w ≥ 0 (Shepperd's method through Eigen, then normalised). For a nearly
// orthonormal matrix (the report's raw M) it is the quaternion of a nearby rotation, not the
// nearest one (that would be the polar factor, i.e. an SVD).
Quat quaternionFromMatrix(const Mat3& sensor_to_earth);
Mat3 matrixFromQuaternion(const Quat& q);  // normalises q first
Quat quaternionFromEuler(const EulerZyxDeg& euler);
EulerZyxDeg eulerFromQuaternion(const Quat& q);

// The rotation vector (axis · angle [rad], angle in [0, π]) of a rotation matrix: the log map,
// used to measure small attitude errors, e.g. rotationVector(C_est · C_trueᵀ).
Vec3 rotationVector(const Mat3& rotation);

}  // namespace geste::attitude
