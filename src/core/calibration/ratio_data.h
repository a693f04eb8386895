#pragma once
// The calibration works in the ratio space r = V / Vcc (docs/method.md §3, Eq. 3 rewritten
// A = S·(r − 1/O)): with the supply measured per sample (the vcc channel) the supply noise and
// drift cancel, since the sensor's outputs are ratiometric; without a vcc channel the profile's
// nominal supply is used. A profile whose channels are already physical (generic) has Vcc ≡ 1.

#include <string>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"

namespace geste::calib {

struct RatioSeries {
  std::vector<Vec3> accelerometer;  // (ax, ay, az) / Vcc; empty when not asked for
  std::vector<Vec3> magnetometer;   // (hx, hy, hz) / Vcc; empty when not asked for
  double rate_hz = 0.0;     // the session's rate, or 1 / mean step for explicit times [Hz]
  double start_s = 0.0;     // time of the first sample [s]
  bool vcc_measured = false;  // a vcc channel was used
  double vcc_mean_V = 0.0;  // mean supply over the session (the nominal one when not measured)
  std::size_t size() const;
  double timeOf(std::size_t i) const { return start_s + static_cast<double>(i) / rate_hz; }
};

// Reads ax ay az (when `accelerometer`) and hx hy hz (when `magnetometer`) and vcc from the
// session. Errors (kInput, naming the session's file) for a missing channel, a non-finite
// value or a supply that is not positive (with the sample index and time), fewer than 10
// samples, or a time base without a usable rate.
Result<RatioSeries> ratiosFromSession(const Session& session, const SensorProfile& profile,
                                      bool accelerometer, bool magnetometer);

}  // namespace geste::calib
