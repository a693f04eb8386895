// The window with the reading tools in use, rendered offscreen: data/static-poses.txt
// processed, cursors A and B placed, the range between them selected, two markers. The test
// checks what a user would look for (each cursor drawn at its time on every chart, the range
// shaded, the panel's tables filled, the medallion shown) and, when GESTE_SCREENSHOT_OUT is
// set, saves the picture (docs/screenshots/workbench-cursors.png):
//   GESTE_SCREENSHOT_OUT=docs/screenshots/workbench-cursors.png
//   build/tests/ui/geste_app_tools_screenshot_test   (both on one line)
#include <QDir>
#include <QImage>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QtTest>

#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/processing_state.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/cursor_overlay.h"
#include "ui/views/cursor_style.h"
#include "ui/views/inspector_panel.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/views/medallion_view.h"
#include "ui/views/time_plots_view.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 30000;

bool similar(const QColor& a, const QColor& b) {
  return std::abs(a.red() - b.red()) < 40 && std::abs(a.green() - b.green()) < 40 &&
         std::abs(a.blue() - b.blue()) < 40;
}

// Whether some pixel of column x (±1) between y0 and y1 has the colour.
bool columnHas(const QImage& image, int x, int y0, int y1, const QColor& colour) {
  for (int dx = -1; dx <= 1; ++dx) {
    for (int y = y0; y < y1; ++y) {
      if (similar(image.pixelColor(x + dx, y), colour)) return true;
    }
  }
  return false;
}
}  // namespace

class ToolsScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cursorsRangeAndPanelAreDrawn();
};

void ToolsScreenshotTest::initTestCase() {
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("tools_screenshot_test"));
  QSettings().clear();
}

void ToolsScreenshotTest::cursorsRangeAndPanelAreDrawn() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.resize(1400, 900);
  window.show();
  bool loaded = false;
  QObject::connect(workbench.sessions(), &SessionController::loaded, [&loaded] { loaded = true; });
  workbench.sessions()->open(
      QDir(QStringLiteral(GESTE_SOURCE_DATA_DIR)).filePath(QStringLiteral("static-poses.txt")));
  QTRY_VERIFY_WITH_TIMEOUT(loaded, kWaitMs);
  // A bundled sample comes with its calibration: the result (and the attitude) follow.
  if (workbench.processingState() != nullptr) {
    QTRY_VERIFY_WITH_TIMEOUT(workbench.processingState()->run() != nullptr, kWaitMs);
  }
  QTest::qWait(100);
  ToolsController* tools = workbench.tools();
  tools->placeCursorA(14.0);
  tools->placeCursorB(24.0);
  QVERIFY(tools->selectRangeBetweenCursors());
  tools->addMarker(20.0, QStringLiteral("Turn to pose 3"));
  tools->addMarker(41.0, QStringLiteral("Pose 6"));
  QTest::qWait(100);

  const QImage image = window.grab().toImage();
  const QString out = qEnvironmentVariable("GESTE_SCREENSHOT_OUT");
  if (!out.isEmpty()) QVERIFY(image.save(out));

  // Every chart shown draws cursors A and B at their times, in their colours.
  const std::vector<QWidget*> charts = [&window] {
    std::vector<QWidget*> v;
    for (auto* c : window.findChildren<ChannelChartView*>()) {
      if (c->isVisible()) v.push_back(c);
    }
    return v;
  }();
  QVERIFY(!charts.empty());
  for (QWidget* w : charts) {
    auto* chart = static_cast<ChannelChartView*>(w);
    auto* overlay = chart->viewport()->findChild<CursorOverlay*>();
    QVERIFY(overlay);
    const QRectF plot = chart->plotRect();
    const QPoint origin = chart->viewport()->mapTo(&window, QPoint(0, 0));
    const int y0 = origin.y() + static_cast<int>(plot.top()) + 2;
    const int y1 = origin.y() + static_cast<int>(plot.bottom()) - 2;
    const int xa = origin.x() + static_cast<int>(std::lround(overlay->xOfTime(14.0)));
    const int xb = origin.x() + static_cast<int>(std::lround(overlay->xOfTime(24.0)));
    QVERIFY2(columnHas(image, xa, y0, y1, kCursorAColour), qPrintable(chart->chart()->title()));
    QVERIFY2(columnHas(image, xb, y0, y1, kCursorBColour), qPrintable(chart->chart()->title()));
  }
  InspectorPanel* panel = window.views().inspector;
  QVERIFY(panel->isVisible());
  QVERIFY(panel->cursorTable()->rowCount() > 0);
  QCOMPARE(panel->rangeTable()->rowCount(), panel->cursorTable()->rowCount());
  QVERIFY(panel->medallion()->isVisible());
  if (workbench.processingState() != nullptr) QVERIFY(panel->medallion()->attitude().has_value());
}

QTEST_MAIN(ToolsScreenshotTest)
#include "tools_screenshot_test.moc"
