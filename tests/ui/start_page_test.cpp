// The start page's bundled samples (docs/workbench.md, "The first minute"): one button per sample session found in data/, in
// that order, none for a folder without them, and a click opens that session in the window.
#include "ui/views/start_page.h"

#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "ui/controllers/session_controller.h"
#include "ui/models/loaded_session.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/views/time_plots_view.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

class StartPageTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void cleanup() { test::closeMessageBoxes(); }

  void offersTheBundledSamplesInOrder() {
    StartPage page(nullptr, QStringLiteral(GESTE_SOURCE_DATA_DIR));
    QStringList names;
    for (const QPushButton* b : page.sampleButtons()) names << b->objectName();
    QCOMPARE(names, (QStringList{QStringLiteral("sample-archery-draw"),
                                 QStringLiteral("sample-static-poses"),
                                 QStringLiteral("sample-guided-lift"),
                                 QStringLiteral("sample-dynamic-z"),
                                 QStringLiteral("sample-magnetic-disturbance"),
                                 QStringLiteral("sample-calibration-tumble")}));
    QCOMPARE(page.sampleButtons().front()->text(), QStringLiteral("Archery draw"));
    QVERIFY(!page.sampleButtons().front()->toolTip().isEmpty());
  }

  void aClickAsksForThatSession() {
    StartPage page(nullptr, QStringLiteral(GESTE_SOURCE_DATA_DIR));
    QSignalSpy requested(&page, &StartPage::sampleRequested);
    page.sampleButtons().at(1)->click();
    QCOMPARE(requested.count(), 1);
    const QString path = requested.front().front().toString();
    QCOMPARE(QFileInfo(path).fileName(), QStringLiteral("static-poses.txt"));
    QVERIFY(QFileInfo::exists(path));
  }

  void aFolderWithoutSamplesShowsNoButtons() {
    QTemporaryDir empty;
    QVERIFY(empty.isValid());
    StartPage page(nullptr, empty.path());
    QVERIFY(page.sampleButtons().isEmpty());
    for (const QLabel* label : page.findChildren<QLabel*>()) {
      QVERIFY(!label->text().contains(QStringLiteral("sample")));
    }
  }

  void theWindowOpensTheSampleClicked() {
    Workbench workbench;  // the real readers
    SessionController& controller = *workbench.sessions();
    MainWindow window(&workbench);
    window.show();
    QVERIFY(!window.views().start_page->sampleButtons().isEmpty());
    QSignalSpy loaded(&controller, &SessionController::loaded);
    window.views().start_page->sampleButtons().front()->click();
    QVERIFY(loaded.wait(20000));
    auto session = loaded.front().front().value<std::shared_ptr<const LoadedSession>>();
    QVERIFY(session != nullptr);
    auto* pages = qobject_cast<QStackedWidget*>(window.centralWidget());
    QTRY_VERIFY_WITH_TIMEOUT(pages->currentWidget() == window.views().plots, 5000);
  }
};

QTEST_MAIN(StartPageTest)
#include "start_page_test.moc"
