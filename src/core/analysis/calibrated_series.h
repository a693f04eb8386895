#pragma once
// A session's voltages turned into physical readings, sample by sample: the accelerometer in
// m/s² and the normalised field, both in the sensor frame. What every analysis (and the
// pipeline) starts from.
//
// Medallion (ratiometric) profile: Eq. 3 / the linear model A = K (V/Vcc − b) with, per sample,
// the measured supply (the session's vcc channel) when there is one, else the calibration's vcc.
// Using the measured Vcc is what makes the model ratiometric (docs/method.md §3): a supply that
// sags by 1 % moves every zero level by 1 %, and dividing by the sample's own Vcc removes it.
// Generic profile: the channels already are physical readings (Vcc ≡ 1); a calibration entry,
// when present, is still applied (A = K (reading − b)), and without one the readings are used
// as they are, an accelerometer channel whose unit is "g" being converted with the standard
// gravity 9.80665 m/s² (the unit's definition, not the site's g).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/model/calibration.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"

namespace geste::analysis {

enum class VccSource {
  kChannelWhenPresent,  // the session's "vcc" channel per sample, else the calibration's vcc
  kCalibration,         // always the calibration's vcc (a noisy or badly wired vcc channel)
};

struct ApplyCalibrationOptions {
  VccSource vcc_source = VccSource::kChannelWhenPresent;
  // A logged supply below this is refused [V]: a disconnected vcc input reads ≈ 0 V and would
  // blow every ratio V/Vcc up instead of failing. The medallion runs at 3–5 V.
  double min_vcc_V = 1.0;

  bool isValid(std::string* why) const;  // min_vcc_V finite and > 0
};

// The standard gravity that defines the unit "g" [m/s²] (CGPM 1901), for generic readings in g.
inline constexpr double kStandardGravity_mps2 = 9.80665;

struct CalibratedSeries {
  TimeBase time;                        // the session's time base, unchanged
  std::vector<Vec3> acc_sensor_mps2;    // specific force, sensor frame [m/s²]
  std::vector<Vec3> field_sensor_unit;  // earth field, sensor frame [normalised field unit]
  // The supply each sample was converted with [V]: the vcc channel, the calibration's vcc, or
  // 1 for generic readings.
  std::vector<double> vcc_V;
  bool vcc_from_channel = false;        // vcc_V came from the session's vcc channel
  std::vector<std::string> warnings;    // e.g. "no vcc channel: the calibration's 5 V is used"

  std::size_t size() const { return acc_sensor_mps2.size(); }
};

// Applies `calibration` to the session's ax ay az hx hy hz channels (and vcc). Errors
// (ErrorKind::kInput) name what is missing: the channels ("missing channels hy, hz"), the
// calibration's entry for a ratiometric profile ("the calibration has no magnetometer entry"),
// or a vcc sample that is not finite or below min_vcc_V (with its row and time).
Result<CalibratedSeries> applyCalibration(const Session& session, const Calibration& calibration,
                                          const SensorProfile& profile,
                                          const ApplyCalibrationOptions& options = {});

// The three voltage channels of one sensor per sample (ax ay az or hx hy hz) and the supply the
// conversion used, for code that needs the raw voltages (the Eq. 8–9 uncertainty). Same
// errors as applyCalibration for missing channels and bad vcc samples.
struct SensorVolts {
  std::vector<Vec3> volts;    // [V] (or the generic reading)
  std::vector<double> vcc_V;  // [V]
  bool vcc_from_channel = false;
};
Result<SensorVolts> sensorVolts(const Session& session, SensorKind sensor,
                                double calibration_vcc_V, const SensorProfile& profile,
                                const ApplyCalibrationOptions& options = {});

}  // namespace geste::analysis
