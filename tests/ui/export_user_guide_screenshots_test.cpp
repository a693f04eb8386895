// The user guide's screenshots (docs/user-guide.md), rendered offscreen from the real window
// on the bundled samples: the start page, the coach's archery draw with cursors, a range and a
// marker, the operator's calibration computed from the tumble, the researcher's dynamic
// session with the Export dialog, and the window in French. As a test each shot must render
// with the plots' colours in it (not blank, not a start page where curves are expected);
// with GESTE_SCREENSHOT_DIR set (scripts: see docs/user-guide.md) the PNGs go there.
#include <QComboBox>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <QSettings>
#include <QImage>
#include <QTemporaryDir>

#include "ui/controllers/calibration_controller.h"
#include "ui/controllers/export_controller.h"
#include "ui/controllers/language_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/protocol_controller.h"
#include "ui/controllers/feedback_controller.h"
#include "ui/views/feedback_view.h"
#include "ui/controllers/tools_controller.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/models/time_window.h"
#include "ui/plot/channel_groups.h"
#include "ui/screenshot.h"
#include "ui/views/main_window.h"
#include "ui/views/work_panel.h"
#include "ui/workbench.h"
#include "ui/views/processing_panel.h"
#include "ui/views/protocol_panel.h"
#include <QDockWidget>
#include <QPushButton>
#include <QTableWidget>
#include "ui/views/result_plots.h"
#include <QComboBox>
#include <QDoubleSpinBox>
#include "export_fixture.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;
using namespace geste::app::test;

namespace {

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

bool settled(MainWindow& w) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < kFixtureWaitMs) {
    QTest::qWait(50);
    const auto run = w.workbench()->processingState()->run();
    if (run && run->session == w.workbench()->processing()->session() && !w.workbench()->processing()->isBusy()) {
      QTest::qWait(600);  // layouts, deferred redraws
      return true;
    }
  }
  return false;
}

bool openAndSettle(MainWindow& w, const QString& path) {
  SessionController* sessions = w.workbench()->sessions();
  QSignalSpy loaded(sessions, &SessionController::loaded);
  sessions->open(path);
  return loaded.wait(kFixtureWaitMs) && settled(w);
}

}  // namespace

class UserGuideScreenshotsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanup();
  void startPage();
  void coachArcheryDraw();
  void operatorCalibration();
  void researcherDynamicExport();
  void coachProtocolPanel();
  void coachFeedbackView();
  void frenchWindow();

 private:
  QString shot(const char* name) const { return out_ + QLatin1Char('/') + QLatin1String(name); }
  QTemporaryDir temporary_;
  QString out_;
};

void UserGuideScreenshotsTest::initTestCase() {
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("user_guide_screenshots"));
  QSettings().clear();
  out_ = qEnvironmentVariable("GESTE_SCREENSHOT_DIR", temporary_.path());
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
}

void UserGuideScreenshotsTest::cleanup() {
  closeMessageBoxes();
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void UserGuideScreenshotsTest::startPage() {
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1400, 900);
  w.show();
  QTest::qWait(300);
  QVERIFY(saveWidgetImage(&w, shot("start-page.png")));
  QImage image(shot("start-page.png"));
  QVERIFY(!image.isNull());
  QCOMPARE(pixelsNear(image, channelColour("ax")), 0);  // no curve yet
}

void UserGuideScreenshotsTest::coachArcheryDraw() {
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1400, 900);
  w.show();
  QVERIFY(openAndSettle(w, sampleFile("archery-draw.txt")));
  // data/archery-draw.truth.json: the anchor from 9 s, the 20 ms release at 12 s. Cursors on
  // both, the anchor selected (its statistics: how still the archer held), both named.
  workbench.timeWindow()->setVisible({7.5, 14.0});
  workbench.tools()->placeCursorA(9.0);
  workbench.tools()->placeCursorB(12.0);
  QVERIFY(workbench.tools()->selectRangeBetweenCursors());
  workbench.tools()->addMarker(9.0, QStringLiteral("Anchor"));
  workbench.tools()->addMarker(12.0, QStringLiteral("Release"));
  QTest::qWait(600);
  QVERIFY(saveWidgetImage(&w, shot("coach-archery.png")));
  QImage image(shot("coach-archery.png"));
  QVERIFY(pixelsNear(image, channelColour("ax")) > 200);
  QVERIFY(pixelsNear(image, channelColour("az")) > 200);
}

void UserGuideScreenshotsTest::operatorCalibration() {
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1400, 900);
  w.show();
  QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
  workbench.sessions()->open(sampleFile("calibration-tumble.txt"));
  QVERIFY(loaded.wait(kFixtureWaitMs));
  QSignalSpy computed(workbench.calibrations(), &CalibrationController::computeFinished);
  workbench.calibrations()->compute(sampleFile("calibration-tumble.txt"), calib::Method::kEllipsoid);
  QVERIFY(computed.wait(120000));
  QVERIFY(settled(w));
  QVERIFY(saveWidgetImage(&w, shot("operator-calibration.png")));
  QImage image(shot("operator-calibration.png"));
  QVERIFY(pixelsNear(image, channelColour("ax")) > 200);
}

