#pragma once
// What every protocol analysis starts from: a session's calibrated readings (sensor frame),
// its still periods, and the Earth references the attitude is solved against. Built once per
// session and shared by the protocols (lifting, archery, holds, cyclic), so the CLI, the
// report and the workbench see the same still periods and the same numbers.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/calibrated_series.h"
#include "core/analysis/static_periods.h"
#include "core/attitude/references.h"
#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/model/calibration.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"

namespace geste::protocols {

struct ProtocolSessionOptions {
  analysis::ApplyCalibrationOptions apply;        // vcc channel or constant
  attitude::AttitudeReferences references = attitude::AttitudeReferences::reportDefaults();  // Gt, Ht
  analysis::StaticPeriodOptions static_periods;   // the still periods (ZUPT, holds, phases)

  bool isValid(std::string* why) const;
};

struct ProtocolSession {
  TimeBase time;                        // the session's
  double sample_rate_hz = 0.0;          // 1 / mean step [Hz]
  std::vector<Vec3> acc_sensor_mps2;    // calibrated specific force, sensor frame [m/s²]
  std::vector<Vec3> field_sensor_unit;  // calibrated field, sensor frame [field unit]
  std::vector<analysis::StaticPeriod> still;  // detected still periods, in order
  attitude::AttitudeReferences references;
  std::vector<std::string> warnings;    // from the calibration and the time base

  std::size_t size() const { return acc_sensor_mps2.size(); }
  double gravityMps2() const { return references.gravity_earth_mps2.norm(); }
};

// Calibrates `session` (a calibration is required for a ratiometric profile; a generic
// profile without one uses its readings as they are) and finds its still periods.
// Errors: invalid options (kUsage), missing channels or calibration entries (kInput), fewer
// than 3 samples or a non-positive rate (kInput).
Result<ProtocolSession> prepareSession(const Session& session,
                                       const std::optional<Calibration>& calibration,
                                       const SensorProfile& profile,
                                       const ProtocolSessionOptions& options = {});

// The same from readings that are already physical (tests, the simulator's truth, a live
// buffer): acc [m/s²] and field, sensor frame, on `time`.
Result<ProtocolSession> prepareReadings(std::vector<Vec3> acc_sensor_mps2,
                                        std::vector<Vec3> field_sensor_unit, TimeBase time,
                                        const ProtocolSessionOptions& options = {});

// The rotation sensor → earth (NWU) from a still period's mean vectors (TRIAD), or an error
// when the pair gives no attitude (gravity and field parallel, a zero vector).
Result<Mat3> stillAttitude(const analysis::StaticPeriod& period,
                           const attitude::AttitudeReferences& references);

// Z-Y-X angles of a rotation sensor → earth [deg]: roll, pitch, yaw.
Vec3 eulerDeg(const Mat3& sensor_to_earth);

// The index of the first sample at or after time t_s (size() when past the end).
std::size_t sampleAtOrAfter(const TimeBase& time, double t_s);

}  // namespace geste::protocols
