#pragma once
// Workbench: the workbench's composition root. It creates and owns every model and controller
// (sessions, the shared time window, cursors and markers, processing, calibration, import,
// export, projects) and wires the ones that talk to each other, so that each controller is
// built once, with what it needs, in one place. It has no widgets: MainWindow lays views and
// menus over it, and tests drive it directly (open a session, change an option, read the
// result) without reaching into the window.
//
// Wiring done here (the order matters only where said):
// - a loaded session resets the cursors and markers (they meant the old session's times),
//   lets the calibration choose the bundled samples' calibration, then starts a processing run;
// - a session of a digital 9-axis IMU (gyroscope channels, readings in physical units: a BROAD
//   trial, a phone's CSV) switches to the generic profile and the 9-axis fusion; a session
//   without a gyroscope leaves the fusion (it cannot run) and, when the profile was switched
//   for an IMU, returns to the medallion's;
// - every processing result gives the 3-D view's attitude source to the tools, and a fusion
//   result is scored against the session's orientation reference (EvaluationController).
//
// - the live acquisition runs its pipeline with the calibration of ProcessingState and opens
//   a finished recording through the SessionController.
//
// A new feature (the guided calibration, feedback) adds its controller here and its views in
// MainWindow (docs/architecture.md).

#include <QObject>

#include "ui/controllers/session_controller.h"

namespace geste::app {

class AcquisitionController;
class CalibrationController;
class CalibrationLibrary;
class EvaluationController;
class ExportController;
class FeedbackController;
class ImportController;
class LanguageController;
class ProcessingController;
class ProcessingState;
class ProjectController;
class ProtocolController;
class TimeWindow;
class ToolsController;

class Workbench : public QObject {
  Q_OBJECT

 public:
  // Reads sessions with readSessionFile (io::readSession; an HDF5 file is a BROAD trial).
  explicit Workbench(QObject* parent = nullptr);
  // Reads sessions with `loader` (tests: instant, slow, failing or by path).
  explicit Workbench(SessionController::Loader loader, QObject* parent = nullptr);
  explicit Workbench(SessionController::FileLoader loader, QObject* parent = nullptr);
  ~Workbench() override;

  SessionController* sessions() const { return sessions_; }
  TimeWindow* timeWindow() const { return time_window_; }
  ToolsController* tools() const { return tools_; }
  ImportController* imports() const { return imports_; }
  ProcessingState* processingState() const { return processing_state_; }
  ProcessingController* processing() const { return processing_; }
  EvaluationController* evaluations() const { return evaluations_; }
  CalibrationLibrary* calibrationLibrary() const { return calibration_library_; }
  CalibrationController* calibrations() const { return calibrations_; }
  ExportController* exports() const { return exports_; }
  ProjectController* projects() const { return projects_; }
  // The live acquisition (sources, live pipeline, recording) of Acquisition > Live.
  AcquisitionController* acquisitions() const { return acquisitions_; }
  // The coach's protocols over the opened session, and the feedback rules run over it.
  ProtocolController* protocols() const { return protocols_; }
  FeedbackController* feedback() const { return feedback_; }
  // The application's language (one per process: it installs the translators).
  LanguageController* languages() const;

 private:
  void connectParts();
  void adaptOptionsToSession(const Session& session);

  SessionController* sessions_;
  TimeWindow* time_window_;
  ToolsController* tools_;
  ImportController* imports_;
  ProcessingState* processing_state_;
  ProcessingController* processing_;
  EvaluationController* evaluations_;
  CalibrationLibrary* calibration_library_;
  CalibrationController* calibrations_;
  ExportController* exports_;
  ProjectController* projects_;
  AcquisitionController* acquisitions_;
  ProtocolController* protocols_;
  FeedbackController* feedback_;
  bool profile_set_for_imu_ = false;  // the generic profile was chosen for an IMU session
};

}  // namespace geste::app
