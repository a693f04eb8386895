#pragma once
// The status-bar strip shown while the pipeline runs: "Processing…", a progress bar and a
// Cancel button. It only displays and asks; ProcessingController does the work. Runs that end
// within kShowDelayMs never show it, so editing a cut-off does not make the status bar flicker.

#include <QTimer>
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace geste::app {

class ProcessingProgressWidget : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kShowDelayMs = 250;

  explicit ProcessingProgressWidget(QWidget* parent = nullptr);

  QProgressBar* bar() const { return bar_; }
  QPushButton* cancelButton() const { return cancel_; }
  // True from start() to finish(), whether or not the strip is visible yet.
  bool isActive() const { return active_; }

  void start();  // shows the strip at 0 % after kShowDelayMs
  void setFraction(double fraction);
  void finish();  // hides it

 signals:
  void cancelRequested();

 private:
  QLabel* label_;
  QProgressBar* bar_;
  QPushButton* cancel_;
  QTimer show_timer_;
  bool active_ = false;
};

}  // namespace geste::app
