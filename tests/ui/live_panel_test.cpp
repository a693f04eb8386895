// The live panel in the window: Acquisition > Live acquisition shows it and gives the centre
// back; its buttons follow the acquisition's state (Connect, then Start, then Stop and Record);
// a run on the simulator fills the plots and the counters with their units; Record then
// "Stop recording" writes a session that "Open recording" opens in the analysis view; the
// panel re-made on a language change shows the same run; a device source that cannot work
// here says why as soon as it is chosen; the screenshot of docs/acquisition.md (with
// GESTE_SCREENSHOT_DIR set, the PNG goes there).
#include "ui/views/live_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <deque>
#include <random>

#include "acquisition/source_registry.h"
#include "ui/controllers/acquisition_controller.h"
#include "ui/controllers/language_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/models/option_words.h"
#include "ui/models/processing_state.h"
#include "ui/plot/channel_groups.h"
#include "ui/views/live_chart.h"
#include "ui/views/main_window.h"
#include "ui/views/medallion_view.h"
#include "ui/views/start_page.h"
#include "ui/views/time_plots_view.h"
#include "ui/workbench.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;
using State = AcquisitionController::State;

namespace {

constexpr int kWaitMs = 30000;

int pixelsNear(const QImage& image, const QColor& colour) {
  int n = 0;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) < 30 && std::abs(c.green() - colour.green()) < 30 &&
           std::abs(c.blue() - colour.blue()) < 30;
    }
  }
  return n;
}

QWidget* currentPage(const MainWindow& w) {
  return qobject_cast<QStackedWidget*>(w.centralWidget())->currentWidget();
}

}  // namespace

class LivePanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanup();
  void liveActionShowsThePanelAndGivesTheCentreBack();
  void runRecordAndOpenTheRecording();
  void unavailableSourceSaysWhyWhenChosen();
  void decimationKeepsEachColumnsExtremes();
  void screenshotOnTheSimulator();

 private:
  QTemporaryDir dir_;
  QString out_;
};

void LivePanelTest::initTestCase() {
  QVERIFY(dir_.isValid());
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("live_panel"));
  QSettings().clear();
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  out_ = qEnvironmentVariable("GESTE_SCREENSHOT_DIR", dir_.path());
}

void LivePanelTest::cleanup() {
  test::closeMessageBoxes();
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
}

