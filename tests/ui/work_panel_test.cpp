// The left panel: scrolling it with the mouse wheel never changes a setting. A spin box or
// combo box takes the wheel only once it has the focus; over an unfocused one the wheel
// scrolls the panel instead (the gravity once went from 9.8100 to 9.8010 and the session was
// processed again, just by scrolling).
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QScrollBar>
#include <QSignalSpy>
#include <QtTest>

#include "ui/models/processing_state.h"
#include "ui/views/processing_panel.h"
#include "ui/views/processing_panel_site.h"
#include "ui/views/work_panel.h"
#include "ui/workbench.h"

using namespace geste;
using namespace geste::app;

namespace {

// One notch of a mouse wheel down, delivered over `target` as the window system would.
void wheelDownOver(QWidget* target) {
  const QPointF local(target->width() / 2.0, target->height() / 2.0);
  QWheelEvent wheel(local, target->mapToGlobal(local), QPoint(), QPoint(0, -120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(target, &wheel);
}

}  // namespace

class WorkPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void init() { QSettings().clear(); }
  void theWheelOverAnUnfocusedBoxScrollsThePanel();
  void aFocusedBoxTakesTheWheel();
};

void WorkPanelTest::theWheelOverAnUnfocusedBoxScrollsThePanel() {
  Workbench workbench;
  WorkPanel panel(&workbench);
  panel.resize(340, 300);  // short: the panel scrolls
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  QDoubleSpinBox* gravity = panel.processingPanel()->site()->gravityBox();
  QComboBox* mode = panel.processingPanel()->modeBox();
  const double g = gravity->value();
  const int mode_index = mode->currentIndex();
  QSignalSpy changed(workbench.processingState(), &ProcessingState::optionsChanged);
  QVERIFY(panel.verticalScrollBar()->maximum() > 0);
  panel.verticalScrollBar()->setValue(0);
  wheelDownOver(gravity);
  QVERIFY(panel.verticalScrollBar()->value() > 0);  // the wheel scrolled the panel instead
  wheelDownOver(mode);
  QCOMPARE(gravity->value(), g);
  QCOMPARE(mode->currentIndex(), mode_index);
  QCOMPARE(changed.count(), 0);
}

void WorkPanelTest::aFocusedBoxTakesTheWheel() {
  Workbench workbench;
  WorkPanel panel(&workbench);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  QDoubleSpinBox* gravity = panel.processingPanel()->site()->gravityBox();
  QVERIFY(gravity->focusPolicy() == Qt::StrongFocus);  // the wheel alone gives no focus
  panel.activateWindow();
  gravity->setFocus(Qt::MouseFocusReason);
  QTRY_VERIFY(gravity->hasFocus());
  const double g = gravity->value();
  wheelDownOver(gravity);
  QVERIFY(gravity->value() < g);
}

QTEST_MAIN(WorkPanelTest)
#include "work_panel_test.moc"
