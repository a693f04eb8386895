// The processing in the window, driven as a user drives it: data/archery-draw.txt opens with
// its (sample) calibration and shows the result charts above the raw channels; changing the
// filter cut-off in the Processing panel re-runs and the curves on screen change, with at most
// two points per pixel column; the dynamic mode on data/dynamic-z.txt adds the earth-frame
// charts; the Eq. 9 bands come on demand; a long run shows progress and Cancel in the status
// bar and the window keeps answering meanwhile.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTimer>
#include <QtTest>
#include <chrono>
#include <thread>

#include "ui/controllers/calibration_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/models/processing_state.h"
#include "ui/views/calibration_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/work_panel.h"
#include "ui/workbench.h"
#include "ui/views/processing_panel.h"
#include "ui/views/progress_strip.h"
#include "ui/views/result_plots.h"
#include "ui/views/result_plots_chart.h"
#include "ui/views/time_plots_view.h"
#include "core/pipeline/process.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 60000;

QString sample(const char* name) {
  return QStringLiteral(GESTE_SOURCE_DATA_DIR "/") + QLatin1String(name);
}

// Opens `path` in `window` and waits for the first result on screen.
bool openAndProcess(MainWindow& window, const QString& path) {
  QSignalSpy finished(window.workbench()->processing(), &ProcessingController::finished);
  window.workbench()->sessions()->open(path);
  return finished.wait(kWaitMs) && window.workbench()->processingState()->run() != nullptr;
}

QList<QPointF> pointsOf(ResultChartView* chart, int series) {
  return chart->series()[static_cast<std::size_t>(series)]->points();
}
}  // namespace

class ProcessingWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void archeryDrawShowsResultsAboveTheRawChannels();
  void cutoffEditUpdatesTheCurves();
  void dynamicModeAddsTheEarthFrameCharts();
  void uncertaintyBandsOnDemand();
  void longRunShowsProgressCancelAndTheWindowAnswers();
  void plotGroupsHideAndRemember();
};

void ProcessingWindowTest::initTestCase() {
  test::useOwnSettings();
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("processing_window_test"));
}

void ProcessingWindowTest::init() { QSettings().clear(); }

void ProcessingWindowTest::archeryDrawShowsResultsAboveTheRawChannels() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndProcess(window, sample("archery-draw.txt")));
  // The sample calibration was chosen, and the panel says so.
  QVERIFY(workbench.processingState()->calibrationSource().kind == CalibrationSource::Kind::kSample);
  QVERIFY(window.views().work_panel->calibrationPanel()->summary().contains(QStringLiteral("sample")));
  const std::vector<ResultChartView*> charts = window.views().result_plots->charts();
  QVERIFY(charts.size() >= 3);
  ResultChartView* angles = window.views().result_plots->chart(QStringLiteral("angles"));
  QVERIFY(angles != nullptr);
  QVERIFY(angles->isVisible());
  QCOMPARE(angles->valueAxis()->titleText(), QStringLiteral("Angle (deg)"));
  // x red, y green, z blue. Roll and yaw are wrapped angles: their series keep the hue with
  // a clear pen, and the chart paints their lines broken at ±180° in that colour.
  QCOMPARE(angles->series()[0]->color().rgb(), QColor(kAxisXColour).rgb());
  QCOMPARE(angles->series()[0]->color().alpha(), 0);
  QCOMPARE(angles->series()[1]->color(), QColor(kAxisYColour));
  QCOMPARE(angles->series()[2]->color().rgb(), QColor(kAxisZColour).rgb());
  QVERIFY(!angles->wrappedRuns(0).points.empty());
  QVERIFY(angles->wrappedRuns(1).points.empty());
  // |G| against g, dashed.
  ResultChartView* acc = window.views().result_plots->chart(QStringLiteral("acceleration"));
  QVERIFY(acc != nullptr && acc->referenceSeries() != nullptr);
  QCOMPARE(acc->referenceSeries()->pen().style(), Qt::DashLine);
  QCOMPARE(acc->valueAxis()->titleText(), QStringLiteral("Acceleration (m/s²)"));
  // The raw voltages are off by default once there are results (View > Plots brings them
  // back, above: plotGroupsHideAndRemember), and come first again without a result.
  QVERIFY(!window.views().plots->charts().empty());
  QVERIFY(window.views().plots->charts().front()->isHidden());
  // The archery draw holds still at the start: the still periods are shaded.
  QVERIFY(!angles->shadedSpans().empty());
  QTRY_VERIFY(!angles->shadedRects(SpanKind::kStill).empty());
}

