#include "ui/controllers/project_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QTimer>
#include <utility>

#include "ui/controllers/session_controller.h"
#include "ui/models/cursors.h"
#include "ui/models/markers.h"
#include "ui/models/processing_state.h"
#include "ui/models/time_window.h"

namespace geste::app {

QString projectFileFilter() {
  return ProjectController::tr("Geste projects (*.geste);;All files (*)");
}

ProjectController::ProjectController(SessionController* sessions, ProcessingState* processing,
                                     TimeWindow* window, CursorModel* cursors,
                                     MarkerModel* markers, QObject* parent)
    : QObject(parent),
      sessions_(sessions),
      processing_(processing),
      window_(window),
      cursors_(cursors),
      markers_(markers) {
  connect(&job_, &BackgroundJob::failed, this, [this](const Error& error) {
    after_save_ = {};
    emit failed(error);
  });
  connect(&job_, &BackgroundJob::cancelled, this, [this] { after_save_ = {}; });
  connect(sessions_, &SessionController::loaded, this, [this] {
    baseline_.reset();  // a new session: its own work starts once it has settled
    onLoaded();
  });
  connect(sessions_, &SessionController::failed, this, [this] { pending_.reset(); });
  connect(sessions_, &SessionController::cancelled, this, [this] { pending_.reset(); });
}

bool ProjectController::canSave() const { return sessions_->current() != nullptr; }

ProjectDocument ProjectController::snapshot() const {
  ProjectDocument d;
  if (const auto loaded = sessions_->current()) d.source_path = loaded->session->source_path;
  d.setReadOptions(sessions_->currentReadOptions());
  if (processing_) {
    d.options = processing_->options();
    d.options.calibration.reset();
    d.options.progress = {};
    d.calibration = processing_->calibration();
    d.calibration_source = processing_->calibrationSource();
    d.bands_wanted = processing_->bandsWanted();
  }
  if (markers_) d.markers = markers_->markers();
  if (window_) d.view = window_->visible();
  if (cursors_) {
    d.cursor_a_s = cursors_->cursorAS();
    d.cursor_b_s = cursors_->cursorBS();
    d.range = cursors_->range();
  }
  return d;
}

bool ProjectController::hasUnsavedChanges() const {
  return canSave() && baseline_.has_value() && workState() != *baseline_;
}

std::string ProjectController::workState() const {
  ProjectDocument d = snapshot();
  d.source_path.clear();
  d.view.reset();
  return projectToJson(d, std::string());
}

void ProjectController::save(const QString& path) {
  if (!canSave()) {
    after_save_ = {};
    emit failed(Error::usage(tr("Open a session before saving a project.").toStdString()));
    return;
  }
  // The snapshot is taken now, on the GUI thread; the worker fingerprints and writes it.
  const std::string state = workState();
  job_.start<QString>(
      [document = snapshot(), path](const ProgressCallback& progress) mutable -> Result<QString> {
        if (Status s = fingerprintSource(document, document.source_path, progress); !s) {
          return s.error();
        }
        if (Status s = writeProjectFile(path.toStdString(), document); !s) return s.error();
        return path;
      },
      [this, state](QString written) {
        path_ = written;
        baseline_ = state;
        emit saved(written);
        if (auto then = std::exchange(after_save_, {})) then();
      },
      {"save the project", "saving the project failed", path.toStdString()});
}

void ProjectController::open(const QString& path) {
  // Asked first (the project replaces the work shown), then read and checked, then opened.
  sessions_->whenAllowedToOpen([this, path] { readAndCheck(path); });
}

void ProjectController::readAndCheck(const QString& path) {
  changed_.reset();
  job_.start<Checked>(
      [path = path.toStdString()](const ProgressCallback& progress) -> Result<Checked> {
        auto document = readProjectFile(path);
        if (!document) return document.error();
        auto check = checkSource(*document, path, progress);
        if (!check) return check.error();
        return Checked{std::move(*document), std::move(*check)};
      },
      [this, path](Checked checked) { onChecked(path, std::move(checked)); },
      {"open the project", "opening the project failed", path.toStdString()});
}

void ProjectController::onChecked(const QString& path, Checked checked) {
  const SourceCheck& check = checked.check;
  Pending pending{std::move(checked.document), path, check.path};
  const QString saved_source = QString::fromStdString(pending.document.source_path);
  switch (check.state) {
    case SourceCheck::State::kSame:
      startLoading(std::move(pending));
      return;
    case SourceCheck::State::kMoved:
      emit notice(tr("The session %1 was not at its saved place; the same file (same "
                     "SHA-256) was found at %2 and is used.")
                      .arg(saved_source, QString::fromStdString(check.path)));
      startLoading(std::move(pending));
      return;
    case SourceCheck::State::kChanged:
      changed_ = std::move(pending);
      emit sourceChanged(
          tr("The session %1 has changed since the project was saved (its SHA-256 differs): "
             "the curves would not be the saved ones. Open it anyway only if you know why it "
             "changed.")
              .arg(QString::fromStdString(check.path)));
      return;
    case SourceCheck::State::kMissing:
      emit failed(Error::io(
          path.toStdString(),
          tr("the session %1 is missing (also looked next to the project). Put the file back, "
             "or keep it next to the project file, then open the project again.")
              .arg(saved_source)
              .toStdString()));
      return;
  }
}

void ProjectController::openAnyway() {
  if (!changed_) return;
  Pending pending = std::move(*changed_);
  changed_.reset();
  startLoading(std::move(pending));
}

void ProjectController::startLoading(Pending pending) {
  const QString source = QString::fromStdString(pending.source_path);
  const io::ReadOptions options = pending.document.readOptions();
  pending_ = std::move(pending);
  sessions_->openWith(source, options, SessionController::Ask::kAlreadyAsked);
}

void ProjectController::onLoaded() {
  if (!pending_) {
    // A plain open: the work to keep starts from what the session came with, once every
    // other slot of `loaded` has run (the tools clear, a sample brings its calibration).
    QTimer::singleShot(0, this, [this] { markSaved(); });
    return;
  }
  const auto loaded = sessions_->current();
  if (!loaded || loaded->session->source_path != pending_->source_path) {
    pending_.reset();  // another file was opened meanwhile: the project is not restored
    return;
  }
  Pending pending = std::move(*pending_);
  pending_.reset();
  // After every other slot of `loaded` (the plots set the time axis, the tools clear the old
  // session's markers, the processing side may pick a default calibration): then the saved
  // calibration, options, view, cursors and markers go back, and win.
  QTimer::singleShot(0, this, [this, pending = std::move(pending)] { restoreView(pending); });
}

void ProjectController::restoreView(const Pending& pending) {
  const ProjectDocument& d = pending.document;
  if (processing_) {
    processing_->setBandsWanted(d.bands_wanted);
    processing_->setOptions(d.options);
    processing_->setCalibration(d.calibration, d.calibration_source);
  }
  if (markers_) markers_->setMarkers(d.markers);
  if (cursors_) {
    cursors_->setCursorA(d.cursor_a_s);
    cursors_->setCursorB(d.cursor_b_s);
    cursors_->setRange(d.range);
  }
  if (window_ && d.view) window_->setVisible(*d.view);
  path_ = pending.project_path;
  markSaved();
  emit restored(path_);
}

void ProjectController::showSaveDialog(QWidget* parent) {
  auto* dialog = new QFileDialog(parent, tr("Save project"), path_, projectFileFilter());
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setDefaultSuffix(QStringLiteral("geste"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& p) { save(p); });
  connect(dialog, &QFileDialog::rejected, this, [this] { after_save_ = {}; });
  dialog->open();
}

void ProjectController::showOpenDialog(QWidget* parent) {
  auto* dialog = new QFileDialog(parent, tr("Open project"), QFileInfo(path_).path(),
                                 projectFileFilter());
  dialog->setFileMode(QFileDialog::ExistingFile);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& p) { open(p); });
  dialog->open();
}

void ProjectController::saveOrAsk(QWidget* parent, std::function<void()> then) {
  after_save_ = std::move(then);
  if (path_.isEmpty()) {
    showSaveDialog(parent);
  } else {
    save(path_);  // failed() reports it
  }
}

}  // namespace geste::app
