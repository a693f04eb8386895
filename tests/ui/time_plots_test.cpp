// The time plots: one chart per channel group on one shared time axis; wheel, rubber band,
// drag and keys zoom and pan every chart together; curves are decimated to the plot width.
#include <QLegend>
#include <QLegendMarker>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "ui/models/time_window.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/time_plots_view.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {

std::shared_ptr<const LoadedSession> prepared(Session s) {
  auto result = prepareForPlotting(std::make_shared<const Session>(std::move(s)));
  return result.ok() ? result.value() : nullptr;
}

bool near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

}  // namespace

class TimePlotsTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void chartsShowEveryGroupInItsColours();
  void timeAxesFollowEachOther();
  void wheelZoomKeepsTheTimeUnderTheCursor();
  void rubberBandZoomsToTheDraggedSpan();
  void rightDragPans();
  void keysPanAndZoom();
  void resetShowsTheWholeSession();
  void curvesAreDecimatedToThePlotWidth();
  void resizeRedecimates();
  void plotAreasLineUp();
  void legendClickHidesACurve();
  void tinySessionsDrawWithoutTrouble();

 private:
  void settle();
  ChannelChartView* chart(std::size_t i) const { return view_->charts().at(i); }
  QPointF inPlot(ChannelChartView* c, double fraction) const {
    const QRectF r = c->plotRect();
    return {r.left() + fraction * r.width(), r.center().y()};
  }

  TimeWindow* window_ = nullptr;
  TimePlotsView* view_ = nullptr;
};

