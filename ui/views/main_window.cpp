#include "ui/views/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QLocale>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUrl>
#include <cmath>

#include "core/dsp/lowpass_fit.h"

#include "ui/controllers/acquisition_controller.h"
#include "ui/controllers/calibration_controller.h"
#include "ui/controllers/export_controller.h"
#include "ui/controllers/import_controller.h"
#include "ui/controllers/language_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/dialogs/about_dialog.h"
#include "ui/dialogs/gestures_dialog.h"
#include "ui/dialogs/session_dialogs.h"
#include "ui/models/option_words.h"
#include "ui/models/session_summary.h"
#include "ui/models/time_window.h"
#include "ui/views/calibration_panel.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/cursor_charts.h"
#include "ui/views/failure_banner.h"
#include "ui/views/feedback_view.h"
#include "ui/views/inspector_panel.h"
#include "ui/views/live_panel.h"
#include "ui/views/overview_strip.h"
#include "ui/views/processing_panel.h"
#include "ui/views/progress_strip.h"
#include "ui/views/protocol_panel.h"
#include "ui/views/result_plots.h"
#include "ui/views/start_page.h"
#include "ui/views/time_plots_view.h"
#include "ui/views/work_panel.h"
#include "ui/workbench.h"

namespace geste::app {

namespace {

constexpr int kStatusMessageMs = 6000;
const QString kGeometryKey = QStringLiteral("window/geometry");
const QString kDockStateKey = QStringLiteral("window/state");
// Room for a curve name and five numbers of six digits; the plots keep the rest.
constexpr int kInspectorWidthPx = 420;
constexpr int kInspectorMinWidthPx = 300;

QAction* makeAction(const QString& text, const QKeySequence& key, const QString& tip,
                    QObject* parent, const QString& object_name = QString()) {
  auto* action = new QAction(text, parent);
  action->setShortcut(key);
  action->setStatusTip(tip);
  if (!object_name.isEmpty()) action->setObjectName(object_name);
  return action;
}

QDockWidget* makeDock(const QString& title, const QString& object_name, QWidget* content,
                      QWidget* parent) {
  auto* dock = new QDockWidget(title, parent);
  dock->setObjectName(object_name);
  dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable);
  dock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
  dock->setWidget(content);
  return dock;
}

// A window-modal message box, deleted on close.
QMessageBox* openBox(QMessageBox::Icon icon, const QString& object_name, const QString& title,
                     const QString& text, const QString& detail, QWidget* parent,
                     QMessageBox::StandardButtons buttons = QMessageBox::Ok) {
  auto* box = new QMessageBox(icon, title, text, buttons, parent);
  box->setObjectName(object_name);
  box->setInformativeText(detail);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  return box;
}

}  // namespace

QString droppedSessionPath(const QMimeData* mime) {
  if (mime == nullptr || !mime->hasUrls() || mime->urls().size() != 1) return QString();
  const QUrl url = mime->urls().front();
  return url.isLocalFile() ? url.toLocalFile() : QString();
}

MainWindow::MainWindow(Workbench* workbench, QWidget* parent)
    : QMainWindow(parent), workbench_(workbench) {
  setAcceptDrops(true);
  workbench_->imports()->setDialogParent(this);
  workbench_->sessions()->setOpenGuard(
      [this](std::function<void()> proceed) { askToKeepWork(std::move(proceed)); });
  rebuild_timer_.setSingleShot(true);
  rebuild_timer_.setInterval(0);
  connect(&rebuild_timer_, &QTimer::timeout, this, &MainWindow::rebuild);
  build();
  resize(1400, 900);
}

void MainWindow::build() {
  build_ = new QObject(this);
  // Widgets take their locale from their parent, and this window kept the one it was made
  // with: its parts follow the language's numbers and dates only if it is told the new one.
  setLocale(QLocale());
  setWindowTitle(tr("Geste workbench"));
  createViews();
  createDocks();
  createStatusBar();
  createActions();
  createMenus();
  connectSessions();
  connectProcessing();
  connectExports();
  connectProjects();
  connectLive();
  showCurrentState();
}

