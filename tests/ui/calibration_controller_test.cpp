// CalibrationController + CalibrationPanel + CalibrationLibrary: a calibration computed from
// data/calibration-tumble.txt off the GUI thread, with the core's verdict shown to the
// operator and used by the processing; a bad calibration file's error names the key; the
// library lists date, method and verdict and gives its entries to the processing; the sample
// sessions get the sample device's calibration and other sessions lose it; Cancel stops a fit.
#include "ui/controllers/calibration_controller.h"

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTreeView>
#include <QtTest>
#include <chrono>
#include <thread>

#include "ui/models/calibration_library.h"
#include "ui/models/processing_state.h"
#include "ui/views/calibration_panel.h"
#include "ui/views/progress_strip.h"
#include "core/calibration/calibrate.h"
#include "core/io/session_reader.h"
#include "core/io/ni_text_writer.h"
#include "core/model/calibration_json.h"
#include "core/sim/simulator.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 120000;  // a Ceres fit under ASan; a passing test never waits this long

QString sample(const char* name) {
  return QStringLiteral(GESTE_SOURCE_DATA_DIR "/") + QLatin1String(name);
}

bool writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
}

std::shared_ptr<const LoadedSession> loadedAt(const std::string& path) {
  auto loaded = std::make_shared<LoadedSession>();
  auto session = std::make_shared<Session>(test::medallionSession(100, 100.0));
  session->source_path = path;
  loaded->session = session;
  return loaded;
}
}  // namespace

class CalibrationControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void computeFromTheTumbleShowsTheCoresVerdict();
  void badCalibrationFileNamesTheKey();
  void loadingAFileUsesIt();
  void libraryListsDateMethodVerdictAndGivesItsEntries();
  void sampleSessionsGetTheSampleCalibration();
  void cancelStopsTheFit();
  void unreadableSessionIsAnError();
  void aRefusedReportIsPlainAndGoesWithTheNextSession();

 private:
  QTemporaryDir dir_;
};

void CalibrationControllerTest::initTestCase() {
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("calibration_controller_test"));
  QVERIFY(dir_.isValid());
}

void CalibrationControllerTest::init() {
  QSettings().clear();
  QDir(dir_.filePath(QStringLiteral("library"))).removeRecursively();
}

void CalibrationControllerTest::computeFromTheTumbleShowsTheCoresVerdict() {
  ProcessingState state;
  CalibrationLibrary library;
  library.setFolder(dir_.filePath(QStringLiteral("library")));
  CalibrationController controller(&state, &library);
  CalibrationPanel panel(&controller);
  const QString tumble = sample("calibration-tumble.txt");
  QSignalSpy finished(&controller, &CalibrationController::computeFinished);
  QSignalSpy progress(&controller, &CalibrationController::computeProgress);
  controller.compute(tumble, calib::Method::kEllipsoid);
  QVERIFY(controller.isComputing());
  QVERIFY(!panel.computeProgress()->isHidden());  // progress and Cancel while it runs
  QVERIFY(!panel.cancelButton()->isHidden());
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(progress.count() > 0);
  QVERIFY(panel.computeProgress()->isHidden());
  const auto computed = controller.computed();
  QVERIFY(computed);

  // The core on the same session and options gives the same verdict and numbers.
  auto session = io::readSession(tumble.toStdString(), {});
  QVERIFY(session.ok());
  calib::CalibrationOptions options;
  options.method = calib::Method::kEllipsoid;
  auto core = calib::calibrateSession(*session, options);
  QVERIFY(core.ok());
  QVERIFY(computed->report.verdict == core->verdict);
  QVERIFY(computed->report.reasons == core->reasons);
  const auto& gui_acc = *computed->report.calibration.accelerometer;
  const auto& core_acc = *core->calibration.accelerometer;
  QVERIFY(gui_acc.model.b == core_acc.model.b);
  QVERIFY(gui_acc.model.K == core_acc.model.K);
  // And it is close to the simulated device's truth (data/README.md): S within 1 %.
  auto truth = readCalibrationFile(sample("calibration-tumble.truth-calibration.json").toStdString());
  QVERIFY(truth.ok());
  const DiagonalModel truth_acc = toDiagonal(truth->accelerometer->model).value();
  const DiagonalModel gui_diag = toDiagonal(gui_acc.model).value();
  for (int k = 0; k < 3; ++k) {
    QVERIFY(std::abs(gui_diag.S[k] / truth_acc.S[k] - 1.0) < 0.01);
  }

  // The operator reads the verdict, its reasons and the coverage.
  QVERIFY(!panel.verdictLabel()->isHidden());
  QVERIFY(panel.verdictLabel()->text().contains(verdictWord(core->verdict)));
  QVERIFY(panel.reportLabel()->text().contains(QStringLiteral("directions seen")));
  QVERIFY(panel.reportLabel()->text().contains(QStringLiteral("Accelerometer (ellipsoid)")));
  // Not refused: in use at once, and the processing knows where it came from.
  QVERIFY(core->verdict != calib::Verdict::kRefuse);
  QVERIFY(state.calibration().has_value());
  QVERIFY(state.calibrationSource().kind == CalibrationSource::Kind::kComputed);
  QCOMPARE(state.calibrationSource().session_path, tumble);
  QVERIFY(panel.summary().contains(QStringLiteral("calibration-tumble.txt")));
  QVERIFY(!panel.saveButton()->isHidden());
}

