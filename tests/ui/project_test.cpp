// The project file (.geste) offscreen: the document round-trips every field it stores, bad
// files are refused naming the key, a moved source is found and said, a changed one is not
// opened silently, a missing one is an error; and through the controllers: save, reopen in a
// fresh set of controllers, same session, calibration, options, result, markers, cursors and
// visible range.
#include <QFile>
#include <QTemporaryDir>

#include "ui/controllers/project_controller.h"
#include "ui/models/cursors.h"
#include "ui/models/markers.h"
#include "ui/models/project_document.h"
#include "ui/models/time_window.h"
#include "core/calibration/source_checksum.h"
#include "export_fixture.h"

using namespace geste;
using namespace geste::app;
using namespace geste::app::test;

namespace {

// Saves on the controller's worker and waits for the outcome: true once saved.
bool saveAndWait(ProjectController& projects, const QString& path) {
  QSignalSpy saved(&projects, &ProjectController::saved);
  QSignalSpy failed(&projects, &ProjectController::failed);
  projects.save(path);
  QTest::qWaitFor([&] { return !saved.isEmpty() || !failed.isEmpty(); }, kFixtureWaitMs);
  return !saved.isEmpty();
}

bool writeText(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

ProjectDocument richDocument() {
  ProjectDocument d;
  d.source_path = "/data/session.txt";
  d.source_size_bytes = 1234;
  d.source_sha256 = std::string(64, 'a');
  d.rate_hz = 200.0;
  d.column_roles = std::vector<std::string>{"time", "ax", "ay", "az", "hx", "hy", "hz", "-"};
  d.read_format = "ni-text";
  auto c = readCalibrationFile(sampleCalibration().toStdString());
  d.calibration = *c;
  d.calibration_source = {CalibrationSource::Kind::kLibrary, QStringLiteral("/lib/é.json"), {}};
  d.options.mode = pipeline::Mode::kDynamic;
  d.options.method = attitude::StaticMethod::kWahba;
  d.options.dynamic.axis = attitude::FreeAxis::kY;
  d.options.dynamic.static_until_s = 2.75;
  d.options.dynamic.zero_velocity_updates = false;
  d.options.earth.site = earth::SiteSpec{48.8566, 2.3522, 35.0, 2026.5};
  d.options.earth.gravity_mps2 = 9.80665;
  d.options.north = earth::NorthReference::kTrue;
  d.options.filter = {.lowpass_hz = 6.5, .prefilter_hz = 30.0, .order = 3, .zero_phase = false};
  d.options.mass_kg = 40.0;
  d.bands_wanted = true;
  d.markers = {{3, QStringLiteral("Lâcher"), 7.125}, {5, QStringLiteral("Rep 2"), 9.0}};
  d.view = TimeRange{1.5, 4.25};
  d.cursor_a_s = 2.0;
  d.range = TimeRange{2.0, 3.0};
  return d;
}

}  // namespace

class ProjectTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void documentRoundTripsEveryField();
  void fusionOptionsRoundTrip();
  void badFilesAreRefusedNamingTheKey();
  void sourceSameMovedChangedMissing();
  void saveAndReopenGivesTheSameView();
  void changedSourceIsOpenedOnlyWhenAsked();
  void missingSourceFailsAndRestoresNothing();
  void theSourceIsHashedOffTheGuiThread();
};

