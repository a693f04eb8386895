#include "ui/controllers/project_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QTimer>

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
  qRegisterMetaType<Error>();
  connect(sessions_, &SessionController::loaded, this, [this] { onLoaded(); });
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

Status ProjectController::save(const QString& path) {
  if (!canSave()) {
    Error e = Error::usage(tr("Open a session before saving a project.").toStdString());
    emit failed(e);
    return e;
  }
  ProjectDocument d = snapshot();
  Status status = fingerprintSource(d, d.source_path);
  if (status) status = writeProjectFile(path.toStdString(), d);
  if (!status) {
    emit failed(status.error());
    return status;
  }
  path_ = path;
  emit saved(path);
  return {};
}

void ProjectController::open(const QString& path) {
  changed_.reset();
  auto document = readProjectFile(path.toStdString());
  if (!document) {
    emit failed(document.error());
    return;
  }
  auto check = checkSource(*document, path.toStdString());
  if (!check) {
    emit failed(check.error());
    return;
  }
  Pending pending{std::move(*document), path, check->path};
  const QString saved_source = QString::fromStdString(pending.document.source_path);
  switch (check->state) {
    case SourceCheck::State::kSame:
      startLoading(std::move(pending));
      return;
    case SourceCheck::State::kMoved:
      emit notice(tr("The session %1 was not at its saved place; the same file (same "
                     "SHA-256) was found at %2 and is used.")
                      .arg(saved_source, QString::fromStdString(check->path)));
      startLoading(std::move(pending));
      return;
    case SourceCheck::State::kChanged:
      changed_ = std::move(pending);
      emit sourceChanged(
          tr("The session %1 has changed since the project was saved (its SHA-256 differs): "
             "the curves would not be the saved ones. Open it anyway only if you know why it "
             "changed.")
              .arg(QString::fromStdString(check->path)));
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
  sessions_->openWith(source, options);
}

void ProjectController::onLoaded() {
  if (!pending_) return;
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
  emit restored(path_);
}

void ProjectController::showSaveDialog(QWidget* parent) {
  auto* dialog = new QFileDialog(parent, tr("Save project"), path_, projectFileFilter());
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setDefaultSuffix(QStringLiteral("geste"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& p) { (void)save(p); });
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

void ProjectController::saveOrAsk(QWidget* parent) {
  if (path_.isEmpty()) {
    showSaveDialog(parent);
  } else {
    (void)save(path_);  // failed() reports it
  }
}

}  // namespace geste::app
