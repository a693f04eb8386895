// MainWindow::assembleProcessing (issue #6, "wbproc"): the left panel (Session, Calibration,
// Processing, ux.md), the result charts above the raw channels, View > Plots, and the
// processing progress in the status bar. In its own file so the three workbench engineers'
// assemblies do not edit the same lines.

#include <algorithm>

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "ui/controllers/calibration_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/attitude_source.h"
#include "ui/models/calibration_library.h"
#include "ui/models/processing_state.h"
#include "ui/models/session_summary.h"
#include "ui/views/calibration_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/processing_panel.h"
#include "ui/views/processing_panel_progress.h"
#include "ui/views/processing_panel_section.h"
#include "ui/views/result_plots.h"

namespace geste::app {

namespace {

constexpr int kStatusMessageMs = 6000;

QMenu* menuTitledProcessing(QMenuBar* bar, const QString& title) {
  for (QAction* action : bar->actions()) {
    if (action->menu() != nullptr && action->menu()->title() == title) return action->menu();
  }
  return nullptr;
}

QString sessionDescription(const LoadedSession& loaded) {
  const Session& s = *loaded.session;
  return MainWindow::tr("%1\n%2").arg(QFileInfo(QString::fromStdString(s.source_path)).fileName(),
                                      sessionSummary(s));
}

}  // namespace

void MainWindow::assembleProcessing() {
  processing_state_ = new ProcessingState(this);  // found by findChild (assembleExport)
  processing_state_->setObjectName(QStringLiteral("processingState"));
  calibration_library_ = new CalibrationLibrary(this);
  calibrations_ = new CalibrationController(processing_state_, calibration_library_, this);
  processing_ = new ProcessingController(processing_state_, this);
  result_plots_ = new ResultPlots(processing_state_, plots_, time_window_, this);
  processing_progress_ = new ProcessingProgressWidget(this);
  statusBar()->insertPermanentWidget(0, processing_progress_);
  calibration_status_ = new QLabel(this);
  calibration_status_->setObjectName(QStringLiteral("calibrationStatus"));
  statusBar()->addPermanentWidget(calibration_status_);

  // The left panel, in the order of the work: what was loaded, how it is calibrated, how it
  // is processed. Each section's header says its state in one line.
  auto* session_label = new QLabel(tr("No session: open one (File > Open)."));
  session_label->setWordWrap(true);
  session_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  session_label->setContentsMargins(4, 0, 4, 0);
  calibration_panel_ = new CalibrationPanel(calibrations_);
  processing_panel_ = new ProcessingPanel(processing_state_, processing_);
  auto* session_section = new PanelSection(tr("Session"), session_label);
  session_section->setObjectName(QStringLiteral("sessionSection"));
  auto* calibration_section = new PanelSection(tr("Calibration"), calibration_panel_);
  calibration_section->setObjectName(QStringLiteral("calibrationSection"));
  auto* processing_section = new PanelSection(tr("Processing"), processing_panel_);
  processing_section->setObjectName(QStringLiteral("processingSection"));
  session_section->setSummary(tr("None"));
  calibration_section->setSummary(calibration_panel_->summary());
  processing_section->setSummary(processing_panel_->summary());
  auto* left = new QWidget;
  auto* left_layout = new QVBoxLayout(left);
  left_layout->setContentsMargins(2, 2, 2, 2);
  left_layout->addWidget(session_section);
  left_layout->addWidget(calibration_section);
  left_layout->addWidget(processing_section);
  left_layout->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(left);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // Never narrower than the widest row's minimum (a button beside a combo, the site's fields):
  // without a horizontal scroll bar a narrower dock clips them at its right edge.
  const int scroll_bar_px = scroll->style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  scroll->setMinimumWidth(std::max(300, left->minimumSizeHint().width() + scroll_bar_px));
  auto* dock = new QDockWidget(tr("Session, calibration and processing"), this);
  dock->setObjectName(QStringLiteral("processingDock"));
  dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable);
  dock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
  dock->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  // Actions: load a calibration (File menu, toolbar), the plot groups and the bands (View).
  auto* load_calibration = new QAction(style()->standardIcon(QStyle::SP_FileDialogStart),
                                       tr("Load &Calibration…"), this);
  load_calibration->setObjectName(QStringLiteral("loadCalibration"));
  load_calibration->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  load_calibration->setStatusTip(tr("Use a calibration file for the processing"));
  connect(load_calibration, &QAction::triggered, calibration_panel_,
          &CalibrationPanel::showLoadDialog);
  if (QMenu* file = menuTitledProcessing(menuBar(), tr("&File"))) {
    file->insertAction(quit_action_, load_calibration);
    file->insertSeparator(quit_action_);
  }
  if (auto* tools = findChild<QToolBar*>(QStringLiteral("sessionToolBar"))) {
    tools->insertAction(reset_zoom_action_, load_calibration);
  }
  auto* plots_menu = new QMenu(tr("&Plots"), this);
  plots_menu->setObjectName(QStringLiteral("plotsMenu"));
  for (QAction* action : result_plots_->groupActions()) plots_menu->addAction(action);
  plots_menu->addSeparator();
  plots_menu->addAction(result_plots_->bandsAction());
  if (QMenu* view = menuTitledProcessing(menuBar(), tr("&View"))) {
    view->addSeparator();
    view->addMenu(plots_menu);
    view->addAction(dock->toggleViewAction());
  }
  dock->toggleViewAction()->setText(tr("&Session and processing panel"));

