// The reading tools on a real sample session (data/static-poses.txt through io::readSession):
// cursors placed by clicks, drags and keys, the crosshair's values, and the right panel's
// tables, every number checked against the session's own samples read here by brute force
// (nearest sample by a linear scan, statistics in long double), never against the tools' code.
#include <QAction>
#include <QDir>
#include <QLabel>
#include <QLineSeries>
#include <QTableWidget>
#include <QtTest>
#include <cmath>
#include <limits>

#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/time_window.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/cursor_overlay.h"
#include "ui/views/inspector_panel.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/views/time_plots_view.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 20000;

QString sampleFile(const char* name) {
  return QDir(QStringLiteral(GESTE_SOURCE_DATA_DIR)).filePath(QString::fromLatin1(name));
}

struct Window {
  Workbench workbench;
  SessionController& controller = *workbench.sessions();
  MainWindow window{&workbench};
  bool loaded = false;
  Window() {
    QObject::connect(&controller, &SessionController::loaded, [this] { loaded = true; });
    window.show();
    controller.open(sampleFile("static-poses.txt"));
    QTRY_VERIFY_WITH_TIMEOUT(loaded, kWaitMs);
    QTest::qWait(30);  // the charts' first layout, the overlays' attachment
  }
  const Session& session() const { return *controller.current()->session; }
  ChannelChartView* chart(std::size_t i = 0) const { return window.views().plots->charts().at(i); }
  CursorOverlay* overlay(std::size_t i = 0) const {
    return chart(i)->viewport()->findChild<CursorOverlay*>();
  }
  ToolsController* tools() const { return window.workbench()->tools(); }
};

std::size_t channelIndex(const Session& s, const char* name) {
  for (std::size_t i = 0; i < s.channels.size(); ++i) {
    if (s.channels[i].name == name) return i;
  }
  return std::numeric_limits<std::size_t>::max();
}

// The sample nearest to t by a scan of every time (the earlier one on a tie).
std::size_t nearestByScan(const TimeBase& time, double t) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (std::abs(time.at(i) - t) < std::abs(time.at(best) - t)) best = i;
  }
  return best;
}

struct Expected {
  std::size_t count = 0;
  long double mean = 0, std = 0, min = 0, max = 0, rms = 0;
};
Expected statsByScan(const Session& s, std::size_t channel, double begin, double end) {
  Expected e;
  long double sum = 0, sum_sq = 0;
  e.min = std::numeric_limits<long double>::infinity();
  e.max = -e.min;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    const double t = s.time.at(i);
    if (t < begin || t > end) continue;
    const long double v = s.channels[channel].values[i];
    ++e.count;
    sum += v;
    sum_sq += v * v;
    e.min = std::min(e.min, v);
    e.max = std::max(e.max, v);
  }
  e.mean = sum / e.count;
  long double m2 = 0;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    const double t = s.time.at(i);
    if (t < begin || t > end) continue;
    const long double d = s.channels[channel].values[i] - e.mean;
    m2 += d * d;
  }
  e.std = std::sqrt(m2 / e.count);
  e.rms = std::sqrt(sum_sq / e.count);
  return e;
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(type, pos, w->mapToGlobal(pos), button, buttons, modifiers);
  QApplication::sendEvent(w, &event);
}

double cellNumber(const QTableWidget* table, int row, int column) {
  bool ok = false;
  const double v = QLocale().toDouble(table->item(row, column)->text(), &ok);
  return ok ? v : std::nan("");
}

// Close within the four significant digits the panel shows (half a unit of the fourth).
bool shownAs(double shown, long double exact) {
  return std::abs(shown - static_cast<double>(exact)) <=
         5e-4 * std::max(1e-300, std::abs(static_cast<double>(exact)));
}

}  // namespace

class ToolsCursorsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void cleanup() { test::closeMessageBoxes(); }
  void everyChartGetsAnOverlay();
  void clickPlacesCursorAAndCtrlClickCursorB();
  void cursorTableReadsTheNearestSamples();
  void rangeBetweenCursorsGivesTheSamplesStatistics();
  void shiftDragSelectsARangeWithoutPanning();
  void draggingACursorMovesItWithoutZooming();
  void crosshairShowsTheChartsValuesUnderThePointer();
  void leavingTheChartHidesTheCrosshair();
  void hiddenCurveLeavesTheTables();
  void keysPlaceCursorsInTheMiddleOfTheView();
  void cursorsStayInsideTheSession();
  void newSessionClearsCursorsRangeAndMarkers();
  void numbersAreNeverCutAndTablesGrowWithTheDock();
};

void ToolsCursorsTest::everyChartGetsAnOverlay() {
  Window w;
  QCOMPARE(w.window.views().plots->charts().size(), std::size_t{3});
  for (std::size_t i = 0; i < 3; ++i) QTRY_VERIFY(w.overlay(i) != nullptr);
  // 7 channels, all visible.
  QCOMPARE(w.tools()->curves().size(), std::size_t{7});
  // Under a header row per chart: Accelerometer, Magnetometer, Supply.
  const InspectorPanel* inspector = w.window.views().inspector;
  QCOMPARE(inspector->cursorTable()->rowCount(), 7 + 3);
  QCOMPARE(inspector->cursorTable()->item(0, 0)->text(),
           w.window.views().plots->charts()[0]->group().title);
  QCOMPARE(inspector->cursorTableRow(0), 1);
  QCOMPARE(inspector->cursorTableRow(3), 5);  // hx, after the Magnetometer header
  QCOMPARE(inspector->cursorTable()->columnSpan(4, 0), InspectorPanel::kCursorColumns);
}

void ToolsCursorsTest::clickPlacesCursorAAndCtrlClickCursorB() {
  Window w;
  QTRY_VERIFY(w.overlay() != nullptr);
  const QRectF plot = w.chart()->plotRect();
  const TimeRange before = w.window.workbench()->timeWindow()->visible();
  const double xa = plot.left() + 0.25 * plot.width();
  const double xb = plot.left() + 0.60 * plot.width();
  QTest::mouseClick(w.chart()->viewport(), Qt::LeftButton, Qt::NoModifier,
                    QPointF(xa, plot.center().y()).toPoint());
  QTest::mouseClick(w.chart()->viewport(), Qt::LeftButton, Qt::ControlModifier,
                    QPointF(xb, plot.center().y()).toPoint());
  const auto a = w.tools()->cursors()->cursorAS();
  const auto b = w.tools()->cursors()->cursorBS();
  QVERIFY(a && b);
  const double px_s = before.spanS() / plot.width();
  QVERIFY(std::abs(*a - (before.begin_s + 0.25 * before.spanS())) <= px_s);
  QVERIFY(std::abs(*b - (before.begin_s + 0.60 * before.spanS())) <= px_s);
  QCOMPARE(w.window.workbench()->timeWindow()->visible(), before);  // a click is not a zoom
  QVERIFY(w.window.views().inspector->cursorSummary()->text().contains(QStringLiteral("Δt")));
}

void ToolsCursorsTest::cursorTableReadsTheNearestSamples() {
  Window w;
  const double ta = 12.2512, tb = 31.0012;  // between samples: the nearest is read
  w.tools()->placeCursorA(ta);
  w.tools()->placeCursorB(tb);
  const Session& s = w.session();
  const std::size_t ia = nearestByScan(s.time, ta);
  const std::size_t ib = nearestByScan(s.time, tb);
  const auto rows = w.tools()->cursorReadouts();
  QCOMPARE(rows.size(), std::size_t{7});
  const QTableWidget* table = w.window.views().inspector->cursorTable();
  const InspectorPanel* inspector = w.window.views().inspector;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::size_t c = channelIndex(s, rows[r].curve.label.toStdString().c_str());
    QVERIFY(c < s.channels.size());
    const double va = s.channels[c].values[ia];
    const double vb = s.channels[c].values[ib];
    QCOMPARE(*rows[r].at_a, va);
    QCOMPARE(*rows[r].at_b, vb);
    QCOMPARE(*rows[r].delta(), vb - va);
    const int row = inspector->cursorTableRow(r);
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kCursorA), va));
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kCursorB), vb));
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kCursorDelta), vb - va));
    // The tooltip has ten digits.
    const double full = QLocale().toDouble(table->item(row, InspectorPanel::kCursorA)->toolTip());
    QVERIFY(std::abs(full - va) <= 5e-10 * std::abs(va));
  }
  QCOMPARE(*w.tools()->cursors()->deltaS(), tb - ta);
  QVERIFY2(w.window.views().inspector->cursorSummary()->text().contains(QStringLiteral("18.750")),
           qPrintable(w.window.views().inspector->cursorSummary()->text()));
}

