#pragma once
// SessionController owns the loading of sessions: it reads the file on a worker thread
// (readSessionFile: io::readSession, or the BROAD reader for an HDF5 trial with its optical
// truth; or an injected loader in tests), builds the plot pyramids there too, and reports
// progress, the loaded session, a failure or a cancellation back on the GUI thread.
//
// The work runs as a BackgroundJob (one at a time, a newer open() supersedes an older one,
// progress throttled, no exception leaves the worker); the destructor waits for it.

#include <QMetaType>
#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <string>

#include "ui/controllers/background_job.h"
#include "ui/models/loaded_session.h"
#include "core/common/error.h"
#include "core/common/result.h"
#include "core/io/session_reader.h"

namespace geste::app {

class SessionController : public QObject {
  Q_OBJECT

 public:
  // Reads a session; called on a worker thread with options.progress set to a callback that
  // returns false once the load is cancelled. Must be safe to call from any thread.
  using Loader =
      std::function<Result<Session>(const std::string& path, const io::ReadOptions& options)>;
  // The same, with what the file brings beside the session (an orientation reference).
  using FileLoader =
      std::function<Result<SessionFile>(const std::string& path, const io::ReadOptions& options)>;

  explicit SessionController(QObject* parent = nullptr);  // reads with readSessionFile
  explicit SessionController(Loader loader, QObject* parent = nullptr);
  explicit SessionController(FileLoader loader, QObject* parent = nullptr);
  ~SessionController() override;

  bool isLoading() const { return job_.isRunning(); }
  // The running load, for a progress strip.
  const BackgroundJob* job() const { return &job_; }
  // The last session loaded successfully (null before the first).
  std::shared_ptr<const LoadedSession> current() const { return current_; }
  // The options current() was read with (--rate, --columns, format; no progress callback):
  // the project file records them.
  const io::ReadOptions& currentReadOptions() const { return current_options_; }

  // Asked before every open: the window uses it to offer saving the work that opening another
  // session would drop. It calls `proceed` to open, or does not, to cancel the open. Without a
  // guard every open proceeds at once.
  using OpenGuard = std::function<void(std::function<void()> proceed)>;
  void setOpenGuard(OpenGuard guard) { guard_ = std::move(guard); }
  // Runs `proceed` once the guard allows opening another session (at once without one): for
  // callers with work of their own before the open (a project's checks).
  void whenAllowedToOpen(std::function<void()> proceed);

  // Starts reading `path` once the guard allows it; a load already running is abandoned
  // silently (the new file wins). kAlreadyAsked: the caller went through whenAllowedToOpen.
  enum class Ask { kGuard, kAlreadyAsked };
  void open(const QString& path);
  void openWith(const QString& path, io::ReadOptions options, Ask ask = Ask::kGuard);
  // Stops the running load: cancelled() at once, and its result, if it comes, is dropped.
  void cancel();

  // True when `error`, the failure of the last load, names a damaged row that
  // io::ReadOptions::skip_bad_rows would leave out (and that load did not skip already).
  bool canSkipBadRows(const Error& error) const;
  // Reads the file of the last load again with the same options and skip_bad_rows set (the
  // error box's "Skip damaged rows and open"); the open was already allowed by the guard.
  void reopenSkippingBadRows();

 signals:
  void loadingStarted(const QString& path);
  void progress(double fraction);  // 0..1, never decreasing within one load
  void loaded(std::shared_ptr<const geste::app::LoadedSession> session);
  void failed(const geste::Error& error);
  void cancelled();

 private:
  void start(const QString& path, io::ReadOptions options);

  FileLoader loader_;
  OpenGuard guard_;
  std::shared_ptr<const LoadedSession> current_;
  io::ReadOptions current_options_;  // of current_
  QString attempt_path_;              // of the last load started (the one that may fail)
  io::ReadOptions attempt_options_;
  BackgroundJob job_;
};

// The workbench's reader, the CLI's choice of reader: an HDF5 file is a BROAD trial (its IMU as
// a session, its optical orientation and `movement` as the reference; the read options do not
// apply), anything else io::readSession with `options`.
Result<SessionFile> readSessionFile(const std::string& path, const io::ReadOptions& options);

}  // namespace geste::app
