#pragma once
// Weight training on a guided bar (the report's second field study, after the MYOTEST):
// the sensor rides on the bar, which moves along one fixed line and does not turn. From the
// acceleration alone: the reps, and per rep the velocity, the range of motion, the force and
// the power of the concentric (lifting) phase, the eccentric (lowering) phase and the time
// under tension; for the set, the velocity loss that velocity-based training stops a set on.
//
// The chain: the first still period (the bar racked or held before the set) gives the
// attitude C (TRIAD of its mean gravity and field) and the gravity the sensor measures there,
// |G0|; the earth-frame motion acceleration is a = C·A − (0, 0, |G0|) (subtracting the
// measured gravity rather than the nominal one removes the calibration's norm error); the
// velocity integrates it with zero-velocity updates at every still period and at every
// bottom turnaround between reps that follow each other without a pause (the velocity is 0
// there too: the ZUPT at each rep's end); everything is then projected on the guide.
// Concentric = velocity along the guide > 0 (upwards), eccentric = < 0. Phase boundaries
// are the velocity's zero crossings, interpolated between samples.
//
// Power is F·v with F = m·(a + g) along the guide: the force that carries the load against
// gravity (the MYOTEST's figure), not the net force m·a of the report's Fig. 1 — the net
// force's mean over a concentric phase is 0 (the bar starts and ends at rest).

#include <optional>
#include <string>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/protocols/protocol_session.h"

namespace geste::protocols {

struct LiftingOptions {
  std::optional<double> mass_kg;      // the load (bar + plates) [kg]; power and force need it
  // The sensor axis along the guide (0 x, 1 y, 2 z), its direction in the earth frame taken
  // from the reference attitude and signed so that up is positive; nullopt = the earth
  // vertical (a vertical guide: smith machine, guided squat rack).
  std::optional<int> guide_sensor_axis;
  double min_reference_still_s = 0.5;  // the still period that gives C and |G0| [s]
  // A concentric (or eccentric) phase counts only if its peak speed reaches this [m/s] and
  // its travel this [m]: below, it is the bar being adjusted in the hands, or noise.
  double min_peak_velocity_mps = 0.15;
  double min_range_m = 0.10;
  // The velocity loss of the set is computed on the reps' mean concentric velocity (the
  // convention of velocity-based training); the peak-velocity loss is given as well.

  bool isValid(std::string* why) const;
};

struct LiftingRep {
  int number = 0;                      // 1-based, in time order
  // Concentric phase (upwards) [s, session time]
  double start_s = 0.0;
  double end_s = 0.0;
  double peak_velocity_mps = 0.0;      // highest upward speed
  double mean_velocity_mps = 0.0;      // mean over the phase
  double range_m = 0.0;                // travel of the phase
  double peak_power_W = 0.0;           // NaN without a mass
  double mean_power_W = 0.0;           // NaN without a mass
  double peak_force_N = 0.0;           // NaN without a mass
  double concentric_s = 0.0;           // end − start [s]
  // Eccentric phase (downwards) paired with it; NaN when the set ends without one.
  double eccentric_start_s = 0.0;
  double eccentric_end_s = 0.0;
  double eccentric_s = 0.0;
  double eccentric_peak_velocity_mps = 0.0;  // highest downward speed (positive number)
  double eccentric_mean_velocity_mps = 0.0;  // mean downward speed (positive number)
  double eccentric_range_m = 0.0;            // downward travel (positive number)
  double time_under_tension_s = 0.0;   // concentric + eccentric [s]
  // |Residual drift| of the ZUPT segment holding the rep [m/s²]: what the integration had
  // to remove; above ≈ 0.05 m/s² the calibration or the still detection is suspect.
  double residual_drift_mps2 = 0.0;
};

struct LiftingSet {
  int reps = 0;
  double best_mean_velocity_mps = 0.0;   // the fastest rep's mean concentric velocity
  double last_mean_velocity_mps = 0.0;
  // (best − last) / best × 100 on the mean concentric velocity [%] (0 with one rep)
  double velocity_loss_pct = 0.0;
  double peak_velocity_loss_pct = 0.0;   // the same on the peak velocity [%]
  double mean_velocity_mps = 0.0;        // mean over the reps
  double mean_power_W = 0.0;             // mean over the reps; NaN without a mass
  double time_under_tension_s = 0.0;     // sum over the reps [s]
};

struct LiftingResult {
  std::optional<double> mass_kg;
  Vec3 guide_earth = Vec3::UnitZ();      // unit direction of the guide, NWU (up positive)
  double reference_gravity_mps2 = 0.0;   // |G0| of the reference still period
  double reference_start_s = 0.0;        // that period [s]
  double reference_end_s = 0.0;
  std::vector<LiftingRep> reps;
  LiftingSet set;
  // Curves along the guide, one per sample (for plots): velocity [m/s], position [m],
  // acceleration [m/s²], power [W] (empty without a mass).
  std::vector<double> velocity_mps, position_m, acceleration_mps2, power_W;
  std::vector<std::string> warnings;
};

// Errors: invalid options (kUsage); no still period of min_reference_still_s to take the
// attitude from (kProcessing, saying to hold the bar still before the set).
Result<LiftingResult> analyzeLifting(const ProtocolSession& session,
                                     const LiftingOptions& options = {});

}  // namespace geste::protocols
