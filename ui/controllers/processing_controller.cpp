#include "ui/controllers/processing_controller.h"

#include <QtConcurrent/QtConcurrentRun>
#include <exception>

#include "ui/controllers/worker_exception.h"
#include "core/analysis/uncertainty.h"
#include "core/pipeline/process.h"

namespace geste::app {

namespace {
// The pipeline dominates; the pyramids and the bounds take the rest of the bar.
constexpr double kProcessShare = 0.85;
constexpr double kProgressStep = 0.005;  // at most ~200 progress events per run

Result<analysis::Eq3Sigma> parameterSigma(const SensorCalibration& sensor, const char* name,
                                          analysis::SensorKind kind) {
  auto stored = analysis::sigmaFromCalibration(sensor, name);
  if (!stored) return stored.error();
  if (stored->has_value()) return **stored;
  return analysis::reportRepeatabilitySigma(
      kind, sensor.method == "extremum" ? "extremum" : "regression");
}
}  // namespace

Result<UncertaintyBounds> eq3Bounds(const Session& session,
                                    const pipeline::ProcessingOptions& options,
                                    const pipeline::ProcessingResult& result) {
  if (!options.profile.ratiometric) {
    return Error::input("the " + options.profile.name +
                        " profile reads physical units: Eq. 9 is for ratiometric voltages");
  }
  if (!options.calibration || !options.calibration->accelerometer ||
      !options.calibration->magnetometer) {
    return Error::input("Eq. 9 needs a calibration of both sensors");
  }
  if (result.acc_x_mps2.empty() || result.field_x.empty()) {
    return Error::input("the run kept no calibrated readings");
  }
  const Calibration& c = *options.calibration;
  analysis::UncertaintyOptions u;
  auto acc = parameterSigma(*c.accelerometer, "accelerometer", analysis::SensorKind::kAccelerometer);
  if (!acc) return acc.error();
  auto field = parameterSigma(*c.magnetometer, "magnetometer", analysis::SensorKind::kMagnetometer);
  if (!field) return field.error();
  u.accelerometer = *acc;
  u.magnetometer = *field;
  auto series = analysis::computeUncertainty(session, c, options.profile, u, options.apply);
  if (!series) return series.error();
  UncertaintyBounds bounds = uncertaintyBounds(result, *series);
  if (bounds.acc_lower[0].empty()) return Error::input("the uncertainty does not match the result");
  return bounds;
}

struct ProcessingController::Job {
  std::atomic<bool> cancel{false};
};

ProcessingController::ProcessingController(ProcessingState* state, QObject* parent)
    : ProcessingController(
          state,
          [](const Session& session, const pipeline::ProcessingOptions& options) {
            return pipeline::process(session, options);
          },
          parent) {}

ProcessingController::ProcessingController(ProcessingState* state, Processor processor,
                                           QObject* parent)
    : QObject(parent), state_(state), processor_(std::move(processor)) {
  qRegisterMetaType<Error>();
  qRegisterMetaType<std::shared_ptr<const ProcessedRun>>();
  pool_.setMaxThreadCount(2);  // a superseded run may still be winding down
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDefaultDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, &ProcessingController::runNow);
  connect(state_, &ProcessingState::optionsChanged, this, &ProcessingController::schedule);
  connect(state_, &ProcessingState::calibrationChanged, this, &ProcessingController::schedule);
  connect(state_, &ProcessingState::bandsWantedChanged, this, &ProcessingController::onBandsWanted);
}

ProcessingController::~ProcessingController() {
  if (job_) job_->cancel = true;
  pool_.waitForDone();
}

QString ProcessingController::blocker() const {
  if (!session_) return tr("Open a session to process it.");
  const pipeline::ProcessingOptions& o = state_->options();
  if (o.profile.ratiometric && !state_->calibration()) {
    return tr("Choose a calibration to see angles: load a calibration file, compute one from a "
              "calibration session, or pick one from the library.");
  }
  return QString();
}

void ProcessingController::setSession(std::shared_ptr<const LoadedSession> session) {
  cancel();
  session_ = std::move(session);
  last_error_.reset();
  state_->clearRun();  // the old result belongs to the old session's time axis
  schedule();
}

void ProcessingController::clearSession() {
  cancel();
  session_.reset();
  last_error_.reset();
  state_->clearRun();
}

void ProcessingController::schedule() { debounce_.start(); }

