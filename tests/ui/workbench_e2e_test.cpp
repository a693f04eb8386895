// Issue #6's "Done when", driven through the real window offscreen: open a sample session,
// change the filter and see the curves update, place cursors and read the statistics, export
// CSV and compare with the CLI byte for byte, save and reopen a project and get the same view,
// open a bad file and get an error dialog. Each step goes through the widgets or the window's
// actions where a user would, and checks against an independent source (the CLI's file, the
// result's samples, the reader's error).
#include <QAction>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QLineSeries>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <cmath>

#include "ui/controllers/export_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/models/time_window.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/main_window.h"
#include "ui/views/work_panel.h"
#include "ui/workbench.h"
#include "ui/views/processing_panel.h"
#include "ui/views/result_plots.h"
#include "ui/views/result_plots_chart.h"
#include "ui/views/time_plots_view.h"
#include "export_fixture.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;
using namespace geste::app::test;

namespace {

// Waits until the window's processing has settled on a run of the current session.
bool waitForProcessing(MainWindow& w) {
  ProcessingState* state = w.workbench()->processingState();
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < kFixtureWaitMs) {
    QTest::qWait(20);
    const auto run = state->run();
    if (run && run->session == w.workbench()->processing()->session() &&
        !w.workbench()->processing()->isBusy()) {
      return true;
    }
  }
  return false;
}

// The roll curve as drawn: the points of the attitude chart's first series.
QList<QPointF> drawnRoll(MainWindow& w) {
  ResultChartView* angles = w.views().result_plots->chart(QStringLiteral("angles"));
  if (angles == nullptr || angles->series().empty()) return {};
  return angles->series().front()->points();
}

}  // namespace

class WorkbenchE2eTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanup() { closeMessageBoxes(); }
  void coachOpensFiltersReadsExportsAndReopens();
  void badFileGivesAnErrorDialog();

 private:
  QTemporaryDir dir_;
};

void WorkbenchE2eTest::initTestCase() {
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("workbench_e2e_test"));
  QVERIFY(dir_.isValid());
}

