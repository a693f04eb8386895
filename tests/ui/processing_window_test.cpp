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
#include "ui/views/processing_panel.h"
#include "ui/views/processing_panel_progress.h"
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
bool openAndProcess(MainWindow& window, SessionController& sessions, const QString& path) {
  QSignalSpy finished(window.processing(), &ProcessingController::finished);
  sessions.open(path);
  return finished.wait(kWaitMs) && window.processingState()->run() != nullptr;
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
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("processing_window_test"));
}

void ProcessingWindowTest::init() { QSettings().clear(); }

void ProcessingWindowTest::archeryDrawShowsResultsAboveTheRawChannels() {
  SessionController sessions;
  MainWindow window(&sessions);
  window.show();
  QVERIFY(openAndProcess(window, sessions, sample("archery-draw.txt")));
  // The sample calibration was chosen, and the panel says so.
  QVERIFY(window.processingState()->calibrationSource().kind == CalibrationSource::Kind::kSample);
  QVERIFY(window.calibrationPanel()->summary().contains(QStringLiteral("sample")));
  const std::vector<ResultChartView*> charts = window.resultPlots()->charts();
  QVERIFY(charts.size() >= 3);
  ResultChartView* angles = window.resultPlots()->chart(QStringLiteral("angles"));
  QVERIFY(angles != nullptr);
  QVERIFY(angles->isVisible());
  QCOMPARE(angles->valueAxis()->titleText(), QStringLiteral("Angle (deg)"));
  // x red, y green, z blue.
  QCOMPARE(angles->series()[0]->color(), QColor(kAxisXColour));
  QCOMPARE(angles->series()[1]->color(), QColor(kAxisYColour));
  QCOMPARE(angles->series()[2]->color(), QColor(kAxisZColour));
  // |G| against g, dashed.
  ResultChartView* acc = window.resultPlots()->chart(QStringLiteral("acceleration"));
  QVERIFY(acc != nullptr && acc->referenceSeries() != nullptr);
  QCOMPARE(acc->referenceSeries()->pen().style(), Qt::DashLine);
  QCOMPARE(acc->valueAxis()->titleText(), QStringLiteral("Acceleration (m/s²)"));
  // The raw voltages are off by default once there are results (View > Plots brings them
  // back, above: plotGroupsHideAndRemember), and come first again without a result.
  QVERIFY(!window.plots()->charts().empty());
  QVERIFY(window.plots()->charts().front()->isHidden());
  // The archery draw holds still at the start: the still periods are shaded.
  QVERIFY(!angles->shadedSpans().empty());
  QTRY_VERIFY(!angles->shadedRects(SpanKind::kStill).empty());
}

void ProcessingWindowTest::cutoffEditUpdatesTheCurves() {
  SessionController sessions;
  MainWindow window(&sessions);
  window.resize(1400, 900);
  window.show();
  QVERIFY(openAndProcess(window, sessions, sample("archery-draw.txt")));
  ResultChartView* before = window.resultPlots()->chart(QStringLiteral("angles"));
  QTRY_VERIFY(!pointsOf(before, 0).isEmpty());
  const QList<QPointF> roll_before = pointsOf(before, 0);
  const auto run_before = window.processingState()->run();

  // The user types 1 Hz into the results' low-pass.
  QSignalSpy finished(window.processing(), &ProcessingController::finished);
  QDoubleSpinBox* lowpass = window.processingPanel()->lowpassBox();
  lowpass->setValue(1.0);
  QVERIFY(finished.wait(kWaitMs));
  const auto run_after = window.processingState()->run();
  QVERIFY(run_after != run_before);
  QCOMPARE(run_after->options.filter.lowpass_hz, 1.0);
  ResultChartView* after = window.resultPlots()->chart(QStringLiteral("angles"));
  QVERIFY(after != nullptr);
  QTRY_VERIFY(!pointsOf(after, 0).isEmpty());
  const QList<QPointF> roll_after = pointsOf(after, 0);
  QVERIFY(roll_after != roll_before);  // the curve on screen changed
  // Decimated: at most two points per pixel column, and the whole session is there.
  QVERIFY(roll_after.size() <= 2 * after->columns() + 4);
  QVERIFY(roll_after.size() >= after->columns());
  const auto& result = *run_after->result;
  QCOMPARE(result.roll_deg.size(), window.processingState()->run()->session->session->time.size());
  // The numbers are the core's on the same options.
  auto core = pipeline::process(*run_after->session->session, window.processingState()->options());
  QVERIFY(core.ok());
  QVERIFY(core->roll_deg == result.roll_deg);
  QVERIFY(window.processingPanel()->summary().contains(QStringLiteral("low-pass 1 Hz")));
}

