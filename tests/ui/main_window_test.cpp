// The first workbench window end to end, offscreen: opening (argument, dialog, drop) shows
// the charts and the status line; a bad file gives an error dialog and never a crash; Cancel
// leaves no session and no dialog; a second file replaces the first.
#include "ui/views/main_window.h"
#include "ui/workbench.h"

#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QUrl>
#include <QtTest>
#include <random>

#include "ui/controllers/session_controller.h"
#include "ui/plot/channel_groups.h"
#include "ui/screenshot.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/progress_strip.h"
#include "ui/views/start_page.h"
#include "ui/views/time_plots_view.h"
#include "core/common/version.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 10000;

bool showsPlots(const MainWindow& w) {
  return qobject_cast<QStackedWidget*>(w.centralWidget())->currentWidget() == w.views().plots;
}

// Pixels close to `colour` in the image (the curves are drawn in exactly these colours).
int pixelsNear(const QImage& image, const QColor& colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) < 40 && std::abs(c.green() - colour.green()) < 40 &&
           std::abs(c.blue() - colour.blue()) < 40;
    }
  }
  return n;
}
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanup();
  void startsOnTheStartPage();
  void loadShowsChartsAndStatus();
  void progressBarShowsWhileReading();
  void failureShowsAnErrorDialog();
  void badFilesNeverCrash();
  void cancelLeavesNoSessionAndNoDialog();
  void dropOpensTheFile();
  void dropRefusesWhatIsNotOneLocalFile();
  void dropOnAChartReachesTheWindow();
  void secondFileReplacesTheFirst();
  void openActionOpensTheChosenFile();
  void resetZoomShowsTheWholeSession();
  void aboutShowsTheVersions();
  void screenshotShowsTheCurves();

 private:
  SessionController::Loader twoSessions() const;
  QTemporaryDir dir_;
};

void MainWindowTest::initTestCase() {
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QVERIFY(dir_.isValid());
}

void MainWindowTest::cleanup() { test::closeMessageBoxes(); }