void ProjectTest::documentRoundTripsEveryField() {
  const ProjectDocument d = richDocument();
  const std::string text = projectToJson(d, "/data/projects/p.geste");
  QVERIFY(text.find("\"relative_path\": \"../session.txt\"") != std::string::npos);
  auto back = parseProjectJson(text, "p.geste");
  QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
  QCOMPARE(back->source_path, d.source_path);
  QCOMPARE(back->source_relative_path, std::string("../session.txt"));
  QCOMPARE(back->source_size_bytes, d.source_size_bytes);
  QCOMPARE(back->source_sha256, d.source_sha256);
  QCOMPARE(back->rate_hz, d.rate_hz);
  QCOMPARE(*back->column_roles, *d.column_roles);
  QCOMPARE(back->read_format, d.read_format);
  QVERIFY(back->calibration.has_value());
  QCOMPARE(calibrationToJson(*back->calibration), calibrationToJson(*d.calibration));
  QVERIFY(back->calibration_source == d.calibration_source);
  const pipeline::ProcessingOptions& o = back->options;
  QCOMPARE(o.mode, pipeline::Mode::kDynamic);
  QCOMPARE(o.method, attitude::StaticMethod::kWahba);
  QCOMPARE(o.dynamic.axis, attitude::FreeAxis::kY);
  QCOMPARE(o.dynamic.static_until_s, std::optional<double>(2.75));
  QCOMPARE(o.dynamic.zero_velocity_updates, false);
  QVERIFY(o.earth.site.has_value());
  QCOMPARE(o.earth.site->latitude_deg, 48.8566);
  QCOMPARE(o.earth.site->longitude_deg, 2.3522);
  QCOMPARE(o.earth.site->height_m, 35.0);
  QCOMPARE(o.earth.site->decimal_year, std::optional<double>(2026.5));
  QCOMPARE(o.earth.gravity_mps2, std::optional<double>(9.80665));
  QVERIFY(!o.earth.inclination_deg.has_value());
  QCOMPARE(o.north, earth::NorthReference::kTrue);
  QCOMPARE(o.filter.lowpass_hz, 6.5);
  QCOMPARE(o.filter.prefilter_hz, 30.0);
  QCOMPARE(o.filter.order, 3);
  QCOMPARE(o.filter.zero_phase, false);
  QCOMPARE(o.mass_kg, std::optional<double>(40.0));
  QVERIFY(back->bands_wanted);
  QVERIFY(back->markers == d.markers);
  QVERIFY(back->view == d.view);
  QCOMPARE(back->cursor_a_s, d.cursor_a_s);
  QVERIFY(!back->cursor_b_s.has_value());
  QVERIFY(back->range == d.range);
  // Defaults survive a minimal file.
  auto minimal = parseProjectJson(
      R"({"format":"geste-project","version":1,"source":{"path":"/a.txt","sha256":")" +
          std::string(64, '0') + R"("}})",
      "m.geste");
  QVERIFY(minimal.ok());
  QCOMPARE(minimal->options.mode, pipeline::Mode::kStatic);
  QCOMPARE(minimal->options.filter.order, 5);
  QVERIFY(!minimal->calibration.has_value());
  QVERIFY(minimal->markers.empty());
}

void ProjectTest::fusionOptionsRoundTrip() {
  ProjectDocument d = richDocument();
  d.options.profile = SensorProfile::generic();
  d.options.mode = pipeline::Mode::kFusion;
  d.options.fusion.filter.filter = fusion::FilterKind::kMahony;
  d.options.fusion.filter.use_magnetometer = false;
  d.options.fusion.gyro_calibration = pipeline::GyroCalibrationMode::kFull;
  d.options.fusion.units.gyr_unit = "deg/s";
  d.options.fusion.kinematics = true;
  auto back = parseProjectJson(projectToJson(d, "/data/projects/p.geste"), "p.geste");
  QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
  const pipeline::ProcessingOptions& o = back->options;
  QCOMPARE(o.profile.name, std::string("generic"));
  QCOMPARE(o.mode, pipeline::Mode::kFusion);
  QCOMPARE(o.fusion.filter.filter, fusion::FilterKind::kMahony);
  QCOMPARE(o.fusion.filter.use_magnetometer, false);
  QCOMPARE(o.fusion.gyro_calibration, pipeline::GyroCalibrationMode::kFull);
  QCOMPARE(o.fusion.units.gyr_unit, std::string("deg/s"));
  QCOMPARE(o.fusion.kinematics, true);
  auto bad = parseProjectJson(
      R"({"format":"geste-project","version":1,"source":{"path":"/a.txt","sha256":")" +
          std::string(64, '0') + R"("},"processing":{"fusion":{"filter":"kalman"}}})",
      "p.geste");
  QVERIFY(!bad.ok());
  QCOMPARE(QString::fromStdString(bad.error().message),
           QStringLiteral("p.geste: processing.fusion.filter: expected \"vqf\", "
                          "\"vqf-offline\", \"madgwick\" or \"mahony\", found \"kalman\""));
}

