#pragma once
// ExportController: everything the workbench writes for use elsewhere: CSV of chosen curves (csv_export.h), MATLAB .mat (mat_export.h), and PNG / SVG / PDF of
// the plots (plot_image_export.h). It knows where the curves are (the latest processing run,
// else the loaded session's raw channels) and the selected range, opens the dialogs, and
// writes files on a worker thread with progress and Cancel: a 1-hour 1 kHz export of twenty
// curves is 1.5 GB of text, which must not freeze the window.
//
// The writing is a BackgroundJob (the destructor waits for it). The curves handed to the
// worker are shared_ptr views (ExportCurves), so a newer processing result may replace the
// state's while a file is being written.

#include <QObject>
#include <QPointer>
#include <QString>
#include <functional>
#include <memory>
#include <optional>

#include "ui/controllers/background_job.h"
#include "ui/export/csv_export.h"
#include "ui/export/export_curves.h"
#include "ui/plot/time_range.h"
#include "core/common/error.h"
#include "core/common/result.h"

class QWidget;

namespace geste::app {

class CursorModel;
class ExportDialog;
class ProcessingState;
class SessionController;

class ExportController : public QObject {
  Q_OBJECT

 public:
  // `processing` may be null (raw channels only), `cursors` too (no selected range).
  ExportController(SessionController* sessions, ProcessingState* processing,
                   CursorModel* cursors = nullptr, QObject* parent = nullptr);
  ~ExportController() override;

  // What can be exported now: the latest run's curves when the run is of the session shown,
  // then the raw channels; empty before a session.
  ExportCurves currentCurves() const;
  bool canExport() const { return !currentCurves().empty(); }
  // The selected range, if any.
  std::optional<TimeRange> selectedRange() const;
  // The `# key: value` lines of an export over `range` ("" keys none when nothing processed).
  std::vector<std::pair<std::string, std::string>> metadataFor(
      const std::optional<TimeRange>& range) const;

  bool isBusy() const { return job_.isRunning(); }
  // The running export, for a progress strip.
  const BackgroundJob* job() const { return &job_; }

  // File > Export > CSV…: the dialog, window-modal (open(), not exec()); its OK starts
  // exportCsv. Returns the dialog (deleted on close), null when there is nothing to export.
  ExportDialog* showCsvDialog(QWidget* parent);

  // Writes on a worker thread. `with_metadata` adds metadataFor(request.range) to the
  // request's own lines. finished(path) or failed(error) or cancelled() follows.
  void exportCsv(CsvExportRequest request, bool with_metadata);
  // A .mat file of the same curves (MATLAB 7.3 / Octave readable, mat_export.h).
  void exportMat(CsvExportRequest request, bool with_metadata);
  // PNG / SVG / PDF (by the suffix) of `charts` stacked top to bottom, under a title naming
  // the session and the run (plot_image_export.h). On the GUI thread: painting widgets must
  // be. finished(path) or failed(error).
  Status exportPlots(const std::vector<QWidget*>& charts, const QString& path);
  // File > Export > Plots…: a save dialog, then exportPlots of what `charts` gives then.
  using ChartsShown = std::function<std::vector<QWidget*>()>;
  void showPlotsDialog(QWidget* parent, ChartsShown charts);
  // The title line of the images: "static-poses.txt — static mode, TRIAD, low-pass 5 Hz".
  QString plotsTitle() const;

  // Stops the running export: nothing is left on disk.
  void cancel();

 signals:
  void started(const QString& path);
  void progress(double fraction);
  void finished(const QString& path);
  void failed(const geste::Error& error);
  void cancelled();

 private:
  using Writer = std::function<Status(const ExportCurves&, const CsvExportRequest&,
                                      const ProgressCallback&)>;
  void start(CsvExportRequest request, bool with_metadata, Writer writer);

  SessionController* sessions_;
  QPointer<ProcessingState> processing_;
  QPointer<CursorModel> cursors_;
  BackgroundJob job_;
};

}  // namespace geste::app
