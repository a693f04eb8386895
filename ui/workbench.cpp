#include "ui/workbench.h"

#include "ui/controllers/acquisition_controller.h"
#include "ui/controllers/calibration_controller.h"
#include "ui/controllers/evaluation_controller.h"
#include "ui/controllers/export_controller.h"
#include "ui/controllers/feedback_controller.h"
#include "ui/controllers/import_controller.h"
#include "ui/controllers/language_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/protocol_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/attitude_source.h"
#include "ui/models/calibration_library.h"
#include "ui/models/processing_state.h"
#include "ui/models/time_window.h"

namespace geste::app {

Workbench::Workbench(QObject* parent)
    : Workbench(SessionController::FileLoader(&readSessionFile), parent) {}

Workbench::Workbench(SessionController::Loader loader, QObject* parent)
    : Workbench(SessionController::FileLoader(
                    [loader = std::move(loader)](const std::string& path,
                                                 const io::ReadOptions& options)
                        -> Result<SessionFile> {
                      auto session = loader(path, options);
                      if (!session) return session.error();
                      return SessionFile{std::move(*session), nullptr};
                    }),
                parent) {}

Workbench::Workbench(SessionController::FileLoader loader, QObject* parent)
    : QObject(parent),
      sessions_(new SessionController(std::move(loader), this)),
      time_window_(new TimeWindow(this)),
      tools_(new ToolsController(time_window_, this)),
      imports_(new ImportController(sessions_, this)),
      processing_state_(new ProcessingState(this)),
      processing_(new ProcessingController(processing_state_, this)),
      evaluations_(new EvaluationController(processing_state_, this)),
      calibration_library_(new CalibrationLibrary(this)),
      calibrations_(new CalibrationController(processing_state_, calibration_library_, this)),
      exports_(new ExportController(sessions_, processing_state_, tools_->cursors(), this)),
      projects_(new ProjectController(sessions_, processing_state_, time_window_,
                                      tools_->cursors(), tools_->markers(), this)),
      acquisitions_(new AcquisitionController(processing_state_, sessions_, this)),
      protocols_(new ProtocolController(sessions_, processing_state_, tools_, this)),
      feedback_(new FeedbackController(sessions_, processing_state_, tools_, this)) {
  connectParts();
}

// Children would go in the order they were made, the sessions first; the parts that point at
// others go first instead, each draining its workers (its destructor waits) before what it
// reads is deleted.
Workbench::~Workbench() {
  delete feedback_;
  delete protocols_;
  delete acquisitions_;  // ends a recording cleanly, joins its threads
  delete projects_;
  delete exports_;
  delete calibrations_;
  delete calibration_library_;
  delete evaluations_;
  delete processing_;
  delete processing_state_;
  delete imports_;
  delete tools_;
  delete time_window_;
  delete sessions_;
}

LanguageController* Workbench::languages() const { return LanguageController::instance(); }

void Workbench::adaptOptionsToSession(const Session& session) {
  const bool imu = hasGyroscope(session) && readsPhysicalUnits(session);
  if (imu) {
    // A 9-axis IMU's readings are physical (no calibration file, no Eq. 3), and free 3-D
    // motion is what it records: the static and dynamic modes stay one click away.
    profile_set_for_imu_ = profile_set_for_imu_ || processing_state_->options().profile.ratiometric;
    processing_state_->setProfile(SensorProfile::generic());
    processing_state_->setMode(pipeline::Mode::kFusion);
    return;
  }
  if (!hasGyroscope(session) && processing_state_->options().mode == pipeline::Mode::kFusion) {
    processing_state_->setMode(pipeline::Mode::kStatic);
  }
  if (profile_set_for_imu_) {
    profile_set_for_imu_ = false;
    processing_state_->setProfile(SensorProfile::medallion());
  }
}

void Workbench::connectParts() {
  // A new session: the options follow what it is (an IMU, a medallion); the old cursors,
  // range and markers meant its times; the calibration may change (the bundled samples bring
  // their own); then a run on the new session.
  connect(sessions_, &SessionController::loaded, processing_state_,
          [this](const auto& loaded) { adaptOptionsToSession(*loaded->session); });
  connect(sessions_, &SessionController::loaded, tools_, &ToolsController::resetForNewSession);
  connect(sessions_, &SessionController::loaded, calibrations_,
          &CalibrationController::sessionOpened);
  connect(sessions_, &SessionController::loaded, processing_, &ProcessingController::setSession);

  // The 3-D medallion follows the result's attitude (the tools read it at the cursor).
  connect(processing_state_, &ProcessingState::runChanged, tools_, [this](const auto& run) {
    tools_->setAttitudeSource(run ? attitudeFromResult(run->result) : AttitudeAt());
  });
}

}  // namespace geste::app
