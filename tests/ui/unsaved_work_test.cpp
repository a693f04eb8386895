// Work is never dropped without a word: opening another session, or quitting, with markers,
// cursors, a range, options or a calibration that were not saved asks Save / Discard / Cancel
// (Cancel keeps everything; Discard goes on; Save saves the project, then goes on); nothing
// unsaved, nothing asked. The window's size and docks come back as they were closed.
#include <QDockWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "test_support.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"

using namespace geste;
using namespace geste::app;

namespace {

constexpr int kWaitMs = 20000;

QString sampleFile(const char* name) {
  return QDir(QStringLiteral(GESTE_SOURCE_DATA_DIR)).filePath(QString::fromLatin1(name));
}

// Opens `path` and waits until it is shown and its work is the "saved" state.
bool openAndWait(MainWindow& window, const QString& path) {
  QSignalSpy loaded(window.workbench()->sessions(), &SessionController::loaded);
  window.workbench()->sessions()->open(path);
  if (!loaded.wait(kWaitMs)) return false;
  QTest::qWait(20);  // the loaded slots' follow-ups (the baseline is taken after them)
  return !window.workbench()->projects()->hasUnsavedChanges();
}

}  // namespace

class UnsavedWorkTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
    QCoreApplication::setApplicationName(QStringLiteral("unsaved_work_test"));
  }
  void init() { QSettings().clear(); }
  void cleanup() { test::closeMessageBoxes(); }
  void nothingUnsavedOpensWithoutAsking();
  void cancelKeepsTheSessionAndItsMarkers();
  void discardOpensTheOtherSession();
  void saveWritesTheProjectThenOpens();
  void quittingAsksAndCancelKeepsTheWindow();
  void theLayoutComesBackAsItWasClosed();
};

void UnsavedWorkTest::nothingUnsavedOpensWithoutAsking() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndWait(window, sampleFile("static-poses.txt")));
  QVERIFY(openAndWait(window, sampleFile("archery-draw.txt")));
  QVERIFY(test::visibleMessageBox(QStringLiteral("unsavedWorkBox")) == nullptr);
}

void UnsavedWorkTest::cancelKeepsTheSessionAndItsMarkers() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndWait(window, sampleFile("static-poses.txt")));
  workbench.tools()->addMarker(3.0, QStringLiteral("Hold"));
  QVERIFY(workbench.projects()->hasUnsavedChanges());
  QSignalSpy started(workbench.sessions(), &SessionController::loadingStarted);
  workbench.sessions()->open(sampleFile("archery-draw.txt"));
  QVERIFY(test::answerUnsavedWork(QMessageBox::Cancel));
  QTest::qWait(50);
  QCOMPARE(started.count(), 0);
  QVERIFY(workbench.sessions()->current()->session->source_path.ends_with("static-poses.txt"));
  QCOMPARE(workbench.tools()->markers()->markers().size(), std::size_t{1});
  // Removing the marker again is nothing to save.
  workbench.tools()->markers()->clear();
  QVERIFY(!workbench.projects()->hasUnsavedChanges());
}

void UnsavedWorkTest::discardOpensTheOtherSession() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndWait(window, sampleFile("static-poses.txt")));
  workbench.tools()->placeCursorA(2.0);
  QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
  workbench.sessions()->open(sampleFile("archery-draw.txt"));
  QVERIFY(test::answerUnsavedWork(QMessageBox::Discard));
  QVERIFY(loaded.wait(kWaitMs));
  QVERIFY(workbench.sessions()->current()->session->source_path.ends_with("archery-draw.txt"));
}

void UnsavedWorkTest::saveWritesTheProjectThenOpens() {
  QTemporaryDir dir;
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndWait(window, sampleFile("static-poses.txt")));
  const QString project = dir.filePath(QStringLiteral("poses.geste"));
  QSignalSpy saved(workbench.projects(), &ProjectController::saved);
  workbench.projects()->save(project);  // the project has a file: Save needs no dialog
  QVERIFY(saved.wait(kWaitMs));
  workbench.tools()->addMarker(5.0, QStringLiteral("Release"));
  QVERIFY(workbench.projects()->hasUnsavedChanges());
  QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
  workbench.sessions()->open(sampleFile("archery-draw.txt"));
  QVERIFY(test::answerUnsavedWork(QMessageBox::Save));
  QVERIFY(loaded.wait(kWaitMs));
  QCOMPARE(saved.count(), 2);
  const auto document = readProjectFile(project.toStdString());
  QVERIFY(document.ok());
  QCOMPARE(document->markers.size(), std::size_t{1});
  QCOMPARE(document->markers.front().name, QStringLiteral("Release"));
}

void UnsavedWorkTest::quittingAsksAndCancelKeepsTheWindow() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QVERIFY(openAndWait(window, sampleFile("static-poses.txt")));
  workbench.tools()->addMarker(3.0, QStringLiteral("Hold"));
  QTimer::singleShot(0, [] { QVERIFY(test::answerUnsavedWork(QMessageBox::Cancel)); });
  QVERIFY(!window.close());
  QTest::qWait(50);
  QVERIFY(window.isVisible());
  QTimer::singleShot(0, [] { QVERIFY(test::answerUnsavedWork(QMessageBox::Discard)); });
  window.close();
  QTRY_VERIFY_WITH_TIMEOUT(!window.isVisible(), kWaitMs);
}

void UnsavedWorkTest::theLayoutComesBackAsItWasClosed() {
  QRect geometry;
  {
    Workbench workbench;
    MainWindow window(&workbench);
    window.show();
    window.resize(1100, 700);
    window.views().inspector_dock->hide();
    QVERIFY(window.close());
    geometry = window.geometry();
  }
  Workbench workbench;
  MainWindow window(&workbench);
  window.restoreLayout();
  window.show();
  QCOMPARE(window.size(), geometry.size());
  QVERIFY(window.views().inspector_dock->isHidden());
  QVERIFY(!window.views().work_dock->isHidden());
}

QTEST_MAIN(UnsavedWorkTest)
#include "unsaved_work_test.moc"
