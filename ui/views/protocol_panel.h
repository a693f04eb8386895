#pragma once
// The Protocol panel: the coach's view of a session. Pick the protocol (weight training on a
// guided bar, archery, holds, cyclic sports) and what it needs (the load's mass, the guide's
// axis, the minimum hold, the smoothness limit, the start signal, the bow's session), run
// it, and read the per-rep / per-shot table with units in the headers and numbers in the
// user's locale; clicking a row zooms the plots onto that rep or shot and puts cursors A
// and B on its ends. The table exports as CSV (the CLI's bytes) and as the coach's one-page
// report (PDF or HTML, English or French).
//
// Everything shown comes from the ProtocolController (options, outcome, failure), so a panel
// re-made after a language change shows the same table; the work is the controller's.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace geste::app {

class ProgressStrip;
class ProtocolController;

class ProtocolPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ProtocolPanel(ProtocolController* controller, QWidget* parent = nullptr);

  QComboBox* protocolBox() const { return protocol_; }
  QDoubleSpinBox* massBox() const { return mass_; }
  QComboBox* axisBox() const { return axis_; }
  QDoubleSpinBox* minHoldBox() const { return min_hold_; }
  QDoubleSpinBox* maxJerkBox() const { return max_jerk_; }
  QDoubleSpinBox* startMarkerBox() const { return start_marker_; }
  QPushButton* bowButton() const { return bow_; }
  QPushButton* bowCalibrationButton() const { return bow_calibration_; }
  QPushButton* runButton() const { return run_; }
  QTableWidget* table() const { return table_; }
  QLabel* summaryLabel() const { return summary_; }
  QLabel* errorLabel() const { return error_; }
  QLineEdit* athleteEdit() const { return athlete_; }
  QComboBox* languageBox() const { return language_; }
  QPushButton* exportButton() const { return export_; }
  QPushButton* reportButton() const { return report_; }
  ProgressStrip* progress() const { return progress_; }

  // Shows the controller's options and outcome again.
  void refresh();

 signals:
  // A status line for the window ("Report written to …").
  void message(const QString& text);

 private:
  void showOptions();
  void showOutcome();
  void applyOptions();
  void chooseBow();
  void chooseBowCalibration();
  void exportTable();
  void writeReport();

  ProtocolController* controller_;
  QComboBox* protocol_;
  QFormLayout* form_;
  QDoubleSpinBox* mass_;
  QComboBox* axis_;
  QDoubleSpinBox* min_hold_;
  QDoubleSpinBox* max_jerk_;
  QDoubleSpinBox* start_marker_;
  QPushButton* bow_;
  QPushButton* bow_calibration_;
  QPushButton* run_;
  ProgressStrip* progress_;
  QLabel* error_;
  QTableWidget* table_;
  QLabel* summary_;
  QLineEdit* athlete_;
  QComboBox* language_;
  QPushButton* export_;
  QPushButton* report_;
  bool showing_ = false;  // refresh() is writing the widgets: their signals are not edits
};

}  // namespace geste::app