SessionController::Loader MainWindowTest::twoSessions() const {
  return test::pathLoader({{"a.txt", test::medallionSession(20'000, 1000.0)},
                           {"b.txt", test::genericSession(500, 2, 50.0)}});
}

void MainWindowTest::startsOnTheStartPage() {
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  QVERIFY(!showsPlots(window));
  QVERIFY(window.views().start_page->isVisible());
  QVERIFY(!window.actions().reset_zoom->isEnabled());
  QCOMPARE(window.windowTitle(), QStringLiteral("Geste workbench"));
}

void MainWindowTest::loadShowsChartsAndStatus() {
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  workbench.sessions()->open(QStringLiteral("/sessions/a.txt"));
  QTRY_COMPARE_WITH_TIMEOUT(window.views().plots->charts().size(), std::size_t{3}, kWaitMs);
  QVERIFY(showsPlots(window));
  QCOMPARE(window.views().summary->text(),
           QStringLiteral("Simulated · 1000 Hz · 20.0 s · 7 channels"));
  QCOMPARE(window.windowTitle(), QStringLiteral("a.txt — Geste workbench"));
  QVERIFY(window.actions().reset_zoom->isEnabled());
  QVERIFY(!window.views().load_progress->isVisible());
  int series = 0;
  for (ChannelChartView* c : window.views().plots->charts())
    series += static_cast<int>(c->series().size());
  QCOMPARE(series, 7);
}

void MainWindowTest::progressBarShowsWhileReading() {
  auto probe = std::make_shared<test::SlowLoaderProbe>();
  Workbench workbench(
      test::slowLoader(test::medallionSession(1000, 100.0), 60, 10, probe));
  MainWindow window(&workbench);
  window.show();
  workbench.sessions()->open(QStringLiteral("slow.txt"));
  QVERIFY(window.views().load_progress->isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(window.views().load_progress->bar()->value() > 0, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(showsPlots(window), kWaitMs);
  QVERIFY(!window.views().load_progress->isVisible());
  QVERIFY(!probe->observed_cancel);
}

void MainWindowTest::failureShowsAnErrorDialog() {
  const Error error = Error::at("/sessions/broken.txt", 3, 14, "a number", "\"1,2.3\"");
  Workbench workbench(test::failingLoader(error));
  MainWindow window(&workbench);
  window.show();
  workbench.sessions()->open(QStringLiteral("/sessions/broken.txt"));
  QTRY_VERIFY_WITH_TIMEOUT(test::visibleMessageBox(QStringLiteral("sessionErrorBox")), kWaitMs);
  QMessageBox* box = test::visibleMessageBox(QStringLiteral("sessionErrorBox"));
  QVERIFY(box->text().contains(QStringLiteral("broken.txt")));
  QVERIFY(box->informativeText().contains(
      QStringLiteral("/sessions/broken.txt:3:14: expected a number, found \"1,2.3\"")));
  QVERIFY(box->informativeText().contains(QStringLiteral("text editor")));  // what to do
  QVERIFY(!showsPlots(window));
  // Closing it from a timer, as a user would, leaves the window usable.
  QTimer::singleShot(0, box, &QMessageBox::accept);
  QTRY_VERIFY(!test::visibleMessageBox(QStringLiteral("sessionErrorBox")));
  QVERIFY(!window.views().load_progress->isVisible());
}

void MainWindowTest::badFilesNeverCrash() {
  // The real reader (io::readSession): a missing file, an empty one, binary garbage, a folder.
  const QString empty = dir_.filePath(QStringLiteral("empty.txt"));
  const QString binary = dir_.filePath(QStringLiteral("binary.txt"));
  QFile(empty).open(QIODevice::WriteOnly);
  {
    QFile f(binary);
    QVERIFY(f.open(QIODevice::WriteOnly));
    std::mt19937 prng(42);
    QByteArray bytes(64 * 1024, '\0');
    for (char& b : bytes) b = static_cast<char>(prng() & 0xFF);
    f.write(bytes);
  }
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  for (const QString& path :
       {dir_.filePath(QStringLiteral("missing.txt")), empty, binary, dir_.path()}) {
    QSignalSpy failed(workbench.sessions(), &SessionController::failed);
    workbench.sessions()->open(path);
    QTRY_VERIFY_WITH_TIMEOUT(test::visibleMessageBox(QStringLiteral("sessionErrorBox")), kWaitMs);
    QCOMPARE(failed.count(), 1);
    const QString text =
        test::visibleMessageBox(QStringLiteral("sessionErrorBox"))->informativeText();
    QVERIFY2(!text.trimmed().isEmpty(), qPrintable(path));
    QCOMPARE(test::closeMessageBoxes(), 1);
    QVERIFY(!showsPlots(window));
  }
}

void MainWindowTest::cancelLeavesNoSessionAndNoDialog() {
  auto probe = std::make_shared<test::SlowLoaderProbe>();
  Workbench workbench(
      test::slowLoader(test::medallionSession(1000, 100.0), 5000, 5, probe));
  MainWindow window(&workbench);
  window.show();
  QSignalSpy progress(workbench.sessions(), &SessionController::progress);
  workbench.sessions()->open(QStringLiteral("long.txt"));
  QVERIFY(progress.wait(kWaitMs));
  QVERIFY(window.views().load_progress->isVisible());
  QTest::mouseClick(window.views().load_progress->cancelButton(), Qt::LeftButton);
  QVERIFY(!window.views().load_progress->isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(probe->observed_cancel.load(), kWaitMs);
  QTest::qWait(100);
  QVERIFY(!workbench.sessions()->current());
  QVERIFY(!showsPlots(window));
  QCOMPARE(test::closeMessageBoxes(), 0);
}

void MainWindowTest::dropOpensTheFile() {
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(QStringLiteral("/drops/a.txt"))});
  const QPoint at(400, 300);
  QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  QVERIFY(drop.isAccepted());
  QTRY_COMPARE_WITH_TIMEOUT(window.views().plots->charts().size(), std::size_t{3}, kWaitMs);
  QCOMPARE(workbench.sessions()->current()->session->source_path, std::string("/drops/a.txt"));
}

void MainWindowTest::dropRefusesWhatIsNotOneLocalFile() {
  QMimeData two;
  two.setUrls({QUrl::fromLocalFile(QStringLiteral("/a.txt")),
               QUrl::fromLocalFile(QStringLiteral("/b.txt"))});
  QMimeData remote;
  remote.setUrls({QUrl(QStringLiteral("https://example.org/a.txt"))});
  QMimeData text;
  text.setText(QStringLiteral("/a.txt"));
  QVERIFY(droppedSessionPath(&two).isEmpty());
  QVERIFY(droppedSessionPath(&remote).isEmpty());
  QVERIFY(droppedSessionPath(&text).isEmpty());
  QMimeData one;
  one.setUrls({QUrl::fromLocalFile(QStringLiteral("/x/é.txt"))});
  QCOMPARE(droppedSessionPath(&one), QStringLiteral("/x/é.txt"));

  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  QSignalSpy started(workbench.sessions(), &SessionController::loadingStarted);
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &two, Qt::LeftButton, Qt::NoModifier);
  enter.setAccepted(false);
  QApplication::sendEvent(&window, &enter);
  QVERIFY(!enter.isAccepted());
  QCOMPARE(started.count(), 0);
}

void MainWindowTest::dropOnAChartReachesTheWindow() {
  // Qt gives a drag to the widget under the pointer that accepts drops, walking up its
  // parents (QWidgetWindow's findDnDTarget); a chart (a QGraphicsView) must not take it.
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  workbench.sessions()->open(QStringLiteral("a.txt"));
  QTRY_VERIFY_WITH_TIMEOUT(showsPlots(window), kWaitMs);
  ChannelChartView* chart = window.views().plots->charts()[1];
  for (const QPointF at : {chart->plotRect().center(), QPointF(5.0, 5.0)}) {
    QWidget* w = window.childAt(chart->viewport()->mapTo(&window, at.toPoint()));
    QVERIFY(w != nullptr);
    while (w != nullptr && !w->acceptDrops()) w = w->parentWidget();
    QCOMPARE(w, static_cast<QWidget*>(&window));
  }
}

void MainWindowTest::secondFileReplacesTheFirst() {
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  workbench.sessions()->open(QStringLiteral("a.txt"));
  QTRY_COMPARE_WITH_TIMEOUT(window.views().plots->charts().size(), std::size_t{3}, kWaitMs);
  QPointer<ChannelChartView> old = window.views().plots->charts().front();
  workbench.sessions()->open(QStringLiteral("b.txt"));
  QTRY_COMPARE_WITH_TIMEOUT(window.views().plots->charts().size(), std::size_t{2}, kWaitMs);
  QVERIFY(old.isNull());  // the first session's charts are gone, not hidden
  QCOMPARE(window.views().plots->charts()[0]->chart()->title(), QStringLiteral("ch1"));
  QCOMPARE(window.views().summary->text(), QStringLiteral("CSV · 50 Hz · 10.0 s · 2 channels"));
  QCOMPARE(window.windowTitle(), QStringLiteral("b.txt — Geste workbench"));
  QVERIFY(std::abs(workbench.timeWindow()->full().end_s - 9.98) < 1e-9);
}

void MainWindowTest::openActionOpensTheChosenFile() {
  const QString path = dir_.filePath(QStringLiteral("a.txt"));
  {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("placeholder: the injected loader serves this path\n");
  }
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  QCOMPARE(window.actions().open->shortcut(), QKeySequence(QKeySequence::Open));
  window.actions().open->trigger();
  QFileDialog* dialog = nullptr;
  QTRY_VERIFY((dialog = window.findChild<QFileDialog*>()) != nullptr && dialog->isVisible());
  dialog->selectFile(path);
  static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept, as the Open button does
  QTRY_COMPARE_WITH_TIMEOUT(window.views().plots->charts().size(), std::size_t{3}, kWaitMs);
  QCOMPARE(QString::fromStdString(workbench.sessions()->current()->session->source_path), path);
}

void MainWindowTest::resetZoomShowsTheWholeSession() {
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  workbench.sessions()->open(QStringLiteral("a.txt"));
  QTRY_VERIFY_WITH_TIMEOUT(showsPlots(window), kWaitMs);
  workbench.timeWindow()->setVisible({2.0, 3.0});
  QCOMPARE(window.views().plots->charts()[1]->timeAxis()->min(), 2.0);
  QVERIFY(window.actions().reset_zoom->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_0)));
  window.actions().reset_zoom->trigger();
  QCOMPARE(workbench.timeWindow()->visible(), workbench.timeWindow()->full());
  for (ChannelChartView* c : window.views().plots->charts()) {
    QCOMPARE(c->timeAxis()->min(), 0.0);
    QVERIFY(std::abs(c->timeAxis()->max() - 19.999) < 1e-9);
  }
}

