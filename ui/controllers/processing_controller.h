#pragma once
// ProcessingController runs the pipeline (pipeline::process, the one entry point the CLI
// uses too) on a worker thread whenever the session, the calibration or an option changes,
// and hands the result to ProcessingState, read-only and shared with every chart.
//
// - Debounced: a change starts a run ~150 ms later, so dragging a spin box's arrows does not
//   start twenty runs; a change during that wait restarts it.
// - A newer run supersedes an older one: the old job's cancel flag is raised, which its
//   ProgressCallback answers with false, so the pipeline stops at its next step; its result,
//   if it still comes, is dropped.
// - Failures are values: failed(Error) carries the pipeline's message (the panel shows it in
//   place, the status bar says it once), never a dialog per run.
// - Nothing to run (no session, or no calibration for the medallion's voltages) is not a
//   failure: blocked(reason) says what the user should do.
// The worker also builds the result's plot pyramids and, when the bands are wanted, the
// Eq. 9 bounds (analysis::computeUncertainty), so the GUI thread never scans a curve.
// The run is a BackgroundJob (the destructor waits for it).

#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "ui/controllers/background_job.h"
#include "ui/models/loaded_session.h"
#include "ui/models/processing_state.h"
#include "core/common/error.h"
#include "core/common/result.h"
#include "core/pipeline/processing_options.h"
#include "core/pipeline/processing_result.h"

namespace geste::app {

class ProcessingController : public QObject {
  Q_OBJECT

 public:
  // Runs the pipeline; called on a worker thread with options.progress set to a callback that
  // returns false once the run is superseded or cancelled. Must be safe on any thread.
  using Processor = std::function<Result<pipeline::ProcessingResult>(
      const Session& session, const pipeline::ProcessingOptions& options)>;
  static constexpr int kDefaultDebounceMs = 150;

  explicit ProcessingController(ProcessingState* state, QObject* parent = nullptr);
  ProcessingController(ProcessingState* state, Processor processor, QObject* parent = nullptr);
  ~ProcessingController() override;

  ProcessingState* state() const { return state_; }
  // Tests inject a slow or failing pipeline; the default is pipeline::process.
  void setProcessor(Processor processor) { processor_ = std::move(processor); }
  void setDebounceMs(int ms) { debounce_.setInterval(ms); }

  std::shared_ptr<const LoadedSession> session() const { return session_; }
  bool isRunning() const { return job_.isRunning(); }
  // The running run, for a progress strip.
  const BackgroundJob* job() const { return &job_; }
  bool isPending() const { return debounce_.isActive(); }
  bool isBusy() const { return isRunning() || isPending(); }
  // Why no run can start now, in the user's words ("" when one can).
  QString blocker() const;
  // The last run's failure (nullopt after a success, a block or a new session).
  const std::optional<Error>& lastError() const { return last_error_; }
  std::uint64_t runsStarted() const { return runs_started_; }

  // A new session: the old result is cleared at once, a run is scheduled.
  void setSession(std::shared_ptr<const LoadedSession> session);
  void clearSession();
  void schedule();  // a run after the debounce delay (restarting it)
  void runNow();    // a run at once (cancels the one running)
  void cancel();    // stops the running or scheduled run; the current result stays

 signals:
  void started();
  void progress(double fraction);  // 0..1, never decreasing within one run
  void finished(std::shared_ptr<const geste::app::ProcessedRun> run);
  void failed(const geste::Error& error);
  void cancelled();
  void blocked(const QString& reason);
  // setSession / clearSession: what the panel offers may change (the fusion needs a gyroscope).
  void sessionChanged();

 private:
  void onBandsWanted(bool wanted);
  void onFinished(std::shared_ptr<const ProcessedRun> run);
  void onFailed(const Error& error);

  ProcessingState* state_;
  Processor processor_;
  std::shared_ptr<const LoadedSession> session_;
  std::optional<Error> last_error_;
  std::uint64_t runs_started_ = 0;
  QTimer debounce_;
  BackgroundJob job_;
};

// The Eq. 9 bounds of a run (the calibration's "sigma" keys, else the report's repeatability
// for its method, as `geste analyze` chooses), or why there are none.
Result<UncertaintyBounds> eq3Bounds(const Session& session,
                                    const pipeline::ProcessingOptions& options,
                                    const pipeline::ProcessingResult& result);

}  // namespace geste::app