void ProcessingWindowTest::dynamicModeAddsTheEarthFrameCharts() {
  SessionController sessions;
  MainWindow window(&sessions);
  window.show();
  QVERIFY(openAndProcess(window, sessions, sample("dynamic-z.txt")));
  QVERIFY(window.resultPlots()->chart(QStringLiteral("earth_acceleration")) == nullptr);
  QSignalSpy finished(window.processing(), &ProcessingController::finished);
  ProcessingPanel* panel = window.processingPanel();
  panel->axisBox()->setCurrentIndex(2);  // z
  panel->modeBox()->setCurrentIndex(1);  // dynamic
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(window.processingState()->options().mode == pipeline::Mode::kDynamic);
  QVERIFY(window.processingState()->options().dynamic.axis == attitude::FreeAxis::kZ);
  for (const char* id : {"earth_acceleration", "velocity", "position"}) {
    ResultChartView* chart = window.resultPlots()->chart(QString::fromLatin1(id));
    QVERIFY2(chart != nullptr, id);
    QVERIFY2(chart->isVisible(), id);
  }
  QCOMPARE(window.resultPlots()->chart(QStringLiteral("velocity"))->valueAxis()->titleText(),
           QStringLiteral("Velocity (m/s)"));
  // No mass: no force; with one, force and power come.
  QVERIFY(window.resultPlots()->chart(QStringLiteral("force")) == nullptr);
  panel->massBox()->setValue(40.0);
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(window.resultPlots()->chart(QStringLiteral("power")) != nullptr);
  QCOMPARE(window.resultPlots()->chart(QStringLiteral("power"))->valueAxis()->titleText(),
           QStringLiteral("Power (W)"));
}

void ProcessingWindowTest::uncertaintyBandsOnDemand() {
  SessionController sessions;
  MainWindow window(&sessions);
  window.show();
  QVERIFY(openAndProcess(window, sessions, sample("static-poses.txt")));
  ResultChartView* acc = window.resultPlots()->chart(QStringLiteral("acceleration"));
  QVERIFY(acc != nullptr);
  QVERIFY(acc->bandSeries().empty());
  QSignalSpy finished(window.processing(), &ProcessingController::finished);
  window.resultPlots()->bandsAction()->trigger();
  QVERIFY(window.processingState()->bandsWanted());
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY2(window.processingState()->run()->bands_note.isEmpty(),
           qPrintable(window.processingState()->run()->bands_note));
  acc = window.resultPlots()->chart(QStringLiteral("acceleration"));
  QCOMPARE(acc->bandSeries().size(), std::size_t{3});
  QVERIFY(acc->bandsVisible());
  QVERIFY(acc->bandSeries()[0]->isVisible());
  // Off again: hidden at once, no re-run needed.
  window.resultPlots()->bandsAction()->trigger();
  QVERIFY(!acc->bandSeries()[0]->isVisible());
}

void ProcessingWindowTest::longRunShowsProgressCancelAndTheWindowAnswers() {
  SessionController sessions;
  MainWindow window(&sessions);
  window.show();
  QVERIFY(openAndProcess(window, sessions, sample("archery-draw.txt")));
  const auto shown = window.processingState()->run();
  auto stopped = std::make_shared<std::atomic<bool>>(false);
  window.processing()->setProcessor(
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
  window.processingPanel()->lowpassBox()->setValue(2.0);
  ProcessingProgressWidget* progress = window.processingProgress();
  QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible(), kWaitMs);
  QTRY_VERIFY(progress->bar()->value() > 0);
  // The GUI thread is free: timers fire, the window repaints.
  int ticks = 0;
  QTimer tick;
  connect(&tick, &QTimer::timeout, this, [&ticks] { ++ticks; });
  tick.start(10);
  QTRY_VERIFY(ticks >= 5);
  QVERIFY(window.processing()->isRunning());
  progress->cancelButton()->click();
  QVERIFY(!progress->isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(stopped->load(), kWaitMs);
  QCOMPARE(window.processingState()->run(), shown);  // the curves shown stay
}

void ProcessingWindowTest::plotGroupsHideAndRemember() {
  {
    SessionController sessions;
    MainWindow window(&sessions);
    window.show();
    QVERIFY(openAndProcess(window, sessions, sample("archery-draw.txt")));
    QAction* field = window.resultPlots()->actionFor(PlotGroup::kField);
    QVERIFY(field != nullptr && field->isChecked());
    field->trigger();
    QVERIFY(!window.resultPlots()->chart(QStringLiteral("field"))->isVisible());
    QAction* raw = window.resultPlots()->actionFor(PlotGroup::kRawVoltages);
    raw->trigger();
    ChannelChartView* voltages = window.plots()->charts().front();
    QVERIFY(!voltages->isHidden());
    QTRY_VERIFY(window.resultPlots()->chart(QStringLiteral("angles"))->y() < voltages->y());
  }
  SessionController sessions;
  MainWindow window(&sessions);
  QVERIFY(!window.resultPlots()->actionFor(PlotGroup::kField)->isChecked());
  QVERIFY(window.resultPlots()->actionFor(PlotGroup::kRawVoltages)->isChecked());
}

QTEST_MAIN(ProcessingWindowTest)
#include "processing_window_test.moc"
