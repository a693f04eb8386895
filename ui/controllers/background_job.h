#pragma once
// BackgroundJob: the one way the workbench runs heavy work (reading a session, processing,
// calibrating, exporting, and whatever comes next) off the GUI thread, with progress and
// Cancel, for the controller that owns it.
//
// - One job at a time: start() supersedes a job still running. The old job's cancel flag is
//   raised (its ProgressCallback answers false, so the core stops at its next step) and its
//   outcome, if it still comes, is dropped: only the newest job is ever reported.
// - Progress is throttled on the worker (at most 1/step events) and relayed on the GUI thread,
//   never decreasing within one job; a job that succeeds always ends at 1.
// - The end is reported once, on the GUI thread: the success handler then succeeded(), or
//   failed(error), or cancelled(). cancel() says cancelled() at once.
// - No exception leaves the worker: whatever the work throws becomes an Error worded by the
//   caller's JobFailureWords ("not enough memory to <task>", "<failure>: <what()>").
// - The destructor cancels and waits for the workers, so no queued call outlives the owner.
//
// Threading: the worker touches only what the work function captured (by value: copies or
// shared_ptr to immutable data) and posts queued calls to this object. QFutureWatcher was the
// rejected alternative: its progress is an int, and its cancellation does not reach a
// ProgressCallback by itself.

#include <QMetaObject>
#include <QObject>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "core/common/error.h"
#include "core/common/progress.h"
#include "core/common/result.h"

namespace geste::app {

// How an exception thrown by a job's work is reported.
struct JobFailureWords {
  std::string task;     // "read this session": "not enough memory to read this session"
  std::string failure;  // "reading failed": "reading failed: <what()>"
  std::string file;     // non-empty: an Error::io about this file; else Error::processing
};

// The Error for the exception being handled, in those words. Call only inside a catch block.
Error currentExceptionError(const JobFailureWords& words);

class BackgroundJob : public QObject {
  Q_OBJECT

 public:
  // `progress_step`: the smallest progress change worth an event (0.005: at most ~200 a job).
  // `threads`: workers; two let a superseded job wind down while the new one starts.
  explicit BackgroundJob(QObject* parent = nullptr, double progress_step = 0.005, int threads = 2);
  ~BackgroundJob() override;

  bool isRunning() const { return token_ != nullptr; }

  // Runs work(progress) on a worker; on the GUI thread, a success calls on_success(value) and
  // then emits succeeded(). `work` returns Result<T> and must be safe to run on any thread.
  template <class T>
  void start(std::function<Result<T>(const ProgressCallback&)> work,
             std::function<void(T)> on_success, JobFailureWords words);

  // Stops the running job: cancelled() at once; its outcome, if it comes, is dropped.
  void cancel();
  // The same without a word: for an owner that says something else instead (a run that
  // cannot start says why), or whose job no longer matters (its input went away).
  void abandon();

 signals:
  void started();
  void progress(double fraction);  // 0..1, never decreasing within one job
  void succeeded();
  void failed(const geste::Error& error);
  void cancelled();

 private:
  struct Token {
    std::atomic<bool> cancel{false};
  };

  std::shared_ptr<Token> begin();
  // A ProgressCallback for the worker: throttled, relayed, false once the token is cancelled.
  ProgressCallback reporterFor(const std::shared_ptr<Token>& token);
  void relayProgress(const std::shared_ptr<Token>& token, double fraction);
  // True when `token` is still the job whose end is wanted; then it is no longer running.
  bool end(const std::shared_ptr<Token>& token);
  void reportFailure(const Error& error);
  void reportSuccess();

  std::shared_ptr<Token> token_;  // the job whose outcome is wanted; null when idle
  double progress_step_;
  double last_progress_ = 0.0;
  QThreadPool pool_;  // ours, so the destructor waits for exactly our workers
};

template <class T>
void BackgroundJob::start(std::function<Result<T>(const ProgressCallback&)> work,
                          std::function<void(T)> on_success, JobFailureWords words) {
  std::shared_ptr<Token> token = begin();
  (void)QtConcurrent::run(&pool_, [this, token, work = std::move(work),
                                   on_success = std::move(on_success),
                                   words = std::move(words)]() mutable {
    auto outcome = std::make_shared<Result<T>>(Error::cancelled());
    try {
      *outcome = work(reporterFor(token));
    } catch (...) {
      *outcome = currentExceptionError(words);
    }
    if (outcome->ok() && token->cancel.load()) *outcome = Error::cancelled();
    QMetaObject::invokeMethod(
        this,
        [this, token, outcome, on_success = std::move(on_success)]() mutable {
          if (!end(token)) return;  // superseded or cancelled: nobody wants it any more
          if (!outcome->ok()) {
            reportFailure(outcome->error());
            return;
          }
          reportSuccess();
          on_success(std::move(*outcome).value());
          emit succeeded();
        },
        Qt::QueuedConnection);
  });
}

}  // namespace geste::app

Q_DECLARE_METATYPE(geste::Error)
