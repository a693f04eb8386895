// The import dialog on real test files (tests/data): what it says was detected, the first rows
// as parsed (compared with the file's text), a corrected mapping reaching the session (the
// channel named ax holds the file's Ay column), a file without time asking for the rate, a
// bad mapping refused with a reason, the choice remembered per file pattern, and the dialog
// offered by itself when a plain open fails for want of a rate.
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "ui/controllers/import_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/dialogs/import_dialog.h"
#include "ui/models/import_settings.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "core/io/session_reader.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 20000;

QString testFile(const char* relative) {
  return QDir(QStringLiteral(GESTE_TEST_DATA_DIR)).filePath(QString::fromLatin1(relative));
}

const Channel* channel(const Session& s, const char* name) {
  for (const Channel& c : s.channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

// The file's data cells of line `line` (1-based), split on tabs.
QStringList fileCells(const QString& path, int line) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  const QList<QByteArray> lines = f.readAll().split('\n');
  return QString::fromUtf8(lines.value(line - 1)).trimmed().split(QLatin1Char('\t'));
}
}  // namespace

class ImportDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init() { QSettings().clear(); }
  void cleanup() { test::closeMessageBoxes(); }
  void showsWhatWasDetected();
  void frenchCsvIsCommaSeparatedWithDecimalCommas();
  void firstRowsAreShownAsParsed();
  void detectedMappingAddsNoColumnsOption();
  void correctedMappingReachesTheSession();
  void fileWithoutTimeAsksForTheRate();
  void nameTwiceIsRefusedWithAReason();
  void choiceIsRememberedPerFilePattern();
  void patternMakesDigitsAWildcard();
  void plainOpenWithoutRateOffersTheDialog();
  void unreadableFileSaysWhy();

 private:
  QTemporaryDir dir_;
};

void ImportDialogTest::initTestCase() {
  test::useOwnSettings();
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("import_dialog_test"));
  QVERIFY(dir_.isValid());
}

void ImportDialogTest::showsWhatWasDetected() {
  ImportDialog d(testFile("ni-text/english_200hz.txt"));
  QVERIFY(d.preview());
  QCOMPARE(d.detectedText(QStringLiteral("format")), QStringLiteral("NI text"));
  QCOMPARE(d.detectedText(QStringLiteral("delimiter")), QStringLiteral("tab"));
  QCOMPARE(d.detectedText(QStringLiteral("decimal")), QStringLiteral("point ."));
  QCOMPARE(d.detectedText(QStringLiteral("rate")), QStringLiteral("200 Hz"));
  QVERIFY(d.detectedText(QStringLiteral("time")).contains(QStringLiteral("Time (s)")));
  QVERIFY(d.detectedText(QStringLiteral("header")).contains(QStringLiteral("names on line 7")));
  // One role box per column, as the reader maps them.
  const QStringList expected{QStringLiteral("time"), QStringLiteral("ax"), QStringLiteral("ay"),
                             QStringLiteral("az"),   QStringLiteral("hx"), QStringLiteral("hy"),
                             QStringLiteral("hz"),   QStringLiteral("vcc")};
  for (int c = 0; c < expected.size(); ++c) QCOMPARE(d.roleBox(c)->currentText(), expected[c]);
  QVERIFY(!d.roleBox(expected.size()));
  QVERIFY(d.openButton()->isEnabled());
  QVERIFY(!d.rateBox()->isEnabled());  // a time column: the rate is the file's
}

void ImportDialogTest::frenchCsvIsCommaSeparatedWithDecimalCommas() {
  ImportDialog d(testFile("csv/excel_fr_semicolon.csv"));
  QVERIFY(d.preview());
  QCOMPARE(d.detectedText(QStringLiteral("format")), QStringLiteral("CSV"));
  QCOMPARE(d.detectedText(QStringLiteral("delimiter")), QStringLiteral("semicolon ;"));
  QCOMPARE(d.detectedText(QStringLiteral("decimal")), QStringLiteral("comma ,"));
  QCOMPARE(d.roleBox(0)->currentText(), QStringLiteral("time"));  // "Temps (s)"
  // 2,4512031 in the file, 2.4512031 to the reader (and in this English UI).
  QCOMPARE(d.table()->item(1, 1)->text(), QStringLiteral("2.4512031"));
}

