#pragma once
// The Calibration section of the left panel: which calibration the processing uses and where
// it came from, in one line; loading a calibration file; computing one from a calibration
// session (method, progress and Cancel, then the verdict with its reasons, the norm residual
// before and after, the coverage and what to do for the directions not seen, and Save); and
// the calibration library (a folder listed by date, method and verdict). All the work is the
// CalibrationController's; errors show here, in place, naming the file and the key.

#include <QWidget>

#include "core/common/error.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTreeView;

namespace geste::app {

class ProgressStrip;

class CalibrationController;
class CalibrationLibrary;
struct ComputedCalibration;

class CalibrationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationPanel(CalibrationController* controller, QWidget* parent = nullptr);

  // "calibration-tumble.truth-calibration.json · truth (sample)", "None: choose one".
  QString summary() const;

  QLabel* currentLabel() const { return current_; }
  QLabel* noteLabel() const { return note_; }
  QLabel* errorLabel() const { return error_; }
  QPushButton* loadButton() const { return load_; }
  QComboBox* methodBox() const { return method_; }
  QPushButton* computeButton() const { return compute_; }
  ProgressStrip* computeProgress() const { return progress_; }
  QPushButton* cancelButton() const;
  QLabel* verdictLabel() const { return verdict_; }
  QLabel* reportLabel() const { return report_; }
  QPushButton* useAnywayButton() const { return use_anyway_; }
  QPushButton* saveButton() const { return save_; }
  QTreeView* libraryView() const { return library_view_; }
  QLabel* folderLabel() const { return folder_; }
  QPushButton* useSelectedButton() const { return use_selected_; }

  // The dialogs behind the buttons (window-modal, opened with open()).
  void showLoadDialog();
  void showComputeDialog();
  void showFolderDialog();
  void showSaveAsDialog();

 signals:
  void summaryChanged(const QString& summary);

 private:
  void showCurrent();
  void showError(const Error& error);
  void clearError();
  void computeStarted();
  void computeEnded();
  void showComputed(const ComputedCalibration& computed);
  void saveToLibrary();
  void useSelected();
  void showFolder();
  void showLibraryRows();  // the list, or a line saying the folder has none

  CalibrationController* controller_;
  CalibrationLibrary* library_;
  QLabel* current_;
  QLabel* note_;
  QLabel* error_;
  QPushButton* load_;
  QComboBox* method_;
  QPushButton* compute_;
  ProgressStrip* progress_;
  QLabel* verdict_;
  QLabel* report_;
  QPushButton* use_anyway_;
  QPushButton* save_;
  QPushButton* save_as_;
  QTreeView* library_view_;
  QLabel* folder_;
  QLabel* library_empty_ = nullptr;
  QPushButton* folder_button_;
  QPushButton* use_selected_;
};

// The calibration in use in one line, for the panel and the status bar.
QString calibrationSummary(const CalibrationController& controller);

}  // namespace geste::app