void MainWindow::rebuild() {
  // Everything the window shows is made again in the language now installed, over the same
  // Workbench: the session, result, cursors and options are the models', so nothing is lost;
  // the layout and the view are put back as they were.
  const QByteArray layout = saveState();
  const TimeRange view = workbench_->timeWindow()->visible();
  const bool had_session = workbench_->sessions()->current() != nullptr;
  const bool live_shown = pages_->currentWidget() == views_.live_page;
  delete build_;  // the actions, the result charts' owner, the window's own connections
  removeToolBar(toolbar_);
  delete toolbar_;
  for (QDockWidget* dock : {views_.work_dock, views_.inspector_dock, views_.overview_dock,
                            views_.protocol_dock, views_.feedback_dock}) {
    removeDockWidget(dock);
    delete dock;
  }
  setMenuBar(new QMenuBar(this));      // deletes the old one and its menus
  setStatusBar(new QStatusBar(this));  // and its strips
  views_ = Views{};
  actions_ = Actions{};
  build();  // the new central widget replaces (and deletes) the old one
  restoreState(layout);
  if (had_session) workbench_->timeWindow()->setVisible(view);
  if (live_shown) actions_.live->setChecked(true);
  statusBar()->showMessage(tr("Language: %1").arg(QLocale().nativeLanguageName()),
                           kStatusMessageMs);
}

void MainWindow::changeEvent(QEvent* event) {
  // One rebuild however many translators were swapped (ours and Qt's each send one).
  if (event->type() == QEvent::LanguageChange) rebuild_timer_.start();
  QMainWindow::changeEvent(event);
}

void MainWindow::showCurrentState() {
  if (const auto session = workbench_->sessions()->current()) showSession(session);
}

void MainWindow::showSession(const std::shared_ptr<const LoadedSession>& session) {
  views_.plots->setSession(session);
  views_.overview->setSession(session);
  views_.work_panel->showSession(*session);
  pages_->setCurrentWidget(views_.plots);
  actions_.live->setChecked(false);
  views_.summary->setText(sessionSummary(*session->session));
  views_.summary->setToolTip(warningsText(*session->session));
  setWindowTitle(windowTitleFor(*session->session));
  for (QAction* action : sessionActions()) action->setEnabled(true);
}

void MainWindow::showProcessingProblem(const QString& text, std::optional<Option> option,
                                       bool is_error) {
  delete fixes_;  // the previous message's buttons went with it
  fixes_ = new QObject(build_);
  views_.failure_banner->showMessage(
      text, fixesFor(option),
      is_error ? FailureBanner::Severity::kError : FailureBanner::Severity::kNotice);
}

QList<QAction*> MainWindow::fixesFor(std::optional<Option> option) {
  QList<QAction*> fixes;
  const auto fix = [this, &fixes](const QString& text, const QString& tip, auto&& act) {
    auto* action = new QAction(text, fixes_);
    action->setToolTip(tip);
    connect(action, &QAction::triggered, this, std::forward<decltype(act)>(act));
    fixes.push_back(action);
  };
  ProcessingState* state = workbench_->processingState();
  const auto show_panel = [this] {
    views_.work_dock->show();
    views_.work_dock->raise();
    views_.work_panel->processingPanel()->setFocus(Qt::OtherFocusReason);
  };
  if (option == Option::kLowpass || option == Option::kPrefilter) {
    // What fits this session, from the same rule the pipeline applied (dsp::fitLowpass).
    const bool lowpass = option == Option::kLowpass;
    const pipeline::FilterOptions filter = state->options().filter;
    const double cutoff = lowpass ? filter.lowpass_hz : filter.prefilter_hz;
    const auto session = workbench_->processing()->session();
    const double step_s = session ? session->session->time.meanStepS() : 0.0;
    if (session && cutoff > 0.0 && step_s > 0.0) {
      // An irregular time column is filtered at its mean rate, as the pipeline does.
      const TimeBase& time = session->session->time;
      auto fit = dsp::fitLowpass(time.size(), time.rateHz().value_or(1.0 / step_s), cutoff,
                                 filter.order);
      if (fit && !fit->padFits() && fit->max_order >= 1) {
        const int order = fit->max_order;
        fix(tr("Use order %1").arg(order),
            tr("The longest filter this session allows: order %1 instead of %2")
                .arg(order)
                .arg(filter.order),
            [state, order] {
              pipeline::FilterOptions f = state->options().filter;
              f.order = order;
              state->setFilter(f);
            });
      } else if (fit && fit->padFits() && fit->belowNyquist() && !fit->settles() &&
                 fit->min_cutoff_hz > 0.0) {
        // Rounded up to two significant digits, so the offer is a number a user would type.
        const double step = std::pow(10.0, std::floor(std::log10(fit->min_cutoff_hz)) - 1.0);
        const double hz = std::ceil(fit->min_cutoff_hz / step) * step;
        fix(tr("Use %1 Hz").arg(QLocale().toString(hz, 'g', 3)),
            tr("The lowest cut-off whose start-up transients leave some of this session clear"),
            [state, hz, lowpass] {
              pipeline::FilterOptions f = state->options().filter;
              (lowpass ? f.lowpass_hz : f.prefilter_hz) = hz;
              state->setFilter(f);
            });
      }
      fix(lowpass ? tr("Turn the low-pass off") : tr("Turn the pre-filter off"),
          tr("Process the session without this filter"), [state, lowpass] {
            pipeline::FilterOptions f = state->options().filter;
            (lowpass ? f.lowpass_hz : f.prefilter_hz) = 0.0;
            state->setFilter(f);
          });
    }
  } else if (option == Option::kRateHz || option == Option::kColumns ||
             option == Option::kGyrUnit) {
    fix(actions_.import->text(), tr("Open the file again with its rate and column roles"),
        [this] { actions_.import->trigger(); });
  } else if (option == Option::kCalibration) {
    fix(actions_.load_calibration->text(), actions_.load_calibration->statusTip(),
        [this] { actions_.load_calibration->trigger(); });
  }
  fix(tr("Show the Processing panel"), tr("The settings this message is about"), show_panel);
  return fixes;
}