void ImportDialogTest::firstRowsAreShownAsParsed() {
  const QString path = testFile("ni-text/english_200hz.txt");
  ImportDialog d(path);
  const QTableWidget* t = d.table();
  QCOMPARE(t->rowCount(), 1 + 12);  // the role row, then the file's 12 data rows
  QCOMPARE(t->columnCount(), 8);
  QCOMPARE(t->horizontalHeaderItem(1)->text(), QStringLiteral("Ax (V)"));
  for (int r = 1; r < t->rowCount(); ++r) {
    const int line = 7 + r;  // names on line 7
    const QStringList cells = fileCells(path, line);
    QCOMPARE(cells.size(), 8);
    for (int c = 0; c < 8; ++c) {
      QCOMPARE(t->item(r, c)->text().toDouble(), cells[c].toDouble());
      QVERIFY(t->item(r, c)->toolTip().contains(cells[c]));
    }
  }
}

void ImportDialogTest::detectedMappingAddsNoColumnsOption() {
  ImportDialog d(testFile("ni-text/english_200hz.txt"));
  const auto options = d.readOptions();
  QVERIFY(options);
  QVERIFY(!options->columns);
  QVERIFY(!options->rate_hz);
}

void ImportDialogTest::correctedMappingReachesTheSession() {
  const QString path = testFile("ni-text/english_200hz.txt");
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  ImportDialog* d = workbench.imports()->showImportDialog(path);
  QVERIFY(d->isVisible());
  // The operator wired Ax and Ay the other way round.
  d->roleBox(1)->setCurrentText(QStringLiteral("ay"));
  d->roleBox(2)->setCurrentText(QStringLiteral("ax"));
  const auto options = d->readOptions();
  QVERIFY(options && options->columns);
  bool loaded = false;
  QObject::connect(workbench.sessions(), &SessionController::loaded, [&loaded] { loaded = true; });
  d->openButton()->click();
  QTRY_VERIFY_WITH_TIMEOUT(loaded, kWaitMs);
  const Session& got = *workbench.sessions()->current()->session;
  const Result<Session> plain = io::readSession(path.toStdString());
  QVERIFY(plain);
  QVERIFY(channel(got, "ax") && channel(*plain, "ay"));
  QCOMPARE(channel(got, "ax")->values, channel(*plain, "ay")->values);
  QCOMPARE(channel(got, "ay")->values, channel(*plain, "ax")->values);
  QCOMPARE(channel(got, "az")->values, channel(*plain, "az")->values);
}

void ImportDialogTest::fileWithoutTimeAsksForTheRate() {
  ImportDialog d(testFile("ni-text/headerless_7ch.txt"));
  QVERIFY(d.preview());
  QVERIFY(d.preview()->needs_rate);
  QCOMPARE(d.detectedText(QStringLiteral("time")), QStringLiteral("none"));
  QVERIFY(d.rateBox()->isEnabled());
  QVERIFY(!d.openButton()->isEnabled());
  QVERIFY(d.problemLabel()->text().contains(QStringLiteral("rate")));
  d.rateBox()->setValue(100.0);
  QVERIFY(d.openButton()->isEnabled());
  const auto options = d.readOptions();
  QVERIFY(options && options->rate_hz);
  QCOMPARE(*options->rate_hz, 100.0);
  // The reader takes what the dialog gives: 100 Hz, seven channels.
  const Result<Session> s = io::readSession(d.path().toStdString(), *options);
  QVERIFY(s);
  QCOMPARE(*s->time.rateHz(), 100.0);
  QCOMPARE(s->channels.size(), std::size_t{7});
}

void ImportDialogTest::nameTwiceIsRefusedWithAReason() {
  ImportDialog d(testFile("ni-text/english_200hz.txt"));
  d.roleBox(2)->setCurrentText(QStringLiteral("ax"));  // ax twice
  QVERIFY(!d.openButton()->isEnabled());
  QString why;
  QVERIFY(!d.readOptions(&why));
  QVERIFY2(why.contains(QStringLiteral("ax")), qPrintable(why));
  QCOMPARE(d.problemLabel()->text(), why);
  d.resetToDetected();
  QVERIFY(d.openButton()->isEnabled());
  QCOMPARE(d.roleBox(2)->currentText(), QStringLiteral("ay"));
}