void ProjectTest::badFilesAreRefusedNamingTheKey() {
  const std::string sha(64, 'a');
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{", "p.geste: not a project file"},
      {R"({"format":"geste-calibration"})", "p.geste: format: expected \"geste-project\""},
      {R"({"format":"geste-project","version":2})", "p.geste: version: expected 1"},
      {R"({"format":"geste-project","version":1})", "p.geste: source: expected an object"},
      {R"({"format":"geste-project","version":1,"source":{"path":"/a","sha256":"12"}})",
       "p.geste: source.sha256: expected 64 hex digits, found \"12\""},
      {R"({"format":"geste-project","version":1,"source":{"path":"/a","sha256":")" + sha +
           R"("},"processing":{"mode":"sideways"}})",
       "p.geste: processing.mode: expected \"static\", \"dynamic\" or \"fusion\", found "
       "\"sideways\""},
      {R"({"format":"geste-project","version":1,"source":{"path":"/a","sha256":")" + sha +
           R"("},"processing":{"filter":{"order":40}}})",
       "p.geste: processing: "},
      {R"({"format":"geste-project","version":1,"source":{"path":"/a","sha256":")" + sha +
           R"("},"markers":[{"name":"x"}]})",
       "p.geste: markers[0].time_s: expected a number"},
      {R"({"format":"geste-project","version":1,"source":{"path":"/a","sha256":")" + sha +
           R"("},"view":{"begin_s":3,"end_s":1}})",
       "p.geste: view: expected begin_s < end_s"},
      {R"({"format":"geste-project","version":1,"source":{"path":"/a","sha256":")" + sha +
           R"("},"calibration":{"data":{"format":"geste-calibration","version":1}}})",
       "p.geste: calibration.data"},
  };
  for (const auto& [text, expected] : cases) {
    auto r = parseProjectJson(text, "p.geste");
    QVERIFY2(!r.ok(), text.c_str());
    const std::string message = r.error().toString();
    QVERIFY2(message.find(expected) != std::string::npos, message.c_str());
  }
}

void ProjectTest::sourceSameMovedChangedMissing() {
  QTemporaryDir dir;
  const QString session = dir.filePath(QStringLiteral("s.txt"));
  QVERIFY(writeText(session, "t\tax\n0\t1\n"));
  ProjectDocument d;
  QVERIFY(fingerprintSource(d, session.toStdString()).ok());
  QCOMPARE(d.source_sha256, calib::sha256Hex("t\tax\n0\t1\n"));
  QCOMPARE(d.source_size_bytes, std::uint64_t{9});
  const QString project = dir.filePath(QStringLiteral("p.geste"));
  QVERIFY(writeProjectFile(project.toStdString(), d).ok());
  auto read = readProjectFile(project.toStdString());
  QVERIFY(read.ok());
  auto same = checkSource(*read, project.toStdString());
  QCOMPARE(same->state, SourceCheck::State::kSame);

  // Both moved to another folder together.
  QTemporaryDir other;
  const QString moved_project = other.filePath(QStringLiteral("p.geste"));
  QVERIFY(QFile::copy(project, moved_project));
  QVERIFY(QFile::rename(session, other.filePath(QStringLiteral("s.txt"))));
  auto moved = checkSource(*readProjectFile(moved_project.toStdString()),
                           moved_project.toStdString());
  QCOMPARE(moved->state, SourceCheck::State::kMoved);
  QCOMPARE(QString::fromStdString(moved->path), other.filePath(QStringLiteral("s.txt")));

  // Changed bytes.
  QVERIFY(writeText(other.filePath(QStringLiteral("s.txt")), "t\tax\n0\t2\n"));
  auto changed = checkSource(*readProjectFile(moved_project.toStdString()),
                             moved_project.toStdString());
  QCOMPARE(changed->state, SourceCheck::State::kChanged);
  QCOMPARE(changed->sha256, calib::sha256Hex("t\tax\n0\t2\n"));

  QVERIFY(QFile::remove(other.filePath(QStringLiteral("s.txt"))));
  auto missing = checkSource(*readProjectFile(moved_project.toStdString()),
                             moved_project.toStdString());
  QCOMPARE(missing->state, SourceCheck::State::kMissing);
  QVERIFY(missing->path.empty());
}