void WorkbenchE2eTest::coachOpensFiltersReadsExportsAndReopens() {
  const QString session = sampleFile("static-poses.txt");
  const QString project = dir_.filePath(QStringLiteral("poses.geste"));
  std::vector<double> roll_saved;
  TimeRange view_saved;
  {
    Workbench workbench;
  MainWindow w(&workbench);
    w.resize(1400, 900);
    w.show();

    // 1. Open a sample session: the plots replace the start page, processed with the
    //    sample device's calibration.
    QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
    workbench.sessions()->open(session);
    QVERIFY(loaded.wait(kFixtureWaitMs));
    QCOMPARE(qobject_cast<QStackedWidget*>(w.centralWidget())->currentWidget(),
             static_cast<QWidget*>(w.views().plots));
    QVERIFY(waitForProcessing(w));
    QCOMPARE(workbench.processingState()->calibrationSource().kind, CalibrationSource::Kind::kSample);
    QTRY_VERIFY_WITH_TIMEOUT(drawnRoll(w).size() > 100, 5000);  // drawn after a short delay
    const QList<QPointF> before = drawnRoll(w);
    const std::vector<double> roll_before = workbench.processingState()->result()->roll_deg;

    // 2. Change the filter in the panel: a new run, and the drawn curve changes with it.
    QDoubleSpinBox* lowpass = w.views().work_panel->processingPanel()->lowpassBox();
    lowpass->setValue(1.5);
    QVERIFY(QMetaObject::invokeMethod(lowpass, "editingFinished"));
    QTRY_COMPARE_WITH_TIMEOUT(workbench.processingState()->options().filter.lowpass_hz, 1.5, 5000);
    QVERIFY(waitForProcessing(w));
    const std::vector<double>& roll_after = workbench.processingState()->result()->roll_deg;
    QCOMPARE(roll_after.size(), roll_before.size());
    QVERIFY(roll_after != roll_before);
    QTRY_VERIFY_WITH_TIMEOUT(drawnRoll(w) != before, 5000);

    // 3. Cursors and statistics: A and B at two times, the range between them, the
    //    statistics of roll against the result's own samples in that range.
    ToolsController* tools = workbench.tools();
    tools->placeCursorA(10.0);
    tools->placeCursorB(14.0);
    QVERIFY(tools->selectRangeBetweenCursors());
    const auto readouts = tools->cursorReadouts();
    QVERIFY(!readouts.empty());
    const auto rows = tools->rangeStats();
    const ToolsController::RangeRow* roll_row = nullptr;
    for (const auto& r : rows) {
      if (r.curve.label == QStringLiteral("roll")) roll_row = &r;
    }
    QVERIFY(roll_row != nullptr);
    const TimeBase& time = workbench.processingState()->result()->time;
    // Roll is a wrapped angle: its statistics are the circular ones of the same samples.
    std::vector<double> in_range;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time.at(i) >= 10.0 && time.at(i) <= 14.0) in_range.push_back(roll_after[i]);
    }
    const analysis::CircularStats expected = analysis::circularStats(in_range);
    QCOMPARE(roll_row->stats.count, in_range.size());
    QVERIFY(std::abs(roll_row->stats.mean - expected.mean_deg) < 1e-9);
    QVERIFY(std::abs(roll_row->stats.min - (expected.mean_deg + expected.min_offset_deg)) < 1e-9);
    QVERIFY(std::abs(roll_row->stats.max - (expected.mean_deg + expected.max_offset_deg)) < 1e-9);
    tools->addMarker(12.0, QStringLiteral("Hold 3"));

    // 4. Export CSV through File > Export Data, whole session: the CLI's file, byte for byte.
    const QString gui_csv = dir_.filePath(QStringLiteral("gui.csv"));
    const QString cli_csv = dir_.filePath(QStringLiteral("cli.csv"));
    w.actions().export_data->trigger();
    auto* dialog = w.findChild<ExportDialog*>();
    QVERIFY(dialog != nullptr && dialog->isVisible());
    QVERIFY(dialog->rangeButton()->isChecked());  // the selection is offered first
    dialog->wholeSessionButton()->setChecked(true);
    dialog->pathEdit()->setText(gui_csv);
    QSignalSpy exported(workbench.exports(), &ExportController::finished);
    dialog->buttons()->button(QDialogButtonBox::Ok)->click();
    QVERIFY(exported.wait(kFixtureWaitMs));
    QVERIFY(runCli({QStringLiteral("attitude"), session, QStringLiteral("--calibration"),
                    sampleCalibration(), QStringLiteral("--lowpass"), QStringLiteral("1.5"),
                    QStringLiteral("-o"), cli_csv}));
    QVERIFY(slurp(cli_csv).startsWith("time_s,roll_deg,pitch_deg,yaw_deg\n"));
    QVERIFY(slurp(gui_csv) == slurp(cli_csv));

    // 5. Save the project.
    workbench.timeWindow()->setVisible({8.0, 16.0});
    view_saved = workbench.timeWindow()->visible();
    roll_saved = roll_after;
    QSignalSpy saved(workbench.projects(), &ProjectController::saved);
    workbench.projects()->save(project);
    QVERIFY(saved.wait(kFixtureWaitMs));
  }

  // 6. Reopen it in a new window: the same session, filter, curves, markers, cursors, view.
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1400, 900);
  w.show();
  QSignalSpy restored(workbench.projects(), &ProjectController::restored);
  workbench.projects()->open(project);
  QVERIFY(restored.wait(kFixtureWaitMs));
  QVERIFY(waitForProcessing(w));
  QCOMPARE(QString::fromStdString(workbench.sessions()->current()->session->source_path), session);
  QCOMPARE(workbench.processingState()->options().filter.lowpass_hz, 1.5);
  QCOMPARE(w.views().work_panel->processingPanel()->lowpassBox()->value(), 1.5);
  QVERIFY(workbench.processingState()->result()->roll_deg == roll_saved);
  QVERIFY(workbench.timeWindow()->visible() == view_saved);
  QCOMPARE(workbench.tools()->cursors()->cursorAS(), std::optional<double>(10.0));
  QVERIFY(workbench.tools()->cursors()->range().has_value());
  QCOMPARE(workbench.tools()->markers()->markers().size(), std::size_t{1});
  QCOMPARE(workbench.tools()->markers()->markers().front().name, QStringLiteral("Hold 3"));
}

void WorkbenchE2eTest::badFileGivesAnErrorDialog() {
  const QString bad = dir_.filePath(QStringLiteral("bad.csv"));
  QFile f(bad);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("time_s,ax,ay\n0,1,2\n0.005,1,oops\n");
  f.close();
  Workbench workbench;
  MainWindow w(&workbench);
  w.show();
  QSignalSpy failed(workbench.sessions(), &SessionController::failed);
  workbench.sessions()->open(bad);
  QVERIFY(failed.wait(kFixtureWaitMs));
  QTRY_VERIFY(visibleMessageBox(QStringLiteral("sessionErrorBox")) != nullptr);
  QMessageBox* box = visibleMessageBox(QStringLiteral("sessionErrorBox"));
  const QString all = box->text() + box->informativeText() + box->detailedText();
  QVERIFY2(all.contains(QStringLiteral("bad.csv:3:")), qPrintable(all));  // FILE:LINE:COLUMN
  QVERIFY(all.contains(QStringLiteral("oops")));
  // The window stays usable: the start page, nothing to export.
  QVERIFY(!w.actions().export_data->isEnabled());
}

QTEST_MAIN(WorkbenchE2eTest)
#include "workbench_e2e_test.moc"