void ImportDialogTest::choiceIsRememberedPerFilePattern() {
  // Two files of one series in another folder: pose-3.txt, then pose-4.txt.
  const QString first = dir_.filePath(QStringLiteral("pose-3.txt"));
  const QString second = dir_.filePath(QStringLiteral("pose-4.txt"));
  QFile::remove(first);
  QFile::remove(second);
  QVERIFY(QFile::copy(testFile("ni-text/headerless_7ch.txt"), first));
  QVERIFY(QFile::copy(testFile("ni-text/headerless_7ch.txt"), second));
  {
    ImportDialog d(first);
    QVERIFY(!d.usedRememberedChoice());
    d.roleBox(6)->setCurrentText(QStringLiteral("-"));  // leave out vcc
    d.rateBox()->setValue(250.0);
    d.accept();
    QCOMPARE(d.result(), int(QDialog::Accepted));
  }
  ImportDialog next(second);
  QVERIFY(next.usedRememberedChoice());
  QCOMPARE(next.roleBox(6)->currentText(), QStringLiteral("-"));
  QCOMPARE(next.rateBox()->value(), 250.0);
  QVERIFY(next.openButton()->isEnabled());
  // Another series is not affected.
  ImportDialog other(testFile("ni-text/headerless_7ch.txt"));
  QVERIFY(!other.usedRememberedChoice());
}

void ImportDialogTest::patternMakesDigitsAWildcard() {
  QCOMPARE(ImportSettings::patternFor(QStringLiteral("/data/2026/pose-3.txt")),
           QStringLiteral("pose-*.txt"));
  QCOMPARE(ImportSettings::patternFor(QStringLiteral("run_012_b7.lvm")),
           QStringLiteral("run_*_b*.lvm"));
  QCOMPARE(ImportSettings::patternFor(QStringLiteral("static-poses.txt")),
           QStringLiteral("static-poses.txt"));
  // A remembered mapping of 7 columns is not offered for a file of 8.
  ImportSettings settings;
  settings.remember(QStringLiteral("a1.txt"), {{"ax", "ay"}, std::nullopt});
  QVERIFY(settings.recall(QStringLiteral("a2.txt"), 2));
  QVERIFY(!settings.recall(QStringLiteral("a2.txt"), 3));
  settings.forget(QStringLiteral("a9.txt"));
  QVERIFY(!settings.recall(QStringLiteral("a2.txt"), 2));
}

void ImportDialogTest::plainOpenWithoutRateOffersTheDialog() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  bool failed = false;
  QObject::connect(workbench.sessions(), &SessionController::failed, [&failed] { failed = true; });
  workbench.sessions()->open(testFile("ni-text/headerless_7ch.txt"));
  QTRY_VERIFY_WITH_TIMEOUT(failed, kWaitMs);
  QTRY_VERIFY(workbench.imports()->dialog() != nullptr);
  ImportDialog* d = workbench.imports()->dialog();
  QVERIFY(d->isVisible());
  QVERIFY(d->findChild<QLabel*>(QStringLiteral("importNote")));
  QVERIFY(!test::visibleMessageBox(QStringLiteral("sessionErrorBox")));  // replaced
  d->rateBox()->setValue(100.0);
  bool loaded = false;
  QObject::connect(workbench.sessions(), &SessionController::loaded, [&loaded] { loaded = true; });
  d->openButton()->click();
  QTRY_VERIFY_WITH_TIMEOUT(loaded, kWaitMs);
  QCOMPARE(*workbench.sessions()->current()->session->time.rateHz(), 100.0);
}

void ImportDialogTest::unreadableFileSaysWhy() {
  ImportDialog d(dir_.filePath(QStringLiteral("missing.txt")));
  QVERIFY(!d.preview());
  QVERIFY(!d.openButton()->isEnabled());
  QVERIFY(d.problemLabel()->text().contains(QStringLiteral("missing.txt")));
  // Another error than a missing rate keeps the usual error box.
  QVERIFY(!ImportController::needsRate(Error::io("x.txt", "no such file")));
}

QTEST_MAIN(ImportDialogTest)
#include "import_dialog_test.moc"
