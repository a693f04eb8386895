#include "ui/views/main_window.h"

#include <QAction>
#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUrl>

#include "ui/controllers/session_controller.h"
#include "ui/dialogs/session_dialogs.h"
#include "ui/models/session_summary.h"
#include "ui/models/time_window.h"
#include "ui/views/load_progress_widget.h"
#include "ui/views/start_page.h"
#include "ui/views/time_plots_view.h"

namespace geste::app {

namespace {
constexpr int kStatusMessageMs = 4000;
}

QString droppedSessionPath(const QMimeData* mime) {
  if (mime == nullptr || !mime->hasUrls() || mime->urls().size() != 1) return QString();
  const QUrl url = mime->urls().front();
  return url.isLocalFile() ? url.toLocalFile() : QString();
}

MainWindow::MainWindow(SessionController* sessions, QWidget* parent)
    : QMainWindow(parent),
      sessions_(sessions),
      time_window_(new TimeWindow(this)),
      pages_(new QStackedWidget(this)),
      start_page_(new StartPage(pages_)),
      plots_(new TimePlotsView(time_window_, pages_)),
      summary_(new QLabel(this)),
      progress_(new LoadProgressWidget(this)) {
  setWindowTitle(tr("Geste workbench"));
  setAcceptDrops(true);
  pages_->addWidget(start_page_);
  pages_->addWidget(plots_);
  setCentralWidget(pages_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(summary_);
  createActions();
  createMenus();
  connectSessions();
  assembleTools();
  assembleProcessing();
  assembleExport();
  resize(1400, 900);
}

void MainWindow::createActions() {
  open_action_ =
      new QAction(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this);
  open_action_->setShortcut(QKeySequence::Open);
  open_action_->setStatusTip(tr("Open a recorded session (NI text, LabVIEW .lvm, CSV)"));
  connect(open_action_, &QAction::triggered, this,
          [this] { showOpenSessionDialog(this, sessions_); });

  quit_action_ = new QAction(tr("&Quit"), this);
  quit_action_->setShortcut(QKeySequence::Quit);
  quit_action_->setMenuRole(QAction::QuitRole);
  connect(quit_action_, &QAction::triggered, this, &QWidget::close);

  zoom_in_action_ = new QAction(tr("Zoom &in"), this);
  zoom_in_action_->setShortcut(QKeySequence::ZoomIn);
  connect(zoom_in_action_, &QAction::triggered, time_window_, &TimeWindow::zoomIn);
  zoom_out_action_ = new QAction(tr("Zoom &out"), this);
  zoom_out_action_->setShortcut(QKeySequence::ZoomOut);
  connect(zoom_out_action_, &QAction::triggered, time_window_, &TimeWindow::zoomOut);
  reset_zoom_action_ =
      new QAction(style()->standardIcon(QStyle::SP_BrowserReload), tr("&Reset zoom"), this);
  reset_zoom_action_->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::Key_0), QKeySequence(Qt::Key_Home)});
  reset_zoom_action_->setStatusTip(tr("Show the whole session"));
  connect(reset_zoom_action_, &QAction::triggered, time_window_, &TimeWindow::reset);
  for (QAction* zoom : {zoom_in_action_, zoom_out_action_, reset_zoom_action_})
    zoom->setEnabled(false);

  about_action_ = new QAction(tr("&About Geste workbench"), this);
  about_action_->setMenuRole(QAction::AboutRole);
  connect(about_action_, &QAction::triggered, this, [this] { showAbout(this); });
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(open_action_);
  file->addSeparator();
  file->addAction(quit_action_);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(zoom_in_action_);
  view->addAction(zoom_out_action_);
  view->addAction(reset_zoom_action_);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(about_action_);

  QToolBar* tools = addToolBar(tr("Session"));
  tools->setObjectName(QStringLiteral("sessionToolBar"));
  tools->setMovable(false);
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tools->addAction(open_action_);
  tools->addAction(reset_zoom_action_);
}

void MainWindow::connectSessions() {
  // Loading: the progress strip follows the controller; Cancel goes back to it.
  connect(sessions_, &SessionController::loadingStarted, progress_, &LoadProgressWidget::start);
  connect(sessions_, &SessionController::progress, progress_, &LoadProgressWidget::setFraction);
  connect(progress_, &LoadProgressWidget::cancelRequested, sessions_, &SessionController::cancel);
  connect(sessions_, &SessionController::cancelled, progress_, &LoadProgressWidget::finish);
  connect(sessions_, &SessionController::loaded, progress_, &LoadProgressWidget::finish);
  connect(sessions_, &SessionController::failed, progress_, &LoadProgressWidget::finish);

  // A session: the plots, the page, the status line, the title, the zoom actions.
  connect(sessions_, &SessionController::loaded, plots_, &TimePlotsView::setSession);
  connect(sessions_, &SessionController::loaded, this,
          [this] { pages_->setCurrentWidget(plots_); });
  connect(sessions_, &SessionController::loaded, summary_,
          [this](const auto& s) { summary_->setText(sessionSummary(*s->session)); });
  connect(sessions_, &SessionController::loaded, summary_,
          [this](const auto& s) { summary_->setToolTip(warningsText(*s->session)); });
  connect(sessions_, &SessionController::loaded, this,
          [this](const auto& s) { setWindowTitle(windowTitleFor(*s->session)); });
  for (QAction* zoom : {zoom_in_action_, zoom_out_action_, reset_zoom_action_}) {
    connect(sessions_, &SessionController::loaded, zoom, [zoom] { zoom->setEnabled(true); });
  }

  // The end of a load that gave nothing.
  connect(sessions_, &SessionController::failed, this,
          [this](const Error& error) { showSessionError(this, error); });
  connect(sessions_, &SessionController::cancelled, statusBar(),
          [this] { statusBar()->showMessage(tr("Opening cancelled"), kStatusMessageMs); });
  connect(start_page_, &StartPage::openRequested, open_action_, &QAction::trigger);
  connect(start_page_, &StartPage::sampleRequested, sessions_, &SessionController::open);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedSessionPath(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = droppedSessionPath(event->mimeData());
  if (path.isEmpty()) return;
  event->acceptProposedAction();
  sessions_->open(path);
}

}  // namespace geste::app
