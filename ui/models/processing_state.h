#pragma once
// The workbench's view of processing: the ProcessingOptions the user chose in the side panel
// (mode, method, site, filters, mass), the calibration in use and where it came from, and the
// latest result (shared read-only with every chart). It does no work: the panel writes the
// options, the CalibrationController the calibration, the ProcessingController runs the
// pipeline when any of them changes and hands the result back here.
//
// The options are pipeline::ProcessingOptions itself, not a copy of its fields: the GUI and
// `geste attitude` / `geste dynamic` fill the same struct, so the same choices give the same
// numbers, and a field added to the pipeline reaches the project file without a GUI change.

#include <QMetaType>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "ui/models/loaded_session.h"
#include "ui/plot/result_groups.h"
#include "core/common/result.h"
#include "core/earth/magnetic_model.h"
#include "core/pipeline/processing_options.h"
#include "core/pipeline/processing_result.h"

namespace geste::app {

// Where the calibration in use came from: shown in the panel and the status bar, written
// into the project file.
struct CalibrationSource {
  enum class Kind {
    kNone,      // no calibration chosen
    kFile,      // a calibration JSON loaded with "Load…"
    kComputed,  // computed from a calibration session in this window (path: once saved)
    kLibrary,   // chosen from the calibration library (path: the library's file)
    kSample,    // the bundled sample sessions' true calibration, chosen automatically
  };
  Kind kind = Kind::kNone;
  QString path;          // the calibration file ("" for a computed one not saved yet)
  QString session_path;  // kComputed: the calibration session it was computed from
  friend bool operator==(const CalibrationSource&, const CalibrationSource&) = default;
};

// One finished run: what was computed, from what, with which options, and the plot data.
struct ProcessedRun {
  std::shared_ptr<const pipeline::ProcessingResult> result;  // never null
  std::shared_ptr<const ResultPlotData> plots;               // never null
  std::shared_ptr<const LoadedSession> session;              // the session it was computed from
  pipeline::ProcessingOptions options;  // as run: calibration included, no progress callback
  CalibrationSource calibration_source;
  // Why the run has no Eq. 9 bands although they were asked for ("" when it has them or
  // they were not asked for): e.g. a calibration with cross-axis terms.
  QString bands_note;
};

class ProcessingState : public QObject {
  Q_OBJECT

 public:
  explicit ProcessingState(QObject* parent = nullptr);

  // The options of the next run. Their `calibration` is calibration() and their `progress`
  // is empty (the controller sets its own).
  const pipeline::ProcessingOptions& options() const { return options_; }
  // Replaces every option (a project file reopened): `options.calibration` and
  // `options.progress` are ignored (setCalibration). Emits optionsChanged.
  void setOptions(const pipeline::ProcessingOptions& options);
  // The side panel's edits; each emits optionsChanged only when the value really changes.
  void setMode(pipeline::Mode mode);
  void setStaticMethod(attitude::StaticMethod method);
  void setFreeAxis(attitude::FreeAxis axis);
  void setStaticUntil(std::optional<double> static_until_s);
  void setEarth(const earth::EarthReferenceOptions& earth);
  void setNorth(earth::NorthReference north);
  void setFilter(const pipeline::FilterOptions& filter);
  void setMass(std::optional<double> mass_kg);
  // The sensor profile: the medallion's voltages, or a digital IMU's physical readings.
  void setProfile(const SensorProfile& profile);
  // The 9-axis fusion's choices (filter, 6D, gyro calibration and unit, velocity and position).
  void setFusion(const pipeline::FusionModeOptions& fusion);

  const std::optional<Calibration>& calibration() const { return options_.calibration; }
  const CalibrationSource& calibrationSource() const { return source_; }
  // The calibration in use and its origin (nullopt + kNone: none). Emits calibrationChanged.
  void setCalibration(std::optional<Calibration> calibration, CalibrationSource source);
  void clearCalibration() { setCalibration(std::nullopt, {}); }

  // Eq. 9 bands wanted (View > Uncertainty bands): the controller computes them only then.
  bool bandsWanted() const { return bands_wanted_; }
  void setBandsWanted(bool wanted);

  // The latest finished run, null before the first and while the current choices gave none
  // (no session, no calibration, a failure).
  const std::shared_ptr<const ProcessedRun>& run() const { return run_; }
  std::shared_ptr<const pipeline::ProcessingResult> result() const {
    return run_ ? run_->result : nullptr;
  }
  void setRun(std::shared_ptr<const ProcessedRun> run);
  void clearRun() { setRun(nullptr); }

  // The Earth references the options give (the site's g, inclination and declination, or the
  // explicit / the report's values), as the pipeline will resolve them. The magnetic model is read once.
  Result<earth::EarthReferences> resolvedReferences() const;
  Result<earth::EarthReferences> resolveReferences(
      const earth::EarthReferenceOptions& earth) const;

 signals:
  void optionsChanged();
  void calibrationChanged();
  void bandsWantedChanged(bool wanted);
  void runChanged(std::shared_ptr<const geste::app::ProcessedRun> run);

 private:
  pipeline::ProcessingOptions options_;
  CalibrationSource source_;
  bool bands_wanted_ = false;
  std::shared_ptr<const ProcessedRun> run_;
  mutable std::optional<Result<earth::MagneticModel>> model_;  // loaded on first use
};

// "ellipsoid", "truth", … : the method of the calibration's sensors ("" when unknown), as
// the library and the panel name it.
QString calibrationMethodName(const Calibration& calibration);
// The verdict a calibration file records (its top-level "verdict" key): "good", "usable",
// "refuse", or "" when it records none.
QString calibrationVerdict(const Calibration& calibration);

}  // namespace geste::app

Q_DECLARE_METATYPE(std::shared_ptr<const geste::app::ProcessedRun>)
