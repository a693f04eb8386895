#pragma once
// The Processing section of the left panel: the mode (static with TRIAD or Wahba, dynamic
// with its free axis and static interval, or — for a session with gyroscope channels — the
// 9-axis fusion with its filter, 6D/9D, gyro calibration and unit), the site (SiteEditor), the Butterworth low-pass of
// the results and/or of the readings (cut-off, order, zero phase) and the mass moved. Every
// edit goes straight into ProcessingState (the ProcessingController re-runs); the section's
// one-line summary and its message line (why nothing runs, or what failed) follow the state
// and the controller. Numbers are in the user's locale, units as suffixes. With an
// EvaluationController, a fusion run of a session with an orientation reference (a BROAD
// trial) shows its error table: total / heading / inclination RMSE and the samples scored.
//
// Filter types: the pipeline filters by low-pass only (pipeline::FilterOptions); `geste
// filter` has high-, band-pass and band-stop for raw channels, which are not results.

#include <QWidget>

#include "core/common/error.h"
#include "core/pipeline/processing_options.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QRadioButton;
class QSpinBox;
class QTableWidget;

namespace geste::app {

class EvaluationController;
class ProcessingController;
class ProcessingState;
class SiteEditor;

class ProcessingPanel : public QWidget {
  Q_OBJECT

 public:
  ProcessingPanel(ProcessingState* state, ProcessingController* controller,
                  EvaluationController* evaluations = nullptr, QWidget* parent = nullptr);

  // The widgets show the state's options (after setOptions: a project reopened).
  void refresh();
  // "Static · TRIAD · g 9.81 m/s², 64° · results low-pass 2 Hz, order 5"
  QString summary() const;

  QComboBox* modeBox() const { return mode_; }
  // The sensor profile: the medallion's voltages (through a calibration) or physical readings.
  QComboBox* profileBox() const { return profile_; }
  QComboBox* methodBox() const { return method_; }
  QComboBox* axisBox() const { return axis_; }
  QRadioButton* automaticIntervalButton() const { return interval_auto_; }
  QRadioButton* untilIntervalButton() const { return interval_until_; }
  QDoubleSpinBox* untilBox() const { return until_s_; }
  SiteEditor* site() const { return site_; }
  QDoubleSpinBox* lowpassBox() const { return lowpass_; }
  QDoubleSpinBox* prefilterBox() const { return prefilter_; }
  QSpinBox* orderBox() const { return order_; }
  QCheckBox* zeroPhaseBox() const { return zero_phase_; }
  QDoubleSpinBox* massBox() const { return mass_; }
  QLabel* messageLabel() const { return message_; }
  // The 9-axis fusion's widgets and the error table.
  QComboBox* fusionFilterBox() const { return fusion_filter_; }
  QCheckBox* magnetometerBox() const { return use_magnetometer_; }
  QComboBox* gyroCalibrationBox() const { return gyro_calibration_; }
  QComboBox* gyroUnitBox() const { return gyro_unit_; }
  QCheckBox* kinematicsBox() const { return kinematics_; }
  QTableWidget* errorTable() const { return error_table_; }
  QLabel* errorNote() const { return error_note_; }
  QWidget* errorGroup() const { return error_group_; }
  // The mode the combo box shows.
  pipeline::Mode shownMode() const;

 signals:
  void summaryChanged(const QString& summary);

 private:
  void apply();  // widgets -> state
  void fillModes();  // the modes the session allows (fusion: gx gy gz)
  void refreshErrors();
  void enableForMode();
  void showMessage(const QString& text, bool is_error);
  void showFailure(const Error& error);
  void clearMessage();

  ProcessingState* state_;
  ProcessingController* controller_;
  EvaluationController* evaluations_;
  QComboBox* mode_;
  QComboBox* profile_;
  QComboBox* method_;
  QComboBox* axis_;
  QRadioButton* interval_auto_;
  QRadioButton* interval_until_;
  QDoubleSpinBox* until_s_;
  SiteEditor* site_;
  QDoubleSpinBox* lowpass_;
  QDoubleSpinBox* prefilter_;
  QSpinBox* order_;
  QCheckBox* zero_phase_;
  QDoubleSpinBox* mass_;
  QLabel* message_;
  QWidget* dynamic_rows_;
  QWidget* method_row_;
  QWidget* fusion_rows_;
  QComboBox* fusion_filter_;
  QCheckBox* use_magnetometer_;
  QComboBox* gyro_calibration_;
  QComboBox* gyro_unit_;
  QCheckBox* kinematics_;
  QWidget* site_group_ = nullptr;
  QWidget* error_group_;
  QTableWidget* error_table_;
  QLabel* error_note_;
};

}  // namespace geste::app