void MainWindow::createViews() {
  pages_ = new QStackedWidget(this);
  views_.start_page = new StartPage(pages_);
  views_.plots = new TimePlotsView(workbench_->timeWindow(), pages_);
  views_.failure_banner = new FailureBanner(views_.plots);
  views_.plots->setBanner(views_.failure_banner);
  pages_->addWidget(views_.start_page);
  pages_->addWidget(views_.plots);
  // In a scroll area: the panel's row of settings and buttons would otherwise widen the whole
  // window beyond its size when the side panels are open.
  auto* live_page = new QScrollArea(pages_);
  views_.live_panel = new LivePanel(workbench_->acquisitions());
  live_page->setWidget(views_.live_panel);
  live_page->setWidgetResizable(true);
  live_page->setFrameShape(QFrame::NoFrame);
  views_.live_page = live_page;
  pages_->addWidget(live_page);
  setCentralWidget(pages_);
  // The cursors' charts listen first: the result plots publish theirs as they are made.
  views_.cursor_charts = new CursorCharts(workbench_->tools(), build_);
  connect(views_.plots, &TimePlotsView::shownChartsChanged, views_.cursor_charts,
          &CursorCharts::setCharts);
  views_.result_plots = new ResultPlots(workbench_->processingState(), views_.plots,
                                        workbench_->timeWindow(), build_);
}

void MainWindow::createDocks() {
  // Left: the work, in its order. Right: the values read off the plots.
  views_.work_panel = new WorkPanel(workbench_);
  views_.work_dock = makeDock(tr("Session, calibration and processing"),
                              QStringLiteral("processingDock"), views_.work_panel, this);
  addDockWidget(Qt::LeftDockWidgetArea, views_.work_dock);

  views_.inspector = new InspectorPanel(workbench_->tools());
  auto* scroll = new QScrollArea;
  scroll->setWidget(views_.inspector);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(kInspectorMinWidthPx);
  views_.inspector_dock = makeDock(tr("Inspector"), QStringLiteral("inspectorDock"), scroll, this);
  addDockWidget(Qt::RightDockWidgetArea, views_.inspector_dock);
  resizeDocks({views_.inspector_dock}, {kInspectorWidthPx}, Qt::Horizontal);

  // The coach's protocols and the feedback rules: tabs beside the inspector, which stays in
  // front (the values under the cursors are what a session is first opened for).
  views_.protocol_panel = new ProtocolPanel(workbench_->protocols());
  views_.protocol_dock =
      makeDock(tr("Protocol"), QStringLiteral("protocolDock"), views_.protocol_panel, this);
  addDockWidget(Qt::RightDockWidgetArea, views_.protocol_dock);
  tabifyDockWidget(views_.inspector_dock, views_.protocol_dock);
  views_.feedback_view = new FeedbackView(workbench_->feedback());
  views_.feedback_dock =
      makeDock(tr("Feedback"), QStringLiteral("feedbackDock"), views_.feedback_view, this);
  addDockWidget(Qt::RightDockWidgetArea, views_.feedback_dock);
  tabifyDockWidget(views_.protocol_dock, views_.feedback_dock);
  views_.inspector_dock->raise();
  connect(views_.protocol_panel, &ProtocolPanel::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, kStatusMessageMs); });
  connect(views_.feedback_view, &FeedbackView::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, kStatusMessageMs); });

  // The overview strip under the plots only: the side panels keep the bottom corners.
  views_.overview = new OverviewStrip(workbench_->timeWindow(), workbench_->tools());
  views_.overview_dock = new QDockWidget(tr("Overview"), this);
  views_.overview_dock->setObjectName(QStringLiteral("overviewDock"));
  views_.overview_dock->setFeatures(QDockWidget::NoDockWidgetFeatures);
  views_.overview_dock->setTitleBarWidget(new QWidget(views_.overview_dock));
  views_.overview_dock->setWidget(views_.overview);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  addDockWidget(Qt::BottomDockWidgetArea, views_.overview_dock);
}

