#pragma once
// A session's calibration: the transfer function of each 3-axis sensor and the supply it
// was made at. The file form is interfaces.md's "geste-calibration" JSON (calibration_json.h).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/model/sensor_model.h"

namespace geste {

// Keys of a JSON object that the program does not interpret, kept as raw JSON text so a
// read-modify-write loses nothing: (key, serialized value).
using ExtraJson = std::vector<std::pair<std::string, std::string>>;

struct SensorCalibration {
  LinearModel model;                  // always set: what converting uses
  std::optional<DiagonalModel> eq3;   // the O/S form, when the entry has one
  double reference_norm = 0.0;        // |A| the fit aimed at: g [m/s²] or 1 (field)
  std::string method;                 // "extremum" | "ellipsoid" | "full" | "" (unknown)
  ExtraJson extra;                    // residuals, coverage, sigma, verdict, ...
};

struct Calibration {
  double vcc_V = 5.0;  // supply used when the session has no Vcc channel [V]
  std::optional<SensorCalibration> accelerometer;
  std::optional<SensorCalibration> magnetometer;
  ExtraJson extra;     // top-level keys beyond format/version/vcc/accelerometer/magnetometer
};

}  // namespace geste
