#pragma once
// A session's calibration: the transfer function of each 3-axis sensor and the supply it
// was made at. The file form is docs/cli.md's "geste-calibration" JSON (calibration_json.h).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/model/sensor_model.h"

namespace geste {

// Keys of a JSON object that the program does not interpret, kept as raw JSON text so a
// read-modify-write loses nothing: (key, serialized value).
using ExtraJson = std::vector<std::pair<std::string, std::string>>;

// The two 3-axis sensors of a session (the medallion's LIS3L02AQ and HMC1023).
enum class SensorKind : std::uint8_t { kAccelerometer, kMagnetometer };
std::string_view toString(SensorKind kind);  // "accelerometer" | "magnetometer"

// How an entry was made; toString() gives the file's "method" words (docs/cli.md
// "Calibration file").
enum class CalibrationMethod : std::uint8_t {
  kExtremum,   // Eq. 4–5: the extreme voltages per channel (docs/method.md §4)
  kEllipsoid,  // Eq. 6–7: an axis-aligned ellipsoid fit
  kFull,       // a 3×3 K and a bias (scale, cross-axis, soft iron)
  kTruth,      // the simulated device's exact parameters (geste simulate), not a fit
};
std::string_view toString(CalibrationMethod method);  // "extremum" | ... | "truth"
std::optional<CalibrationMethod> parseCalibrationMethod(std::string_view word);

struct SensorCalibration {
  LinearModel model;                  // always set: what converting uses
  std::optional<DiagonalModel> eq3;   // the O/S form, when the entry has one
  double reference_norm = 0.0;        // |A| the fit aimed at: g [m/s²] or 1 (field)
  // nullopt when the entry names no method, or one Geste does not know (then other_method).
  std::optional<CalibrationMethod> method;
  // The entry's "method" word when it is none of CalibrationMethod's (another program wrote
  // the file): kept, so writing the file back says what it said; empty otherwise.
  std::string other_method;
  ExtraJson extra;                    // residuals, coverage, sigma, verdict, ...
};

// The entry's "method" word as the file says it: toString(method), other_method, or "".
std::string methodWord(const SensorCalibration& sensor);

struct Calibration {
  double vcc_V = 5.0;  // supply used when the session has no Vcc channel [V]
  std::optional<SensorCalibration> accelerometer;
  std::optional<SensorCalibration> magnetometer;
  ExtraJson extra;     // top-level keys beyond format/version/vcc/accelerometer/magnetometer

  const std::optional<SensorCalibration>& sensor(SensorKind kind) const {
    return kind == SensorKind::kAccelerometer ? accelerometer : magnetometer;
  }
};

}  // namespace geste
