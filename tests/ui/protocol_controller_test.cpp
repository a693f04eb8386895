// ProtocolController on the bundled samples, against their simulator truth (data/*.truth.json):
// the table has the truth's reps / shots, each row's span is the truth's rep or shot (lifting
// within 50 ms, archery within 50 ms: the tolerances of docs/protocols.md), showing a row
// puts cursors A/B on its ends and the plots around it; the numbers are the core's
// (protocols::runProtocol on the same file and calibration, as `geste protocol` runs it),
// the CSV is the core writer's bytes, the report is a one-page PDF; a new session drops the
// table, a failure is a value.
#include "ui/controllers/protocol_controller.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/processing_state.h"
#include "ui/models/time_window.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 30000;

QString sample(const char* name) {
  return QDir(QStringLiteral(GESTE_SOURCE_DATA_DIR)).filePath(QString::fromLatin1(name));
}

nlohmann::json truth(const char* stem) {
  std::ifstream in(sample(stem).toStdString() + ".truth.json");
  return nlohmann::json::parse(in);
}

// Opens a bundled sample; its true calibration is chosen by the workbench itself.
bool open(Workbench& wb, const char* name) {
  bool loaded = false;
  auto c = QObject::connect(wb.sessions(), &SessionController::loaded, [&] { loaded = true; });
  wb.sessions()->open(sample(name));
  const bool ok = QTest::qWaitFor([&] { return loaded; }, kWaitMs);
  QObject::disconnect(c);
  return ok && wb.processingState()->calibration().has_value();
}

bool runAndWait(ProtocolController* p) {
  bool ended = false;
  auto a = QObject::connect(p, &ProtocolController::finished, [&] { ended = true; });
  auto b = QObject::connect(p, &ProtocolController::failed, [&] { ended = true; });
  const bool started = p->run();
  const bool ok = started && QTest::qWaitFor([&] { return ended; }, kWaitMs);
  QObject::disconnect(a);
  QObject::disconnect(b);
  return ok;
}

// The core's own run on the same file and calibration (what `geste protocol` computes).
protocols::ProtocolOutcome coreRun(const char* name, const Calibration& calibration,
                                   const protocols::ProtocolRunOptions& options) {
  auto session = io::readSession(sample(name).toStdString());
  if (!session) qFatal("%s", session.error().toString().c_str());
  auto prepared = protocols::prepareSession(*session, calibration, SensorProfile::medallion());
  if (!prepared) qFatal("%s", prepared.error().toString().c_str());
  auto outcome = protocols::runProtocol(*prepared, options);
  if (!outcome) qFatal("%s", outcome.error().toString().c_str());
  return std::move(*outcome);
}

bool sameTable(const protocols::ProtocolTable& a, const protocols::ProtocolTable& b) {
  if (a.rows.size() != b.rows.size() || a.columns.size() != b.columns.size()) return false;
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
      const double x = a.rows[r][c], y = b.rows[r][c];
      if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
    }
  }
  return true;
}
}  // namespace

class ProtocolControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void liftingRepsAreTheTruths();
  void archeryShotIsTheTruths_data();
  void archeryShotIsTheTruths();
  void archeryPairIsAlignedOnTheRelease();
  void showRowZoomsAndPlacesTheCursors();
  void csvIsTheCoreWritersAndReportIsOnePage();
  void aNewSessionDropsTheTable();
  void failuresAreValues();
};

void ProtocolControllerTest::liftingRepsAreTheTruths() {
  Workbench wb;
  QVERIFY(open(wb, "guided-lift.txt"));
  const nlohmann::json t = truth("guided-lift");
  ProtocolController* p = wb.protocols();
  protocols::ProtocolRunOptions o = p->options();
  o.protocol = protocols::Protocol::kLifting;
  o.lifting.mass_kg = t["mass_kg"].get<double>();
  p->setOptions(o);
  QVERIFY(runAndWait(p));
  QVERIFY2(p->outcome() != nullptr, p->lastError() ? p->lastError()->toString().c_str() : "");
  const protocols::ProtocolOutcome& out = *p->outcome();
  QCOMPARE(out.table.item_key, std::string("reps"));
  QCOMPARE(out.table.rows.size(), t["reps"].size());
  int peak_column = -1;
  for (std::size_t c = 0; c < out.table.columns.size(); ++c) {
    if (out.table.columns[c].key == "peak_velocity_mps") peak_column = static_cast<int>(c);
  }
  QVERIFY(peak_column >= 0);
  for (std::size_t k = 0; k < out.table.rows.size(); ++k) {
    const nlohmann::json& rep = t["reps"][k];
    const auto span = protocolRowSpan(out, static_cast<int>(k));
    QVERIFY(span.has_value());
    QVERIFY2(std::abs(span->begin_s - rep["up_start_s"].get<double>()) < 0.05,
             qPrintable(QString::number(span->begin_s)));
    QVERIFY2(std::abs(span->end_s - rep["down_end_s"].get<double>()) < 0.05,
             qPrintable(QString::number(span->end_s)));
    const double peak = out.table.rows[k][static_cast<std::size_t>(peak_column)];
    const double true_peak = rep["peak_up_velocity_mps"].get<double>();
    QVERIFY(std::abs(peak - true_peak) < 0.05 * true_peak);
  }
  // The CLI's numbers: the same run through the core alone.
  const auto core = coreRun("guided-lift.txt", *wb.processingState()->calibration(), o);
  QVERIFY(sameTable(out.table, core.table));
}

