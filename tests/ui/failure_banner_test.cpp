// FailureBanner (ui/views/failure_banner.h) over the plots: a run that fails says so where the
// user looks, in the workbench's words (no --flag), with the fix that works — a low-pass too
// long for a short session offers the longest order the session allows, and taking it gives a
// run that succeeds and hides the banner; a session without a calibration gets a notice whose
// button is the window's own Load calibration action; the banner goes when the run succeeds.
#include "ui/views/failure_banner.h"

#include <QAction>
#include <QToolButton>
#include <QtTest>

#include "core/dsp/lowpass_fit.h"
#include "core/model/calibration_json.h"
#include "test_support.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/models/option_words.h"
#include "ui/models/processing_state.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"

using namespace geste;
using namespace geste::app;

namespace {

constexpr int kWaitMs = 30000;

Calibration sampleCalibration() {
  auto c = readCalibrationFile(GESTE_SOURCE_DATA_DIR "/calibration-tumble.truth-calibration.json");
  if (!c) qFatal("%s", c.error().toString().c_str());
  return std::move(*c);
}

QStringList buttonTexts(const FailureBanner* banner) {
  QStringList texts;
  for (const QToolButton* b : banner->fixButtons()) texts << b->text();
  return texts;
}

}  // namespace

class FailureBannerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
    QCoreApplication::setApplicationName(QStringLiteral("failure_banner_test"));
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  }
  void cleanup() { test::closeMessageBoxes(); }
  void aFilterTooLongOffersTheLongestThatFits();
  void noCalibrationOffersToLoadOne();
};

void FailureBannerTest::aFilterTooLongOffersTheLongestThatFits() {
  Workbench workbench(test::fixedLoader(test::medallionSession(10, 200.0)));
  MainWindow window(&workbench);
  window.resize(1200, 800);
  window.show();
  ProcessingState* state = workbench.processingState();
  state->setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  pipeline::FilterOptions filter = state->options().filter;
  filter.lowpass_hz = 2.0;  // order 5 pads 18 samples: 10 are too few
  state->setFilter(filter);
  QSignalSpy failed(workbench.processing(), &ProcessingController::failed);
  workbench.sessions()->open(QStringLiteral("short.txt"));
  QVERIFY(failed.wait(kWaitMs));

  FailureBanner* banner = window.views().failure_banner;
  QTRY_VERIFY(banner->isVisible());
  const QString text = banner->text();
  QVERIFY2(!text.contains(QStringLiteral("--")), qPrintable(text));
  QVERIFY2(text.contains(WorkbenchWords::name(Option::kLowpass)), qPrintable(text));
  // The order offered is the core's answer for these 10 samples, not a number of this test's.
  const auto fit = dsp::fitLowpass(10, 200.0, 2.0, 5);
  QVERIFY(fit.ok() && !fit->padFits() && fit->max_order >= 1);
  const QString use_order = QStringLiteral("Use order %1").arg(fit->max_order);
  const QStringList buttons = buttonTexts(banner);
  QVERIFY2(buttons.contains(use_order), qPrintable(buttons.join(QLatin1Char('|'))));
  QVERIFY(buttons.contains(QStringLiteral("Turn the low-pass off")));

  QSignalSpy finished(workbench.processing(), &ProcessingController::finished);
  for (QToolButton* b : banner->fixButtons()) {
    if (b->text() == use_order) b->click();
  }
  QCOMPARE(state->options().filter.order, fit->max_order);
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(state->run() != nullptr);
  QVERIFY(!banner->isVisible());
}

void FailureBannerTest::noCalibrationOffersToLoadOne() {
  Workbench workbench(test::fixedLoader(test::medallionSession(400, 200.0)));
  MainWindow window(&workbench);
  window.resize(1200, 800);
  window.show();
  QSignalSpy blocked(workbench.processing(), &ProcessingController::blocked);
  workbench.sessions()->open(QStringLiteral("medallion.txt"));
  QVERIFY(blocked.wait(kWaitMs));
  FailureBanner* banner = window.views().failure_banner;
  QTRY_VERIFY(banner->isVisible());
  QVERIFY(buttonTexts(banner).contains(window.actions().load_calibration->text()));
  // A calibration arrives: the run succeeds and the notice goes.
  QSignalSpy finished(workbench.processing(), &ProcessingController::finished);
  workbench.processingState()->setCalibration(sampleCalibration(),
                                              {CalibrationSource::Kind::kFile, {}, {}});
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(!banner->isVisible());
  // Closing by hand hides it too.
  banner->showMessage(QStringLiteral("x"), {}, FailureBanner::Severity::kNotice);
  QVERIFY(banner->isVisible());
  banner->closeButton()->click();
  QVERIFY(!banner->isVisible());
}

QTEST_MAIN(FailureBannerTest)
#include "failure_banner_test.moc"