void CalibrationControllerTest::badCalibrationFileNamesTheKey() {
  ProcessingState state;
  CalibrationController controller(&state, nullptr);
  CalibrationPanel panel(&controller, nullptr);
  const QString bad = dir_.filePath(QStringLiteral("bad.json"));
  QVERIFY(writeText(bad, R"({"format": "geste-calibration", "version": 1, "vcc": 5.0,
  "accelerometer": {"O": [2.0, 2.0, 2.0], "S": [141.2, 138.3], "reference_norm": 9.81},
  "magnetometer": {"O": [2.7, 1.6, 2.2], "S": [6.2, 6.2, 5.9], "reference_norm": 1.0}}
)"));
  QSignalSpy failed(&controller, &CalibrationController::loadFailed);
  const Status status = controller.loadFile(bad);
  QVERIFY(!status.ok());
  QCOMPARE(failed.count(), 1);
  const QString shown = panel.errorLabel()->text();
  QVERIFY(!panel.errorLabel()->isHidden());
  QVERIFY2(shown.contains(QStringLiteral("accelerometer.S")), qPrintable(shown));
  QVERIFY2(shown.contains(QStringLiteral("bad.json")), qPrintable(shown));
  QVERIFY(!state.calibration().has_value());  // nothing half-loaded
  // A JSON syntax error says where.
  QVERIFY(writeText(bad, "{\"format\": \"geste-calibration\",\n  \"version\": 1,,\n}\n"));
  QVERIFY(!controller.loadFile(bad).ok());
  QVERIFY2(panel.errorLabel()->text().contains(QStringLiteral("bad.json:2:")),
           qPrintable(panel.errorLabel()->text()));
}

void CalibrationControllerTest::loadingAFileUsesIt() {
  ProcessingState state;
  CalibrationController controller(&state, nullptr);
  CalibrationPanel panel(&controller, nullptr);
  QSignalSpy changed(&state, &ProcessingState::calibrationChanged);
  const QString truth = sample("calibration-tumble.truth-calibration.json");
  QVERIFY(controller.loadFile(truth).ok());
  QCOMPARE(changed.count(), 1);
  QVERIFY(state.calibration().has_value());
  QVERIFY(state.calibrationSource().kind == CalibrationSource::Kind::kFile);
  QCOMPARE(state.calibrationSource().path, QFileInfo(truth).absoluteFilePath());
  QVERIFY(panel.currentLabel()->text().contains(QStringLiteral("truth")));
  QVERIFY(panel.errorLabel()->isHidden());
}