  // A session: the panel's first section, the calibration's sample rule, then a run.
  connect(sessions_, &SessionController::loaded, session_label,
          [session_label](const auto& s) { session_label->setText(sessionDescription(*s)); });
  connect(sessions_, &SessionController::loaded, session_section, [session_section](const auto& s) {
    session_section->setSummary(
        QFileInfo(QString::fromStdString(s->session->source_path)).fileName());
  });
  connect(sessions_, &SessionController::loaded, calibrations_,
          &CalibrationController::sessionOpened);
  connect(sessions_, &SessionController::loaded, processing_, &ProcessingController::setSession);

  // Summaries follow the panels.
  connect(calibration_panel_, &CalibrationPanel::summaryChanged, calibration_section,
          &PanelSection::setSummary);
  connect(calibration_panel_, &CalibrationPanel::summaryChanged, calibration_status_,
          [this](const QString& text) { calibration_status_->setText(tr("Calibration: %1").arg(text)); });
  connect(processing_panel_, &ProcessingPanel::summaryChanged, processing_section,
          &PanelSection::setSummary);
  calibration_status_->setText(tr("Calibration: %1").arg(calibration_panel_->summary()));

  // Progress and Cancel in the status bar; a failure said once there (the panel keeps it).
  connect(processing_, &ProcessingController::started, processing_progress_,
          &ProcessingProgressWidget::start);
  connect(processing_, &ProcessingController::progress, processing_progress_,
          &ProcessingProgressWidget::setFraction);
  connect(processing_, &ProcessingController::cancelled, processing_progress_,
          &ProcessingProgressWidget::finish);
  connect(processing_, &ProcessingController::finished, processing_progress_,
          &ProcessingProgressWidget::finish);
  connect(processing_, &ProcessingController::failed, processing_progress_,
          &ProcessingProgressWidget::finish);
  connect(processing_, &ProcessingController::blocked, processing_progress_,
          &ProcessingProgressWidget::finish);
  connect(processing_progress_, &ProcessingProgressWidget::cancelRequested, processing_,
          &ProcessingController::cancel);
  connect(processing_, &ProcessingController::failed, statusBar(), [this](const Error& error) {
    statusBar()->showMessage(
        tr("Processing failed: %1").arg(QString::fromStdString(error.message)), kStatusMessageMs);
  });

  // The 3-D medallion follows the result's attitude (the tools' view reads it at the cursor).
  if (tools_ != nullptr) {
    connect(processing_state_, &ProcessingState::runChanged, tools_, [this](const auto& run) {
      tools_->setAttitudeSource(run ? attitudeFromResult(run->result) : AttitudeAt());
    });
  }
}

}  // namespace geste::app
