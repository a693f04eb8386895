#pragma once
// ProjectController: File > Save Project / Open Project (`.geste`, project_document.h).
// Saving gathers the session's path and fingerprint, how it was read, the calibration and
// options of ProcessingState, the markers, the visible range and the cursors. Opening reads
// the file, checks that the source is still the file that was saved, opens it with the saved
// read options, and once it is loaded puts back the calibration, options (a processing run
// follows), markers, cursors and view.
//
// A source that moved (found next to the project with the same bytes) is opened and said so;
// a source whose bytes changed is not opened unless the user says "Open anyway" (the numbers
// would no longer be the saved ones); a missing source is an error that says where it was
// looked for. Never silently.
//
// Hashing the source (SHA-256 with nettle, ~500 MB/s: half a second for a 1-hour 1 kHz NI text
// file) runs as a BackgroundJob, with progress: the window never freezes on a Save or an Open.
//
// Unsaved work: what a save would keep (calibration, options, markers, cursors and range; not
// the view, which every zoom changes) is compared with what was last saved, opened, or found
// once a session had loaded; hasUnsavedChanges() says whether they differ, so the window can
// ask before that work is dropped.

#include <QObject>
#include <QPointer>
#include <QString>
#include <functional>
#include <optional>
#include <string>

#include "ui/controllers/background_job.h"
#include "ui/models/project_document.h"
#include "core/common/error.h"
#include "core/common/result.h"

class QWidget;

namespace geste::app {

class CursorModel;
class MarkerModel;
class ProcessingState;
class SessionController;
class TimeWindow;

class ProjectController : public QObject {
  Q_OBJECT

 public:
  // `cursors` and `markers` (ToolsController's) may be null: then cursors and markers are
  // neither saved nor restored.
  ProjectController(SessionController* sessions, ProcessingState* processing,
                    TimeWindow* window, CursorModel* cursors = nullptr,
                    MarkerModel* markers = nullptr, QObject* parent = nullptr);

  // The project file last saved or opened ("" when none).
  QString currentPath() const { return path_; }
  bool canSave() const;

  // What would be saved now (no fingerprint: see save()).
  ProjectDocument snapshot() const;
  // True when the calibration, options, markers, cursors or range differ from the state last
  // saved, opened, or reached once the session loaded.
  bool hasUnsavedChanges() const;
  // The running fingerprint (Save) or source check (Open), for a progress strip.
  const BackgroundJob* job() const { return &job_; }
  bool isBusy() const { return job_.isRunning(); }
  // Stops the running fingerprint or source check: nothing is written, nothing opened.
  void cancel() { job_.cancel(); }

  // Saves to `path`, fingerprinting the source on a worker: saved(path) or failed(error).
  void save(const QString& path);
  // Reads `path` and checks its source on a worker, then opens the session; the view is
  // restored after the load (restored(path)). failed(error) when the file is bad or the
  // source missing; sourceChanged(message) when its bytes changed (openAnyway() opens it).
  void open(const QString& path);
  void openAnyway();
  bool hasPendingChangedSource() const { return changed_.has_value(); }

  // The menu's dialogs (window-modal, open() not exec()).
  void showSaveDialog(QWidget* parent);
  void showOpenDialog(QWidget* parent);
  // Save Project: to currentPath() when there is one, else the dialog. `then` (optional) is
  // called once the project is saved, not if the save fails or the dialog is cancelled.
  void saveOrAsk(QWidget* parent, std::function<void()> then = {});

 signals:
  void saved(const QString& path);
  void restored(const QString& path);  // the session is loaded and the saved view is back
  void failed(const geste::Error& error);
  void notice(const QString& message);         // e.g. the source was found elsewhere
  void sourceChanged(const QString& message);  // its bytes differ; openAnyway() or not

 private:
  struct Pending {
    ProjectDocument document;
    QString project_path;
    std::string source_path;  // the file actually opened
  };
  struct Checked {
    ProjectDocument document;
    SourceCheck check;
  };
  void readAndCheck(const QString& path);
  void onChecked(const QString& project_path, Checked checked);
  void startLoading(Pending pending);
  void onLoaded();
  void restoreView(const Pending& pending);
  // What hasUnsavedChanges() compares: the project's JSON without the source and the view.
  std::string workState() const;
  void markSaved() { baseline_ = workState(); }

  SessionController* sessions_;
  QPointer<ProcessingState> processing_;
  QPointer<TimeWindow> window_;
  QPointer<CursorModel> cursors_;
  QPointer<MarkerModel> markers_;
  QString path_;
  std::optional<Pending> pending_;  // waiting for its session to load
  std::optional<Pending> changed_;  // waiting for "Open anyway"
  std::function<void()> after_save_;  // saveOrAsk's `then`, until saved() or failed()
  // workState() when last saved, opened or settled after a load; none in between.
  std::optional<std::string> baseline_;
  BackgroundJob job_;
};

// The name filter of the project dialogs.
QString projectFileFilter();

}  // namespace geste::app