void MainWindow::createStatusBar() {
  views_.load_progress = new ProgressStrip({tr("Stop reading this file"), 0, 200}, this);
  views_.load_progress->setObjectName(QStringLiteral("loadProgress"));
  views_.load_progress->follow(workbench_->sessions()->job());
  views_.processing_progress = new ProgressStrip(
      {tr("Stop this processing run; the curves shown stay"), 250, 160}, this);
  views_.processing_progress->setObjectName(QStringLiteral("processingProgress"));
  views_.processing_progress->setText(tr("Processing…"));
  views_.processing_progress->follow(workbench_->processing()->job());
  views_.export_progress = new ProgressStrip({tr("Stop the export: nothing is written"), 0, 160}, this);
  views_.export_progress->setObjectName(QStringLiteral("exportProgress"));
  views_.export_progress->follow(workbench_->exports()->job());
  views_.project_progress = new ProgressStrip(
      {tr("Stop: the project is neither saved nor opened"), 250, 160}, this);
  views_.project_progress->setObjectName(QStringLiteral("projectProgress"));
  views_.project_progress->setText(tr("Checking the session's fingerprint…"));
  views_.project_progress->follow(workbench_->projects()->job());
  views_.summary = new QLabel(this);
  views_.calibration_status = new QLabel(this);
  views_.calibration_status->setObjectName(QStringLiteral("calibrationStatus"));
  for (QWidget* w : std::initializer_list<QWidget*>{
           views_.load_progress, views_.processing_progress, views_.export_progress,
           views_.project_progress, views_.summary, views_.calibration_status}) {
    statusBar()->addPermanentWidget(w);
  }
}

