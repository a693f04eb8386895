// Zoom and pan arithmetic and the shared TimeWindow: the time under the cursor stays put,
// edges keep the zoom level, the window only speaks when its range changes.
#include "ui/plot/time_range.h"

#include <QSignalSpy>
#include <QtTest>
#include <cmath>
#include <random>

#include "ui/models/time_window.h"

using namespace geste::app;

class TimeRangeTest : public QObject {
  Q_OBJECT

 private slots:
  void zoomKeepsTheAnchorInPlace();
  void clampMovesInsteadOfCutting();
  void clampHonoursMinimumAndMaximumSpan();
  void windowSpeaksOnlyOnChange();
  void windowZoomAndPanStayInside();
};

void TimeRangeTest::zoomKeepsTheAnchorInPlace() {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const TimeRange r{-100.0 + 200.0 * u(prng), 0.0};
    const TimeRange range{r.begin_s, r.begin_s + 0.01 + 500.0 * u(prng)};
    const double anchor = range.begin_s + u(prng) * range.spanS();
    const double factor = 0.1 + 3.0 * u(prng);
    const TimeRange z = zoomedAround(range, anchor, factor);
    const double before = (anchor - range.begin_s) / range.spanS();
    const double after = (anchor - z.begin_s) / z.spanS();
    QVERIFY(std::abs(before - after) < 1e-9);
    QVERIFY(std::abs(z.spanS() - factor * range.spanS()) < 1e-9 * range.spanS());
  }
}

void TimeRangeTest::clampMovesInsteadOfCutting() {
  const TimeRange bounds{0.0, 100.0};
  QCOMPARE(clampedTo({90.0, 110.0}, bounds, 0.01), (TimeRange{80.0, 100.0}));
  QCOMPARE(clampedTo({-5.0, 5.0}, bounds, 0.01), (TimeRange{0.0, 10.0}));
  QCOMPARE(clampedTo({20.0, 30.0}, bounds, 0.01), (TimeRange{20.0, 30.0}));
}

void TimeRangeTest::clampHonoursMinimumAndMaximumSpan() {
  const TimeRange bounds{0.0, 100.0};
  QCOMPARE(clampedTo({-50.0, 500.0}, bounds, 0.01), bounds);
  const TimeRange narrow = clampedTo({50.0, 50.0001}, bounds, 0.5);
  QVERIFY(std::abs(narrow.spanS() - 0.5) < 1e-12);
  QVERIFY(std::abs(narrow.centreS() - 50.00005) < 1e-9);
  const TimeRange nonsense = clampedTo({NAN, 3.0}, bounds, 1.0);
  QVERIFY(nonsense.isValid());
  QVERIFY(nonsense.begin_s >= 0.0 && nonsense.end_s <= 100.0);
}


void TimeRangeTest::windowSpeaksOnlyOnChange() {
  TimeWindow window;
  QSignalSpy spy(&window, &TimeWindow::visibleChanged);
  window.setFull({0.0, 3600.0}, 0.008);
  QCOMPARE(spy.count(), 1);
  window.setVisible({0.0, 3600.0});
  QCOMPARE(spy.count(), 1);
  window.setVisible({10.0, 20.0});
  QCOMPARE(spy.count(), 2);
  QCOMPARE(spy.last().at(0).value<TimeRange>(), (TimeRange{10.0, 20.0}));
  window.setVisible({10.0, 20.0});
  QCOMPARE(spy.count(), 2);
  window.reset();
  QCOMPARE(window.visible(), window.full());
}

void TimeRangeTest::windowZoomAndPanStayInside() {
  TimeWindow window;
  window.setFull({0.0, 100.0}, 1.0);
  window.zoomAround(25.0, 0.5);
  QCOMPARE(window.visible(), (TimeRange{12.5, 62.5}));
  window.pan(-1000.0);
  QCOMPARE(window.visible(), (TimeRange{0.0, 50.0}));
  for (int k = 0; k < 40; ++k) window.zoomIn();
  QVERIFY(std::abs(window.visible().spanS() - 1.0) < 1e-9);
  for (int k = 0; k < 40; ++k) window.zoomOut();
  QCOMPARE(window.visible(), window.full());
}

QTEST_GUILESS_MAIN(TimeRangeTest)
#include "time_range_test.moc"
