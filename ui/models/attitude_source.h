#pragma once
// The attitude the 3-D medallion view shows, as a function of time: the pipeline's result
// (ProcessingState's run) gives it once a session is processed; before that
// there is none and the view says "no attitude yet". The view never computes an attitude.

#include <functional>
#include <memory>
#include <optional>

#include "core/pipeline/processing_result.h"

namespace geste::app {

// A unit quaternion (Hamilton, w ≥ 0) rotating sensor coordinates into the earth frame NWU
// (x north, y west, z up): v_earth = q · v_sensor · q*. Identity = the box lying flat, its x
// to the north.
struct Attitude {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Attitude&, const Attitude&) = default;
};

// The attitude at time t [s], or nullopt where there is none (no result, outside it, a sample
// flagged kFlagNoAttitude).
using AttitudeAt = std::function<std::optional<Attitude>(double t_s)>;

// From a pipeline result's quaternion (q_w..q_z, both modes), at the sample nearest to t.
// An empty function when the result has no quaternion.
AttitudeAt attitudeFromResult(std::shared_ptr<const pipeline::ProcessingResult> result);

// Z-Y-X Euler angles (docs/cli.md, "Euler angles": C = Rz(yaw)·Ry(pitch)·Rx(roll)) as a quaternion, for
// tests and for showing a known pose.
Attitude attitudeFromEulerDeg(double roll_deg, double pitch_deg, double yaw_deg);

}  // namespace geste::app
