// WorkbenchWords (ui/models/option_words.h): the core's errors and warnings in the workbench's words. Real core failures (a
// file without a time column, a low-pass too long for the session, a bad site, a rate that
// disagrees with the file's times) rendered for the window name its widgets, never a `--flag`
// nor a "{field}" placeholder; the import controller knows a rate would fix the first one from
// the error's structure, not its text.
#include "ui/models/option_words.h"

#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>

#include "core/common/math_types.h"
#include "core/earth/site.h"
#include "core/io/session_reader.h"
#include "core/pipeline/process.h"
#include "ui/controllers/import_controller.h"
#include "ui/controllers/language_controller.h"

using namespace geste;
using namespace geste::app;

namespace {

// No command-line flag ("--rate") and no core placeholder ("{rate_hz}") is left.
void checkWorkbenchWords(const QString& text) {
  QVERIFY2(!text.isEmpty(), "empty text");
  QVERIFY2(!text.contains(QStringLiteral("--")), qPrintable(text));
  for (Option o : kAllOptions) {
    const QString key = QLatin1Char('{') + QString::fromLatin1(optionKey(o).data(),
                                                              qsizetype(optionKey(o).size()));
    QVERIFY2(!text.contains(key), qPrintable(text));
  }
}

std::string writeFile(const QTemporaryDir& dir, const char* name, const std::string& bytes) {
  const std::string path = dir.filePath(QString::fromLatin1(name)).toStdString();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// A still, level generic sensor (physical units: no calibration needed) for `rows` samples.
Session levelSession(std::size_t rows) {
  Session s;
  s.source_path = "level.txt";
  s.format = std::string(toString(SessionFormat::kNiText));
  s.time = TimeBase::uniform(200.0, 0.0, rows);
  s.time_column = true;
  const double incl = kSeedInclination_deg * kRadPerDeg;
  const double values[] = {0.0, 0.0, 9.81, std::cos(incl), 0.0, -std::sin(incl)};
  const char* names[] = {"ax", "ay", "az", "hx", "hy", "hz"};
  for (int k = 0; k < 6; ++k) s.channels.push_back({names[k], "", "", std::vector<double>(rows, values[k])});
  return s;
}

}  // namespace

class OptionWordsTest : public QObject {
  Q_OBJECT

 private slots:
  void everyOptionHasWorkbenchWords();
  void aFileWithoutTimeAsksForTheImportRate();
  void aLowpassTooLongForTheSessionNamesTheProcessingPanel();
  void aBadSiteNamesTheSiteFields();
  void aRateWarningSaysTheValueInTheWorkbenchWords();
  void theWordsAreTranslated();
};

void OptionWordsTest::everyOptionHasWorkbenchWords() {
  for (Option o : kAllOptions) {
    checkWorkbenchWords(WorkbenchWords::name(o));
    checkWorkbenchWords(WorkbenchWords::withValue(o, QStringLiteral("42")));
    QVERIFY(WorkbenchWords::withValue(o, QStringLiteral("42")).contains(QStringLiteral("42")));
  }
}

void OptionWordsTest::aFileWithoutTimeAsksForTheImportRate() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const std::string file = writeFile(dir, "no_time.txt",
                                     "2.45\t2.51\t3.14\t2.74\t1.65\t2.26\t5.00\n"
                                     "2.45\t2.51\t3.14\t2.74\t1.65\t2.26\t5.00\n");
  const auto read = io::readSession(file);
  QVERIFY(!read.ok());
  const Error& e = read.error();
  QVERIFY(ImportController::needsRate(e));  // from fixed_by, not from the text
  const QString text = WorkbenchWords::render(e);
  checkWorkbenchWords(text);
  QVERIFY2(text.contains(QStringLiteral("give the sample rate with the sample rate (File > Import…)")),
           qPrintable(text));
  QVERIFY2(text.startsWith(QString::fromStdString(file) + QStringLiteral(": ")), qPrintable(text));
  QVERIFY(!WorkbenchWords::message(e).contains(QString::fromStdString(file)));
  // A bad cell is not something a rate fixes.
  const std::string bad = writeFile(dir, "bad.txt", "Time (s)\tAx (V)\n0\t1\n0.005\tx\n");
  const auto refused = io::readSession(bad);
  QVERIFY(!refused.ok());
  QVERIFY(!ImportController::needsRate(refused.error()));
}

void OptionWordsTest::aLowpassTooLongForTheSessionNamesTheProcessingPanel() {
  pipeline::ProcessingOptions o;
  o.profile = SensorProfile::generic();
  o.filter.lowpass_hz = 2.0;  // a zero-phase order-5 filter pads 18 samples: 10 are too few
  const auto r = pipeline::process(levelSession(10), o);
  QVERIFY(!r.ok());
  QVERIFY(r.error().options() == std::vector<Option>{Option::kLowpass});
  const QString text = WorkbenchWords::render(r.error());
  checkWorkbenchWords(text);
  QVERIFY2(text.contains(WorkbenchWords::name(Option::kLowpass)), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("needs more than 18")), qPrintable(text));
}

void OptionWordsTest::aBadSiteNamesTheSiteFields() {
  const auto site = earth::parseSiteSpec("95,3");
  QVERIFY(!site.ok());
  const QString text = WorkbenchWords::message(site.error());
  checkWorkbenchWords(text);
  QCOMPARE(text, QStringLiteral("the site fields of the Processing panel: item 1 (latitude): "
                                "expected degrees from -90 to 90, found \"95\""));
  // The processing options' own check (true north without a site) in the same words.
  pipeline::ProcessingOptions o;
  o.profile = SensorProfile::generic();
  o.north = earth::NorthReference::kTrue;
  std::string why;
  QVERIFY(!o.isValid(&why));
  checkWorkbenchWords(WorkbenchWords::render(why));
  QVERIFY(WorkbenchWords::render(why).contains(WorkbenchWords::name(Option::kSite)));
}

void OptionWordsTest::aRateWarningSaysTheValueInTheWorkbenchWords() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const std::string file = writeFile(dir, "timed.txt",
                                     "Time (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\n"
                                     "0.000\t1\t2\t3\t4\t5\t6\n0.005\t1\t2\t3\t4\t5\t6\n"
                                     "0.010\t1\t2\t3\t4\t5\t6\n");
  io::ReadOptions options;
  options.rate_hz = 100.0;
  const auto read = io::readSession(file, options);
  QVERIFY2(read.ok(), read.ok() ? "" : read.error().toString().c_str());
  QVERIFY(!read->warnings.empty());
  const QString text = WorkbenchWords::render(read->warnings.front());
  checkWorkbenchWords(text);
  QVERIFY2(text.startsWith(QStringLiteral("the sample rate of 100 Hz (File > Import…) disagrees")),
           qPrintable(text));
}

void OptionWordsTest::theWordsAreTranslated() {
  LanguageController::instance()->choose(LanguageController::Choice::kFrench);
  const QString rate = WorkbenchWords::name(Option::kRateHz);
  const QString both = WorkbenchWords::withValue(Option::kSensors, QStringLiteral("both"));
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  QCOMPARE(rate, QStringLiteral("la fréquence d’échantillonnage (Fichier > Importer…)"));
  QCOMPARE(both, QStringLiteral("les deux capteurs"));
  QCOMPARE(WorkbenchWords::name(Option::kRateHz), QStringLiteral("the sample rate (File > Import…)"));
}

QTEST_MAIN(OptionWordsTest)
#include "option_words_test.moc"
