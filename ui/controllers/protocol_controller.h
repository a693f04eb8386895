#pragma once
// ProtocolController: the coach's protocols (lifting, archery, holds, cyclic) run over the
// opened session, on a BackgroundJob, with the calibration, sensor profile and Earth
// references the processing uses — the same protocols::runProtocol as `geste protocol` and
// `geste report`, so the workbench's table, its CSV and the PDF are the CLI's numbers.
//
// It keeps what the Protocol panel shows (the options, the last outcome, its failure), so a
// panel re-made after a language change shows the same table. It also turns a table row
// into the stretch of the session it covers (a rep's concentric and eccentric phases, a
// shot from the raise to the end of the follow-through) and shows it: the plots zoom there
// and cursors A and B go on its ends.
//
// A new session drops the old outcome (its times meant the old session); a run is started by
// the user, not by every change of an option (a run re-reads a bow session from disk).

#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "core/common/error.h"
#include "core/common/result.h"
#include "core/protocols/protocol_outcome.h"
#include "ui/controllers/background_job.h"
#include "ui/models/loaded_session.h"
#include "ui/plot/time_range.h"

namespace geste::app {

class ProcessingState;
class SessionController;
class ToolsController;

// The stretch of the session that row `row` of the outcome's table covers [s, session time]:
// lifting — from the earlier start to the later end of the rep's concentric and eccentric
// phases; archery — raise start (else draw start) to follow-through end (else release);
// holds — start to end; cyclic — the cycle's start to start + duration. nullopt when the row
// does not exist or its times are missing.
std::optional<TimeRange> protocolRowSpan(const protocols::ProtocolOutcome& outcome, int row);

// A table cell as the panel shows it: locale numbers with the unit's decimals, yes/no for
// flags, "–" for no value.
QString protocolCellText(const protocols::TableColumn& column, double value);
// A column header: the JSON key and its unit ("peak_velocity_mps\n[m/s]").
QString protocolHeaderText(const protocols::TableColumn& column);

class ProtocolController : public QObject {
  Q_OBJECT

 public:
  ProtocolController(SessionController* sessions, ProcessingState* processing,
                     ToolsController* tools, QObject* parent = nullptr);
  ~ProtocolController() override;

  // The protocol and its parameters (the panel's fields). `bow` is always null here: the
  // bow's session is bowPath(), read by each run.
  const protocols::ProtocolRunOptions& options() const { return options_; }
  void setOptions(const protocols::ProtocolRunOptions& options);
  void setProtocol(protocols::Protocol protocol);
  // Archery with a second medallion on the bow: its session file ("" = none).
  const QString& bowPath() const { return bow_path_; }
  void setBowPath(const QString& path);
  // The bow medallion's own calibration file ("" = the processing's calibration), as
  // `geste protocol --bow-calibration`: the two sensors are two devices.
  const QString& bowCalibrationPath() const { return bow_calibration_path_; }
  void setBowCalibrationPath(const QString& path);

  // Why no run can start now, in the user's words ("" when one can).
  QString blocker() const;
  // Runs the protocol on the opened session; false (and nothing started) when blocker() says
  // why not. The outcome arrives with finished(), a failure with failed().
  bool run();
  void cancel();
  bool isRunning() const { return job_.isRunning(); }
  const BackgroundJob* job() const { return &job_; }
  const BackgroundJob* reportJob() const { return &report_job_; }

  // The last run's outcome (null before, after a new session or a failure) and the session
  // file it was computed from.
  const std::shared_ptr<const protocols::ProtocolOutcome>& outcome() const { return outcome_; }
  // The last run's failure (nullopt after a success or a new session).
  const std::optional<Error>& lastError() const { return last_error_; }

  // Zooms the plots onto row `row` (its span and a margin of 15 % each side) and places
  // cursors A and B on its ends. False when there is no such row.
  bool showRow(int row);

  // The table as CSV (protocols::writeTableCsv, the same bytes as `geste protocol -o`).
  Status exportCsv(const QString& path) const;
  // The coach's report (PDF or HTML by the extension) of the last outcome, on the job:
  // reportWritten(path) or failed() (the table stays). False when there is no outcome.
  bool writeReport(const QString& path, const QString& athlete, const QString& language_code);

 signals:
  void optionsChanged();
  void started();
  void finished();         // outcome() is the new one
  void failed(const geste::Error& error);
  void outcomeChanged();   // outcome() or lastError() changed (run, failure, new session)
  void reportWritten(const QString& path);

 private:
  void sessionLoaded(std::shared_ptr<const LoadedSession> session);

  SessionController* sessions_;
  ProcessingState* processing_;
  ToolsController* tools_;
  protocols::ProtocolRunOptions options_;
  QString bow_path_;
  QString bow_calibration_path_;
  std::shared_ptr<const protocols::ProtocolOutcome> outcome_;
  std::shared_ptr<const LoadedSession> outcome_session_;  // the session outcome_ is of
  std::optional<Error> last_error_;
  BackgroundJob job_;
  BackgroundJob report_job_;
};

}  // namespace geste::app
