#pragma once
// The calibration file: docs/cli.md's "geste-calibration" JSON, version 1.
//
//   {"format": "geste-calibration", "version": 1, "vcc": 5.0,
//    "accelerometer": {"O": [..3], "S": [..3], "reference_norm": 9.81, "method": "ellipsoid"},
//    "magnetometer":  {"K": [[..3],[..3],[..3]], "b": [..3], ...}}
//
// Reading is strict about what the program uses (a key it knows with a malformed value is
// refused with a message naming the key: "cal.json: accelerometer.S: expected 3 finite numbers,
// found 2") and tolerant of the rest (unknown keys are kept verbatim in `extra`, so a
// read-modify-write round trip loses nothing). Writing reproduces every double exactly.
//
// nlohmann-json does the parsing and number formatting; it stays out of this header so that
// code including the model does not pay for it at compile time.

#include <string>
#include <string_view>

#include "core/common/result.h"
#include "core/model/calibration.h"

namespace geste {

// Parses the JSON text of a calibration file. `source_name` (usually the file name) starts
// every error message; JSON syntax errors carry its line and column (1-based, characters).
Result<Calibration> parseCalibrationJson(std::string_view text, std::string_view source_name);

// Reads and parses a calibration file (errors name `path`).
Result<Calibration> readCalibrationFile(const std::string& path);

// The text of an extra key that holds a JSON string ("verdict": "good" gives "good"); "" when
// the key is absent or holds something else. The doors show the report's words this way.
std::string extraString(const ExtraJson& extra, std::string_view key);

// What a writer would refuse: a non-finite or non-positive vcc, a sensor model that is not
// finite and invertible, an Eq. 3 form with a zero or non-finite O/S. The message names the key.
Status validateCalibration(const Calibration& calibration);

// The file's text: 2-space indent, keys in docs/cli.md's order (format, version, vcc,
// accelerometer, magnetometer, then the extra keys in their order), numbers as the shortest
// text that reads back as the same double. A sensor is written as O and S when its model is
// the Eq. 3 form of those exact numbers, as K and b when it has cross-axis terms, and as all
// four when O/S alone would not give back the same K and b bit for bit (see the .cpp).
// Ends with a newline. Does not validate (see validateCalibration).
std::string calibrationToJson(const Calibration& calibration);

// Validates, then writes calibrationToJson() atomically: a temporary file in the same folder,
// flushed, then renamed over `path`. On any failure `path` is untouched and no temporary is
// left behind.
Status writeCalibrationFile(const std::string& path, const Calibration& calibration);

}  // namespace geste
