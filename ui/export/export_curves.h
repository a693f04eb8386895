#pragma once
// What the Export dialog offers: every curve of the latest processing result, under the
// column names and in the order `geste attitude` / `geste dynamic` write them (built by the
// pipeline's own exportTable, never re-listed here), then the session's raw channels.
//
// The curves are views, not copies (a 1-hour 1 kHz result has 20-odd curves of 29 MB each):
// ExportCurves keeps the session, the result and the pipeline's ExportTable alive, so it can
// be handed to a worker thread while the window moves on to a newer result.

#include <QString>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/model/session.h"
#include "core/pipeline/export.h"
#include "core/pipeline/processing_result.h"

namespace geste::app {

struct ExportCurve {
  enum class Source { kResult, kRaw };
  std::string column;  // the file's column and the .mat field: "roll_deg", "ax (V)"
  std::string unit;    // "deg", "m/s^2", "V", "1" (dimensionless), "" (unknown)
  Source source = Source::kResult;
  // One of the columns `geste attitude|dynamic FILE -o OUT.csv` writes without --with-*
  // options: selected by default, so the default export is the CLI's file.
  bool standard = false;
  std::span<const double> values;  // one per sample of ExportCurves::time()
};

class ExportCurves {
 public:
  ExportCurves() = default;
  // `result` may be null (nothing processed yet: raw channels only). The raw channels are
  // left out when their length is not the result's (a result of another session).
  static ExportCurves build(std::shared_ptr<const Session> session,
                            std::shared_ptr<const pipeline::ProcessingResult> result);

  const std::vector<ExportCurve>& curves() const { return curves_; }
  const ExportCurve* find(const std::string& column) const;
  const TimeBase& time() const;
  bool empty() const { return curves_.empty(); }
  // The standard columns, in order.
  std::vector<std::string> standardColumns() const;

  const std::shared_ptr<const Session>& session() const { return session_; }
  const std::shared_ptr<const pipeline::ProcessingResult>& result() const { return result_; }

 private:
  std::shared_ptr<const Session> session_;
  std::shared_ptr<const pipeline::ProcessingResult> result_;
  std::shared_ptr<const pipeline::ExportTable> table_;  // owns the flag columns
  std::vector<ExportCurve> curves_;
};

// The unit of a pipeline column from its name (docs/cli.md, "Output CSV", puts units in names): "deg",
// "m/s^2", "m/s", "m", "N", "W"; "1" for quaternions and 0/1 flags; "|Ht|" for the calibrated
// field, which is expressed in units of the reference field's norm.
std::string columnUnit(const std::string& column);

// What a curve is, in the user's language, for the dialog: "Roll", "Earth-frame
// acceleration, north"; the column name itself for a curve it does not know.
QString curveDescription(const ExportCurve& curve);

}  // namespace geste::app
