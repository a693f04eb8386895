// The overview strip: it frames the visible range, a press outside the frame centres the view
// there, a drag moves it by the time the pointer moved (zoom kept), the wheel zooms around the
// pointer; and it sits in the window under the plots once a session is open.
#include <QDockWidget>
#include <QtTest>

#include "ui/controllers/session_controller.h"
#include "ui/models/time_window.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/views/overview_strip.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
std::shared_ptr<const LoadedSession> loaded(Session s) {
  auto prepared = prepareForPlotting(std::make_shared<const Session>(std::move(s)));
  return prepared ? *prepared : nullptr;
}

void send(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}
}  // namespace

class ToolsOverviewTest : public QObject {
  Q_OBJECT

 private slots:
  void framesTheVisibleRange();
  void pressOutsideCentresAndDragMoves();
  void wheelZoomsAroundThePointer();
  void stripIsInTheWindowUnderThePlots();
};

void ToolsOverviewTest::framesTheVisibleRange() {
  TimeWindow window;
  OverviewStrip strip(&window, nullptr);
  strip.resize(606, 56);  // a 600 px area
  strip.setSession(loaded(test::medallionSession(6000, 100.0)));  // 60 s
  window.setFull({0.0, 60.0}, 0.1);
  window.setVisible({15.0, 30.0});
  const QRectF frame = strip.visibleFrame();
  QVERIFY(std::abs(frame.left() - strip.xOfTime(15.0)) < 1e-9);
  QVERIFY(std::abs(frame.width() - 150.0) < 1e-9);  // a quarter of 600 px
  QVERIFY(std::abs(strip.timeOfX(strip.xOfTime(42.0)) - 42.0) < 1e-9);
}

void ToolsOverviewTest::pressOutsideCentresAndDragMoves() {
  TimeWindow window;
  OverviewStrip strip(&window, nullptr);
  strip.resize(606, 56);
  strip.setSession(loaded(test::medallionSession(6000, 100.0)));
  window.setFull({0.0, 60.0}, 0.1);
  window.setVisible({0.0, 10.0});
  const double y = 28.0;
  send(&strip, QEvent::MouseButtonPress, QPointF(strip.xOfTime(40.0), y), Qt::LeftButton);
  QVERIFY(std::abs(window.visible().centreS() - 40.0) < 1e-9);
  QVERIFY(std::abs(window.visible().spanS() - 10.0) < 1e-9);
  send(&strip, QEvent::MouseMove, QPointF(strip.xOfTime(30.0), y), Qt::LeftButton);
  QVERIFY(std::abs(window.visible().begin_s - 25.0) < 1e-9);
  QVERIFY(std::abs(window.visible().spanS() - 10.0) < 1e-9);
  send(&strip, QEvent::MouseButtonRelease, QPointF(strip.xOfTime(30.0), y), Qt::NoButton);
  send(&strip, QEvent::MouseMove, QPointF(strip.xOfTime(50.0), y), Qt::NoButton);
  QVERIFY(std::abs(window.visible().begin_s - 25.0) < 1e-9);  // released: no more dragging
}

void ToolsOverviewTest::wheelZoomsAroundThePointer() {
  TimeWindow window;
  OverviewStrip strip(&window, nullptr);
  strip.resize(606, 56);
  strip.setSession(loaded(test::medallionSession(6000, 100.0)));
  window.setFull({0.0, 60.0}, 0.1);
  const QPointF at(strip.xOfTime(15.0), 28.0);
  QWheelEvent wheel(at, strip.mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&strip, &wheel);
  QCOMPARE(window.visible(), zoomedAround({0.0, 60.0}, 15.0, kWheelZoomPerNotch));
}

void ToolsOverviewTest::stripIsInTheWindowUnderThePlots() {
  Workbench workbench(test::fixedLoader(test::medallionSession(2000, 100.0)));
  MainWindow window(&workbench);
  window.show();
  bool done = false;
  QObject::connect(workbench.sessions(), &SessionController::loaded, [&done] { done = true; });
  workbench.sessions()->open(QStringLiteral("a.txt"));
  QTRY_VERIFY(done);
  auto* strip = window.findChild<OverviewStrip*>();
  QVERIFY(strip && strip->isVisible());
  QCOMPARE(window.dockWidgetArea(window.findChild<QDockWidget*>(QStringLiteral("overviewDock"))),
           Qt::BottomDockWidgetArea);
  QVERIFY(!strip->visibleFrame().isEmpty());
}

QTEST_MAIN(ToolsOverviewTest)
#include "tools_overview_test.moc"
