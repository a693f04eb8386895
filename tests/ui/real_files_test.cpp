// The window on real files through the real readers (io::readSession): the formats open into
// the right charts and status line, a broken file says where it is broken, and the sample
// sessions shipped in data/ all open.
#include <QDir>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QtTest>
#include <algorithm>

#include "ui/controllers/session_controller.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/views/time_plots_view.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 20000;

QString testFile(const char* relative) {
  return QDir(QStringLiteral(GESTE_TEST_DATA_DIR)).filePath(QString::fromLatin1(relative));
}

// Opens `path` in a fresh window and waits for the outcome.
struct Opened {
  Workbench workbench;
  SessionController& controller = *workbench.sessions();
  MainWindow window{&workbench};
  bool loaded = false;
  QString error;
  explicit Opened(const QString& path, io::ReadOptions options = {}) {
    QObject::connect(&controller, &SessionController::loaded, [this] { loaded = true; });
    QObject::connect(&controller, &SessionController::failed,
                     [this](const Error& e) { error = QString::fromStdString(e.toString()); });
    window.show();
    controller.openWith(path, std::move(options));
    QTRY_VERIFY_WITH_TIMEOUT(loaded || !error.isEmpty(), kWaitMs);
    QTest::qWait(20);  // the charts' first layout
  }
  std::vector<QString> chartTitles() const {
    std::vector<QString> titles;
    for (ChannelChartView* c : window.views().plots->charts()) titles.push_back(c->chart()->title());
    return titles;
  }
};

const std::vector<QString> kMedallionCharts = {
    QStringLiteral("Accelerometer"), QStringLiteral("Magnetometer"), QStringLiteral("Supply")};
}  // namespace

class RealFilesTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void cleanup() { test::closeMessageBoxes(); }
  void niTextOpensIntoTheMedallionCharts();
  void frenchNiTextOpensToo();
  void lvmOpens();
  void csvWithoutVccHasNoSupplyChart();
  void readerWarningsShowInTheStatusLine();
  void brokenFileSaysWhereItIsBroken();
  void damagedRowsCanBeSkippedFromTheErrorBox();
  void fileWithoutTimeNeedsARate();
  void sampleSessionsOpen();
  void archeryDrawShowsTheRelease();
};

void RealFilesTest::niTextOpensIntoTheMedallionCharts() {
  Opened o(testFile("ni-text/english_200hz.txt"));
  QVERIFY2(o.loaded, qPrintable(o.error));
  QCOMPARE(o.chartTitles(), kMedallionCharts);
  // 12 rows at 200 Hz.
  QCOMPARE(o.window.views().summary->text(),
           QStringLiteral("NI text · 200 Hz · 60 ms · 7 channels"));
  const auto* az = o.window.views().plots->charts()[0]->series()[2];
  QCOMPARE(az->count(), 12);  // so few samples are drawn as they are
  QCOMPARE(az->at(0), QPointF(0.0, 3.1405519));
  QCOMPARE(o.window.windowTitle(), QStringLiteral("english_200hz.txt — Geste workbench"));
}

void RealFilesTest::frenchNiTextOpensToo() {
  Opened o(testFile("ni-text/french_200hz.txt"));
  QVERIFY2(o.loaded, qPrintable(o.error));
  QCOMPARE(o.chartTitles(), kMedallionCharts);
  QCOMPARE(o.window.views().plots->charts()[0]->series()[2]->at(0), QPointF(0.0, 3.1405519));
}

void RealFilesTest::lvmOpens() {
  Opened o(testFile("lvm/daqmx_seven_channels.lvm"));
  QVERIFY2(o.loaded, qPrintable(o.error));
  QCOMPARE(o.chartTitles(), kMedallionCharts);
  QVERIFY(o.window.views().summary->text().startsWith(QStringLiteral("LabVIEW LVM · ")));
}

void RealFilesTest::csvWithoutVccHasNoSupplyChart() {
  Opened o(testFile("csv/plain.csv"));
  QVERIFY2(o.loaded, qPrintable(o.error));
  QCOMPARE(o.chartTitles(),
           (std::vector<QString>{QStringLiteral("Accelerometer"), QStringLiteral("Magnetometer")}));
  QVERIFY(o.window.views().summary->text().startsWith(QStringLiteral("CSV · 50 Hz · ")));
}

void RealFilesTest::readerWarningsShowInTheStatusLine() {
  Opened o(testFile("ni-text/daqmx_dev1_ai.txt"));  // Dev1/ai0..6: medallion order, warned
  QVERIFY2(o.loaded, qPrintable(o.error));
  QCOMPARE(o.chartTitles(), kMedallionCharts);
  QVERIFY(o.window.views().summary->text().contains(QStringLiteral("warning")));
  QVERIFY(!o.window.views().summary->toolTip().isEmpty());
}

void RealFilesTest::brokenFileSaysWhereItIsBroken() {
  Opened o(testFile("ni-text/bad_text_cell.txt"));
  QVERIFY(!o.loaded);
  QTRY_VERIFY(test::visibleMessageBox(QStringLiteral("sessionErrorBox")));
  const QString text =
      test::visibleMessageBox(QStringLiteral("sessionErrorBox"))->informativeText();
  QVERIFY2(text.contains(QStringLiteral("bad_text_cell.txt:9:20: expected a number")),
           qPrintable(text));
  QVERIFY(text.contains(QStringLiteral("\"2.5O08744\"")));
  for (const char* bad : {"ni-text/bad_binary.txt", "ni-text/bad_nan.txt", "lvm/bad_ragged_row.lvm",
                          "ni-text/bad_no_numbers.txt"}) {
    test::closeMessageBoxes();
    Opened broken(testFile(bad));
    QVERIFY2(!broken.loaded, bad);
    QTRY_VERIFY(test::visibleMessageBox(QStringLiteral("sessionErrorBox")));
  }
}