void TimePlotsTest::init() {
  window_ = new TimeWindow;
  view_ = new TimePlotsView(window_);
  view_->resize(1200, 800);
  view_->show();
  QVERIFY(QTest::qWaitForWindowExposed(view_));
  view_->setSession(prepared(test::medallionSession(200'000, 1000.0)));  // 200 s
  settle();
}

void TimePlotsTest::cleanup() {
  delete view_;
  delete window_;
}

// Lets the charts' layouts, alignment and width-driven redraws run.
void TimePlotsTest::settle() {
  for (int k = 0; k < 5; ++k) QTest::qWait(10);
}

void TimePlotsTest::chartsShowEveryGroupInItsColours() {
  QCOMPARE(view_->charts().size(), std::size_t{3});
  QCOMPARE(chart(0)->chart()->title(), QStringLiteral("Accelerometer"));
  QCOMPARE(chart(1)->chart()->title(), QStringLiteral("Magnetometer"));
  QCOMPARE(chart(2)->chart()->title(), QStringLiteral("Supply"));
  QCOMPARE(chart(0)->series().size(), std::size_t{3});
  QCOMPARE(chart(0)->series()[0]->name(), QStringLiteral("ax"));
  QCOMPARE(chart(0)->series()[0]->pen().color(), kAxisXColour);
  QCOMPARE(chart(1)->series()[1]->pen().color(), kAxisYColour);
  QCOMPARE(chart(1)->series()[2]->pen().color(), kAxisZColour);
  QCOMPARE(chart(2)->series()[0]->pen().color(), kScalarColour);
  QCOMPARE(chart(0)->valueAxis()->titleText(), QStringLiteral("Voltage (V)"));
  QCOMPARE(chart(2)->timeAxis()->titleText(), QStringLiteral("Time (s)"));
  QVERIFY(chart(2)->timeAxis()->isTitleVisible());
  QVERIFY(!chart(0)->timeAxis()->isTitleVisible());
  for (ChannelChartView* c : view_->charts()) {
    for (QLineSeries* s : c->series()) QVERIFY(s->count() > 100);
  }
}

void TimePlotsTest::timeAxesFollowEachOther() {
  chart(0)->timeAxis()->setRange(10.0, 20.0);  // as a QChart zoom would
  QCOMPARE(window_->visible(), (TimeRange{10.0, 20.0}));
  for (ChannelChartView* c : view_->charts()) {
    QCOMPARE(c->timeAxis()->min(), 10.0);
    QCOMPARE(c->timeAxis()->max(), 20.0);
  }
  window_->setVisible({50.0, 51.5});
  for (ChannelChartView* c : view_->charts()) {
    QCOMPARE(c->timeAxis()->min(), 50.0);
    QCOMPARE(c->timeAxis()->max(), 51.5);
  }
  // A request outside the session is clamped, and every axis shows the clamped range.
  chart(1)->timeAxis()->setRange(-30.0, -10.0);
  QCOMPARE(window_->visible().begin_s, 0.0);
  QCOMPARE(chart(1)->timeAxis()->min(), 0.0);
  QCOMPARE(chart(2)->timeAxis()->max(), 20.0);
}

void TimePlotsTest::wheelZoomKeepsTheTimeUnderTheCursor() {
  window_->setVisible({40.0, 140.0});
  ChannelChartView* c = chart(1);
  const QPointF pos = inPlot(c, 0.3);
  const QRectF plot = c->plotRect();
  const double t_before = timeAtPixel(window_->visible(), plot.left(), plot.width(), pos.x());
  QWheelEvent wheel(pos, c->viewport()->mapToGlobal(pos), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(c->viewport(), &wheel);
  const TimeRange after = window_->visible();
  QVERIFY(near(after.spanS(), 100.0 * kWheelZoomPerNotch, 1e-9));  // one notch
  const double t_after = timeAtPixel(after, plot.left(), plot.width(), pos.x());
  QVERIFY(near(t_after, t_before, 1e-9));
  QVERIFY(near(t_before, 70.0, 0.5));  // 30 % into [40, 140]
  for (ChannelChartView* other : view_->charts()) QCOMPARE(other->timeAxis()->min(), after.begin_s);
}

void TimePlotsTest::rubberBandZoomsToTheDraggedSpan() {
  ChannelChartView* c = chart(0);
  const TimeRange before = window_->visible();
  const QPointF a = inPlot(c, 0.25);
  const QPointF b = inPlot(c, 0.5);
  const auto send = [&](QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, c->viewport()->mapToGlobal(pos), Qt::LeftButton, buttons,
                  Qt::NoModifier);
    QApplication::sendEvent(c->viewport(), &e);
  };
  send(QEvent::MouseButtonPress, a, Qt::LeftButton);
  send(QEvent::MouseMove, b, Qt::LeftButton);
  QCOMPARE(window_->visible(), before);  // nothing moves until the button is released
  send(QEvent::MouseButtonRelease, b, Qt::NoButton);
  const TimeRange after = window_->visible();
  const double span = before.spanS();
  QVERIFY(near(after.begin_s, before.begin_s + 0.25 * span, 1e-6 * span));
  QVERIFY(near(after.end_s, before.begin_s + 0.5 * span, 1e-6 * span));
  QCOMPARE(chart(2)->timeAxis()->min(), after.begin_s);
}

void TimePlotsTest::rightDragPans() {
  window_->setVisible({100.0, 120.0});
  ChannelChartView* c = chart(2);
  const QPointF a = inPlot(c, 0.5);
  const QPointF b = inPlot(c, 0.75);  // a quarter of the plot to the right: 5 s earlier
  const auto send = [&](QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, c->viewport()->mapToGlobal(pos), Qt::RightButton, buttons,
                  Qt::NoModifier);
    QApplication::sendEvent(c->viewport(), &e);
  };
  send(QEvent::MouseButtonPress, a, Qt::RightButton);
  send(QEvent::MouseMove, b, Qt::RightButton);
  QVERIFY(near(window_->visible().begin_s, 95.0, 1e-6));
  QVERIFY(near(window_->visible().spanS(), 20.0, 1e-9));
  send(QEvent::MouseButtonRelease, b, Qt::NoButton);
  QCOMPARE(chart(0)->timeAxis()->min(), window_->visible().begin_s);
}

void TimePlotsTest::keysPanAndZoom() {
  window_->setVisible({100.0, 120.0});
  chart(0)->setFocus();
  QTest::keyClick(chart(0), Qt::Key_Right);
  QVERIFY(near(window_->visible().begin_s, 102.0, 1e-9));
  QTest::keyClick(chart(0), Qt::Key_Minus);
  QVERIFY(near(window_->visible().spanS(), 40.0, 1e-9));
  QTest::keyClick(chart(0), Qt::Key_Plus);
  QVERIFY(near(window_->visible().spanS(), 20.0, 1e-9));
}

void TimePlotsTest::resetShowsTheWholeSession() {
  window_->setVisible({3.0, 4.0});
  window_->reset();
  const TimeRange full = window_->full();
  QCOMPARE(full.begin_s, 0.0);
  QVERIFY(near(full.end_s, 199.999, 1e-9));  // the last sample
  for (ChannelChartView* c : view_->charts()) {
    QCOMPARE(c->timeAxis()->min(), full.begin_s);
    QCOMPARE(c->timeAxis()->max(), full.end_s);
  }
}

void TimePlotsTest::curvesAreDecimatedToThePlotWidth() {
  for (ChannelChartView* c : view_->charts()) {
    QVERIFY(std::abs(c->columns() - c->plotRect().width()) <= 1.0);
    QVERIFY(c->columns() >= c->plotRect().width());  // no pixel column left out
    for (QLineSeries* s : c->series()) {
      QVERIFY(s->count() <= 2 * c->columns() + 2);
      QVERIFY(s->count() >= c->columns());
    }
  }
  // Zoomed in to 50 samples: drawn as they are.
  window_->setVisible({10.0, 10.049});
  QCOMPARE(chart(0)->series()[0]->count(), 52);  // 50 samples and the two neighbours
}

void TimePlotsTest::resizeRedecimates() {
  const int before = chart(0)->columns();
  view_->resize(800, 800);
  QTRY_VERIFY(chart(0)->columns() < before - 300);
  QTRY_VERIFY(std::abs(chart(0)->columns() - chart(0)->plotRect().width()) <= 1.0);
  QVERIFY(chart(0)->series()[0]->count() <= 2 * chart(0)->columns() + 2);
}

void TimePlotsTest::plotAreasLineUp() {
  // The supply's labels ("5.000") and the accelerometer's ("2.2") differ in width; the plot
  // areas still start and end at the same x, so one instant is one vertical line.
  QTRY_VERIFY(std::abs(chart(0)->plotRect().left() - chart(2)->plotRect().left()) <= 1.0);
  for (ChannelChartView* c : view_->charts()) {
    QVERIFY(std::abs(c->plotRect().left() - chart(0)->plotRect().left()) <= 1.0);
    QVERIFY(std::abs(c->plotRect().right() - chart(0)->plotRect().right()) <= 1.0);
  }
}

void TimePlotsTest::legendClickHidesACurve() {
  ChannelChartView* c = chart(0);
  QLegendMarker* marker = c->chart()->legend()->markers(c->series()[1]).value(0);
  QVERIFY(marker != nullptr);
  emit marker->clicked();
  QVERIFY(!c->series()[1]->isVisible());
  QVERIFY(marker->isVisible());  // still there, to bring the curve back
  emit marker->clicked();
  QVERIFY(c->series()[1]->isVisible());
}

void TimePlotsTest::tinySessionsDrawWithoutTrouble() {
  // No sample, one sample, two: nothing to decimate, a zero-length session, a step.
  for (const std::size_t rows : {0, 1, 2}) {
    view_->setSession(prepared(test::medallionSession(rows, 100.0)));
    settle();
    QCOMPARE(view_->charts().size(), std::size_t{3});
    QVERIFY(window_->full().isValid());
    QCOMPARE(chart(0)->series()[0]->count(), static_cast<int>(rows));
    window_->zoomIn();
    window_->reset();
  }
}

QTEST_MAIN(TimePlotsTest)
#include "time_plots_test.moc"
