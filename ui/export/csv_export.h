#pragma once
// The workbench's CSV export: chosen curves of ExportCurves, over the whole session or a
// range of it, on the result's one time base, in a dialect preset, with or without the
// pipeline's `# key: value` description of the run. The standard dialect of a whole-session
// export of the CLI's columns goes through io::writeCsv with the pipeline's exportTable
// columns, so it is `geste attitude` / `geste dynamic`'s file byte for byte
// (tests/ui/export_csv_test.cpp runs the CLI and compares).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ui/export/export_curves.h"
#include "ui/plot/time_range.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/io/csv_dialect_writer.h"

namespace geste::app {

struct ProcessedRun;

struct CsvExportRequest {
  std::string path;                  // the file to write (replaced atomically)
  std::vector<std::string> columns;  // ExportCurve::column values; written in ExportCurves order
  std::optional<TimeRange> range;    // session time [s]; nullopt = the whole session
  io::CsvDialect dialect;            // io::standardCsvDialect() = docs/cli.md, "Output CSV"
  // `# key: value` lines first (the pipeline's describeRun, plus the range when there is one).
  std::vector<std::pair<std::string, std::string>> metadata;

  bool isValid(std::string* why) const;
};

// The rows [first, last) of `time` whose times fall in `range` (both ends included).
std::pair<std::size_t, std::size_t> rowsIn(const TimeBase& time, const TimeRange& range);

// Writes the request. Errors: an unknown column or none (kUsage), an empty range (kUsage), the
// writer's (kIo, kProcessing), kCancelled when `progress` answered false (nothing is left).
Status writeCurvesCsv(const ExportCurves& curves, const CsvExportRequest& request,
                      const ProgressCallback& progress = {});

// The calibration as `--calibration` names it in the CLI's metadata: the file's path, "none",
// or where a calibration computed in the window came from.
std::string calibrationSourceText(const ProcessedRun& run);

// pipeline::describeRun of the run (what `--with-metadata` writes), with `range_s` added when
// the export covers only a range.
std::vector<std::pair<std::string, std::string>> exportMetadata(
    const ProcessedRun& run, const std::optional<TimeRange>& range);

}  // namespace geste::app
