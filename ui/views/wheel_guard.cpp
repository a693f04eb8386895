#include "ui/views/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QCoreApplication>
#include <QComboBox>
#include <QEvent>
#include <QWidget>

namespace geste::app {

void WheelGuard::guardChildrenOf(QWidget* root) {
  const auto guard = [this](QWidget* w) {
    w->setFocusPolicy(Qt::StrongFocus);
    w->installEventFilter(this);
  };
  for (QAbstractSpinBox* box : root->findChildren<QAbstractSpinBox*>()) guard(box);
  for (QComboBox* box : root->findChildren<QComboBox*>()) guard(box);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::Wheel) return false;
  const auto* widget = qobject_cast<QWidget*>(watched);
  if (widget == nullptr || widget->hasFocus()) return false;
  // Not for the box: the scrolling panel around it gets it (sent there rather than left to
  // propagate, which Qt does only for the window system's own wheel events).
  for (QWidget* up = widget->parentWidget(); up != nullptr; up = up->parentWidget()) {
    if (auto* area = qobject_cast<QAbstractScrollArea*>(up)) {
      QCoreApplication::sendEvent(area->viewport(), event);
      return true;
    }
  }
  event->ignore();
  return true;
}

}  // namespace geste::app