void MainWindow::createActions() {
  Actions& a = actions_;
  a.open = makeAction(tr("&Open…"), QKeySequence::Open,
                      tr("Open a recorded session (NI text, LabVIEW .lvm, CSV, BROAD HDF5)"), build_);
  a.open->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
  a.import = makeAction(
      tr("&Import…"), QKeySequence(Qt::CTRL | Qt::Key_I),
      tr("Open a session after checking how its columns are read (delimiter, time, mapping)"),
      this, QStringLiteral("importSession"));
  a.recent = new QMenu(tr("Open &Recent"), menuBar());
  a.recent->setObjectName(QStringLiteral("recentMenu"));
  a.open_project = makeAction(
      tr("Open &Project…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O),
      tr("Reopen a saved project: its session, calibration, options, markers and view"), build_);
  a.save_project = makeAction(
      tr("&Save Project"), QKeySequence::Save,
      tr("Save the session's path and checksum, calibration, options, markers and view"), build_);
  a.save_project_as = makeAction(tr("Save Project &As…"), QKeySequence::SaveAs, QString(), build_);
  a.load_calibration = makeAction(tr("Load &Calibration…"), QKeySequence(Qt::CTRL | Qt::Key_L),
                                  tr("Use a calibration file for the processing"), build_,
                                  QStringLiteral("loadCalibration"));
  a.load_calibration->setIcon(style()->standardIcon(QStyle::SP_FileDialogStart));
  a.export_data = makeAction(
      tr("&Export Data…"), QKeySequence(Qt::CTRL | Qt::Key_E),
      tr("Write chosen curves as CSV (standard or French Excel) or MATLAB .mat"), build_);
  a.export_plots = makeAction(tr("Export &Plots…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
                              tr("Save the plots shown as PNG, SVG or PDF"), build_);
  a.quit = makeAction(tr("&Quit"), QKeySequence::Quit, QString(), build_);
  a.quit->setMenuRole(QAction::QuitRole);

  a.zoom_in = makeAction(tr("Zoom &in"), QKeySequence::ZoomIn, QString(), build_);
  a.zoom_out = makeAction(tr("Zoom &out"), QKeySequence::ZoomOut, QString(), build_);
  a.reset_zoom = makeAction(tr("&Reset zoom"), QKeySequence(Qt::CTRL | Qt::Key_0),
                            tr("Show the whole session, every value axis fitted"), build_);
  a.reset_zoom->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_0), QKeySequence(Qt::Key_Home)});
  a.reset_zoom->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));

  a.place_cursor_a = makeAction(tr("Place cursor &A"), QKeySequence(Qt::Key_A),
                                tr("Put cursor A under the pointer, or in the middle of the view"),
                                build_, QStringLiteral("placeCursorA"));
  a.place_cursor_b = makeAction(tr("Place cursor &B"), QKeySequence(Qt::Key_B),
                                tr("Put cursor B under the pointer, or in the middle of the view"),
                                build_, QStringLiteral("placeCursorB"));
  a.select_range = makeAction(tr("Select the range between A and B"), QKeySequence(Qt::Key_R),
                              tr("Show the statistics of every curve between the cursors"), build_,
                              QStringLiteral("selectRangeAB"));
  a.clear_cursors = makeAction(tr("&Clear cursors and range"), QKeySequence(Qt::Key_Escape),
                               tr("Remove cursors A and B and the selected range"), build_,
                               QStringLiteral("clearCursors"));
  a.add_marker = makeAction(
      tr("Add &marker"), QKeySequence(Qt::Key_M),
      tr("Add a named event marker under the pointer, or in the middle of the view"), build_,
      QStringLiteral("addMarker"));
  a.next_marker = makeAction(tr("&Next marker"), QKeySequence(Qt::Key_N),
                             tr("Go to the next marker after cursor A"), build_,
                             QStringLiteral("nextMarker"));
  a.previous_marker = makeAction(tr("&Previous marker"), QKeySequence(Qt::SHIFT | Qt::Key_N),
                                 tr("Go to the marker before cursor A"), build_,
                                 QStringLiteral("previousMarker"));
  a.live = makeAction(tr("&Live acquisition"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L),
                      tr("Read a source live (the simulator, a replay, a DAQ): plots, attitude, "
                         "counters, recording"),
                      build_, QStringLiteral("liveAcquisition"));
  a.live->setCheckable(true);
  a.gestures = makeAction(tr("&Keyboard and mouse"), QKeySequence::HelpContents,
                          tr("Every gesture of the plots and every shortcut"), build_,
                          QStringLiteral("showGestures"));
  a.about = new QAction(tr("&About Geste workbench"), build_);
  a.about->setMenuRole(QAction::AboutRole);
  for (QAction* action : sessionActions()) action->setEnabled(false);

  // What each action does: one call.
  SessionController* sessions = workbench_->sessions();
  TimeWindow* window = workbench_->timeWindow();
  ToolsController* tools = workbench_->tools();
  ImportController* imports = workbench_->imports();
  ProjectController* projects = workbench_->projects();
  ExportController* exports = workbench_->exports();
  connect(a.open, &QAction::triggered, build_, [this, sessions] { showOpenSessionDialog(this, sessions); });
  connect(a.import, &QAction::triggered, imports, &ImportController::chooseAndImport);
  connect(a.recent, &QMenu::aboutToShow, imports, [imports, menu = a.recent] { imports->fillRecentMenu(menu); });
  imports->fillRecentMenu(a.recent);
  connect(a.open_project, &QAction::triggered, build_, [this, projects] { projects->showOpenDialog(this); });
  connect(a.save_project, &QAction::triggered, build_, [this, projects] { projects->saveOrAsk(this); });
  connect(a.save_project_as, &QAction::triggered, build_, [this, projects] { projects->showSaveDialog(this); });
  connect(a.load_calibration, &QAction::triggered, views_.work_panel->calibrationPanel(),
          &CalibrationPanel::showLoadDialog);
  connect(a.export_data, &QAction::triggered, build_, [this, exports] { exports->showCsvDialog(this); });
  connect(a.export_plots, &QAction::triggered, build_, [this, exports] {
    exports->showPlotsDialog(this, [plots = views_.plots] {
      const std::vector<ChannelChartView*> shown = plots->shownCharts();
      return std::vector<QWidget*>(shown.begin(), shown.end());
    });
  });
  connect(a.quit, &QAction::triggered, build_, [this] { close(); });
  connect(a.zoom_in, &QAction::triggered, window, &TimeWindow::zoomIn);
  connect(a.zoom_out, &QAction::triggered, window, &TimeWindow::zoomOut);
  connect(a.reset_zoom, &QAction::triggered, window, &TimeWindow::reset);
  connect(a.reset_zoom, &QAction::triggered, views_.plots, &TimePlotsView::resetValueZoom);
  connect(a.place_cursor_a, &QAction::triggered, tools, [tools] { tools->placeCursorA(); });
  connect(a.place_cursor_b, &QAction::triggered, tools, [tools] { tools->placeCursorB(); });
  connect(a.select_range, &QAction::triggered, tools, &ToolsController::selectRangeBetweenCursors);
  connect(a.clear_cursors, &QAction::triggered, tools, &ToolsController::clearCursors);
  connect(a.add_marker, &QAction::triggered, tools, [tools] { tools->addMarker(); });
  connect(a.next_marker, &QAction::triggered, tools, &ToolsController::goToNextMarker);
  connect(a.previous_marker, &QAction::triggered, tools, &ToolsController::goToPreviousMarker);
  connect(a.gestures, &QAction::triggered, build_, [this] {
    const Actions& a = actions_;
    auto* dialog = new GesturesDialog(
        {a.open, a.import, a.open_project, a.save_project, a.save_project_as, a.load_calibration,
         a.export_data, a.export_plots, a.quit, a.zoom_in, a.zoom_out, a.reset_zoom,
         a.place_cursor_a, a.place_cursor_b, a.select_range, a.clear_cursors, a.add_marker,
         a.next_marker, a.previous_marker, a.live, a.gestures},
        this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
  });
  connect(a.about, &QAction::triggered, build_, [this] { showAboutDialog(this); });
  connect(a.live, &QAction::toggled, build_, [this](bool live) { showLivePage(live); });
}