void UserGuideScreenshotsTest::researcherDynamicExport() {
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1500, 1150);  // six motion charts: a tall screen
  w.show();
  QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
  workbench.sessions()->open(sampleFile("dynamic-z.txt"));
  QVERIFY(loaded.wait(kFixtureWaitMs));
  QVERIFY(settled(w));
  // As the researcher does it: in the Processing panel, dynamic about z, 2 kg; the calibrated
  // sensor-frame charts hidden (View > Plots) to give the motion's charts room.
  ProcessingPanel* panel = w.views().work_panel->processingPanel();
  panel->modeBox()->setCurrentIndex(1);
  panel->axisBox()->setCurrentIndex(static_cast<int>(attitude::FreeAxis::kZ));
  panel->massBox()->setValue(2.0);
  w.views().result_plots->setGroupShown(PlotGroup::kAcceleration, false);
  w.views().result_plots->setGroupShown(PlotGroup::kField, false);
  QTest::qWait(300);
  QVERIFY(settled(w));
  QCOMPARE(workbench.processingState()->result()->mode, pipeline::Mode::kDynamic);
  QVERIFY(saveWidgetImage(&w, shot("researcher-dynamic.png")));
  QImage image(shot("researcher-dynamic.png"));
  QVERIFY(pixelsNear(image, channelColour("ax")) > 200);
  workbench.tools()->placeCursorA(3.0);
  workbench.tools()->placeCursorB(8.0);
  QVERIFY(workbench.tools()->selectRangeBetweenCursors());
  w.actions().export_data->trigger();
  auto* dialog = w.findChild<ExportDialog*>();
  QVERIFY(dialog != nullptr);
  dialog->pathEdit()->setText(QStringLiteral("/home/researcher/dynamic-z-push.mat"));
  dialog->formatBox()->setCurrentIndex(
      dialog->formatBox()->findData(static_cast<int>(ExportFormat::kMat)));
  dialog->metadataBox()->setChecked(true);
  QTest::qWait(200);
  QVERIFY(saveWidgetImage(dialog, shot("export-dialog.png")));
  QVERIFY(!QImage(shot("export-dialog.png")).isNull());
  dialog->reject();
  w.views().result_plots->setGroupShown(PlotGroup::kAcceleration, true);  // remembered: put back
  w.views().result_plots->setGroupShown(PlotGroup::kField, true);
}

void UserGuideScreenshotsTest::coachProtocolPanel() {
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1500, 950);
  w.show();
  QVERIFY(openAndSettle(w, sampleFile("guided-lift.txt")));
  // As the coach does it: the Protocol tab, weight training with the bar's 40 kg
  // (data/guided-lift.truth.json), Run, then the third rep clicked.
  w.views().protocol_dock->raise();
  w.resizeDocks({w.views().protocol_dock}, {640}, Qt::Horizontal);
  ProtocolPanel* panel = w.views().protocol_panel;
  panel->protocolBox()->setCurrentIndex(
      panel->protocolBox()->findData(static_cast<int>(protocols::Protocol::kLifting)));
  panel->massBox()->setValue(40.0);
  QSignalSpy finished(workbench.protocols(), &ProtocolController::finished);
  panel->runButton()->click();
  QVERIFY(finished.wait(kFixtureWaitMs));
  QCOMPARE(panel->table()->rowCount(), 5);
  panel->table()->selectRow(2);
  QTest::qWait(600);
  QVERIFY(saveWidgetImage(&w, shot("protocol-panel.png")));
  QImage image(shot("protocol-panel.png"));
  QVERIFY(pixelsNear(image, channelColour("az")) > 200);  // the curves are drawn
}

void UserGuideScreenshotsTest::coachFeedbackView() {
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1500, 950);
  w.show();
  QVERIFY(openAndSettle(w, sampleFile("guided-lift.txt")));
  // The velocity-loss preset run over the set: its rep markers on the plots, the list, the
  // latency counters.
  w.views().feedback_dock->raise();
  w.resizeDocks({w.views().feedback_dock}, {560}, Qt::Horizontal);
  FeedbackView* view = w.views().feedback_view;
  view->presetBox()->setCurrentIndex(
      view->presetBox()->findData(QStringLiteral("lifting-velocity-loss")));
  QSignalSpy finished(workbench.feedback(), &FeedbackController::finished);
  view->runButton()->click();
  QVERIFY(finished.wait(kFixtureWaitMs));
  QVERIFY(view->decisions()->rowCount() > 0);
  QTest::qWait(600);
  QVERIFY(saveWidgetImage(&w, shot("feedback-view.png")));
  QVERIFY(pixelsNear(QImage(shot("feedback-view.png")), channelColour("az")) > 200);
}

void UserGuideScreenshotsTest::frenchWindow() {
  LanguageController::instance()->choose(LanguageController::Choice::kFrench);
  QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  Workbench workbench;
  MainWindow w(&workbench);
  w.resize(1400, 900);
  w.show();
  QVERIFY(openAndSettle(w, sampleFile("static-poses.txt")));
  QVERIFY(w.windowTitle().contains(QStringLiteral("Atelier Geste")));
  QVERIFY(saveWidgetImage(&w, shot("french-static-poses.png")));
  QVERIFY(pixelsNear(QImage(shot("french-static-poses.png")), channelColour("ax")) > 200);
}

QTEST_MAIN(UserGuideScreenshotsTest)
#include "export_user_guide_screenshots_test.moc"