void ProcessingWindowTest::cutoffEditUpdatesTheCurves() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.resize(1400, 900);
  window.show();
  QVERIFY(openAndProcess(window, sample("archery-draw.txt")));
  ResultChartView* before = window.views().result_plots->chart(QStringLiteral("angles"));
  QTRY_VERIFY(!pointsOf(before, 0).isEmpty());
  const QList<QPointF> roll_before = pointsOf(before, 0);
  const auto run_before = workbench.processingState()->run();

  // The user types 1 Hz into the results' low-pass.
  QSignalSpy finished(workbench.processing(), &ProcessingController::finished);
  QDoubleSpinBox* lowpass = window.views().work_panel->processingPanel()->lowpassBox();
  lowpass->setValue(1.0);
  QVERIFY(finished.wait(kWaitMs));
  const auto run_after = workbench.processingState()->run();
  QVERIFY(run_after != run_before);
  QCOMPARE(run_after->options.filter.lowpass_hz, 1.0);
  ResultChartView* after = window.views().result_plots->chart(QStringLiteral("angles"));
  QVERIFY(after != nullptr);
  QTRY_VERIFY(!pointsOf(after, 0).isEmpty());
  const QList<QPointF> roll_after = pointsOf(after, 0);
  QVERIFY(roll_after != roll_before);  // the curve on screen changed
  // Decimated: at most two points per pixel column, and the whole session is there.
  QVERIFY(roll_after.size() <= 2 * after->columns() + 4);
  QVERIFY(roll_after.size() >= after->columns());
  const auto& result = *run_after->result;
  QCOMPARE(result.roll_deg.size(), workbench.processingState()->run()->session->session->time.size());
  // The numbers are the core's on the same options.
  auto core = pipeline::process(*run_after->session->session, workbench.processingState()->options());
  QVERIFY(core.ok());
  QVERIFY(core->roll_deg == result.roll_deg);
  QVERIFY(window.views().work_panel->processingPanel()->summary().contains(QStringLiteral("low-pass 1 Hz")));
}

void ProcessingWindowTest::dynamicModeAddsTheEarthFrameCharts() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndProcess(window, sample("dynamic-z.txt")));
  QVERIFY(window.views().result_plots->chart(QStringLiteral("earth_acceleration")) == nullptr);
  QSignalSpy finished(workbench.processing(), &ProcessingController::finished);
  ProcessingPanel* panel = window.views().work_panel->processingPanel();
  panel->axisBox()->setCurrentIndex(2);  // z
  panel->modeBox()->setCurrentIndex(1);  // dynamic
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(workbench.processingState()->options().mode == pipeline::Mode::kDynamic);
  QVERIFY(workbench.processingState()->options().dynamic.axis == attitude::FreeAxis::kZ);
  for (const char* id : {"earth_acceleration", "velocity", "position"}) {
    ResultChartView* chart = window.views().result_plots->chart(QString::fromLatin1(id));
    QVERIFY2(chart != nullptr, id);
    QVERIFY2(chart->isVisible(), id);
  }
  QCOMPARE(window.views().result_plots->chart(QStringLiteral("velocity"))->valueAxis()->titleText(),
           QStringLiteral("Velocity (m/s)"));
  // No mass: no force; with one, force and power come.
  QVERIFY(window.views().result_plots->chart(QStringLiteral("force")) == nullptr);
  panel->massBox()->setValue(40.0);
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(window.views().result_plots->chart(QStringLiteral("power")) != nullptr);
  QCOMPARE(window.views().result_plots->chart(QStringLiteral("power"))->valueAxis()->titleText(),
           QStringLiteral("Power (W)"));
}

