#pragma once
// CalibrationController gives the processing its calibration, from one of four places:
// - a calibration JSON the user loads (errors name the file and the key: the model's
//   readCalibrationFile);
// - one computed here from a calibration session (calib::calibrateSession, the module behind
//   `geste calibrate`, on a worker thread with progress and Cancel), judged good / usable /
//   refuse with its reasons, which the user can use and save;
// - the calibration library (CalibrationLibrary, a folder of files);
// - the bundled sample sessions' true calibration, chosen by itself when a sample session is
//   opened and no calibration is chosen yet (see sessionOpened()).
// It writes the choice into ProcessingState; the ProcessingController re-runs from there.

#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "ui/controllers/background_job.h"
#include "ui/models/loaded_session.h"
#include "ui/models/processing_state.h"
#include "core/calibration/calibration_options.h"
#include "core/calibration/calibration_report.h"
#include "core/common/error.h"
#include "core/common/result.h"
#include "core/io/session_reader.h"

namespace geste::app {

class CalibrationLibrary;

// A calibration computed in this window, with everything that judges it.
struct ComputedCalibration {
  calib::CalibrationReport report;  // report.calibration carries the extras (verdict, date, …)
  calib::Method method = calib::Method::kEllipsoid;
  QString session_path;             // the calibration session it was computed from
  QString saved_path;               // "" until saved
};

class CalibrationController : public QObject {
  Q_OBJECT

 public:
  using SessionReader =
      std::function<Result<Session>(const std::string& path, const io::ReadOptions& options)>;
  using Calibrator = std::function<Result<calib::CalibrationReport>(
      const Session& session, const calib::CalibrationOptions& options)>;

  CalibrationController(ProcessingState* state, CalibrationLibrary* library,
                        QObject* parent = nullptr);
  ~CalibrationController() override;

  ProcessingState* state() const { return state_; }
  CalibrationLibrary* library() const { return library_; }
  // Tests inject these; the defaults are io::readSession and calib::calibrateSession.
  void setSessionReader(SessionReader reader) { reader_ = std::move(reader); }
  void setCalibrator(Calibrator calibrator) { calibrator_ = std::move(calibrator); }

  // Reads a calibration file and uses it. On failure the calibration in use stays, and the
  // error (FILE: KEY: expected …) is returned and emitted as loadFailed.
  Status loadFile(const QString& path);
  // Uses the library's entry `row` (same errors as loadFile).
  Status useLibraryEntry(int row);

  // Computes a calibration from the session at `session_path` with `method` (extremum,
  // ellipsoid, full), with the site's g and inclination. A computation already running is
  // abandoned. computeFinished() gives the report; a calibration that is not refused is used
  // at once, a refused one only after useComputed().
  void compute(const QString& session_path, calib::Method method);
  void cancelCompute();
  bool isComputing() const { return job_.isRunning(); }
  // The running computation, for a progress strip.
  const BackgroundJob* job() const { return &job_; }
  std::shared_ptr<const ComputedCalibration> computed() const { return computed_; }
  void useComputed();  // "Use anyway" for a refused one
  // Writes the computed calibration into the library (a new file) and uses it from there.
  Result<QString> saveComputedToLibrary();
  // Writes it to `path` (atomically) and uses it from there.
  Result<QString> saveComputedAs(const QString& path);

  // The true calibration of the bundled sample sessions, if `session_path` is one of them: a
  // file `calibration-tumble.truth-calibration.json` next to it, and its own `X.truth.json`
  // (data/README.md). "" otherwise.
  static QString sampleCalibrationFor(const QString& session_path);
  // A session was opened. A sample session with no calibration chosen gets the sample
  // calibration, with a visible note; a non-sample session drops the sample calibration (it
  // belongs to the simulated device only), with a note; a calibration the user chose is never
  // replaced.
  void sessionOpened(const std::shared_ptr<const LoadedSession>& session);
  // What the panel shows under the calibration ("" = nothing to say).
  QString note() const { return note_; }

 signals:
  void loadFailed(const geste::Error& error);
  void computeStarted(const QString& session_path);
  void computeProgress(double fraction);
  void computeFinished(std::shared_ptr<const geste::app::ComputedCalibration> computed);
  void computeFailed(const geste::Error& error);
  void computeCancelled();
  void noteChanged(const QString& note);
  void saved(const QString& path);
  // The computed calibration's report is put away: another session was opened (the report,
  // its verdict and reasons are about the calibration session). A calibration in use stays.
  void computedDismissed();

 private:
  void setNote(const QString& note);
  Result<calib::CalibrationOptions> computeOptions(calib::Method method) const;
  void onComputed(std::shared_ptr<const ComputedCalibration> computed);
  void useComputedFrom(const QString& path);

  ProcessingState* state_;
  CalibrationLibrary* library_;
  SessionReader reader_;
  Calibrator calibrator_;
  std::shared_ptr<const ComputedCalibration> computed_;
  QString note_;
  BackgroundJob job_;
};

// The verdict in the operator's words: "Good", "Usable", "Refused".
QString verdictWord(calib::Verdict verdict);
// The report in a few lines for the panel: verdict and reasons, per sensor the norm residual
// before → after, the coverage, and what to do for the directions not seen.
QString reportText(const calib::CalibrationReport& report,
                   FieldPolarity polarity = FieldPolarity::kMinusB);
// One reason the calibration is not good, translated (the core's Finding).
QString findingText(const calib::Finding& finding);
// What to do about a region of directions never seen, translated (the core's advice words).
QString missingText(const calib::MissingRegion& region, SensorKind kind, FieldPolarity polarity);

}  // namespace geste::app

Q_DECLARE_METATYPE(std::shared_ptr<const geste::app::ComputedCalibration>)