void LivePanelTest::liveActionShowsThePanelAndGivesTheCentreBack() {
  Workbench workbench;
  MainWindow w(&workbench);
  QVERIFY(currentPage(w) == w.views().start_page);
  w.actions().live->trigger();
  QVERIFY(w.actions().live->isChecked());
  QVERIFY(currentPage(w) == w.views().live_page);
  // The panel never widens the window beyond its size, side panels open (it scrolls).
  w.resize(1400, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QCOMPARE(w.width(), 1400);
  w.actions().live->trigger();
  QVERIFY(currentPage(w) == w.views().start_page);
}

void LivePanelTest::runRecordAndOpenTheRecording() {
  Workbench workbench;
  AcquisitionController* c = workbench.acquisitions();
  LiveSettings s = c->settings();
  s.folder = dir_.filePath(QStringLiteral("panel"));
  QVERIFY(c->setSettings(s).ok());
  MainWindow w(&workbench);
  w.show();
  w.actions().live->trigger();
  LivePanel* panel = w.views().live_panel;
  QCOMPARE(panel->sourceBox()->currentData().toString(), QStringLiteral("simulator"));
  QCOMPARE(panel->argumentBox()->currentText(), QStringLiteral("static"));
  QVERIFY(panel->connectButton()->isEnabled());
  QVERIFY(!panel->startButton()->isEnabled());
  QVERIFY(!panel->stopButton()->isEnabled());
  QVERIFY(!panel->recordButton()->isEnabled());
  QVERIFY(!panel->openRecordingButton()->isEnabled());

  QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
  QVERIFY2(QTest::qWaitFor([&] { return c->state() == State::kConnected; }, kWaitMs),
           qPrintable(panel->messageLabel()->text()));
  QCOMPARE(panel->connectButton()->text(), QStringLiteral("Disconnect"));
  QVERIFY(panel->startButton()->isEnabled());
  QVERIFY(!panel->sourceBox()->isEnabled());  // settings are fixed while connected
  QVERIFY(panel->deviceLabel()->text().contains(QStringLiteral("simulator")));
  workbench.processingState()->setCalibration(*c->simulatorTruth(),
                                              {CalibrationSource::Kind::kFile, "truth.json", ""});

  QTest::mouseClick(panel->startButton(), Qt::LeftButton);
  QCOMPARE(c->state(), State::kRunning);
  QVERIFY(!panel->startButton()->isEnabled());
  QVERIFY(panel->stopButton()->isEnabled());
  QVERIFY(panel->recordButton()->isEnabled());
  QVERIFY(!panel->connectButton()->isEnabled());
  QVERIFY(QTest::qWaitFor([&] { return c->counters().rate_hz > 0.0; }, kWaitMs));
  QTest::qWait(100);
  QVERIFY(panel->rateLabel()->text().contains(QStringLiteral(" Hz")));
  QCOMPARE(panel->droppedLabel()->text(), QStringLiteral("0 samples"));
  QVERIFY(panel->bufferLabel()->text().endsWith(QStringLiteral(" %")));
  QVERIFY(panel->diskLabel()->text().contains(QStringLiteral("B")));
  QVERIFY(panel->latencyLabel()->text().endsWith(QStringLiteral(" ms")));
  QVERIFY(panel->anglesLabel()->text().contains(QStringLiteral("°")));
  QVERIFY(panel->medallion()->attitude().has_value());
  QCOMPARE(panel->voltsChart()->series().size(), std::size_t{7});
  QVERIFY(panel->voltsChart()->series()[0]->count() > 10);
  QVERIFY(panel->anglesChart()->series()[0]->count() > 10);
  // Decimated: at most two points a pixel column (and the ends).
  QVERIFY(panel->voltsChart()->series()[0]->count() <=
          2 * static_cast<int>(panel->voltsChart()->chart()->plotArea().width()) + 32);

  QSignalSpy finished(c, &AcquisitionController::recordingFinished);
  QTest::mouseClick(panel->recordButton(), Qt::LeftButton);
  QVERIFY(c->isRecording());
  QCOMPARE(panel->recordButton()->text(), QStringLiteral("Stop recording"));
  QVERIFY(QTest::qWaitFor([&] { return c->counters().recorded_samples >= 100; }, kWaitMs));
  QTest::qWait(60);
  QVERIFY(panel->recordingLabel()->text().startsWith(QStringLiteral("00:00:0")));
  QVERIFY(panel->recordingLabel()->text().contains(QStringLiteral("session-")));

  // A language change re-makes the panel over the same run.
  LanguageController::instance()->choose(LanguageController::Choice::kFrench);
  QVERIFY(QTest::qWaitFor([&] { return w.views().live_panel != panel; }, kWaitMs));
  panel = w.views().live_panel;
  QVERIFY(currentPage(w) == w.views().live_page);
  QVERIFY(panel->stopButton()->isEnabled());
  QVERIFY(!panel->startButton()->isEnabled());
  QTest::qWait(100);
  QVERIFY(panel->voltsChart()->series()[0]->count() > 10);
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  QVERIFY(QTest::qWaitFor([&] { return w.views().live_panel != panel; }, kWaitMs));
  panel = w.views().live_panel;
  QVERIFY(QTest::qWaitFor([&] { return panel->recordButton()->isVisible(); }, kWaitMs));
  QCOMPARE(panel->recordButton()->text(), QStringLiteral("Stop recording"));

  QTest::mouseClick(panel->recordButton(), Qt::LeftButton);
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(QTest::qWaitFor([&] { return panel->openRecordingButton()->isEnabled(); }, kWaitMs));
  QCOMPARE(panel->recordButton()->text(), QStringLiteral("Record"));
  QVERIFY(panel->messageLabel()->text().contains(QStringLiteral("Recorded session-")));
  const QString path = finished.at(0).at(0).toString();

  QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
  QTest::mouseClick(panel->openRecordingButton(), Qt::LeftButton);
  QVERIFY(loaded.wait(kWaitMs));
  QCOMPARE(QString::fromStdString(workbench.sessions()->current()->session->source_path), path);
  QCOMPARE(static_cast<std::uint64_t>(workbench.sessions()->current()->session->rows()),
           c->counters().recorded_samples);
  QVERIFY(currentPage(w) == w.views().plots);
  QVERIFY(!w.actions().live->isChecked());
  // The acquisition goes on behind the analysis view until stopped.
  QCOMPARE(c->state(), State::kRunning);
  QTest::mouseClick(w.views().live_panel->stopButton(), Qt::LeftButton);
  QVERIFY(QTest::qWaitFor([&] { return c->state() == State::kConnected; }, kWaitMs));
  QVERIFY(w.views().live_panel->startButton()->isEnabled());
}

void LivePanelTest::unavailableSourceSaysWhyWhenChosen() {
  const acq::SourceFactory* f = acq::SourceRegistry::builtin().find("nidaqmx");
  QVERIFY(f != nullptr);
  const Status available = f->available();
  if (available.ok()) QSKIP("NI-DAQmx is installed on this machine");
  Workbench workbench;
  LivePanel panel(workbench.acquisitions());
  panel.show();
  panel.sourceBox()->setCurrentIndex(panel.sourceBox()->findData(QStringLiteral("nidaqmx")));
  QCOMPARE(panel.messageLabel()->text(), WorkbenchWords::render(available.error()));
  QCOMPARE(workbench.acquisitions()->settings().kind, QStringLiteral("nidaqmx"));
  // Connecting anyway fails with the same line, and the panel stays usable.
  QSignalSpy failed(workbench.acquisitions(), &AcquisitionController::failed);
  QTest::mouseClick(panel.connectButton(), Qt::LeftButton);
  QVERIFY(failed.count() == 1 || failed.wait(kWaitMs));
  QCOMPARE(workbench.acquisitions()->state(), State::kDisconnected);
  QCOMPARE(panel.messageLabel()->text(), WorkbenchWords::render(available.error()));
  QVERIFY(panel.connectButton()->isEnabled());
  QVERIFY(panel.sourceBox()->isEnabled());
  // Back to the simulator: the message goes.
  panel.sourceBox()->setCurrentIndex(panel.sourceBox()->findData(QStringLiteral("simulator")));
  QVERIFY(panel.messageLabel()->text().isEmpty());
}

void LivePanelTest::decimationKeepsEachColumnsExtremes() {
  // 1000 samples over 10 s in 20 columns: each column's min and max, in time order.
  std::deque<double> t, v;
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    t.push_back(0.01 * i);
    v.push_back(noise(prng));
  }
  QList<QPointF> points;
  decimateLive(t, v, 0.0, 10.0, 20, &points);
  QVERIFY(points.size() <= 40);
  for (int col = 0; col < 20; ++col) {
    double lo = 1e9, hi = -1e9;
    for (int i = col * 50; i < col * 50 + 50; ++i) {
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
    }
    double seen_lo = 1e9, seen_hi = -1e9;
    for (const QPointF& p : points) {
      if (p.x() >= col * 0.5 - 1e-9 && p.x() < (col + 1) * 0.5 - 1e-9) {
        seen_lo = std::min(seen_lo, p.y());
        seen_hi = std::max(seen_hi, p.y());
      }
    }
    QCOMPARE(seen_lo, lo);
    QCOMPARE(seen_hi, hi);
  }
  for (int i = 1; i < points.size(); ++i) QVERIFY(points[i].x() >= points[i - 1].x());
  // Few samples: drawn as they are.
  decimateLive(t, v, 9.0, 10.0, 200, &points);
  QCOMPARE(points.size(), 100);
}

