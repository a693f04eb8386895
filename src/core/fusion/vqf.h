#pragma once
// VQF, the orientation filter of D. Laidig and T. Seel, "VQF: Highly Accurate IMU Orientation
// Estimation with Bias Estimation and Magnetic Disturbance Rejection", Information Fusion 91
// (2023), written from the paper's description:
// - gyroscope strapdown integration (exact exponential step of the bias-corrected rate) into an
//   almost-inertial frame I;
// - accelerometer correction: the specific force is taken into I, low-passed there (second-order
//   Butterworth, time constant tau_acc) — in I a transient acceleration averages out while
//   gravity stays put — and the inclination quaternion turns the low-passed vector onto the
//   vertical in one step each sample (the filter is the low-pass, not a gain);
// - gyroscope bias: a Kalman-like estimator on three states, fed at rest by the low-passed gyro
//   rate (rest: gyro and acc deviations from their own low-pass under thresholds for rest_min_s)
//   and in motion by the inclination correction seen through the low-passed rotation matrix;
// - magnetometer: heading correction δ about the vertical with first-order gain from tau_mag,
//   fast initial convergence (gain ≥ 1/N for the first samples), and disturbance rejection: the
//   field's norm and dip are compared with a reference learnt while undisturbed; a disturbed
//   field gets no correction for up to mag_max_rejection_s (then a reduced gain), and a new
//   steady field is accepted after mag_new_s of motion (mag_new_first_s for the first).
//
// Frames: the 6D output maps sensor → I' (I corrected in inclination: z up, heading arbitrary);
// the 9D output maps sensor → NWU (x magnetic north, y west, z up), Geste's earth frame, so δ is
// chosen to turn the horizontal field onto +x. (The authors' code chooses +y, ENU; the two differ
// by a constant Rz(90°) and behave identically.)
//
// Parameters (VqfParams), coefficients derived from them (VqfCoefficients), state (VqfState) and
// outputs are kept apart: state() / setState() save and restore a filter bit for bit, so a stream
// cut into blocks, or stopped and resumed, gives the same numbers as one offline pass.

#include <array>
#include <string>

#include "core/common/result.h"
#include "core/fusion/low_pass.h"
#include "core/fusion/quaternion.h"

namespace geste::fusion {

struct VqfParams {
  double tau_acc_s = 3.0;  // accelerometer low-pass time constant in I [s]
  double tau_mag_s = 9.0;  // heading correction time constant [s]

  bool motion_bias_estimation = true;    // bias from the inclination correction while moving
  bool rest_bias_estimation = true;      // rest detection and bias at rest
  bool mag_disturbance_rejection = true;  // norm/dip check of the field

  double bias_sigma_init_dps = 0.5;        // initial bias uncertainty σ [°/s]
  double bias_forgetting_time_s = 100.0;   // σ grows by 0.1 °/s in this time without updates [s]
  double bias_clip_dps = 2.0;              // |bias| and the update error are clipped here [°/s]
  double bias_sigma_motion_dps = 0.1;      // measurement σ of the motion update [°/s]
  double bias_vertical_forgetting_factor = 1e-4;  // weight of the vertical axis in motion [-]
  double bias_sigma_rest_dps = 0.03;       // measurement σ of the rest update [°/s]

  double rest_min_s = 1.5;             // rest is declared after this long below thresholds [s]
  double rest_filter_tau_s = 0.5;      // low-pass time constant of the rest detection [s]
  double rest_threshold_gyr_dps = 2.0;  // gyro deviation from its low-pass [°/s]
  double rest_threshold_acc_mps2 = 0.5;  // acc deviation from its low-pass [m/s²]

  double mag_current_tau_s = 0.05;       // low-pass of the field's norm and dip [s] (0: none)
  double mag_ref_tau_s = 20.0;           // adaptation of the accepted reference [s]
  double mag_norm_threshold = 0.1;       // relative norm deviation that is a disturbance [-]
  double mag_dip_threshold_deg = 10.0;   // dip deviation that is a disturbance [°]
  double mag_new_s = 20.0;               // a new field is accepted after this much motion [s]
  double mag_new_first_s = 5.0;          // ... the first one after this [s]
  double mag_new_min_gyr_dps = 20.0;     // "motion" for the acceptance: |ω| above this [°/s]
  double mag_min_undisturbed_s = 0.5;    // undisturbed this long before the field is trusted [s]
  double mag_max_rejection_s = 60.0;     // longest run of rejected corrections [s]
  double mag_rejection_factor = 2.0;     // gain divisor after that, and the recovery rate [-]

