#pragma once
// Shared by the export, project and end-to-end suites: a sample session read and
// processed through the workbench's own controllers (SessionController, ProcessingState,
// ProcessingController: the GUI's path, not a shortcut to the pipeline), and the CLI run on
// the same file with the same options, so a test can compare the two files byte for byte.
// Header-only: each suite is its own executable.

#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QString>
#include <QStringList>
#include <QtTest>
#include <memory>

#include "ui/controllers/processing_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/models/processing_state.h"
#include "core/model/calibration_json.h"

namespace geste::app::test {

inline constexpr int kFixtureWaitMs = 30000;

inline QString sampleFile(const char* name) {
  return QStringLiteral(GESTE_SOURCE_DATA_DIR "/") + QLatin1String(name);
}
inline QString sampleCalibration() {
  return sampleFile("calibration-tumble.truth-calibration.json");
}

inline QByteArray slurp(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return QByteArray();
  return f.readAll();
}

// The workbench's controllers on one session, processed with the sample device's calibration.
struct ProcessedFixture {
  SessionController sessions;
  ProcessingState state;
  ProcessingController processing{&state};

  ProcessedFixture() {
    processing.setDebounceMs(0);
    QObject::connect(&sessions, &SessionController::loaded, &processing,
                     &ProcessingController::setSession);
  }

  // Opens `path`, loads the calibration file (as "Load…" would), waits for the first run.
  // Without a calibration: true once the session is loaded (nothing can be processed).
  bool open(const QString& path, const QString& calibration = sampleCalibration()) {
    QSignalSpy loaded(&sessions, &SessionController::loaded);
    sessions.open(path);
    if (!loaded.wait(kFixtureWaitMs)) return false;
    if (calibration.isEmpty()) return true;
    {
      auto c = readCalibrationFile(calibration.toStdString());
      if (!c) return false;
      state.setCalibration(std::move(*c), {CalibrationSource::Kind::kFile, calibration, {}});
    }
    return waitForRun();
  }
  // Waits until the latest change has been processed (a run of the current session).
  bool waitForRun() {
    QSignalSpy finished(&processing, &ProcessingController::finished);
    processing.runNow();
    return finished.wait(kFixtureWaitMs) && state.run() != nullptr;
  }
};

#ifdef GESTE_CLI
// Runs `geste ARGS`; true when it exits with 0. Its stderr goes to the test log on failure.
inline bool runCli(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(GESTE_CLI), args);
  if (!p.waitForFinished(120000)) return false;
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    qWarning("geste %s: exit %d: %s", qPrintable(args.join(QLatin1Char(' '))), p.exitCode(),
             p.readAllStandardError().constData());
    return false;
  }
  return true;
}
#endif

}  // namespace geste::app::test
