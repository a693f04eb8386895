#include "ui/controllers/processing_controller.h"

#include "ui/models/option_words.h"
#include "core/analysis/uncertainty.h"
#include "core/pipeline/process.h"

namespace geste::app {

namespace {
// The pipeline dominates; the pyramids and the bounds take the rest of the bar.
constexpr double kProcessShare = 0.85;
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
  auto acc = analysis::parameterSigma(*c.accelerometer, SensorKind::kAccelerometer);
  if (!acc) return acc.error();
  auto field = analysis::parameterSigma(*c.magnetometer, SensorKind::kMagnetometer);
  if (!field) return field.error();
  u.accelerometer = acc->sigma;
  u.magnetometer = field->sigma;
  auto series = analysis::computeUncertainty(session, c, options.profile, u, options.apply);
  if (!series) return series.error();
  UncertaintyBounds bounds = uncertaintyBounds(result, *series);
  if (bounds.acc_lower[0].empty()) return Error::input("the uncertainty does not match the result");
  return bounds;
}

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
  qRegisterMetaType<std::shared_ptr<const ProcessedRun>>();
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDefaultDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, &ProcessingController::runNow);
  connect(state_, &ProcessingState::optionsChanged, this, &ProcessingController::schedule);
  connect(state_, &ProcessingState::calibrationChanged, this, &ProcessingController::schedule);
  connect(state_, &ProcessingState::bandsWantedChanged, this, &ProcessingController::onBandsWanted);
  connect(&job_, &BackgroundJob::started, this, &ProcessingController::started);
  connect(&job_, &BackgroundJob::progress, this, &ProcessingController::progress);
  connect(&job_, &BackgroundJob::failed, this, &ProcessingController::onFailed);
  connect(&job_, &BackgroundJob::cancelled, this, &ProcessingController::cancelled);
}

ProcessingController::~ProcessingController() = default;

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
  emit sessionChanged();
  schedule();
}

void ProcessingController::clearSession() {
  cancel();
  session_.reset();
  last_error_.reset();
  state_->clearRun();
  emit sessionChanged();
}

void ProcessingController::schedule() { debounce_.start(); }

void ProcessingController::onBandsWanted(bool wanted) {
  const auto& run = state_->run();
  if (wanted && run && !run->plots->hasBands() && run->bands_note.isEmpty()) schedule();
}

void ProcessingController::runNow() {
  debounce_.stop();
  const QString why = blocker();
  if (!why.isEmpty()) {
    job_.abandon();
    last_error_.reset();
    state_->clearRun();
    emit blocked(why);
    return;
  }
  ++runs_started_;
  pipeline::ProcessingOptions options = state_->options();
  options.progress = {};
  // Worker thread: its own copies (the session and the result are immutable, shared).
  job_.start<std::shared_ptr<const ProcessedRun>>(
      [processor = processor_, session = session_, options = std::move(options),
       source = state_->calibrationSource(), bands = state_->bandsWanted()](
          const ProgressCallback& report) mutable -> Result<std::shared_ptr<const ProcessedRun>> {
        options.progress = subProgress(report, 0.0, kProcessShare);
        Result<pipeline::ProcessingResult> processed = processor(*session->session, options);
        options.progress = {};
        if (!processed) return processed.error();
        auto result = std::make_shared<const pipeline::ProcessingResult>(std::move(*processed));
        auto done = std::make_shared<ProcessedRun>();
        std::optional<UncertaintyBounds> bounds;
        if (bands) {
          auto computed = eq3Bounds(*session->session, options, *result);
          if (computed) {
            bounds = std::move(*computed);
          } else {
            done->bands_note = WorkbenchWords::message(computed.error());
          }
        }
        auto plots = ResultPlotData::build(result, std::move(bounds),
                                           subProgress(report, kProcessShare, 1.0));
        if (!plots) return plots.error();
        done->result = std::move(result);
        done->plots = std::move(*plots);
        done->session = std::move(session);
        done->options = std::move(options);
        done->calibration_source = std::move(source);
        return std::shared_ptr<const ProcessedRun>(std::move(done));
      },
      [this](std::shared_ptr<const ProcessedRun> run) { onFinished(std::move(run)); },
      {"process this session", "processing failed", {}});
}

void ProcessingController::cancel() {
  const bool only_pending = isPending() && !isRunning();
  debounce_.stop();
  job_.cancel();  // says cancelled() when a run was going
  if (only_pending) emit cancelled();
}

void ProcessingController::onFinished(std::shared_ptr<const ProcessedRun> run) {
  last_error_.reset();
  state_->setRun(run);
  emit finished(run);
}

void ProcessingController::onFailed(const Error& error) {
  last_error_ = error;
  state_->clearRun();  // curves of other options would be read as these options' answer
  emit failed(error);
}

}  // namespace geste::app