void LivePanelTest::screenshotOnTheSimulator() {
  Workbench workbench;
  AcquisitionController* c = workbench.acquisitions();
  LiveSettings s = c->settings();
  s.argument = QStringLiteral("calibration");  // the hand tumble: every curve moves
  s.folder = dir_.filePath(QStringLiteral("shot"));
  QVERIFY(c->setSettings(s).ok());
  MainWindow w(&workbench);
  w.resize(1500, 900);
  w.views().inspector_dock->hide();
  w.show();
  w.actions().live->trigger();
  c->connectSource();
  QVERIFY(QTest::qWaitFor([&] { return c->state() == State::kConnected; }, kWaitMs));
  workbench.processingState()->setCalibration(*c->simulatorTruth(),
                                              {CalibrationSource::Kind::kFile, "truth.json", ""});
  QVERIFY(c->start().ok());
  QVERIFY(c->startRecording().ok());
  QVERIFY(QTest::qWaitFor([&] { return c->latestTime() >= 5.0; }, kWaitMs));
  QTest::qWait(100);
  const QImage image = w.grab().toImage();
  QVERIFY(pixelsNear(image, kAxisXColour) > 200);
  QVERIFY(pixelsNear(image, kAxisZColour) > 200);
  QVERIFY(image.save(QDir(out_).filePath(QStringLiteral("live-panel.png"))));
  c->stop();
}

QTEST_MAIN(LivePanelTest)
#include "live_panel_test.moc"
