#pragma once
// The two classic complementary orientation filters, in double precision, in the forms the BROAD
// benchmark scores (its example code runs the authors' public C versions):
// - Madgwick (S. Madgwick, "An efficient orientation filter for inertial and inertial/magnetic
//   sensor arrays", 2010): one normalised gradient-descent step of the gravity (and field)
//   misfit per sample, weighted by beta, subtracted from the gyro's quaternion derivative;
// - Mahony (R. Mahony et al., "Nonlinear complementary filters on the special orthogonal group",
//   IEEE TAC 2008): the cross product of measured and predicted directions fed back to the rate
//   through a proportional gain Kp and an integral gain Ki (which estimates the gyro bias).
// Both integrate the quaternion derivative with a first-order (Euler) step and renormalise, as
// the published versions do, so their errors on BROAD are the published ones. The field
// reference is re-derived every sample from the measured field turned into earth coordinates
// (its horizontal part on +x): the earth frame is NWU, x magnetic north, z up.
// Initial orientation: from the first accelerometer and magnetometer sample (TRIAD), as the
// benchmark's example does, or identity when the caller has nothing better.

#include <string>

#include "core/fusion/quaternion.h"

namespace geste::fusion {

struct MadgwickParams {
  double beta = 0.12;  // gradient step gain [rad/s]; BROAD's best single value over its trials
  bool isValid(std::string* why) const;
};

struct MadgwickState {
  Quaternion q;              // sensor → NWU
  bool initialized = false;  // q set from a first sample (see OrientationFilter)
  bool operator==(const MadgwickState&) const = default;
};

class Madgwick {
 public:
  Madgwick(const MadgwickParams& params, double ts_s);
  void update(const Vec3d& gyr_rps, const Vec3d& acc_mps2);  // 6D (IMU)
  void update(const Vec3d& gyr_rps, const Vec3d& acc_mps2, const Vec3d& mag);  // 9D
  Quaternion quaternion() const { return state_.q; }
  const MadgwickState& state() const { return state_; }
  void setState(const MadgwickState& state) { state_ = state; }
  const MadgwickParams& params() const { return params_; }

 private:
  MadgwickParams params_;
  double ts_s_;
  MadgwickState state_;
};

struct MahonyParams {
  double kp = 0.74;    // proportional gain [rad/s]; BROAD's best single pair over its trials
  double ki = 0.0012;  // integral gain [rad/s²]
  bool isValid(std::string* why) const;
};

struct MahonyState {
  Quaternion q;       // sensor → NWU
  bool initialized = false;  // q set from a first sample (see OrientationFilter)
  Vec3d integral{};   // integral feedback 2·Ki·∫e dt [rad/s] (the negated bias estimate)
  bool operator==(const MahonyState&) const = default;
};

class Mahony {
 public:
  Mahony(const MahonyParams& params, double ts_s);
  void update(const Vec3d& gyr_rps, const Vec3d& acc_mps2);
  void update(const Vec3d& gyr_rps, const Vec3d& acc_mps2, const Vec3d& mag);
  Quaternion quaternion() const { return state_.q; }
  const MahonyState& state() const { return state_; }
  void setState(const MahonyState& state) { state_ = state; }
  const MahonyParams& params() const { return params_; }

 private:
  void integrate(Vec3d rate_rps);
  MahonyParams params_;
  double ts_s_;
  MahonyState state_;
};

// The orientation (sensor → NWU) whose z axis is along the specific force and whose x axis is
// the horizontal part of the field (TRIAD). Identity when either vector is zero or they are
// parallel.
Quaternion orientationFromAccMag(const Vec3d& acc_mps2, const Vec3d& mag);
// The orientation with z along the specific force and the smallest rotation from the sensor's
// axes (heading 0 in the sense of the 6D filters).
Quaternion orientationFromAcc(const Vec3d& acc_mps2);

}  // namespace geste::fusion
