#pragma once
// Spin boxes and combo boxes inside a scrolling panel take the mouse wheel only once they
// have the focus (a click or Tab gives it): otherwise scrolling the panel over them would
// change a setting — gravity from 9.8100 to 9.8010 and a new processing run — without the
// user meaning to. An unfocused one passes the wheel on to the panel, which scrolls.
// The usual Qt fix: Qt::StrongFocus (no focus from the wheel) plus an event filter.

#include <QObject>

class QWidget;

namespace geste::app {

class WheelGuard : public QObject {
  Q_OBJECT

 public:
  explicit WheelGuard(QObject* parent = nullptr) : QObject(parent) {}

  // Guards every spin box and combo box under `root` now (call once its widgets exist).
  void guardChildrenOf(QWidget* root);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace geste::app