void ToolsCursorsTest::rangeBetweenCursorsGivesTheSamplesStatistics() {
  Window w;
  // A span covering several poses, so the statistics are not those of one level.
  const double ta = 8.002, tb = 37.5;
  w.tools()->placeCursorA(tb);  // B before A: the range is put in order
  w.tools()->placeCursorB(ta);
  QVERIFY(w.tools()->selectRangeBetweenCursors());
  const auto range = w.tools()->cursors()->range();
  QVERIFY(range);
  QCOMPARE(range->begin_s, ta);
  QCOMPARE(range->end_s, tb);
  const Session& s = w.session();
  const auto rows = w.tools()->rangeStats();
  QCOMPARE(rows.size(), std::size_t{7});
  const QTableWidget* table = w.window.views().inspector->rangeTable();
  QCOMPARE(table->rowCount(), 7 + 3);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::size_t c = channelIndex(s, rows[r].curve.label.toStdString().c_str());
    const Expected e = statsByScan(s, c, ta, tb);
    const RangeStats& got = rows[r].stats;
    QCOMPARE(got.count, e.count);
    const auto close = [](double x, long double y) {
      return std::abs(x - static_cast<double>(y)) <= 1e-12 * std::max(1.0L, std::abs(y));
    };
    QVERIFY(close(got.mean, e.mean));
    QVERIFY2(std::abs(got.std - static_cast<double>(e.std)) <= 1e-10,
             qPrintable(QStringLiteral("%1 vs %2").arg(got.std).arg(double(e.std))));
    QCOMPARE(got.min, static_cast<double>(e.min));
    QCOMPARE(got.max, static_cast<double>(e.max));
    QVERIFY(close(got.rms, e.rms));
    const int row = w.window.views().inspector->rangeTableRow(r);
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kRangeMean), e.mean));
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kRangeStd), e.std));
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kRangeMin), e.min));
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kRangeMax), e.max));
    QVERIFY(shownAs(cellNumber(table, row, InspectorPanel::kRangeRms), e.rms));
  }
  // 200 Hz: the samples at 8.005 .. 37.500 s.
  const Expected first = statsByScan(s, 0, ta, tb);
  QVERIFY2(w.window.views().inspector->rangeSummary()->text().contains(
               QStringLiteral("%1 samples").arg(first.count)),
           qPrintable(w.window.views().inspector->rangeSummary()->text()));
}