void CalibrationControllerTest::libraryListsDateMethodVerdictAndGivesItsEntries() {
  ProcessingState state;
  CalibrationLibrary library;
  const QString folder = dir_.filePath(QStringLiteral("library"));
  library.setFolder(folder);
  QCOMPARE(QSettings().value(QStringLiteral("calibration/libraryFolder")).toString(),
           QDir(folder).absolutePath());  // remembered
  CalibrationController controller(&state, &library);
  CalibrationPanel panel(&controller, nullptr);
  QCOMPARE(library.rowCount(), 0);
  // A computed one saved into the library, and an unreadable file that stays listed.
  QSignalSpy finished(&controller, &CalibrationController::computeFinished);
  controller.compute(sample("calibration-tumble.txt"), calib::Method::kExtremum);
  QVERIFY(finished.wait(kWaitMs));
  auto saved = controller.saveComputedToLibrary();
  QVERIFY2(saved.ok(), saved.ok() ? "" : saved.error().toString().c_str());
  QVERIFY(writeText(QDir(folder).filePath(QStringLiteral("broken.json")), "{not json"));
  library.refresh();
  QCOMPARE(library.rowCount(), 2);
  QCOMPARE(panel.libraryView()->model()->rowCount(), 2);
  const int row = library.rowOf(*saved);
  QVERIFY(row >= 0);
  const CalibrationEntry& entry = library.entries()[static_cast<std::size_t>(row)];
  QCOMPARE(entry.method, QStringLiteral("extremum"));
  const QString verdict = QString::fromLatin1(
      std::string(calib::toString(controller.computed()->report.verdict)).c_str());
  QCOMPARE(entry.verdict, verdict);
  QVERIFY(entry.date.isValid());
  QVERIFY(entry.date.secsTo(QDateTime::currentDateTime()) < 3600);  // made now
  QCOMPARE(library.data(library.index(row, CalibrationLibrary::kMethod)).toString(),
           QStringLiteral("extremum"));
  const int broken = 1 - row;
  QVERIFY(!library.entries()[static_cast<std::size_t>(broken)].isReadable());
  QVERIFY(library.data(library.index(broken, CalibrationLibrary::kMethod), Qt::ToolTipRole)
              .toString()
              .contains(QStringLiteral("broken.json")));
  // Chosen in the list: used, from the library.
  state.clearCalibration();
  panel.libraryView()->setCurrentIndex(library.index(row, 0));
  QVERIFY(panel.useSelectedButton()->isEnabled());
  panel.useSelectedButton()->click();
  QVERIFY(state.calibrationSource().kind == CalibrationSource::Kind::kLibrary);
  QCOMPARE(state.calibrationSource().path, *saved);
  // The unreadable one: an error, the calibration in use stays.
  QVERIFY(!controller.useLibraryEntry(broken).ok());
  QVERIFY(state.calibrationSource().kind == CalibrationSource::Kind::kLibrary);
  QVERIFY(!panel.errorLabel()->isHidden());
}

void CalibrationControllerTest::sampleSessionsGetTheSampleCalibration() {
  ProcessingState state;
  CalibrationController controller(&state, nullptr);
  const std::string archery = sample("archery-draw.txt").toStdString();
  QCOMPARE(CalibrationController::sampleCalibrationFor(QString::fromStdString(archery)),
           sample("calibration-tumble.truth-calibration.json"));
  controller.sessionOpened(loadedAt(archery));
  QVERIFY(state.calibrationSource().kind == CalibrationSource::Kind::kSample);
  QVERIFY(controller.note().contains(QStringLiteral("sample")));
  // Another session: the simulated device's calibration is not its own.
  controller.sessionOpened(loadedAt(dir_.filePath(QStringLiteral("mine.txt")).toStdString()));
  QVERIFY(!state.calibration().has_value());
  QVERIFY(controller.note().contains(QStringLiteral("mine.txt")));
  // A calibration the user chose is never replaced.
  QVERIFY(controller.loadFile(sample("calibration-tumble.truth-calibration.json")).ok());
  controller.sessionOpened(loadedAt(archery));
  QVERIFY(state.calibrationSource().kind == CalibrationSource::Kind::kFile);
}

