#pragma once
// What the window shows before a session is open: how to open one.

#include <QWidget>

class QPushButton;

namespace geste::app {

class StartPage : public QWidget {
  Q_OBJECT

 public:
  explicit StartPage(QWidget* parent = nullptr);
  QPushButton* openButton() const { return open_; }

 signals:
  void openRequested();

 private:
  QPushButton* open_;
};

}  // namespace geste::app