void ProtocolControllerTest::archeryShotIsTheTruths_data() {
  QTest::addColumn<QString>("stem");
  QTest::newRow("wrist") << QStringLiteral("archery-draw");
  QTest::newRow("bow") << QStringLiteral("archery-bow");
}

void ProtocolControllerTest::archeryShotIsTheTruths() {
  QFETCH(QString, stem);
  const std::string file = stem.toStdString() + ".txt";
  Workbench wb;
  QVERIFY(open(wb, file.c_str()));
  const nlohmann::json t = truth(stem.toStdString().c_str());
  ProtocolController* p = wb.protocols();
  p->setProtocol(protocols::Protocol::kArchery);
  QVERIFY(runAndWait(p));
  QVERIFY2(p->outcome() != nullptr, p->lastError() ? p->lastError()->toString().c_str() : "");
  const protocols::ProtocolOutcome& out = *p->outcome();
  QCOMPARE(out.table.item_key, std::string("shots"));
  QCOMPARE(out.table.rows.size(), t["shots"].size());
  for (std::size_t k = 0; k < out.table.rows.size(); ++k) {
    const nlohmann::json& shot = t["shots"][k];
    const auto span = protocolRowSpan(out, static_cast<int>(k));
    QVERIFY(span.has_value());
    QVERIFY2(std::abs(span->begin_s - shot["raise_start_s"].get<double>()) < 0.05,
             qPrintable(QString::number(span->begin_s)));
    QVERIFY2(std::abs(span->end_s - shot["follow_through_end_s"].get<double>()) < 0.05,
             qPrintable(QString::number(span->end_s)));
  }
  const auto core =
      coreRun(file.c_str(), *wb.processingState()->calibration(), p->options());
  QVERIFY(sameTable(out.table, core.table));
}

void ProtocolControllerTest::archeryPairIsAlignedOnTheRelease() {
  Workbench wb;
  QVERIFY(open(wb, "archery-draw.txt"));
  ProtocolController* p = wb.protocols();
  p->setProtocol(protocols::Protocol::kArchery);
  p->setBowPath(sample("archery-bow.txt"));
  p->setBowCalibrationPath(sample("archery-bow.truth-calibration.json"));
  QVERIFY(runAndWait(p));
  QVERIFY2(p->outcome() != nullptr, p->lastError() ? p->lastError()->toString().c_str() : "");
  const protocols::ProtocolOutcome& out = *p->outcome();
  // The bow's clock leads by the truth's 0.37 s (data/archery-bow.truth.json).
  const double lead = truth("archery-bow")["clock_lead_s"].get<double>();
  QVERIFY(out.json.contains("bow") && out.json["bow"].is_object());
  QVERIFY(std::abs(out.json["bow"]["clock_offset_s"].get<double>() - lead) < 1e-3);
  // The same as the core's pair, each sensor with its own calibration.
  auto wrist_session = io::readSession(sample("archery-draw.txt").toStdString());
  auto bow_session = io::readSession(sample("archery-bow.txt").toStdString());
  auto bow_calibration =
      readCalibrationFile(sample("archery-bow.truth-calibration.json").toStdString());
  QVERIFY(wrist_session.ok() && bow_session.ok() && bow_calibration.ok());
  auto wrist = protocols::prepareSession(*wrist_session, *wb.processingState()->calibration(),
                                         SensorProfile::medallion());
  auto bow = protocols::prepareSession(*bow_session, *bow_calibration, SensorProfile::medallion());
  QVERIFY(wrist.ok() && bow.ok());
  protocols::ProtocolRunOptions o = p->options();
  o.bow = &*bow;
  auto core = protocols::runProtocol(*wrist, o);
  QVERIFY(core.ok());
  QVERIFY(sameTable(out.table, core->table));
  int differential = -1;
  for (std::size_t c = 0; c < out.table.columns.size(); ++c) {
    if (out.table.columns[c].key == "differential_draw_rms_mps2") differential = static_cast<int>(c);
  }
  QVERIFY(differential >= 0);
  QVERIFY(std::isfinite(out.table.rows[0][static_cast<std::size_t>(differential)]));

  // A bow file that cannot be read is the run's failure, naming it.
  p->setBowPath(sample("no-such-bow.txt"));
  QVERIFY(runAndWait(p));
  QVERIFY(p->lastError().has_value());
  QVERIFY(p->outcome() == nullptr);  // the pair's table is not shown beside the error
  QVERIFY(QString::fromStdString(p->lastError()->toString()).contains(QStringLiteral("no-such-bow")));
}