void ProjectTest::saveAndReopenGivesTheSameView() {
  QTemporaryDir dir;
  const QString session = dir.filePath(QStringLiteral("draw.txt"));
  QVERIFY(QFile::copy(sampleFile("archery-draw.txt"), session));
  const QString project = dir.filePath(QStringLiteral("draw.geste"));
  std::vector<double> saved_roll;
  {
    ProcessedFixture f;
    TimeWindow window;
    CursorModel cursors;
    MarkerModel markers;
    QObject::connect(&f.sessions, &SessionController::loaded, &window, [&](const auto& s) {
      window.setFull({s->session->time.startS(), s->session->time.at(s->session->rows() - 1)},
                     0.01);
    });
    QVERIFY(f.open(session));
    pipeline::FilterOptions filter;
    filter.lowpass_hz = 3.0;
    f.state.setFilter(filter);
    QVERIFY(f.waitForRun());
    saved_roll = f.state.result()->roll_deg;
    window.setVisible({6.0, 9.5});
    cursors.setCursorA(7.0);
    cursors.setCursorB(8.25);
    cursors.setRange(TimeRange{7.0, 8.25});
    markers.add(7.42, QStringLiteral("Release"));
    markers.add(2.0, QStringLiteral("Raise"));
    ProjectController projects(&f.sessions, &f.state, &window, &cursors, &markers);
    QVERIFY(saveAndWait(projects, project));
    QCOMPARE(projects.currentPath(), project);
  }
  ProcessedFixture f;
  TimeWindow window;
  CursorModel cursors;
  MarkerModel markers;
  QObject::connect(&f.sessions, &SessionController::loaded, &window, [&](const auto& s) {
    window.setFull({s->session->time.startS(), s->session->time.at(s->session->rows() - 1)},
                   0.01);
    markers.clear();  // as the tools do for a new session
  });
  ProjectController projects(&f.sessions, &f.state, &window, &cursors, &markers);
  QSignalSpy restored(&projects, &ProjectController::restored);
  QSignalSpy finished(&f.processing, &ProcessingController::finished);
  projects.open(project);
  QVERIFY(restored.wait(kFixtureWaitMs));
  QVERIFY(finished.wait(kFixtureWaitMs) || !finished.isEmpty());
  while (f.processing.isBusy()) QVERIFY(finished.wait(kFixtureWaitMs));
  QCOMPARE(QString::fromStdString(f.sessions.current()->session->source_path), session);
  QVERIFY(window.visible() == (TimeRange{6.0, 9.5}));
  QCOMPARE(cursors.cursorAS(), std::optional<double>(7.0));
  QCOMPARE(cursors.cursorBS(), std::optional<double>(8.25));
  QVERIFY(cursors.range() == (std::optional<TimeRange>(TimeRange{7.0, 8.25})));
  QCOMPARE(markers.markers().size(), std::size_t{2});
  QCOMPARE(markers.markers()[0].name, QStringLiteral("Raise"));
  QCOMPARE(markers.markers()[1].time_s, 7.42);
  QCOMPARE(f.state.options().filter.lowpass_hz, 3.0);
  QCOMPARE(f.state.calibrationSource().path, sampleCalibration());
  QVERIFY(f.state.result() != nullptr);
  QVERIFY(f.state.result()->roll_deg == saved_roll);  // the same numbers, bit for bit
}

