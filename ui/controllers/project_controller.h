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
// Hashing runs on the GUI thread: SHA-256 with nettle reads ~500 MB/s, a 1-hour 1 kHz NI text
// file (~250 MB) takes about half a second — tolerable for a Save or an Open, which the user
// waits for anyway; a worker would have been the alternative at the cost of a project state
// machine spread over threads.

#include <QObject>
#include <QPointer>
#include <QString>
#include <optional>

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
  // Saves to `path` (fingerprinting the source). saved(path) or failed(error).
  Status save(const QString& path);
  // Reads `path`, checks the source and opens it; the view is restored after the load
  // (restored(path)). failed(error) when the file is bad or the source missing;
  // sourceChanged(message) when its bytes changed (openAnyway() then opens it).
  void open(const QString& path);
  void openAnyway();
  bool hasPendingChangedSource() const { return changed_.has_value(); }

  // The menu's dialogs (window-modal, open() not exec()).
  void showSaveDialog(QWidget* parent);
  void showOpenDialog(QWidget* parent);
  // Save Project: to currentPath() when there is one, else the dialog.
  void saveOrAsk(QWidget* parent);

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
  void startLoading(Pending pending);
  void onLoaded();
  void restoreView(const Pending& pending);

  SessionController* sessions_;
  QPointer<ProcessingState> processing_;
  QPointer<TimeWindow> window_;
  QPointer<CursorModel> cursors_;
  QPointer<MarkerModel> markers_;
  QString path_;
  std::optional<Pending> pending_;  // waiting for its session to load
  std::optional<Pending> changed_;  // waiting for "Open anyway"
};

// The name filter of the project dialogs.
QString projectFileFilter();

}  // namespace geste::app
