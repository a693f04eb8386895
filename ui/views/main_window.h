#pragma once
// The workbench window. It assembles: menus, toolbar, status bar, the start page and the
// time plots, and connects them to the controllers. It owns no data and does no work; every
// slot here is one call.

#include <QMainWindow>
#include <memory>

#include "ui/models/loaded_session.h"
#include "core/common/error.h"

class QAction;
class QLabel;
class QMimeData;
class QStackedWidget;

namespace geste::app {

class CalibrationController;
class CalibrationLibrary;
class CalibrationPanel;
class CursorCharts;
class ImportController;
class ExportController;
class ProjectController;
class InspectorPanel;
class LoadProgressWidget;
class PanelSection;
class ProcessingController;
class ProcessingPanel;
class ProcessingProgressWidget;
class ProcessingState;
class ResultPlots;
class SessionController;
class StartPage;
class TimePlotsView;
class TimeWindow;
class ToolsController;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(SessionController* sessions, QWidget* parent = nullptr);

  TimeWindow* timeWindow() const { return time_window_; }
  TimePlotsView* plots() const { return plots_; }
  StartPage* startPage() const { return start_page_; }
  QLabel* summaryLabel() const { return summary_; }
  LoadProgressWidget* progressWidget() const { return progress_; }
  QAction* openAction() const { return open_action_; }
  QAction* resetZoomAction() const { return reset_zoom_action_; }
  // Navigation and reading values (issue #6, "wbtools"): cursors, range, markers, the right
  // panel.
  ToolsController* tools() const { return tools_; }
  InspectorPanel* inspector() const { return inspector_; }
  ImportController* imports() const { return imports_; }
  // Processing and calibration (issue #6, "wbproc"): the left panel, the result charts.
  ProcessingState* processingState() const { return processing_state_; }
  ProcessingController* processing() const { return processing_; }
  CalibrationController* calibrations() const { return calibrations_; }
  CalibrationLibrary* calibrationLibrary() const { return calibration_library_; }
  ResultPlots* resultPlots() const { return result_plots_; }
  CalibrationPanel* calibrationPanel() const { return calibration_panel_; }
  ProcessingPanel* processingPanel() const { return processing_panel_; }
  ProcessingProgressWidget* processingProgress() const { return processing_progress_; }
  // Export, project files, language, About (issue #6, "wbexport").
  ExportController* exports() const { return exports_; }
  ProjectController* projects() const { return projects_; }
  QAction* exportDataAction() const { return export_data_action_; }
  QAction* exportPlotsAction() const { return export_plots_action_; }
  QAction* saveProjectAction() const { return save_project_action_; }
  QAction* openProjectAction() const { return open_project_action_; }

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void connectSessions();
  // Cursors, range statistics, markers, the right panel and the Cursors menu
  // (main_window_tools.cpp, "wbtools").
  void assembleTools();
  // The left panel (Session / Calibration / Processing), the result charts, View > Plots,
  // the processing progress (main_window_processing.cpp, "wbproc"). Before assembleExport.
  void assembleProcessing();
  // CSV / .mat / image export, project files, View > Language, Help > About
  // (main_window_export.cpp, "wbexport"). Called last: it uses the others' models.
  void assembleExport();

  SessionController* sessions_;
  TimeWindow* time_window_;
  QStackedWidget* pages_;
  StartPage* start_page_;
  TimePlotsView* plots_;
  QLabel* summary_;
  LoadProgressWidget* progress_;
  QAction* open_action_ = nullptr;
  QAction* quit_action_ = nullptr;
  QAction* zoom_in_action_ = nullptr;
  QAction* zoom_out_action_ = nullptr;
  QAction* reset_zoom_action_ = nullptr;
  QAction* about_action_ = nullptr;
  // assembleTools()
  ToolsController* tools_ = nullptr;
  CursorCharts* cursor_charts_ = nullptr;
  InspectorPanel* inspector_ = nullptr;
  ImportController* imports_ = nullptr;
  // assembleProcessing()
  ProcessingState* processing_state_ = nullptr;
  ProcessingController* processing_ = nullptr;
  CalibrationLibrary* calibration_library_ = nullptr;
  CalibrationController* calibrations_ = nullptr;
  ResultPlots* result_plots_ = nullptr;
  CalibrationPanel* calibration_panel_ = nullptr;
  ProcessingPanel* processing_panel_ = nullptr;
  ProcessingProgressWidget* processing_progress_ = nullptr;
  QLabel* calibration_status_ = nullptr;
  // assembleExport()
  ExportController* exports_ = nullptr;
  ProjectController* projects_ = nullptr;
  QAction* export_data_action_ = nullptr;
  QAction* export_plots_action_ = nullptr;
  QAction* save_project_action_ = nullptr;
  QAction* save_project_as_action_ = nullptr;
  QAction* open_project_action_ = nullptr;
};

// The local file a drag carries, if it carries exactly one ("" otherwise).
QString droppedSessionPath(const QMimeData* mime);

}  // namespace geste::app