void ProtocolControllerTest::showRowZoomsAndPlacesTheCursors() {
  Workbench wb;
  MainWindow window(&wb);  // its plots give the time window the session's extent
  QVERIFY(open(wb, "guided-lift.txt"));
  ProtocolController* p = wb.protocols();
  QVERIFY(!p->showRow(0));  // no table yet
  p->setProtocol(protocols::Protocol::kLifting);
  QVERIFY(runAndWait(p));
  QVERIFY(p->outcome() != nullptr);
  const int rows = static_cast<int>(p->outcome()->table.rows.size());
  for (int k = 0; k < rows; ++k) {
    QVERIFY(p->showRow(k));
    const TimeRange span = *protocolRowSpan(*p->outcome(), k);
    const CursorModel* cursors = wb.tools()->cursors();
    QCOMPARE(*cursors->cursorAS(), span.begin_s);
    QCOMPARE(*cursors->cursorBS(), span.end_s);
    const TimeRange visible = wb.timeWindow()->visible();
    QVERIFY(visible.begin_s <= span.begin_s && visible.end_s >= span.end_s);
    // Zoomed onto the rep: not the whole session.
    QVERIFY(visible.spanS() < 0.5 * wb.timeWindow()->full().spanS());
  }
  QVERIFY(!p->showRow(rows));
  QVERIFY(!p->showRow(-1));
}

void ProtocolControllerTest::csvIsTheCoreWritersAndReportIsOnePage() {
  Workbench wb;
  QVERIFY(open(wb, "archery-draw.txt"));
  ProtocolController* p = wb.protocols();
  QTemporaryDir dir;
  QVERIFY(!p->exportCsv(dir.filePath(QStringLiteral("none.csv"))));  // nothing to export
  QVERIFY(!p->writeReport(dir.filePath(QStringLiteral("none.pdf")), QString(), QStringLiteral("en")));
  p->setProtocol(protocols::Protocol::kArchery);
  QVERIFY(runAndWait(p));
  QVERIFY(p->outcome() != nullptr);
  const QString csv = dir.filePath(QStringLiteral("shots.csv"));
  QVERIFY(p->exportCsv(csv));
  QFile f(csv);
  QVERIFY(f.open(QIODevice::ReadOnly));
  const auto core = coreRun("archery-draw.txt", *wb.processingState()->calibration(), p->options());
  QCOMPARE(f.readAll().toStdString(), protocols::tableCsvText(core.table));

  const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
  QString written;
  connect(p, &ProtocolController::reportWritten, this, [&](const QString& path) { written = path; });
  QVERIFY(p->writeReport(pdf, QStringLiteral("A. Archer"), QStringLiteral("fr")));
  QTRY_VERIFY_WITH_TIMEOUT(!written.isEmpty(), kWaitMs);
  QCOMPARE(written, pdf);
  QFile report(pdf);
  QVERIFY(report.open(QIODevice::ReadOnly));
  const QByteArray bytes = report.readAll();
  QVERIFY(bytes.startsWith("%PDF-"));
  QVERIFY(bytes.contains("/Count 1"));  // one page
}

void ProtocolControllerTest::aNewSessionDropsTheTable() {
  Workbench wb;
  QVERIFY(open(wb, "archery-draw.txt"));
  ProtocolController* p = wb.protocols();
  p->setProtocol(protocols::Protocol::kArchery);
  QVERIFY(runAndWait(p));
  QVERIFY(p->outcome() != nullptr);
  QVERIFY(open(wb, "guided-lift.txt"));
  QVERIFY(p->outcome() == nullptr);
  QVERIFY(!p->lastError().has_value());
  QCOMPARE(p->options().protocol, protocols::Protocol::kArchery);  // the choice stays
}

void ProtocolControllerTest::failuresAreValues() {
  Workbench wb;
  ProtocolController* p = wb.protocols();
  QVERIFY(!p->blocker().isEmpty());  // no session
  QVERIFY(!p->run());
  QVERIFY(open(wb, "guided-lift.txt"));
  QVERIFY(p->blocker().isEmpty());
  protocols::ProtocolRunOptions o = p->options();
  o.protocol = protocols::Protocol::kCyclic;
  o.cyclic.start_marker_s = 1e5;  // far past the end of the session
  p->setOptions(o);
  QVERIFY(runAndWait(p));
  QVERIFY(p->outcome() == nullptr);
  QVERIFY(p->lastError().has_value());
  QVERIFY(!p->lastError()->message.empty());
}

QTEST_MAIN(ProtocolControllerTest)
#include "protocol_controller_test.moc"