void MainWindowTest::aboutShowsTheVersions() {
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.show();
  QAction* about = nullptr;
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->text().contains(QStringLiteral("About"))) about = a;
  }
  QVERIFY(about != nullptr);
  about->trigger();
  QTRY_VERIFY(test::visibleMessageBox(QStringLiteral("aboutBox")));
  const QString text = test::visibleMessageBox(QStringLiteral("aboutBox"))->text();
  QVERIFY(text.contains(QString::fromLatin1(kVersion)));
  QVERIFY(text.contains(QString::fromLatin1(qVersion())));
}

void MainWindowTest::screenshotShowsTheCurves() {
  Workbench workbench(twoSessions());
  MainWindow window(&workbench);
  window.resize(1400, 900);
  window.show();
  const QString png = dir_.filePath(QStringLiteral("shots/window.png"));
  int status = -1;
  captureAfterLoad(&window, workbench.sessions(), png, [&status](int s) { status = s; });
  workbench.sessions()->open(QStringLiteral("a.txt"));
  QTRY_COMPARE_WITH_TIMEOUT(status, 0, kWaitMs);
  const QImage image(png);
  QCOMPARE(image.size(), QSize(1400, 900));
  // Each axis colour really reaches the screen (curves drawn, not empty charts).
  QVERIFY(pixelsNear(image, kAxisXColour) > 200);
  QVERIFY(pixelsNear(image, kAxisYColour) > 200);
  QVERIFY(pixelsNear(image, kAxisZColour) > 200);
}

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
