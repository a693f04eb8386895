// A wrapped angle on a chart and in the Inspector: a sensor upside down reads roll 179.9°,
// −179.9°, ... — drawn as it is, a comb of vertical lines across the chart, and averaged
// linearly, a mean near 0°. The chart draws it in runs broken at the ±180° seam (no segment of
// a run spans more than 180°, every point within ±180°), and the range statistics are the
// circular ones (mean 180° within the noise). A plain curve on the same chart is unchanged.
#include <QApplication>
#include <QLineSeries>
#include <QtTest>
#include <cmath>
#include <random>

#include "ui/controllers/tools_controller.h"
#include "ui/models/cursors.h"
#include "ui/models/loaded_session.h"
#include "ui/models/time_window.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/cursor_charts.h"

using namespace geste;
using namespace geste::app;

namespace {

// 2000 samples at 100 Hz of an angle noisy about 180° (σ 0.3°, wrapped) and a line.
std::shared_ptr<const LoadedSession> upsideDown() {
  Session s;
  s.source_path = "upside-down.txt";
  s.time = TimeBase::uniform(100.0, 0.0, 2000);
  s.time_column = true;
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> roll(2000), line(2000);
  for (std::size_t i = 0; i < roll.size(); ++i) {
    const double a = 180.0 + noise(prng);
    roll[i] = a > 180.0 ? a - 360.0 : a;
    line[i] = 0.01 * static_cast<double>(i);
  }
  s.channels.push_back({"roll", "deg", "", roll});
  s.channels.push_back({"ramp", "deg", "", line});
  auto prepared = prepareForPlotting(std::make_shared<const Session>(std::move(s)));
  return prepared ? *prepared : nullptr;
}

}  // namespace

class WrappedAngleChartTest : public QObject {
  Q_OBJECT

 private slots:
  void drawnBrokenAtTheSeamAndAveragedCircularly() {
    const auto session = upsideDown();
    QVERIFY(session);
    TimeWindow window;
    window.setFull({0.0, 19.99}, 0.1);
    ChannelGroup group;
    group.title = QStringLiteral("Attitude");
    group.value_axis_title = QStringLiteral("Angle (deg)");
    group.channels = {PlotChannel{0, QStringLiteral("roll"), Qt::red, /*wrapped_deg=*/true},
                      PlotChannel{1, QStringLiteral("ramp"), Qt::blue, false}};
    ChannelChartView chart(session, group, &window);
    chart.resize(800, 300);
    chart.show();
    QVERIFY(QTest::qWaitForWindowExposed(&chart));
    chart.redraw();

    const PolylineRuns& runs = chart.wrappedRuns(0);
    QVERIFY(runs.runCount() > 10);  // the noise crosses the seam again and again
    for (std::size_t r = 0; r < runs.runCount(); ++r) {
      const auto run = runs.run(r);
      for (std::size_t i = 0; i < run.size(); ++i) {
        QVERIFY(std::abs(run[i].y) <= 180.0 + 1e-9);
        if (i > 0) QVERIFY2(std::abs(run[i].y - run[i - 1].y) <= 180.0, "a run crosses the chart");
      }
    }
    QVERIFY(chart.wrappedRuns(1).points.empty());  // the plain curve is the series' own line
    QVERIFY(chart.series()[1]->count() > 0);
    QCOMPARE(chart.series()[0]->count(), chart.series()[1]->count());  // points kept for the tools

    ToolsController tools(&window);
    CursorCharts cursor_charts(&tools);
    cursor_charts.setCharts({&chart});
    tools.cursors()->setRange(TimeRange{2.0, 18.0});
    const auto rows = tools.rangeStats();
    QCOMPARE(rows.size(), std::size_t{2});
    const RangeStats& roll = rows[0].stats;
    QVERIFY(roll.count > 1500);
    // Circular: 180° within the noise's standard error, not the linear mean near 0°.
    QVERIFY2(std::abs(std::abs(roll.mean) - 180.0) < 0.05, qPrintable(QString::number(roll.mean)));
    QVERIFY2(std::abs(roll.std - 0.3) < 0.05, qPrintable(QString::number(roll.std)));
    const RangeStats& ramp = rows[1].stats;
    QVERIFY(std::abs(ramp.mean - 10.0) < 0.02);  // linear, as before
  }
};

QTEST_MAIN(WrappedAngleChartTest)
#include "wrapped_angle_chart_test.moc"
