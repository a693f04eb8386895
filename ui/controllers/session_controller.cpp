#include "ui/controllers/session_controller.h"

#include "core/io/hdf5/broad_reader.h"

namespace geste::app {

namespace {
// Reading dominates; the pyramids take the last few percent of the bar.
constexpr double kReadShare = 0.95;
}  // namespace

Result<SessionFile> readSessionFile(const std::string& path, const io::ReadOptions& options) {
  if (io::looksLikeHdf5(path)) {
    auto trial = io::readBroadTrial(path);
    if (!trial) return trial.error();
    if (!reportProgress(options.progress, 1.0)) return Error::cancelled();
    SessionFile file{io::sessionFromBroadTrial(*trial), nullptr};
    auto reference = std::make_shared<OrientationReference>();
    reference->quat_enu = std::move(trial->opt_quat_enu);
    reference->scored = std::move(trial->movement);
    file.reference = std::move(reference);
    return file;
  }
  auto session = io::readSession(path, options);
  if (!session) return session.error();
  return SessionFile{std::move(*session), nullptr};
}

SessionController::SessionController(QObject* parent)
    : SessionController(FileLoader(&readSessionFile), parent) {}

SessionController::SessionController(Loader loader, QObject* parent)
    : SessionController(
          FileLoader([loader = std::move(loader)](
                         const std::string& path,
                         const io::ReadOptions& options) -> Result<SessionFile> {
            auto session = loader(path, options);
            if (!session) return session.error();
            return SessionFile{std::move(*session), nullptr};
          }),
          parent) {}

SessionController::SessionController(FileLoader loader, QObject* parent)
    : QObject(parent), loader_(std::move(loader)) {
  qRegisterMetaType<std::shared_ptr<const LoadedSession>>();
  connect(&job_, &BackgroundJob::progress, this, &SessionController::progress);
  connect(&job_, &BackgroundJob::failed, this, &SessionController::failed);
  connect(&job_, &BackgroundJob::cancelled, this, &SessionController::cancelled);
}

SessionController::~SessionController() = default;

void SessionController::open(const QString& path) { openWith(path, {}); }

void SessionController::whenAllowedToOpen(std::function<void()> proceed) {
  if (guard_) {
    guard_(std::move(proceed));
  } else {
    proceed();
  }
}

void SessionController::openWith(const QString& path, io::ReadOptions options, Ask ask) {
  options.progress = {};
  if (ask == Ask::kAlreadyAsked) {
    start(path, std::move(options));
    return;
  }
  whenAllowedToOpen(
      [this, path, options = std::move(options)]() mutable { start(path, std::move(options)); });
}

void SessionController::start(const QString& path, io::ReadOptions options) {
  io::ReadOptions kept = options;
  attempt_path_ = path;
  attempt_options_ = options;
  emit loadingStarted(path);
  const std::string file = path.toStdString();
  job_.start<std::shared_ptr<const LoadedSession>>(
      // Worker thread: its own copies of the loader, the path and the options.
      [loader = loader_, file, options = std::move(options)](
          const ProgressCallback& progress) mutable -> Result<std::shared_ptr<const LoadedSession>> {
        options.progress = subProgress(progress, 0.0, kReadShare);
        Result<SessionFile> read = loader(file, options);
        if (!read) return read.error();
        auto session = std::make_shared<const Session>(std::move(read->session));
        return prepareForPlotting(std::move(session), subProgress(progress, kReadShare, 1.0),
                                  std::move(read->reference));
      },
      [this, kept = std::move(kept)](std::shared_ptr<const LoadedSession> session) {
        current_ = std::move(session);
        current_options_ = kept;
        emit loaded(current_);
      },
      {"read this session", "reading failed", file});
}

void SessionController::cancel() { job_.cancel(); }

bool SessionController::canSkipBadRows(const Error& error) const {
  return error.fixed_by == Option::kSkipBadRows && !attempt_options_.skip_bad_rows &&
         !attempt_path_.isEmpty();
}

void SessionController::reopenSkippingBadRows() {
  if (attempt_path_.isEmpty()) return;
  io::ReadOptions options = attempt_options_;
  options.skip_bad_rows = true;
  start(attempt_path_, std::move(options));
}

}  // namespace geste::app
