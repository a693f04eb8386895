#pragma once
// The report's kinematic chain (Fig. 1, docs/method.md §7): v = v0 + ∫a dt, x = x0 + ∫v dt,
// F = m·a, P = F·v, W = ∫P dt, on an earth-frame motion acceleration (gravity removed).
//
// Integration turns every bias into a drift (a 0.01 m/s² bias is 3 cm/s after 3 s), so drift
// control is part of the job. Zero-velocity updates (ZUPT): at each static period the velocity
// is 0; between two still instants — the last sample of one period and the first of the next —
// the acceleration is integrated from v = 0 and the linear ramp that brings the velocity back to
// 0 at the far end is subtracted (the report's drift control). The ramp's slope is the residual
// drift of that segment [m/s per s]: the mean acceleration error over it, what the calibration,
// the attitude and the noise left. Before the first period the velocity is anchored at its
// first sample (integrated backwards from v = 0); after the last one it is integrated forwards
// from v = 0 with nothing to correct it (that open segment's drift is unknown: NaN).
// Position integrates the corrected velocity, from initial_position_m at the first sample.
// Without static periods (or with zero_velocity_updates off) the velocity starts at
// initial_velocity_mps. An optional zero-phase Butterworth high-pass on the velocity and on the
// position removes what drift remains when there is no still instant to anchor to (cyclic
// motion); it also removes any true slow motion, so it is off by default.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/integration.h"
#include "core/analysis/static_periods.h"
#include "core/common/math_types.h"
#include "core/common/result.h"

namespace geste::analysis {

struct KinematicsOptions {
  IntegrationRule rule = IntegrationRule::kTrapezoid;
  bool zero_velocity_updates = true;  // ZUPT at the still ranges given
  // −3 dB cut-off of the zero-phase high-pass applied to the velocity and to the position
  // [Hz]; 0 = off.
  double highpass_hz = 0.0;
  int highpass_order = 2;             // Butterworth order of that high-pass, 1..10
  Vec3 initial_velocity_mps = Vec3::Zero();  // used only when no still range anchors it
  Vec3 initial_position_m = Vec3::Zero();    // position at the first sample [m]
  // Mass moved [kg]: with it, force, power and work are computed.
  std::optional<double> mass_kg;
  // true: F = m (a + Gt), the force applied to carry the mass against gravity (a bar's force,
  // what the MYOTEST reports); false: F = m a, the report's Fig. 1 (net force of the motion).
  bool force_includes_gravity = false;
  Vec3 gravity_earth_mps2 = Vec3(0.0, 0.0, kSeedGravity_mps2);  // Gt, NWU [m/s²]

  bool isValid(std::string* why) const;
};

// One motion segment between two still instants.
struct ZuptSegment {
  std::size_t from_sample = 0;  // the last still sample before the motion
  std::size_t to_sample = 0;    // the first still sample after it (n − 1 for the open end)
  double start_s = 0.0;         // from_sample's time, counted from the first sample [s]
  double end_s = 0.0;           // to_sample's time, counted from the first sample [s]
  // false: before the first or after the last still period (anchored at one end only, so
  // not corrected)
  bool closed = true;
  // Slope of the ramp removed: the mean acceleration error over the segment [m/s per s]
  // (NaN for an open segment).
  Vec3 residual_drift_mps2 = Vec3::Zero();
  // The uncorrected velocity at the far still instant: slope × duration [m/s].
  Vec3 velocity_misclosure_mps = Vec3::Zero();
};

struct KinematicsResult {
  std::vector<Vec3> velocity_mps;  // earth frame
  std::vector<Vec3> position_m;
  std::vector<Vec3> force_N;       // empty without a mass
  std::vector<double> power_W;     // F·v; empty without a mass
  std::vector<double> work_J;      // ∫P dt from the first sample; empty without a mass
  std::vector<ZuptSegment> segments;  // empty without ZUPT
  // The largest |residual drift| over the closed segments [m/s²] (0 when there are none).
  double max_residual_drift_mps2 = 0.0;
};

// `acc_earth_mps2`: motion acceleration (gravity removed), earth frame, uniform sampling at
// sample_rate_hz. `still`: sorted, non-overlapping sample ranges inside the series (e.g.
// sampleRanges(detectStaticPeriods(...))). Errors: invalid options, a rate that is not
// finite and > 0, still ranges out of order or out of bounds, non-finite accelerations, a
// series too short for the high-pass.
Result<KinematicsResult> integrateKinematics(std::span<const Vec3> acc_earth_mps2,
                                             double sample_rate_hz,
                                             std::span<const SampleRange> still,
                                             const KinematicsOptions& options = {});

// at = C · Ac − Gt for a fixed attitude C (sensor → earth): the earth-frame motion
// acceleration of a sensor that does not turn (a guided bar), e.g. with C from the first static
// period's mean vectors.
std::vector<Vec3> earthMotionAcceleration(std::span<const Vec3> acc_sensor_mps2,
                                          const Mat3& sensor_to_earth,
                                          const Vec3& gravity_earth_mps2);

}  // namespace geste::analysis
