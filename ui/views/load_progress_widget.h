#pragma once
// The status-bar strip shown while a session is read: what is being read, a progress bar and
// a Cancel button. It only displays and asks; SessionController does the work.

#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace geste::app {

class LoadProgressWidget : public QWidget {
  Q_OBJECT

 public:
  explicit LoadProgressWidget(QWidget* parent = nullptr);

  QProgressBar* bar() const { return bar_; }
  QPushButton* cancelButton() const { return cancel_; }

  void start(const QString& path);  // shows the strip at 0 %
  void setFraction(double fraction);
  void finish();  // hides it

 signals:
  void cancelRequested();

 private:
  QLabel* label_;
  QProgressBar* bar_;
  QPushButton* cancel_;
};

}  // namespace geste::app
