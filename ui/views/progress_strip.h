#pragma once
// The strip that shows a background job (BackgroundJob) running: what it does, a progress bar
// and a Cancel button. One class for every job of the window (reading, processing,
// calibrating, exporting, recording): it only displays and asks; Cancel goes back to whoever
// owns the job through cancelRequested().
//
// A strip with a show delay stays hidden for jobs that end within it, so editing a cut-off,
// which starts a short run per step, does not make the status bar flicker.

#include <QTimer>
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace geste::app {

class BackgroundJob;

class ProgressStrip : public QWidget {
  Q_OBJECT

 public:
  struct Options {
    QString cancel_tip;       // what Cancel does, in the user's words
    int show_delay_ms = 0;    // 0: shown at once
    int bar_width_px = 160;
  };

  explicit ProgressStrip(const Options& options, QWidget* parent = nullptr);

  QLabel* label() const { return label_; }
  QProgressBar* bar() const { return bar_; }
  QPushButton* cancelButton() const { return cancel_; }
  // True from start() to finish(), whether or not the strip is visible yet.
  bool isActive() const { return active_; }

  // Shows the job's life: started -> start(), progress -> setFraction(), any end -> finish().
  void follow(const BackgroundJob* job);
  // The words before the bar ("Reading archery-draw.txt"); empty hides them.
  void setText(const QString& text);

  void start();  // at 0 %, shown after the delay
  void setFraction(double fraction);
  void finish();  // hidden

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
