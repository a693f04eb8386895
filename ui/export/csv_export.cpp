#include "ui/export/csv_export.h"

#include <algorithm>
#include <charconv>

#include "ui/models/processing_state.h"

namespace geste::app {
namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

bool CsvExportRequest::isValid(std::string* why) const {
  const auto fail = [why](const char* reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (path.empty()) return fail("no file was chosen to export to");
  if (columns.empty()) return fail("no curve was chosen: tick at least one curve to export");
  if (range && !range->isValid()) return fail("the selected range is empty");
  return dialect.isValid(why);
}

std::pair<std::size_t, std::size_t> rowsIn(const TimeBase& time, const TimeRange& range) {
  const std::size_t n = time.size();
  // Times never go backwards (checkPlottable), so both ends are binary searches.
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (time.at(mid) < range.begin_s) lo = mid + 1; else hi = mid;
  }
  const std::size_t first = lo;
  hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (time.at(mid) <= range.end_s) lo = mid + 1; else hi = mid;
  }
  return {first, lo};
}

Status writeCurvesCsv(const ExportCurves& curves, const CsvExportRequest& request,
                      const ProgressCallback& progress) {
  if (std::string why; !request.isValid(&why)) return atPath(Error::usage(why), request.path);
  for (const std::string& name : request.columns) {
    if (curves.find(name) == nullptr) {
      return atPath(Error::usage("there is no curve \"" + name + "\" to export"), request.path);
    }
  }
  const TimeBase& full_time = curves.time();
  std::size_t first = 0, last = full_time.size();
  if (request.range) std::tie(first, last) = rowsIn(full_time, *request.range);
  if (first >= last) {
    return atPath(Error::usage("the selected range holds no sample: select a wider range"),
                  request.path);
  }
  std::vector<io::CsvColumn> columns;
  for (const ExportCurve& c : curves.curves()) {  // the CLI's order, whatever the ticking order
    if (std::find(request.columns.begin(), request.columns.end(), c.column) ==
        request.columns.end()) {
      continue;
    }
    columns.push_back({c.column, c.values.subspan(first, last - first)});
  }
  io::CsvWriteOptions options;
  options.metadata = request.metadata;
  options.progress = progress;
  if (first == 0 && last == full_time.size()) {
    return io::writeCsvInDialect(request.path, full_time, columns, request.dialect, options);
  }
  // A range: the very same doubles as the whole-session file's rows (no start + k / rate
  // recomputed from a shifted start, which could round differently).
  std::vector<double> times(last - first);
  for (std::size_t i = first; i < last; ++i) times[i - first] = full_time.at(i);
  return io::writeCsvInDialect(request.path, TimeBase::explicitTimes(std::move(times)), columns,
                               request.dialect, options);
}

std::string calibrationSourceText(const ProcessedRun& run) {
  const CalibrationSource& s = run.calibration_source;
  switch (s.kind) {
    case CalibrationSource::Kind::kNone:
      return "";
    case CalibrationSource::Kind::kComputed:
      if (!s.path.isEmpty()) return s.path.toStdString();
      return "computed from " + s.session_path.toStdString();
    case CalibrationSource::Kind::kFile:
    case CalibrationSource::Kind::kLibrary:
    case CalibrationSource::Kind::kSample:
      return s.path.isEmpty() ? std::string("unnamed") : s.path.toStdString();
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> exportMetadata(
    const ProcessedRun& run, const std::optional<TimeRange>& range) {
  auto m = pipeline::describeRun(*run.session->session, run.options, *run.result,
                                 calibrationSourceText(run));
  if (range) m.emplace_back("range_s", shortest(range->begin_s) + " to " + shortest(range->end_s));
  return m;
}

}  // namespace geste::app
