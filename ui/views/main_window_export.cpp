// MainWindow::assembleExport() ("wbexport"): File > Open Project / Save Project / Save
// Project As / Export data / Export plots, View > Language, Help > About with the library
// versions, and the status-bar strip of a running export. Only wiring: the work is in
// ExportController, ProjectController and LanguageController.
#include <QAction>
#include <QHBoxLayout>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include "ui/controllers/export_controller.h"
#include "ui/controllers/language_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/dialogs/about_dialog.h"
#include "ui/models/processing_state.h"
#include "ui/views/main_window.h"
#include "ui/views/processing_panel.h"
#include "ui/views/time_plots_view.h"

namespace geste::app {
namespace {

constexpr int kStatusMs = 6000;

// The menu an action of this window sits in (null when none).
QMenu* menuOf(QAction* action) {
  if (action == nullptr) return nullptr;
  for (QObject* o : action->associatedObjects()) {
    if (auto* menu = qobject_cast<QMenu*>(o)) return menu;
  }
  return nullptr;
}

QMessageBox* errorBox(QWidget* parent, const QString& title, const QString& text,
                      const QString& detail) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
  box->setObjectName(QStringLiteral("exportErrorBox"));
  box->setInformativeText(detail);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
  return box;
}

}  // namespace

void MainWindow::assembleExport() {
  ProcessingState* processing = processing_state_;  // assembleProcessing() ran first
  exports_ = new ExportController(sessions_, processing, this);
  projects_ = new ProjectController(sessions_, processing, time_window_, this);
  if (tools_ != nullptr) {
    exports_->setCursors(tools_->cursors());
    projects_->setTools(tools_->cursors(), tools_->markers());
  }

  open_project_action_ = new QAction(tr("Open &Project…"), this);
  open_project_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  open_project_action_->setStatusTip(
      tr("Reopen a saved project: its session, calibration, options, markers and view"));
  connect(open_project_action_, &QAction::triggered, this,
          [this] { projects_->showOpenDialog(this); });
  save_project_action_ = new QAction(tr("&Save Project"), this);
  save_project_action_->setShortcut(QKeySequence::Save);
  save_project_action_->setStatusTip(
      tr("Save the session's path and checksum, calibration, options, markers and view"));
  connect(save_project_action_, &QAction::triggered, this,
          [this] { projects_->saveOrAsk(this); });
  save_project_as_action_ = new QAction(tr("Save Project &As…"), this);
  save_project_as_action_->setShortcut(QKeySequence::SaveAs);
  connect(save_project_as_action_, &QAction::triggered, this,
          [this] { projects_->showSaveDialog(this); });
  export_data_action_ = new QAction(tr("&Export Data…"), this);
  export_data_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  export_data_action_->setStatusTip(
      tr("Write chosen curves as CSV (standard or French Excel) or MATLAB .mat"));
  connect(export_data_action_, &QAction::triggered, this,
          [this] { exports_->showCsvDialog(this); });
  export_plots_action_ = new QAction(tr("Export &Plots…"), this);
  export_plots_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  export_plots_action_->setStatusTip(tr("Save the plots shown as PNG, SVG or PDF"));
  connect(export_plots_action_, &QAction::triggered, this,
          [this] { exports_->showPlotsDialog(this, plots_); });
  for (QAction* a : {save_project_action_, save_project_as_action_, export_data_action_,
                     export_plots_action_}) {
    a->setEnabled(false);
    connect(sessions_, &SessionController::loaded, a, [a] { a->setEnabled(true); });
  }

  if (QMenu* file = menuOf(quit_action_)) {
    file->insertAction(quit_action_, open_project_action_);
    file->insertAction(quit_action_, save_project_action_);
    file->insertAction(quit_action_, save_project_as_action_);
    file->insertSeparator(quit_action_);
    file->insertAction(quit_action_, export_data_action_);
    file->insertAction(quit_action_, export_plots_action_);
    file->insertSeparator(quit_action_);
  }
  if (QMenu* view = menuOf(reset_zoom_action_)) {
    view->addSeparator();
    view->addMenu(LanguageController::instance()->createMenu(view));
  }
  connect(LanguageController::instance(), &LanguageController::languageChanged, this, [this] {
    statusBar()->showMessage(
        tr("Language changed: new dialogs use it now, the whole window after a restart."),
        kStatusMs);
  });
  // Help > About: the library versions.
  disconnect(about_action_, &QAction::triggered, this, nullptr);
  connect(about_action_, &QAction::triggered, this, [this] { showAboutDialog(this); });

  // A running export: a bar and Cancel in the status bar; the end said there.
  auto* strip = new QWidget(this);
  auto* bar = new QProgressBar(strip);
  bar->setRange(0, 1000);
  bar->setMaximumWidth(160);
  auto* cancel = new QPushButton(tr("Cancel"), strip);
  cancel->setToolTip(tr("Stop the export: nothing is written"));
  auto* layout = new QHBoxLayout(strip);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(bar);
  layout->addWidget(cancel);
  strip->setObjectName(QStringLiteral("exportProgress"));
  strip->hide();
  statusBar()->addPermanentWidget(strip);
  connect(cancel, &QPushButton::clicked, exports_, &ExportController::cancel);
  connect(exports_, &ExportController::started, strip, [strip, bar] {
    bar->setValue(0);
    strip->show();
  });
  connect(exports_, &ExportController::progress, bar,
          [bar](double f) { bar->setValue(static_cast<int>(f * 1000.0)); });
  connect(exports_, &ExportController::cancelled, strip, &QWidget::hide);
  connect(exports_, &ExportController::finished, strip, &QWidget::hide);
  connect(exports_, &ExportController::failed, strip, &QWidget::hide);
  connect(exports_, &ExportController::finished, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Exported %1").arg(path), kStatusMs);
  });
  connect(exports_, &ExportController::cancelled, this,
          [this] { statusBar()->showMessage(tr("Export cancelled"), kStatusMs); });
  connect(exports_, &ExportController::failed, this, [this](const Error& e) {
    errorBox(this, tr("Export failed"), tr("The file could not be written."),
             QString::fromStdString(e.toString()));
  });

  // A reopened project's options go back into the panel's widgets.
  if (processing_panel_ != nullptr) {
    connect(projects_, &ProjectController::restored, processing_panel_, &ProcessingPanel::refresh);
  }
  // Projects: saved and restored in the status bar, problems in a box.
  connect(projects_, &ProjectController::saved, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Project saved to %1").arg(path), kStatusMs);
  });
  connect(projects_, &ProjectController::restored, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Project %1 reopened").arg(path), kStatusMs);
  });
  connect(projects_, &ProjectController::failed, this, [this](const Error& e) {
    errorBox(this, tr("Project"), tr("The project could not be saved or opened."),
             QString::fromStdString(e.toString()));
  });
  connect(projects_, &ProjectController::notice, this, [this](const QString& message) {
    auto* box = new QMessageBox(QMessageBox::Information, tr("Project"), message,
                                QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("projectNoticeBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });
  connect(projects_, &ProjectController::sourceChanged, this, [this](const QString& message) {
    auto* box = new QMessageBox(QMessageBox::Warning, tr("The session has changed"), message,
                                QMessageBox::Cancel, this);
    box->setObjectName(QStringLiteral("projectSourceChangedBox"));
    QPushButton* anyway = box->addButton(tr("Open &Anyway"), QMessageBox::AcceptRole);
    box->setDefaultButton(QMessageBox::Cancel);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(anyway, &QPushButton::clicked, projects_, &ProjectController::openAnyway);
    box->open();
  });
}

}  // namespace geste::app
