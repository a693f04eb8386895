#pragma once
// The live panel (Acquisition > Live acquisition): the source and its settings, Connect /
// Start / Stop / Record / Open recording, the scrolling live plots (volts, calibrated
// acceleration and field, roll/pitch/yaw), the live angles with the 3-D medallion, and the
// counters with their units (docs/workbench.md, "Live"). Everything it shows comes from the
// AcquisitionController (its settings, state, history and counters), so a panel re-made on a
// language change shows the same run; every button is one call to the controller.

#include <QWidget>

#include "ui/controllers/acquisition_controller.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace geste::app {

class LiveChart;
class MedallionView;

class LivePanel : public QWidget {
  Q_OBJECT

 public:
  explicit LivePanel(AcquisitionController* controller, QWidget* parent = nullptr);

  QComboBox* sourceBox() const { return source_; }
  QComboBox* argumentBox() const { return argument_; }
  QPushButton* browseButton() const { return browse_; }
  QDoubleSpinBox* rateBox() const { return rate_; }
  QDoubleSpinBox* blockBox() const { return block_; }
  QDoubleSpinBox* speedBox() const { return speed_; }
  QPushButton* connectButton() const { return connect_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* stopButton() const { return stop_; }
  QPushButton* recordButton() const { return record_; }
  QPushButton* openRecordingButton() const { return open_recording_; }
  QPushButton* folderButton() const { return folder_button_; }
  QLabel* messageLabel() const { return message_; }
  QLabel* noteLabel() const { return note_; }
  QLabel* deviceLabel() const { return device_; }
  QLabel* anglesLabel() const { return angles_; }
  QLabel* stillLabel() const { return still_; }
  QLabel* rateLabel() const { return rate_value_; }
  QLabel* droppedLabel() const { return dropped_value_; }
  QLabel* bufferLabel() const { return buffer_value_; }
  QLabel* recordingLabel() const { return recording_value_; }
  QLabel* diskLabel() const { return disk_value_; }
  QLabel* latencyLabel() const { return latency_value_; }
  LiveChart* voltsChart() const { return volts_chart_; }
  LiveChart* accelerationChart() const { return acc_chart_; }
  LiveChart* fieldChart() const { return field_chart_; }
  LiveChart* anglesChart() const { return angles_chart_; }
  MedallionView* medallion() const { return medallion_; }

  // The folder dialog behind "Folder…" (window-modal).
  void showFolderDialog();
  void showReplayDialog();

 private:
  void fillArgument();
  void applySettings();
  void showState();
  void showFrame();
  void showError(const Error& error);
  void showMessage(const QString& text, bool error);
  void showFolder();

  AcquisitionController* controller_;
  QComboBox* source_;
  QComboBox* argument_;
  QPushButton* browse_;
  QDoubleSpinBox* rate_;
  QDoubleSpinBox* block_;
  QDoubleSpinBox* speed_;
  QLabel* speed_label_;
  QPushButton* connect_;
  QPushButton* start_;
  QPushButton* stop_;
  QPushButton* record_;
  QPushButton* open_recording_;
  QLabel* folder_;
  QPushButton* folder_button_;
  QLabel* message_;
  QLabel* note_;
  QLabel* device_;
  LiveChart* volts_chart_;
  LiveChart* acc_chart_;
  LiveChart* field_chart_;
  LiveChart* angles_chart_;
  QLabel* angles_;
  QLabel* still_;
  MedallionView* medallion_;
  QLabel* rate_value_;
  QLabel* dropped_value_;
  QLabel* buffer_value_;
  QLabel* recording_value_;
  QLabel* disk_value_;
  QLabel* latency_value_;
  bool filling_ = false;  // the widgets are being set from the controller
};

// "12.3 MB", "212 GB" in the user's locale.
QString byteSize(qint64 bytes);

}  // namespace geste::app
