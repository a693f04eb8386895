#pragma once
// The workbench window: it lays out the views over the Workbench's models and controllers —
// the start page and the time plots in the middle, the work panel (session, calibration,
// processing) on the left, the inspector on the right with the Protocol and Feedback panels
// as tabs beside it, the overview strip under the plots,
// menus, toolbar and status bar — and connects them. It owns no data and runs no work: every
// slot here is one call to a controller or a view. Menus are built in one place, from actions
// made in one place, so nothing looks another part up by its title or name.
//
// A language change rebuilds every part of the window (views, docks, menus, actions, status
// bar) in the new language, over the same Workbench: what is shown comes from the models, so
// the session, its result, the cursors and the options stay, as do the layout and the view.
// One rebuild rather than a retranslate() in each of twenty widgets, which would have to repeat
// every label they set and could forget one.

#include <QList>
#include <QMainWindow>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/error.h"
#include "core/common/option_text.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QMimeData;
class QStackedWidget;
class QToolBar;

namespace geste::app {

struct LoadedSession;
class CursorCharts;
class FailureBanner;
class FeedbackView;
class InspectorPanel;
class LivePanel;
class OverviewStrip;
class ProgressStrip;
class ProtocolPanel;
class ResultPlots;
class StartPage;
class TimePlotsView;
class Workbench;
class WorkPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(Workbench* workbench, QWidget* parent = nullptr);

  // The window's parts, for the tests and the screenshots.
  struct Views {
    StartPage* start_page = nullptr;
    TimePlotsView* plots = nullptr;
    ResultPlots* result_plots = nullptr;
    CursorCharts* cursor_charts = nullptr;
    WorkPanel* work_panel = nullptr;
    LivePanel* live_panel = nullptr;  // Acquisition > Live acquisition
    QWidget* live_page = nullptr;     // the centre's page that holds it (scrolls when narrow)
    InspectorPanel* inspector = nullptr;
    ProtocolPanel* protocol_panel = nullptr;  // the coach's protocols
    FeedbackView* feedback_view = nullptr;    // the feedback rules, run over the session
    OverviewStrip* overview = nullptr;
    ProgressStrip* load_progress = nullptr;
    ProgressStrip* processing_progress = nullptr;
    ProgressStrip* export_progress = nullptr;
    ProgressStrip* project_progress = nullptr;
    QLabel* summary = nullptr;             // format · rate · duration · channels
    QLabel* calibration_status = nullptr;  // "Calibration: …"
    FailureBanner* failure_banner = nullptr;  // over the plots: why they are not what was asked
    QDockWidget* work_dock = nullptr;
    QDockWidget* inspector_dock = nullptr;
    QDockWidget* overview_dock = nullptr;
    QDockWidget* protocol_dock = nullptr;  // tabbed with the inspector
    QDockWidget* feedback_dock = nullptr;
  };
  struct Actions {
    QAction* open = nullptr;
    QAction* import = nullptr;
    QMenu* recent = nullptr;
    QAction* open_project = nullptr;
    QAction* save_project = nullptr;
    QAction* save_project_as = nullptr;
    QAction* load_calibration = nullptr;
    QAction* export_data = nullptr;
    QAction* export_plots = nullptr;
    QAction* quit = nullptr;
    QAction* zoom_in = nullptr;
    QAction* zoom_out = nullptr;
    QAction* reset_zoom = nullptr;
    QAction* place_cursor_a = nullptr;
    QAction* place_cursor_b = nullptr;
    QAction* select_range = nullptr;
    QAction* clear_cursors = nullptr;
    QAction* add_marker = nullptr;
    QAction* next_marker = nullptr;
    QAction* previous_marker = nullptr;
    QAction* live = nullptr;      // Acquisition > Live acquisition (checked: the live page)
    QAction* gestures = nullptr;  // Help > Keyboard and mouse
    QAction* about = nullptr;
  };

  Workbench* workbench() const { return workbench_; }
  const Views& views() const { return views_; }
  const Actions& actions() const { return actions_; }

  // Runs `then` once the work shown may be dropped: at once when nothing is unsaved, else
  // after the user chose Save (and it saved) or Discard in a window-modal box; Cancel drops
  // `then`. Every open and the window's close go through it.
  void askToKeepWork(std::function<void()> then);
  // The window's size, position and docks as last closed (QSettings), if any.
  void restoreLayout();

 protected:
  void changeEvent(QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void build();
  void rebuild();
  void showCurrentState();
  void showSession(const std::shared_ptr<const LoadedSession>& session);
  void createViews();
  void createDocks();
  void createStatusBar();
  void createActions();
  void createMenus();
  void connectSessions();
  void connectProcessing();
  // The banner over the plots with `text` and the fixes for the option that caused it.
  void showProcessingProblem(const QString& text, std::optional<Option> option, bool is_error);
  QList<QAction*> fixesFor(std::optional<Option> option);
  void connectExports();
  void connectProjects();
  void connectLive();
  // The live page when `live`, else the plots (with a session) or the start page.
  void showLivePage(bool live);
  // The actions that need a session, enabled once one is shown.
  std::vector<QAction*> sessionActions() const;

  void saveLayout() const;

  Workbench* workbench_;
  QObject* build_ = nullptr;  // owns the actions and the window's own connections of one build
  QObject* fixes_ = nullptr;  // owns the failure banner's fix actions of the message shown
  QStackedWidget* pages_ = nullptr;
  QToolBar* toolbar_ = nullptr;
  QTimer rebuild_timer_;
  bool closing_confirmed_ = false;
  Views views_;
  Actions actions_;
};

// The local file a drag carries, if it carries exactly one ("" otherwise).
QString droppedSessionPath(const QMimeData* mime);

}  // namespace geste::app