void RealFilesTest::damagedRowsCanBeSkippedFromTheErrorBox() {
  // A cell garbled on line 9: the box offers to skip it, and the session then opens with the
  // row left out, counted in the status line and listed in its tooltip.
  Opened o(testFile("ni-text/bad_text_cell.txt"));
  QVERIFY(!o.loaded);
  QTRY_VERIFY(test::visibleMessageBox(QStringLiteral("sessionErrorBox")));
  QMessageBox* box = test::visibleMessageBox(QStringLiteral("sessionErrorBox"));
  auto* skip = box->findChild<QPushButton*>(QStringLiteral("skipBadRowsButton"));
  QVERIFY(skip != nullptr);
  QCOMPARE(skip->text(), QStringLiteral("Skip damaged rows and open"));
  QSignalSpy loaded(&o.controller, &SessionController::loaded);
  skip->click();
  QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, kWaitMs);
  QVERIFY(o.controller.currentReadOptions().skip_bad_rows);
  const Session& s = *o.controller.current()->session;
  QCOMPARE(s.skipped_rows, std::size_t{1});
  const QString summary = o.window.views().summary->text();
  QVERIFY2(summary.contains(QStringLiteral("1 damaged row skipped")), qPrintable(summary));
  const QString tip = o.window.views().summary->toolTip();
  QVERIFY2(tip.contains(QStringLiteral("bad_text_cell.txt:9:20: skipped a damaged row")),
           qPrintable(tip));
  // The workbench's words for the option, never the CLI's flag.
  QVERIFY2(!tip.contains(QStringLiteral("--skip-bad-rows")), qPrintable(tip));
  // A file damaged in its header is not offered the button: no row of it can be trusted.
  test::closeMessageBoxes();
  Opened header(testFile("ni-text/bad_binary.txt"));
  QTRY_VERIFY(test::visibleMessageBox(QStringLiteral("sessionErrorBox")));
  QVERIFY(!test::visibleMessageBox(QStringLiteral("sessionErrorBox"))
               ->findChild<QPushButton*>(QStringLiteral("skipBadRowsButton")));
}

void RealFilesTest::fileWithoutTimeNeedsARate() {
  {
    Opened o(testFile("ni-text/headerless_7ch.txt"));
    QVERIFY(!o.loaded);
    QVERIFY2(o.error.contains(QStringLiteral("rate")), qPrintable(o.error));
  }
  test::closeMessageBoxes();
  io::ReadOptions options;
  options.rate_hz = 100.0;  // geste-workbench --rate 100
  Opened o(testFile("ni-text/headerless_7ch.txt"), options);
  QVERIFY2(o.loaded, qPrintable(o.error));
  QVERIFY(o.window.views().summary->text().contains(QStringLiteral("100 Hz")));
}

void RealFilesTest::sampleSessionsOpen() {
  // Every session data/README.md ships opens, into charts.
  const QDir data(QStringLiteral(GESTE_SOURCE_DATA_DIR));
  const QStringList sessions = data.entryList(
      {QStringLiteral("*.txt"), QStringLiteral("*.lvm"), QStringLiteral("*.csv")}, QDir::Files);
  QVERIFY2(sessions.size() >= 6, qPrintable(sessions.join(QLatin1Char(' '))));
  for (const QString& name : sessions) {
    Opened o(data.filePath(name));
    QVERIFY2(o.loaded, qPrintable(name + QStringLiteral(": ") + o.error));
    QCOMPARE(o.chartTitles(), kMedallionCharts);
  }
}

void RealFilesTest::archeryDrawShowsTheRelease() {
  // The coach's sample (French NI text): the ≈ 5 g release jolt lasts 20 ms, 4 samples at
  // 200 Hz, yet the full-session view must still show its peak (min/max decimation).
  Opened o(
      QDir(QStringLiteral(GESTE_SOURCE_DATA_DIR)).filePath(QStringLiteral("archery-draw.txt")));
  QVERIFY2(o.loaded, qPrintable(o.error));
  QVERIFY(o.window.views().summary->text().startsWith(QStringLiteral("NI text · 200 Hz · ")));
  const auto& session = *o.controller.current()->session;
  const std::vector<double>& ax = session.find("ax")->values;
  const double peak = *std::max_element(ax.begin(), ax.end());
  const double low = *std::min_element(ax.begin(), ax.end());
  const QLineSeries* drawn = o.window.views().plots->charts()[0]->series()[0];
  QVERIFY(drawn->count() < static_cast<int>(ax.size()));  // decimated, not drawn sample by sample
  double drawn_peak = -1e300;
  double drawn_low = 1e300;
  for (const QPointF& p : drawn->points()) {
    drawn_peak = std::max(drawn_peak, p.y());
    drawn_low = std::min(drawn_low, p.y());
  }
  QCOMPARE(drawn_peak, peak);
  QCOMPARE(drawn_low, low);
}

QTEST_MAIN(RealFilesTest)
#include "real_files_test.moc"
