#include "ui/controllers/session_controller.h"

#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <exception>

#include "ui/controllers/worker_exception.h"

namespace geste::app {

namespace {
// Reading dominates; the pyramids take the last few percent of the bar.
constexpr double kReadShare = 0.95;
// Progress is posted to the GUI thread only in steps this large (at most ~200 events).
constexpr double kProgressStep = 0.005;
}  // namespace

struct SessionController::Job {
  std::atomic<bool> cancel{false};
};

SessionController::SessionController(QObject* parent)
    : SessionController(
          [](const std::string& path, const io::ReadOptions& options) {
            return io::readSession(path, options);
          },
          parent) {}

SessionController::SessionController(Loader loader, QObject* parent)
    : QObject(parent), loader_(std::move(loader)) {
  qRegisterMetaType<std::shared_ptr<const LoadedSession>>();
  qRegisterMetaType<Error>();
  // Two threads: a superseded load may still be winding down while the new one starts.
  pool_.setMaxThreadCount(2);
}

SessionController::~SessionController() {
  if (job_) job_->cancel = true;
  pool_.waitForDone();
}

void SessionController::open(const QString& path) { openWith(path, {}); }

void SessionController::openWith(const QString& path, io::ReadOptions options) {
  if (job_) job_->cancel = true;
  auto job = std::make_shared<Job>();
  job_ = job;
  last_progress_ = 0.0;
  pending_options_ = options;
  pending_options_.progress = {};
  emit loadingStarted(path);
  // The pool's queue, not a dedicated QThread: a worker is only needed while reading.
  (void)QtConcurrent::run(
      &pool_, [this, job, path = path.toStdString(), options = std::move(options)]() mutable {
        run(job, std::move(path), std::move(options));
      });
}

void SessionController::cancel() {
  if (!job_) return;
  job_->cancel = true;
  job_.reset();
  emit cancelled();
}

// Worker thread. Touches nothing of the controller but loader_ (immutable) and posts.
void SessionController::run(const std::shared_ptr<Job>& job, std::string path,
                            io::ReadOptions options) {
  SessionController* self = this;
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
  options.progress = subProgress(report, 0.0, kReadShare);

  auto outcome = std::make_shared<Outcome>(Error::cancelled());
  // No exception may cross the thread boundary or reach the event loop: the reader's are
  // turned into an Error the dialog can show.
  try {
    Result<Session> read = loader_(path, options);
    if (!read) {
      *outcome = read.error();
    } else if (job->cancel) {
      *outcome = Error::cancelled();
    } else {
      auto session = std::make_shared<const Session>(std::move(read).value());
      *outcome = prepareForPlotting(std::move(session), subProgress(report, kReadShare, 1.0));
    }
  } catch (...) {
    *outcome = Error::io(path, currentExceptionMessage("read this session", "reading failed"));
  }
  QMetaObject::invokeMethod(
      self, [self, job, outcome] { self->finish(job, outcome); }, Qt::QueuedConnection);
}

void SessionController::relayProgress(const std::shared_ptr<Job>& job, double fraction) {
  if (job != job_ || fraction <= last_progress_) return;
  last_progress_ = std::min(fraction, 1.0);
  emit progress(last_progress_);
}

void SessionController::finish(const std::shared_ptr<Job>& job,
                               const std::shared_ptr<Outcome>& outcome) {
  if (job != job_) return;  // superseded or cancelled: the user no longer wants it
  job_.reset();
  if (outcome->ok()) {
    if (last_progress_ < 1.0) {  // the last posted step may have stopped just short of 1
      last_progress_ = 1.0;
      emit progress(1.0);
    }
    current_ = outcome->value();
    current_options_ = pending_options_;
    emit loaded(current_);
  } else if (outcome->error().kind == ErrorKind::kCancelled) {
    emit cancelled();
  } else {
    emit failed(outcome->error());
  }
}

}  // namespace geste::app
