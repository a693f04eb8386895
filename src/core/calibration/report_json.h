#pragma once
// A calibration report as the calibration file's extra keys (docs/cli.md: "extra keys are
// welcome"), and as the short summary `geste calibrate` prints. The keys are documented in
// docs/calibration.md; readers ignore them, so adding one never breaks a script.

#include <optional>
#include <string>

#include "core/calibration/calibration_report.h"

namespace geste::calib {

// Where the calibration came from.
struct ReportContext {
  std::string source_file;                   // the session's path as given
  std::optional<std::string> source_sha256;  // hex digest of the session file's bytes
  std::optional<std::string> session_date;   // ISO 8601, from the file's metadata or mtime
  std::string created_utc;                   // when the calibration was made, ISO 8601 UTC
  ExtraJson additional;                      // more top-level keys (site, options), verbatim
};

// Fills report.calibration's extra keys (top level and per sensor); earlier extras are replaced.
void attachExtras(CalibrationReport& report, const ReportContext& context);

// Verdict, residuals before/after, coverage and what to do, in a few lines for a terminal.
std::string formatSummary(const CalibrationReport& report);

// The current time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utcNowIso8601();

}  // namespace geste::calib