std::vector<QAction*> MainWindow::sessionActions() const {
  const Actions& a = actions_;
  return {a.save_project,   a.save_project_as, a.export_data,   a.export_plots,
          a.zoom_in,        a.zoom_out,        a.reset_zoom,    a.place_cursor_a,
          a.place_cursor_b, a.select_range,    a.clear_cursors, a.add_marker,
          a.next_marker,    a.previous_marker};
}

void MainWindow::createMenus() {
  const Actions& a = actions_;
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addActions({a.open, a.import});
  file->addMenu(a.recent);
  file->addSeparator();
  file->addActions({a.open_project, a.save_project, a.save_project_as});
  file->addSeparator();
  file->addAction(a.load_calibration);
  file->addSeparator();
  file->addActions({a.export_data, a.export_plots});
  file->addSeparator();
  file->addAction(a.quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addActions({a.zoom_in, a.zoom_out, a.reset_zoom});
  view->addSeparator();
  auto* plots = view->addMenu(tr("&Plots"));
  plots->setObjectName(QStringLiteral("plotsMenu"));
  for (QAction* action : views_.result_plots->groupActions()) plots->addAction(action);
  plots->addSeparator();
  plots->addAction(views_.result_plots->bandsAction());
  QAction* show_work = views_.work_dock->toggleViewAction();
  show_work->setText(tr("&Session and processing panel"));
  QAction* show_inspector = views_.inspector_dock->toggleViewAction();
  show_inspector->setText(tr("&Inspector panel"));
  show_inspector->setObjectName(QStringLiteral("showInspector"));
  QAction* show_protocol = views_.protocol_dock->toggleViewAction();
  show_protocol->setText(tr("P&rotocol panel"));
  show_protocol->setObjectName(QStringLiteral("showProtocol"));
  QAction* show_feedback = views_.feedback_dock->toggleViewAction();
  show_feedback->setText(tr("&Feedback panel"));
  show_feedback->setObjectName(QStringLiteral("showFeedback"));
  view->addActions({show_work, show_inspector, show_protocol, show_feedback});
  view->addSeparator();
  view->addMenu(workbench_->languages()->createMenu(view));

  QMenu* cursors = menuBar()->addMenu(tr("&Cursors"));
  cursors->addActions({a.place_cursor_a, a.place_cursor_b, a.select_range, a.clear_cursors});
  cursors->addSeparator();
  cursors->addActions({a.add_marker, a.next_marker, a.previous_marker});

  QMenu* acquisition = menuBar()->addMenu(tr("&Acquisition"));
  acquisition->addAction(a.live);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addActions({a.gestures, a.about});

  toolbar_ = addToolBar(tr("Session"));
  toolbar_->setObjectName(QStringLiteral("sessionToolBar"));
  toolbar_->setMovable(false);
  toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar_->addActions({a.open, a.load_calibration, a.reset_zoom, a.live});
}

void MainWindow::connectSessions() {
  SessionController* sessions = workbench_->sessions();
  ProgressStrip* progress = views_.load_progress;
  connect(sessions, &SessionController::loadingStarted, progress, [progress](const QString& path) {
    progress->setText(tr("Reading %1").arg(QFileInfo(path).fileName()));
  });
  connect(progress, &ProgressStrip::cancelRequested, sessions, &SessionController::cancel);

  // A session: the plots, the page, the status line, the title, the actions.
  connect(sessions, &SessionController::loaded, build_,
          [this](const auto& session) { showSession(session); });

  // The end of a load that gave nothing. A file that only lacks its rate gets the import
  // dialog instead of the box (ImportController opens it).
  connect(sessions, &SessionController::failed, build_, [this, sessions](const Error& error) {
    if (ImportController::needsRate(error)) return;
    std::function<void()> skip;
    if (sessions->canSkipBadRows(error)) skip = [sessions] { sessions->reopenSkippingBadRows(); };
    showSessionError(this, error, std::move(skip));
  });
  connect(sessions, &SessionController::cancelled, statusBar(),
          [this] { statusBar()->showMessage(tr("Opening cancelled"), kStatusMessageMs); });
  connect(views_.start_page, &StartPage::openRequested, actions_.open, &QAction::trigger);
  connect(views_.start_page, &StartPage::sampleRequested, sessions, &SessionController::open);

}

void MainWindow::connectProcessing() {
  ProcessingController* processing = workbench_->processing();
  connect(views_.processing_progress, &ProgressStrip::cancelRequested, processing,
          &ProcessingController::cancel);
  // A run that cannot start ends the strip of the one it replaced, without a word there.
  connect(processing, &ProcessingController::blocked, views_.processing_progress,
          &ProgressStrip::finish);
  connect(processing, &ProcessingController::failed, build_, [this](const Error& error) {
    const QString text = tr("Processing failed: %1").arg(WorkbenchWords::message(error));
    statusBar()->showMessage(text, kStatusMessageMs);
    const std::optional<Option> option = WorkbenchWords::settingOf(error);
    showProcessingProblem(text, option, true);
  });
  connect(processing, &ProcessingController::blocked, build_, [this](const QString& why) {
    const bool no_calibration = workbench_->processing()->session() != nullptr &&
                                !workbench_->processingState()->calibration();
    if (no_calibration) {
      showProcessingProblem(why, Option::kCalibration, false);
    } else {
      views_.failure_banner->clear();
    }
  });
  connect(processing, &ProcessingController::finished, views_.failure_banner,
          &FailureBanner::clear);
  CalibrationPanel* calibration = views_.work_panel->calibrationPanel();
  QLabel* status = views_.calibration_status;
  const auto say = [status](const QString& text) {
    status->setText(tr("Calibration: %1").arg(text));
  };
  connect(calibration, &CalibrationPanel::summaryChanged, status, say);
  say(calibration->summary());
}

void MainWindow::connectExports() {
  ExportController* exports = workbench_->exports();
  connect(views_.export_progress, &ProgressStrip::cancelRequested, exports, &ExportController::cancel);
  connect(exports, &ExportController::finished, build_, [this](const QString& path) {
    statusBar()->showMessage(tr("Exported %1").arg(path), kStatusMessageMs);
  });
  connect(exports, &ExportController::cancelled, this,
          [this] { statusBar()->showMessage(tr("Export cancelled"), kStatusMessageMs); });
  connect(exports, &ExportController::failed, build_, [this](const Error& e) {
    openBox(QMessageBox::Warning, QStringLiteral("exportErrorBox"), tr("Export failed"),
            tr("The file could not be written."), WorkbenchWords::render(e), this)
        ->open();
  });
}

void MainWindow::connectProjects() {
  ProjectController* projects = workbench_->projects();
  connect(views_.project_progress, &ProgressStrip::cancelRequested, projects,
          &ProjectController::cancel);
  // A reopened project's options go back into the panel's widgets.
  connect(projects, &ProjectController::restored, views_.work_panel->processingPanel(),
          &ProcessingPanel::refresh);
  connect(projects, &ProjectController::saved, build_, [this](const QString& path) {
    statusBar()->showMessage(tr("Project saved to %1").arg(path), kStatusMessageMs);
  });
  connect(projects, &ProjectController::restored, build_, [this](const QString& path) {
    statusBar()->showMessage(tr("Project %1 reopened").arg(path), kStatusMessageMs);
  });
  connect(projects, &ProjectController::failed, build_, [this](const Error& e) {
    openBox(QMessageBox::Warning, QStringLiteral("exportErrorBox"), tr("Project"),
            tr("The project could not be saved or opened."), WorkbenchWords::render(e),
            this)
        ->open();
  });
  connect(projects, &ProjectController::notice, build_, [this](const QString& message) {
    openBox(QMessageBox::Information, QStringLiteral("projectNoticeBox"), tr("Project"), message,
            QString(), this)
        ->open();
  });
  connect(projects, &ProjectController::sourceChanged, build_, [this, projects](const QString& message) {
    QMessageBox* box = openBox(QMessageBox::Warning, QStringLiteral("projectSourceChangedBox"),
                               tr("The session has changed"), message, QString(), this,
                               QMessageBox::Cancel);
    QPushButton* anyway = box->addButton(tr("Open &Anyway"), QMessageBox::AcceptRole);
    box->setDefaultButton(QMessageBox::Cancel);
    connect(anyway, &QPushButton::clicked, projects, &ProjectController::openAnyway);
    box->open();
  });
}

void MainWindow::connectLive() {
  AcquisitionController* live = workbench_->acquisitions();
  connect(live, &AcquisitionController::recordingFinished, build_,
          [this](const QString& path, const QString&) {
            statusBar()->showMessage(tr("Recorded %1").arg(path), kStatusMessageMs);
          });
}

void MainWindow::showLivePage(bool live) {
  if (live) {
    pages_->setCurrentWidget(views_.live_page);
  } else if (pages_->currentWidget() == views_.live_page) {
    pages_->setCurrentWidget(workbench_->sessions()->current() ? static_cast<QWidget*>(views_.plots)
                                                               : views_.start_page);
  }
}

void MainWindow::askToKeepWork(std::function<void()> then) {
  ProjectController* projects = workbench_->projects();
  if (!projects->hasUnsavedChanges()) {
    then();
    return;
  }
  QMessageBox* box = openBox(
      QMessageBox::Question, QStringLiteral("unsavedWorkBox"), tr("Unsaved changes"),
      tr("Save the markers, cursors, calibration and options of this session as a project?"),
      tr("Without saving they are lost."), this,
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  box->setDefaultButton(QMessageBox::Save);
  connect(box, &QMessageBox::finished, box, [this, box, projects, then = std::move(then)] {
    switch (box->standardButton(box->clickedButton())) {
      case QMessageBox::Save:
        projects->saveOrAsk(this, then);
        break;
      case QMessageBox::Discard:
        then();
        break;
      default:
        break;  // Cancel, Escape: the work stays
    }
  });
  box->open();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!closing_confirmed_ && workbench_->projects()->hasUnsavedChanges()) {
    event->ignore();
    askToKeepWork([this] {
      closing_confirmed_ = true;
      close();
    });
    return;
  }
  saveLayout();
  QMainWindow::closeEvent(event);
}

void MainWindow::saveLayout() const {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kDockStateKey, saveState());
}

void MainWindow::restoreLayout() {
  const QSettings settings;
  if (settings.contains(kGeometryKey)) restoreGeometry(settings.value(kGeometryKey).toByteArray());
  if (settings.contains(kDockStateKey)) restoreState(settings.value(kDockStateKey).toByteArray());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedSessionPath(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = droppedSessionPath(event->mimeData());
  if (path.isEmpty()) return;
  event->acceptProposedAction();
  workbench_->sessions()->open(path);
}

}  // namespace geste::app