void CalibrationControllerTest::cancelStopsTheFit() {
  ProcessingState state;
  CalibrationController controller(&state, nullptr);
  CalibrationPanel panel(&controller, nullptr);
  auto saw_cancel = std::make_shared<std::atomic<bool>>(false);
  controller.setSessionReader([](const std::string&, const io::ReadOptions&) -> Result<Session> {
    return test::medallionSession(1000, 100.0);
  });
  controller.setCalibrator([saw_cancel](const Session&, const calib::CalibrationOptions& options)
                               -> Result<calib::CalibrationReport> {
    for (int i = 1; i <= 2000; ++i) {  // 10 s if not stopped
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (!options.progress(i / 2000.0)) {
        *saw_cancel = true;
        return Error::cancelled();
      }
    }
    return Error::processing("not cancelled");
  });
  QSignalSpy progress(&controller, &CalibrationController::computeProgress);
  QSignalSpy cancelled(&controller, &CalibrationController::computeCancelled);
  QSignalSpy finished(&controller, &CalibrationController::computeFinished);
  controller.compute(QStringLiteral("memory.txt"), calib::Method::kEllipsoid);
  QVERIFY(progress.wait(kWaitMs));
  panel.cancelButton()->click();
  QCOMPARE(cancelled.count(), 1);
  QVERIFY(!controller.isComputing());
  QTRY_VERIFY_WITH_TIMEOUT(saw_cancel->load(), kWaitMs);
  QTest::qWait(50);
  QCOMPARE(finished.count(), 0);
  QVERIFY(panel.computeProgress()->isHidden());
  QVERIFY(panel.computeButton()->isEnabled());
}

void CalibrationControllerTest::unreadableSessionIsAnError() {
  ProcessingState state;
  CalibrationController controller(&state, nullptr);
  CalibrationPanel panel(&controller, nullptr);
  QSignalSpy failed(&controller, &CalibrationController::computeFailed);
  controller.compute(dir_.filePath(QStringLiteral("missing.txt")), calib::Method::kEllipsoid);
  QVERIFY(failed.wait(kWaitMs));
  QVERIFY(panel.errorLabel()->text().contains(QStringLiteral("missing.txt")));
  QVERIFY(!state.calibration().has_value());
}

// A session near metal (the simulator's disturbed scenario) is refused: the report gives each
// reason once, in its sensor's block, in plain words (no figure numbers of the report, no
// --flags), says what "before" and "after" compare, and lists the core's findings; opening
// another session puts the report away.
void CalibrationControllerTest::aRefusedReportIsPlainAndGoesWithTheNextSession() {
  sim::ScenarioOptions scenario;
  scenario.scenario = sim::Scenario::kDisturbed;
  scenario.seed = 2;
  auto simulated = sim::simulate(scenario);
  QVERIFY(simulated.ok());
  const QString path = dir_.filePath(QStringLiteral("disturbed.txt"));
  QVERIFY(io::writeNiText(simulated->session, path.toStdString()).ok());

  ProcessingState state;
  CalibrationController controller(&state, nullptr);
  CalibrationPanel panel(&controller);
  panel.show();
  QSignalSpy finished(&controller, &CalibrationController::computeFinished);
  controller.compute(path, calib::Method::kEllipsoid);
  QVERIFY(finished.wait(kWaitMs));
  const auto computed = controller.computed();
  QVERIFY(computed);
  QVERIFY(computed->report.verdict == calib::Verdict::kRefuse);
  const calib::SensorReport& mag = *computed->report.magnetometer;
  QVERIFY(!mag.findings.empty());

  const QString text = panel.reportLabel()->text();
  QVERIFY2(!text.contains(QStringLiteral("Fig.")), qPrintable(text));
  QVERIFY2(!text.contains(QStringLiteral("--")), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("for a plain fit of every sample")), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("for this calibration on the samples used")),
           qPrintable(text));
  for (const calib::Finding& f : mag.findings) {
    QVERIFY2(text.contains(findingText(f)), qPrintable(findingText(f)));
  }
  QStringList reasons;
  for (const QString& line : text.split(QLatin1Char('\n'))) {
    if (line.startsWith(QStringLiteral("  • "))) reasons << line;
  }
  QVERIFY(!reasons.isEmpty());
  QCOMPARE(QSet<QString>(reasons.begin(), reasons.end()).size(), reasons.size());
  QVERIFY(text.contains(QStringLiteral("metal nearby")));

  QSignalSpy dismissed(&controller, &CalibrationController::computedDismissed);
  controller.sessionOpened(loadedAt(dir_.filePath(QStringLiteral("trial.txt")).toStdString()));
  QCOMPARE(dismissed.count(), 1);
  QVERIFY(!controller.computed());
  QVERIFY(panel.reportLabel()->isHidden());
  QVERIFY(panel.verdictLabel()->isHidden());
}

QTEST_MAIN(CalibrationControllerTest)
#include "calibration_controller_test.moc"