void ProjectTest::changedSourceIsOpenedOnlyWhenAsked() {
  QTemporaryDir dir;
  const QString session = dir.filePath(QStringLiteral("poses.txt"));
  QVERIFY(QFile::copy(sampleFile("static-poses.txt"), session));
  QFile::setPermissions(session, QFile::ReadOwner | QFile::WriteOwner);
  const QString project = dir.filePath(QStringLiteral("poses.geste"));
  {
    ProcessedFixture f;
    QVERIFY(f.open(session));
    ProjectController projects(&f.sessions, &f.state, nullptr);
    QVERIFY(saveAndWait(projects, project));
  }
  QFile edit(session);
  QVERIFY(edit.open(QIODevice::Append));
  edit.write("\n");
  edit.close();
  ProcessedFixture f;
  ProjectController projects(&f.sessions, &f.state, nullptr);
  QSignalSpy changed(&projects, &ProjectController::sourceChanged);
  QSignalSpy started(&f.sessions, &SessionController::loadingStarted);
  projects.open(project);
  QTRY_COMPARE_WITH_TIMEOUT(changed.size(), 1, kFixtureWaitMs);
  QVERIFY(changed.first().first().toString().contains(session));
  QCOMPARE(started.size(), 0);  // not opened behind the user's back
  QVERIFY(projects.hasPendingChangedSource());
  QSignalSpy restored(&projects, &ProjectController::restored);
  projects.openAnyway();
  QCOMPARE(started.size(), 1);
  QVERIFY(restored.wait(kFixtureWaitMs));
}

void ProjectTest::missingSourceFailsAndRestoresNothing() {
  QTemporaryDir dir;
  const QString session = dir.filePath(QStringLiteral("poses.txt"));
  QVERIFY(QFile::copy(sampleFile("static-poses.txt"), session));
  const QString project = dir.filePath(QStringLiteral("poses.geste"));
  {
    ProcessedFixture f;
    QVERIFY(f.open(session, QString()));
    ProjectController projects(&f.sessions, &f.state, nullptr);
    QVERIFY(saveAndWait(projects, project));
  }
  QVERIFY(QFile::remove(session));
  ProcessedFixture f;
  ProjectController projects(&f.sessions, &f.state, nullptr);
  QSignalSpy failed(&projects, &ProjectController::failed);
  QSignalSpy started(&f.sessions, &SessionController::loadingStarted);
  projects.open(project);
  QTRY_COMPARE_WITH_TIMEOUT(failed.size(), 1, kFixtureWaitMs);
  const std::string message = failed.first().first().value<Error>().toString();
  QVERIFY2(message.find("poses.txt is missing") != std::string::npos, message.c_str());
  QCOMPARE(started.size(), 0);
  // Saving without a session is refused.
  QVERIFY(!saveAndWait(projects, dir.filePath(QStringLiteral("x.geste"))));
  // A file that is not a project.
  projects.open(sampleCalibration());
  QTRY_COMPARE_WITH_TIMEOUT(failed.size(), 3, kFixtureWaitMs);
  QVERIFY(failed.last().first().value<Error>().toString().find("format") != std::string::npos);
}

// Save and Open return at once: the SHA-256 of the source (half a second for a 1-hour file)
// is computed on a worker, with progress, and the end is said by a signal.
void ProjectTest::theSourceIsHashedOffTheGuiThread() {
  QTemporaryDir dir;
  ProcessedFixture f;
  QVERIFY(f.open(sampleFile("static-poses.txt")));
  ProjectController projects(&f.sessions, &f.state, nullptr);
  QSignalSpy saved(&projects, &ProjectController::saved);
  QSignalSpy progress(projects.job(), &BackgroundJob::progress);
  const QString project = dir.filePath(QStringLiteral("p.geste"));
  projects.save(project);
  QVERIFY(projects.isBusy());
  QCOMPARE(saved.count(), 0);  // not yet: the worker hashes
  QVERIFY(saved.wait(kFixtureWaitMs));
  QVERIFY(!projects.isBusy());
  QVERIFY(!progress.isEmpty());
  QCOMPARE(progress.last().first().toDouble(), 1.0);
  QSignalSpy restored(&projects, &ProjectController::restored);
  QSignalSpy started(&f.sessions, &SessionController::loadingStarted);
  projects.open(project);
  QVERIFY(projects.isBusy());
  QCOMPARE(started.count(), 0);  // the source is checked first, on the worker
  QVERIFY(restored.wait(kFixtureWaitMs));
}

QTEST_MAIN(ProjectTest)
#include "project_test.moc"
