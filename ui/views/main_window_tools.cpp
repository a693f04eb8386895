// MainWindow::assembleTools (issue #6, "wbtools"): navigation and reading values. In its own
// file so the three workbench engineers' assemblies do not edit the same lines.

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>

#include "ui/controllers/import_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/views/cursor_charts.h"
#include "ui/views/inspector_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/overview_strip.h"
#include "ui/views/time_plots_view.h"

namespace geste::app {

namespace {

// Room for a curve name and five numbers of six digits; the plots keep the rest.
constexpr int kInspectorWidthPx = 420;
constexpr int kInspectorMinWidthPx = 300;

// The menu of the menu bar with that title (the window's own menus), or null.
QMenu* menuTitled(QMenuBar* bar, const QString& title) {
  for (QAction* action : bar->actions()) {
    if (action->menu() != nullptr && action->menu()->title() == title) return action->menu();
  }
  return nullptr;
}

QAction* makeAction(const QString& text, const QKeySequence& key, const QString& tip,
                    const QString& name, QObject* parent) {
  auto* action = new QAction(text, parent);
  action->setShortcut(key);
  action->setStatusTip(tip);
  action->setObjectName(name);
  action->setEnabled(false);
  return action;
}

}  // namespace

void MainWindow::assembleTools() {
  tools_ = new ToolsController(time_window_, this);
  cursor_charts_ = new CursorCharts(plots_, tools_, this);
  inspector_ = new InspectorPanel(tools_);

  auto* scroll = new QScrollArea;
  scroll->setWidget(inspector_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(kInspectorMinWidthPx);
  auto* dock = new QDockWidget(tr("Inspector"), this);
  dock->setObjectName(QStringLiteral("inspectorDock"));
  dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable);
  dock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
  dock->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  resizeDocks({dock}, {kInspectorWidthPx}, Qt::Horizontal);

  // The overview strip under the plots only: the side panels keep the bottom corners.
  auto* overview = new OverviewStrip(time_window_, tools_);
  auto* strip = new QDockWidget(tr("Overview"), this);
  strip->setObjectName(QStringLiteral("overviewDock"));
  strip->setFeatures(QDockWidget::NoDockWidgetFeatures);
  strip->setTitleBarWidget(new QWidget(strip));
  strip->setWidget(overview);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  addDockWidget(Qt::BottomDockWidgetArea, strip);
  connect(sessions_, &SessionController::loaded, overview, &OverviewStrip::setSession);

  QAction* place_a =
      makeAction(tr("Place cursor &A"), QKeySequence(Qt::Key_A),
                 tr("Put cursor A under the pointer, or in the middle of the view"),
                 QStringLiteral("placeCursorA"), this);
  connect(place_a, &QAction::triggered, tools_, [this] { tools_->placeCursorA(); });
  QAction* place_b =
      makeAction(tr("Place cursor &B"), QKeySequence(Qt::Key_B),
                 tr("Put cursor B under the pointer, or in the middle of the view"),
                 QStringLiteral("placeCursorB"), this);
  connect(place_b, &QAction::triggered, tools_, [this] { tools_->placeCursorB(); });
  QAction* select = makeAction(tr("Select the range between A and B"), QKeySequence(Qt::Key_R),
                               tr("Show the statistics of every curve between the cursors"),
                               QStringLiteral("selectRangeAB"), this);
  connect(select, &QAction::triggered, tools_, &ToolsController::selectRangeBetweenCursors);
  QAction* clear = makeAction(tr("&Clear cursors and range"), QKeySequence(Qt::Key_Escape),
                              tr("Remove cursors A and B and the selected range"),
                              QStringLiteral("clearCursors"), this);
  connect(clear, &QAction::triggered, tools_, &ToolsController::clearCursors);
  QAction* add_marker =
      makeAction(tr("Add &marker"), QKeySequence(Qt::Key_M),
                 tr("Add a named event marker under the pointer, or in the middle of the view"),
                 QStringLiteral("addMarker"), this);
  connect(add_marker, &QAction::triggered, tools_, [this] { tools_->addMarker(); });
  QAction* next = makeAction(tr("&Next marker"), QKeySequence(Qt::Key_N),
                             tr("Go to the next marker after cursor A"),
                             QStringLiteral("nextMarker"), this);
  connect(next, &QAction::triggered, tools_, &ToolsController::goToNextMarker);
  QAction* previous = makeAction(tr("&Previous marker"), QKeySequence(Qt::SHIFT | Qt::Key_N),
                                 tr("Go to the marker before cursor A"),
                                 QStringLiteral("previousMarker"), this);
  connect(previous, &QAction::triggered, tools_, &ToolsController::goToPreviousMarker);

  auto* menu = new QMenu(tr("&Cursors"), this);
  menu->addActions({place_a, place_b, select, clear});
  menu->addSeparator();
  menu->addActions({add_marker, next, previous});
  QMenu* help = menuTitled(menuBar(), tr("&Help"));
  menuBar()->insertMenu(help != nullptr ? help->menuAction() : nullptr, menu);
  QAction* show_panel = dock->toggleViewAction();
  show_panel->setText(tr("&Inspector panel"));
  show_panel->setObjectName(QStringLiteral("showInspector"));
  if (QMenu* view = menuTitled(menuBar(), tr("&View"))) {
    view->addSeparator();
    view->addAction(show_panel);
  } else {
    menu->addAction(show_panel);
  }

  // File > Import… and File > Open Recent, after File > Open.
  imports_ = new ImportController(sessions_, this, this);
  auto* import = new QAction(tr("&Import…"), this);
  import->setObjectName(QStringLiteral("importSession"));
  import->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  import->setStatusTip(
      tr("Open a session after checking how its columns are read (delimiter, time, mapping)"));
  connect(import, &QAction::triggered, imports_, &ImportController::chooseAndImport);
  auto* recent = new QMenu(tr("Open &Recent"), this);
  recent->setObjectName(QStringLiteral("recentMenu"));
  connect(recent, &QMenu::aboutToShow, imports_,
          [this, recent] { imports_->fillRecentMenu(recent); });
  imports_->fillRecentMenu(recent);
  if (QMenu* file = menuTitled(menuBar(), tr("&File"))) {
    const QList<QAction*> actions = file->actions();
    const qsizetype at = actions.indexOf(open_action_);
    QAction* before = at >= 0 && at + 1 < actions.size() ? actions[at + 1] : nullptr;
    file->insertAction(before, import);
    file->insertMenu(before, recent);
  }

  // A new session: the old cursors, range and markers meant its times.
  connect(sessions_, &SessionController::loaded, tools_, &ToolsController::resetForNewSession);
  for (QAction* action : {place_a, place_b, select, clear, add_marker, next, previous}) {
    connect(sessions_, &SessionController::loaded, action, [action] { action->setEnabled(true); });
  }
}

}  // namespace geste::app
