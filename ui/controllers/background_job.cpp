#include "ui/controllers/background_job.h"

#include <algorithm>
#include <exception>
#include <new>

namespace geste::app {

Error currentExceptionError(const JobFailureWords& words) {
  std::string message;
  try {
    throw;
  } catch (const std::bad_alloc&) {
    message = "not enough memory to " + words.task;
  } catch (const std::exception& e) {
    message = words.failure + ": " + e.what();
  } catch (...) {
    message = words.failure + " for an unknown reason";
  }
  return words.file.empty() ? Error::processing(std::move(message))
                            : Error::io(words.file, std::move(message));
}

BackgroundJob::BackgroundJob(QObject* parent, double progress_step, int threads)
    : QObject(parent), progress_step_(progress_step) {
  qRegisterMetaType<Error>();
  pool_.setMaxThreadCount(std::max(1, threads));
}

BackgroundJob::~BackgroundJob() {
  if (token_) token_->cancel = true;
  pool_.waitForDone();
}

std::shared_ptr<BackgroundJob::Token> BackgroundJob::begin() {
  if (token_) token_->cancel = true;  // the new job wins; the old one's end is dropped
  token_ = std::make_shared<Token>();
  last_progress_ = 0.0;
  emit started();
  return token_;
}

void BackgroundJob::cancel() {
  if (!token_) return;
  abandon();
  emit cancelled();
}

void BackgroundJob::abandon() {
  if (!token_) return;
  token_->cancel = true;
  token_.reset();
}

// Worker thread: the callback lives on the worker's stack for one job; `posted` is its own.
ProgressCallback BackgroundJob::reporterFor(const std::shared_ptr<Token>& token) {
  auto posted = std::make_shared<double>(0.0);
  return [this, token, posted, step = progress_step_](double fraction) {
    if (fraction >= *posted + step || (fraction >= 1.0 && *posted < 1.0)) {
      *posted = fraction;
      QMetaObject::invokeMethod(
          this, [this, token, fraction] { relayProgress(token, fraction); },
          Qt::QueuedConnection);
    }
    return !token->cancel.load();
  };
}

void BackgroundJob::relayProgress(const std::shared_ptr<Token>& token, double fraction) {
  if (token != token_ || fraction <= last_progress_) return;
  last_progress_ = std::min(fraction, 1.0);
  emit progress(last_progress_);
}

bool BackgroundJob::end(const std::shared_ptr<Token>& token) {
  if (token != token_) return false;
  token_.reset();
  return true;
}

void BackgroundJob::reportFailure(const Error& error) {
  if (error.kind == ErrorKind::kCancelled) {
    emit cancelled();
  } else {
    emit failed(error);
  }
}

void BackgroundJob::reportSuccess() {
  if (last_progress_ < 1.0) {  // the last posted step may have stopped just short of 1
    last_progress_ = 1.0;
    emit progress(1.0);
  }
}

}  // namespace geste::app