void ProcessingWindowTest::uncertaintyBandsOnDemand() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndProcess(window, sample("static-poses.txt")));
  ResultChartView* acc = window.views().result_plots->chart(QStringLiteral("acceleration"));
  QVERIFY(acc != nullptr);
  QVERIFY(acc->bandSeries().empty());
  QSignalSpy finished(workbench.processing(), &ProcessingController::finished);
  window.views().result_plots->bandsAction()->trigger();
  QVERIFY(workbench.processingState()->bandsWanted());
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY2(workbench.processingState()->run()->bands_note.isEmpty(),
           qPrintable(workbench.processingState()->run()->bands_note));
  acc = window.views().result_plots->chart(QStringLiteral("acceleration"));
  QCOMPARE(acc->bandSeries().size(), std::size_t{3});
  QVERIFY(acc->bandsVisible());
  QVERIFY(acc->bandSeries()[0]->isVisible());
  // Off again: hidden at once, no re-run needed.
  window.views().result_plots->bandsAction()->trigger();
  QVERIFY(!acc->bandSeries()[0]->isVisible());
}

void ProcessingWindowTest::longRunShowsProgressCancelAndTheWindowAnswers() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndProcess(window, sample("archery-draw.txt")));
  const auto shown = workbench.processingState()->run();
  auto stopped = std::make_shared<std::atomic<bool>>(false);
  workbench.processing()->setProcessor(
      [stopped](const Session&, const pipeline::ProcessingOptions& options)
          -> Result<pipeline::ProcessingResult> {
        for (int i = 1; i <= 4000; ++i) {  // 20 s if not stopped
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          if (!options.progress(i / 4000.0)) {
            *stopped = true;
            return Error::cancelled();
          }
        }
        return Error::processing("not cancelled");
      });
  window.views().work_panel->processingPanel()->lowpassBox()->setValue(2.0);
  ProgressStrip* progress = window.views().processing_progress;
  QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible(), kWaitMs);
  QTRY_VERIFY(progress->bar()->value() > 0);
  // The GUI thread is free: timers fire, the window repaints.
  int ticks = 0;
  QTimer tick;
  connect(&tick, &QTimer::timeout, this, [&ticks] { ++ticks; });
  tick.start(10);
  QTRY_VERIFY(ticks >= 5);
  QVERIFY(workbench.processing()->isRunning());
  progress->cancelButton()->click();
  QVERIFY(!progress->isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(stopped->load(), kWaitMs);
  QCOMPARE(workbench.processingState()->run(), shown);  // the curves shown stay
}

void ProcessingWindowTest::plotGroupsHideAndRemember() {
  {
    Workbench workbench;
  MainWindow window(&workbench);
    window.show();
    QVERIFY(openAndProcess(window, sample("archery-draw.txt")));
    QAction* field = window.views().result_plots->actionFor(PlotGroup::kField);
    QVERIFY(field != nullptr && field->isChecked());
    field->trigger();
    QVERIFY(!window.views().result_plots->chart(QStringLiteral("field"))->isVisible());
    QAction* raw = window.views().result_plots->actionFor(PlotGroup::kRawVoltages);
    raw->trigger();
    ChannelChartView* voltages = window.views().plots->charts().front();
    QVERIFY(!voltages->isHidden());
    QTRY_VERIFY(window.views().result_plots->chart(QStringLiteral("angles"))->y() < voltages->y());
  }
  Workbench reopened;
  MainWindow window(&reopened);
  QVERIFY(!window.views().result_plots->actionFor(PlotGroup::kField)->isChecked());
  QVERIFY(window.views().result_plots->actionFor(PlotGroup::kRawVoltages)->isChecked());
}

QTEST_MAIN(ProcessingWindowTest)
#include "processing_window_test.moc"