  bool isValid(std::string* why) const;
};

// Sample intervals of the three sensors [s] (all the same for one-rate data).
struct VqfRates {
  double gyr_ts_s = 0.0;
  double acc_ts_s = 0.0;
  double mag_ts_s = 0.0;
  static VqfRates uniform(double rate_hz) {
    return {1.0 / rate_hz, 1.0 / rate_hz, 1.0 / rate_hz};
  }
  bool isValid(std::string* why) const;
};

// Everything that changes from sample to sample.
struct VqfState {
  Quaternion gyr_quat;      // sensor → I (strapdown integration)
  Quaternion acc_quat;      // I → I' (inclination correction)
  double delta_rad = 0.0;   // heading of I' → NWU, in (−π, π]
  bool rest_detected = false;
  bool mag_disturbed = true;

  Vec3d last_acc_lp_inertial{};  // last low-passed specific force in I [m/s²]
  LowPassState<3> acc_lp;

  double k_mag_init = 1.0;            // the 1/N gain of the first samples (0 once done)
  double last_mag_disagreement_rad = 0.0;

  Vec3d bias_rps{};                   // gyro bias estimate [rad/s]
  // Bias covariance in (0.01 °/s)²: the scale the authors chose so the numbers stay near 1.
  std::array<double, 9> bias_p{};
  LowPassState<9> motion_bias_r_lp;   // low-passed rotation matrix (sensor → I'), row-major
  LowPassState<2> motion_bias_b_lp;   // low-passed R·b (x, y)

  std::array<double, 2> rest_last_squared_deviation{};  // gyro [rad²/s²], acc [m²/s⁴]
  double rest_time_s = 0.0;
  Vec3d rest_last_gyr_lp{};           // [rad/s]
  LowPassState<3> rest_gyr_lp;
  Vec3d rest_last_acc_lp{};           // [m/s²]
  LowPassState<3> rest_acc_lp;

  double mag_ref_norm = 0.0;          // accepted field norm [field unit]
  double mag_ref_dip_rad = 0.0;       // accepted dip [rad]
  double mag_undisturbed_s = 0.0;
  double mag_reject_s = 0.0;          // set to mag_max_rejection_s by reset()
  double mag_candidate_norm = -1.0;
  double mag_candidate_dip_rad = 0.0;
  double mag_candidate_s = 0.0;
  std::array<double, 2> mag_norm_dip{};  // current (low-passed) norm and dip
  LowPassState<2> mag_norm_dip_lp;

  bool operator==(const VqfState&) const = default;
};

// Derived once from the parameters and rates.
struct VqfCoefficients {
  VqfRates rates;
  LowPassCoefficients acc_lp;
  double k_mag = 0.0;
  double bias_p0 = 0.0;
  double bias_v = 0.0;
  double bias_motion_w = 0.0;
  double bias_vertical_w = 0.0;
  double bias_rest_w = 0.0;
  LowPassCoefficients rest_gyr_lp;
  LowPassCoefficients rest_acc_lp;
  double k_mag_ref = 0.0;
  LowPassCoefficients mag_norm_dip_lp;
};

class Vqf {
 public:
  // `params` and `rates` must be valid (asserted): check them with isValid first.
  Vqf(const VqfParams& params, const VqfRates& rates);

  // One sample: gyro [rad/s], specific force [m/s²] (about +9.81 on the axis pointing up at
  // rest), field in any unit (only its direction, norm ratio and dip are used). A [0 0 0]
  // accelerometer or field sample is skipped (a missing reading).
  void update(const Vec3d& gyr_rps, const Vec3d& acc_mps2);
  void update(const Vec3d& gyr_rps, const Vec3d& acc_mps2, const Vec3d& mag);
  // The three steps, for sensors sampled at different rates: updateGyr at the gyro rate, then
  // updateAcc and updateMag whenever those sensors deliver.
  void updateGyr(const Vec3d& gyr_rps);
  void updateAcc(const Vec3d& acc_mps2);
  void updateMag(const Vec3d& mag);

  Quaternion quat3d() const { return state_.gyr_quat; }             // sensor → I
  Quaternion quat6d() const { return state_.acc_quat * state_.gyr_quat; }  // sensor → I'
  Quaternion quat9d() const { return rotateHeading(quat6d(), state_.delta_rad); }  // → NWU
  Vec3d biasRps() const { return state_.bias_rps; }
  // σ of the bias estimate in its worst direction [rad/s] (a Gershgorin bound of P's largest
  // eigenvalue, capped at the initial σ).
  double biasSigmaRps() const;
  bool restDetected() const { return state_.rest_detected; }
  bool magDisturbed() const { return state_.mag_disturbed; }

  const VqfParams& params() const { return params_; }
  const VqfCoefficients& coefficients() const { return coeffs_; }
  const VqfState& state() const { return state_; }
  void setState(const VqfState& state) { state_ = state; }
  void reset();

  // Sets the bias estimate [rad/s] and, when sigma_rps > 0, its covariance to σ²·I.
  void setBias(const Vec3d& bias_rps, double sigma_rps);

 private:
  VqfParams params_;
  VqfCoefficients coeffs_;
  VqfState state_;
};

}  // namespace geste::fusion