void ProcessingController::onBandsWanted(bool wanted) {
  const auto& run = state_->run();
  if (wanted && run && !run->plots->hasBands() && run->bands_note.isEmpty()) schedule();
}

void ProcessingController::runNow() {
  debounce_.stop();
  if (job_) job_->cancel = true;
  job_.reset();
  const QString why = blocker();
  if (!why.isEmpty()) {
    last_error_.reset();
    state_->clearRun();
    emit blocked(why);
    return;
  }
  auto job = std::make_shared<Job>();
  job_ = job;
  last_progress_ = 0.0;
  ++runs_started_;
  emit started();
  pipeline::ProcessingOptions options = state_->options();
  options.progress = {};
  (void)QtConcurrent::run(&pool_, [this, job, processor = processor_, session = session_,
                                   options = std::move(options),
                                   source = state_->calibrationSource(),
                                   bands = state_->bandsWanted()]() mutable {
    run(job, processor, std::move(session), std::move(options), std::move(source), bands);
  });
}

void ProcessingController::cancel() {
  const bool was_busy = isBusy();
  debounce_.stop();
  if (job_) job_->cancel = true;
  job_.reset();
  if (was_busy) emit cancelled();
}

// Worker thread: touches nothing of the controller (its own copies only) and posts back.
void ProcessingController::run(const std::shared_ptr<Job>& job, const Processor& processor,
                               std::shared_ptr<const LoadedSession> session,
                               pipeline::ProcessingOptions options, CalibrationSource source,
                               bool bands) {
  ProcessingController* self = this;
  double posted = 0.0;
  const ProgressCallback report = [self, job, &posted](double fraction) {
    if (fraction >= posted + kProgressStep || (fraction >= 1.0 && posted < 1.0)) {
      posted = fraction;
      QMetaObject::invokeMethod(
          self, [self, job, fraction] { self->relayProgress(job, fraction); },
          Qt::QueuedConnection);
    }
    return !job->cancel.load();
  };
  auto outcome = std::make_shared<Outcome>(Error::cancelled());
  // No exception may cross the thread boundary or reach the event loop.
  try {
    options.progress = subProgress(report, 0.0, kProcessShare);
    Result<pipeline::ProcessingResult> processed = processor(*session->session, options);
    options.progress = {};
    if (!processed) {
      *outcome = processed.error();
    } else if (job->cancel) {
      *outcome = Error::cancelled();
    } else {
      auto result = std::make_shared<const pipeline::ProcessingResult>(std::move(*processed));
      auto done = std::make_shared<ProcessedRun>();
      std::optional<UncertaintyBounds> bounds;
      if (bands) {
        auto computed = eq3Bounds(*session->session, options, *result);
        if (computed) {
          bounds = std::move(*computed);
        } else {
          done->bands_note = QString::fromStdString(computed.error().message);
        }
      }
      auto plots =
          ResultPlotData::build(result, std::move(bounds), subProgress(report, kProcessShare, 1.0));
      if (!plots) {
        *outcome = plots.error();
      } else {
        done->result = std::move(result);
        done->plots = std::move(*plots);
        done->session = std::move(session);
        done->options = std::move(options);
        done->calibration_source = std::move(source);
        *outcome = std::shared_ptr<const ProcessedRun>(std::move(done));
      }
    }
  } catch (...) {
    *outcome = Error::processing(
        currentExceptionMessage("process this session", "processing failed"));
  }
  QMetaObject::invokeMethod(
      self, [self, job, outcome] { self->finish(job, outcome); }, Qt::QueuedConnection);
}

void ProcessingController::relayProgress(const std::shared_ptr<Job>& job, double fraction) {
  if (job != job_ || fraction <= last_progress_) return;
  last_progress_ = std::min(fraction, 1.0);
  emit progress(last_progress_);
}

void ProcessingController::finish(const std::shared_ptr<Job>& job,
                                  const std::shared_ptr<Outcome>& outcome) {
  if (job != job_) return;  // superseded or cancelled: nobody wants it any more
  job_.reset();
  if (outcome->ok()) {
    if (last_progress_ < 1.0) {
      last_progress_ = 1.0;
      emit progress(1.0);
    }
    last_error_.reset();
    state_->setRun(outcome->value());
    emit finished(outcome->value());
  } else if (outcome->error().kind == ErrorKind::kCancelled) {
    emit cancelled();
  } else {
    last_error_ = outcome->error();
    state_->clearRun();  // curves of other options would be read as these options' answer
    emit failed(outcome->error());
  }
}

}  // namespace geste::app