void ToolsCursorsTest::shiftDragSelectsARangeWithoutPanning() {
  Window w;
  QTRY_VERIFY(w.overlay() != nullptr);
  QWidget* vp = w.chart()->viewport();
  const QRectF plot = w.chart()->plotRect();
  const TimeRange before = w.window.workbench()->timeWindow()->visible();
  const QPointF p0(plot.left() + 0.2 * plot.width(), plot.center().y());
  const QPointF p1(plot.left() + 0.5 * plot.width(), plot.center().y());
  sendMouse(vp, QEvent::MouseButtonPress, p0, Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
  sendMouse(vp, QEvent::MouseMove, (p0 + p1) / 2, Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
  sendMouse(vp, QEvent::MouseMove, p1, Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
  sendMouse(vp, QEvent::MouseButtonRelease, p1, Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
  const auto range = w.tools()->cursors()->range();
  QVERIFY(range);
  const double px_s = before.spanS() / plot.width();
  QVERIFY(std::abs(range->begin_s - (before.begin_s + 0.2 * before.spanS())) <= px_s);
  QVERIFY(std::abs(range->end_s - (before.begin_s + 0.5 * before.spanS())) <= px_s);
  QCOMPARE(w.window.workbench()->timeWindow()->visible(), before);
  QCOMPARE(w.window.views().inspector->rangeTable()->rowCount(), 7 + 3);
}

void ToolsCursorsTest::draggingACursorMovesItWithoutZooming() {
  Window w;
  QTRY_VERIFY(w.overlay() != nullptr);
  QWidget* vp = w.chart()->viewport();
  const QRectF plot = w.chart()->plotRect();
  const TimeRange before = w.window.workbench()->timeWindow()->visible();
  w.tools()->placeCursorA(before.begin_s + 0.3 * before.spanS());
  const double x = w.overlay()->xOfTime(*w.tools()->cursors()->cursorAS());
  const QPointF from(x + 2.0, plot.center().y());  // within grab distance
  const QPointF to(x + 80.0, plot.center().y());
  sendMouse(vp, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  sendMouse(vp, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  sendMouse(vp, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  const double expected = w.overlay()->timeOfX(to.x());
  QCOMPARE(*w.tools()->cursors()->cursorAS(), expected);
  QCOMPARE(w.window.workbench()->timeWindow()->visible(), before);  // the rubber band never started
  QVERIFY(!w.tools()->cursors()->cursorBS());
}

void ToolsCursorsTest::crosshairShowsTheChartsValuesUnderThePointer() {
  Window w;
  QTRY_VERIFY(w.overlay(1) != nullptr);
  ChannelChartView* magnetometer = w.chart(1);
  const QRectF plot = magnetometer->plotRect();
  const QPointF at(plot.left() + 0.7 * plot.width(), plot.center().y());
  sendMouse(magnetometer->viewport(), QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton);
  const auto hover = w.tools()->cursors()->hoverS();
  QVERIFY(hover);
  QCOMPARE(*hover, w.overlay(1)->timeOfX(at.x()));
  const auto values = w.tools()->valuesAt(*hover, magnetometer);
  QCOMPARE(values.size(), std::size_t{3});  // hx hy hz: only this chart's curves
  const Session& s = w.session();
  const std::size_t i = nearestByScan(s.time, *hover);
  for (const auto& v : values) {
    const std::size_t c = channelIndex(s, v.curve.label.toStdString().c_str());
    QCOMPARE(v.value, s.channels[c].values[i]);
    QCOMPARE(v.sample_time_s, s.time.at(i));
    QCOMPARE(v.curve.unit, QStringLiteral("V"));
  }
  w.overlay(1)->repaint();
  QVERIFY(!w.overlay(1)->valueBoxRect().isEmpty());
  QVERIFY(plot.contains(w.overlay(1)->valueBoxRect().center()));
  // The 3-D view follows the crosshair while there is one.
  QCOMPARE(w.tools()->cursors()->focusS(), hover);
}

void ToolsCursorsTest::leavingTheChartHidesTheCrosshair() {
  Window w;
  QTRY_VERIFY(w.overlay() != nullptr);
  const QRectF plot = w.chart()->plotRect();
  sendMouse(w.chart()->viewport(), QEvent::MouseMove, plot.center(), Qt::NoButton, Qt::NoButton);
  QVERIFY(w.tools()->cursors()->hoverS());
  QEvent leave(QEvent::Leave);
  QApplication::sendEvent(w.chart()->viewport(), &leave);
  QVERIFY(!w.tools()->cursors()->hoverS());
  w.overlay()->repaint();
  QVERIFY(w.overlay()->valueBoxRect().isEmpty());
}

void ToolsCursorsTest::hiddenCurveLeavesTheTables() {
  Window w;
  QTRY_VERIFY(w.overlay() != nullptr);
  w.tools()->placeCursorA(5.0);
  QCOMPARE(w.window.views().inspector->cursorTable()->rowCount(), 7 + 3);
  w.chart()->series()[1]->setVisible(false);  // what a click on "ay" in the legend does
  QTRY_COMPARE(w.window.views().inspector->cursorTable()->rowCount(), 6 + 3);
  for (const CurveRef& c : w.tools()->curves()) QVERIFY(c.label != QStringLiteral("ay"));
}

void ToolsCursorsTest::keysPlaceCursorsInTheMiddleOfTheView() {
  Window w;
  w.window.workbench()->timeWindow()->setVisible({10.0, 20.0});
  auto* place_a = w.window.findChild<QAction*>(QStringLiteral("placeCursorA"));
  auto* place_b = w.window.findChild<QAction*>(QStringLiteral("placeCursorB"));
  QVERIFY(place_a && place_b);
  QVERIFY(place_a->isEnabled());
  QCOMPARE(place_a->shortcut(), QKeySequence(Qt::Key_A));
  place_a->trigger();
  QCOMPARE(*w.tools()->cursors()->cursorAS(), 15.0);
  w.window.workbench()->timeWindow()->setVisible({20.0, 22.0});
  place_b->trigger();
  QCOMPARE(*w.tools()->cursors()->cursorBS(), 21.0);
  w.window.findChild<QAction*>(QStringLiteral("selectRangeAB"))->trigger();
  QCOMPARE(*w.tools()->cursors()->range(), (TimeRange{15.0, 21.0}));
  w.window.findChild<QAction*>(QStringLiteral("clearCursors"))->trigger();
  QVERIFY(!w.tools()->cursors()->cursorAS() && !w.tools()->cursors()->range());
}

void ToolsCursorsTest::cursorsStayInsideTheSession() {
  Window w;
  const TimeRange full = w.window.workbench()->timeWindow()->full();
  w.tools()->placeCursorA(full.begin_s - 100.0);
  w.tools()->placeCursorB(full.end_s + 100.0);
  QCOMPARE(*w.tools()->cursors()->cursorAS(), full.begin_s);
  QCOMPARE(*w.tools()->cursors()->cursorBS(), full.end_s);
  // Both ends have a sample: the readouts are not blank.
  for (const auto& row : w.tools()->cursorReadouts()) QVERIFY(row.at_a && row.at_b);
}

void ToolsCursorsTest::newSessionClearsCursorsRangeAndMarkers() {
  Window w;
  w.tools()->placeCursorA(3.0);
  w.tools()->placeCursorB(4.0);
  w.tools()->selectRangeBetweenCursors();
  w.tools()->addMarker(3.5, QStringLiteral("Pose 1"));
  bool loaded = false;
  QObject::connect(&w.controller, &SessionController::loaded, [&loaded] { loaded = true; });
  w.controller.open(sampleFile("archery-draw.txt"));
  QVERIFY(test::answerUnsavedWork(QMessageBox::Discard));  // the window asks first
  QTRY_VERIFY_WITH_TIMEOUT(loaded, kWaitMs);
  QVERIFY(!w.tools()->cursors()->cursorAS());
  QVERIFY(!w.tools()->cursors()->cursorBS());
  QVERIFY(!w.tools()->cursors()->range());
  QCOMPARE(w.tools()->markers()->rowCount(), 0);
  QTRY_VERIFY(w.overlay() != nullptr);  // the new charts have overlays too
}

void ToolsCursorsTest::numbersAreNeverCutAndTablesGrowWithTheDock() {
  Window w;
  w.window.resize(1400, 700);
  w.tools()->placeCursorA(12.2512);
  w.tools()->placeCursorB(-1.0e9);  // clamped to the session's start
  QTest::qWait(50);
  QTableWidget* table = w.window.views().inspector->cursorTable();
  const QFontMetrics metrics(table->font());
  for (int r = 0; r < table->rowCount(); ++r) {
    for (int c = InspectorPanel::kCursorA; c < table->columnCount(); ++c) {
      const QTableWidgetItem* item = table->item(r, c);
      if (item == nullptr) continue;
      QVERIFY2(table->columnWidth(c) >= metrics.horizontalAdvance(item->text()),
               qPrintable(item->text()));
    }
  }
  const int short_height = table->height();
  int all_rows = 0;
  for (int r = 0; r < table->rowCount(); ++r) all_rows += table->rowHeight(r);
  w.window.resize(1400, 1600);
  QTRY_VERIFY(table->height() > short_height);
  QTRY_VERIFY(table->viewport()->height() >= all_rows);  // every row in view, no scrolling
}

QTEST_MAIN(ToolsCursorsTest)
#include "tools_cursors_test.moc"
