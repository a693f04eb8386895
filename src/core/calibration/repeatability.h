#pragma once
// Repeatability of a sensor's calibration over N calibrations, as the report's table
// (docs/method.md §4: mean and standard deviation of every S and O, per method), and its drift
// over time (a linear trend of each parameter against the sessions' dates). The CLI feeds it calibrations
// made from N sessions (or read from calibration files); this only does the statistics and
// the text, CSV and JSON renderings.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration_options.h"
#include "core/model/calibration.h"

namespace geste::calib {

inline constexpr std::array<const char*, 6> kEq3ParameterNames = {"Sx", "Sy", "Sz",
                                                                  "Ox", "Oy", "Oz"};

struct RepeatabilityEntry {
  std::string label;                  // the session's (or calibration file's) name
  std::optional<double> time_unix_s;  // when the session was recorded (drift); nullopt = unknown
  std::string method;                 // "extremum", "ellipsoid", "full", or a file's method
  std::optional<SensorCalibration> accelerometer;
  std::optional<SensorCalibration> magnetometer;
};

// S and O of a sensor entry: its Eq. 3 form, or for a full model diag(K) and 1/b (the Eq. 3
// numbers the same device would have without cross-axis terms, to first order).
std::array<double, 6> eq3Parameters(const SensorCalibration& sensor);

struct ParameterStats {
  double mean = 0.0;
  double stddev = 0.0;  // sample standard deviation (N − 1), as the report's table
  std::size_t n = 0;
};

struct RepeatabilityRow {
  SensorKind sensor = SensorKind::kMagnetometer;
  std::string method;
  std::array<ParameterStats, 6> stats;  // kEq3ParameterNames order
};

struct DriftTrend {
  SensorKind sensor = SensorKind::kMagnetometer;
  std::string method;
  std::size_t parameter = 0;       // index into kEq3ParameterNames
  double slope_per_day = 0.0;      // least-squares slope [parameter unit per day]
  double slope_sigma_per_day = 0.0;  // its standard error (residual-based)
  double value_at_first = 0.0;     // the trend's value at the first session
  double first_unix_s = 0.0;
  double span_days = 0.0;          // last − first session
  std::size_t n = 0;
};

struct RepeatabilityTable {
  std::size_t calibrations = 0;
  std::vector<RepeatabilityRow> rows;  // magnetometer rows first, then accelerometer (report order)
  std::vector<DriftTrend> drift;       // only for (sensor, method) with ≥ 3 dated sessions
                                       // spread over time
  std::vector<RepeatabilityEntry> entries;  // the input, for the JSON's per-session values
};

RepeatabilityTable computeRepeatability(const std::vector<RepeatabilityEntry>& entries);

// The report's layout: one block per sensor, a mean row and a std row per method; then drift.
std::string repeatabilityText(const RepeatabilityTable& table);
// One table: sensor,method,statistic,Sx,Sy,Sz,Ox,Oy,Oz with statistic mean | std | n |
// slope_per_day | slope_sigma_per_day.
std::string repeatabilityCsv(const RepeatabilityTable& table);
// {"calibrations": N, "table": [...], "drift": [...], "sessions": [...]}.
std::string repeatabilityJson(const RepeatabilityTable& table);

}  // namespace geste::calib
