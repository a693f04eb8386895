// The 9-axis fusion in the workbench, through the real readers and the real window:
// - a BROAD trial (tests/data/broad, HDF5) opens with its gyroscope chart, switches to the
//   generic profile and the "9-axis fusion" mode, plots the fused orientation and the
//   earth-frame acceleration, turns the 3-D view with the fused quaternion, and its error
//   table equals (bit for bit) pipeline::scoreAgainstReference on a run made here with the
//   options `geste evaluate` uses, equals `geste evaluate --json` itself (the built binary),
//   and equals the VQF reference implementation's published figures for the four shared
//   trials (tests/data/broad/published.json: 1.93 / 1.49 / 0.90 / 1.55° total) within their
//   rounding;
// - a 6-channel medallion session is not offered the mode (and leaves it after a trial);
// - a 9-axis CSV written here (a sensor tilted 20° about x, turning at 30°/s about the
//   vertical, units in the header: m/s², deg/s, µT) opens and fuses to the motion it was
//   made from: roll 20°, pitch 0, yaw 30°/s·t from magnetic north.
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "ui/controllers/evaluation_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/cursors.h"
#include "ui/models/processing_state.h"
#include "ui/screenshot.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/main_window.h"
#include "ui/views/processing_panel.h"
#include "ui/views/time_plots_view.h"
#include "ui/views/work_panel.h"
#include "ui/workbench.h"
#include "core/common/math_types.h"
#include "core/io/hdf5/broad_reader.h"
#include "core/pipeline/fusion_evaluation.h"
#include "core/pipeline/process.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {

constexpr int kWaitMs = 60000;

QString trialPath(const QString& name) {
  return QDir(QStringLiteral(GESTE_TEST_DATA_DIR "/broad")).filePath(name + QStringLiteral(".hdf5"));
}

// The published figures of the VQF reference implementation (published.json's "vqf").
struct Published {
  const char* trial;
  double total_deg, heading_deg, inclination_deg;
};
constexpr Published kVqf[] = {
    {"03_undisturbed_slow_rotation_C", 1.93, 1.88, 0.42},
    {"09_undisturbed_fast_rotation_with_breaks_B", 1.49, 1.20, 0.87},
    {"11_undisturbed_slow_translation_B", 0.90, 0.80, 0.42},
    {"24_disturbed_tapping_A", 1.55, 1.42, 0.61},
};

// What `geste evaluate TRIAL` computes (cmd_evaluate.cpp's options), made here without the
// workbench.
fusion::OrientationErrors coreScore(const QString& path, bool six_d = false) {
  auto trial = io::readBroadTrial(path.toStdString());
  if (!trial) qFatal("%s", trial.error().toString().c_str());
  pipeline::ProcessingOptions options;
  options.profile = SensorProfile::generic();
  options.mode = pipeline::Mode::kFusion;
  options.fusion.filter.use_magnetometer = !six_d;
  options.contents.calibrated = false;
  auto result = pipeline::process(io::sessionFromBroadTrial(*trial), options);
  if (!result) qFatal("%s", result.error().toString().c_str());
  auto errors = pipeline::scoreAgainstReference(*result, trial->opt_quat_enu, trial->movement);
  if (!errors) qFatal("%s", errors.error().toString().c_str());
  return *errors;
}

// A workbench and its window on real files.
struct Bench {
  Workbench workbench;
  MainWindow window{&workbench};
  Bench() {
    workbench.processing()->setDebounceMs(0);
    window.resize(1400, 900);
    window.show();
  }
  ProcessingPanel* panel() const { return window.views().work_panel->processingPanel(); }
  // Opens `path` and waits until its run is finished (or cannot start) and, when it can be,
  // scored.
  bool open(const QString& path) {
    QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
    workbench.sessions()->open(path);
    if (!loaded.wait(kWaitMs)) return false;
    return settle();
  }
  bool settle() {
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < kWaitMs) {
      QTest::qWait(20);
      ProcessingController* p = workbench.processing();
      if (!p->isBusy() && (!p->blocker().isEmpty() || p->lastError())) return true;  // no run
      const auto& run = workbench.processingState()->run();
      EvaluationController* e = workbench.evaluations();
      if (run && run->session == workbench.processing()->session() &&
          !workbench.processing()->isBusy() &&
          (!e->hasReference() || e->score() || !e->problem().isEmpty())) {
        return true;
      }
    }
    return false;
  }
  QString tableText(int row) const { return panel()->errorTable()->item(row, 1)->text(); }
  std::vector<QString> chartTitles() const {
    std::vector<QString> titles;
    for (ChannelChartView* c : window.views().plots->charts()) titles.push_back(c->chart()->title());
    return titles;
  }
};

// The motion: R(t) = Rz(ω t) · Rx(φ), sensor → NWU. Body rate R^T·(0, 0, ω) = (0, ω sin φ,
// ω cos φ), constant; gravity and the field are the earth's vectors seen in the sensor frame.
constexpr double kRateHz = 100.0, kSeconds = 20.0;
constexpr double kOmegaDps = 30.0, kRollDeg = 20.0;

// Writes the turning sensor as a CSV (rates in deg/s), with units in the header or without;
// "" when it cannot be written.
QString writeTurningSensor(const QString& path, bool units) {
  constexpr double kFieldUt = 47.0, kDipDeg = 64.0, kG = 9.81;
  const double phi = kRollDeg / kDegPerRad;
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) return QString();
  QTextStream out(&file);
  out.setRealNumberPrecision(10);
  out << (units ? "time (s),ax (m/s^2),ay (m/s^2),az (m/s^2),gx (deg/s),gy (deg/s),gz (deg/s),"
                  "hx (uT),hy (uT),hz (uT)\n"
                : "time,ax,ay,az,gx,gy,gz,hx,hy,hz\n");
  const Vec3 b_earth(kFieldUt * std::cos(kDipDeg / kDegPerRad), 0.0,
                     -kFieldUt * std::sin(kDipDeg / kDegPerRad));
  for (int i = 0; i < static_cast<int>(kRateHz * kSeconds); ++i) {
    const double t = i / kRateHz;
    const Mat3 r = (Eigen::AngleAxisd(kOmegaDps * t / kDegPerRad, Vec3::UnitZ()) *
                    Eigen::AngleAxisd(phi, Vec3::UnitX()))
                       .toRotationMatrix();
    const Vec3 a = r.transpose() * Vec3(0.0, 0.0, kG);
    const Vec3 h = r.transpose() * b_earth;
    out << t << ',' << a.x() << ',' << a.y() << ',' << a.z() << ',' << 0.0 << ','
        << kOmegaDps * std::sin(phi) << ',' << kOmegaDps * std::cos(phi) << ',' << h.x() << ','
        << h.y() << ',' << h.z() << '\n';
  }
  return path;
}

// The largest roll / pitch / yaw error [deg] of a run against the turning sensor's motion.
double worstTurnErrorDeg(const pipeline::ProcessingResult& r) {
  double worst_deg = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double yaw = std::remainder(kOmegaDps * r.time.at(i), 360.0);
    worst_deg = std::max({worst_deg, std::abs(r.roll_deg[i] - kRollDeg), std::abs(r.pitch_deg[i]),
                          std::abs(std::remainder(r.yaw_deg[i] - yaw, 360.0))});
  }
  return worst_deg;
}

bool offersFusion(const QComboBox* modes) {
  return modes->findData(static_cast<int>(pipeline::Mode::kFusion)) >= 0;
}

}  // namespace

class FusionModeTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void cleanup() { test::closeMessageBoxes(); }
  void broadTrialOpensIntoTheFusion();
  void errorTableIsTheCoresAndThePublishedFigures();
  void errorTableIsWhatGesteEvaluatePrints();
  void sixDIsJudgedOnInclination();
  void medallionSessionIsNotOfferedTheFusion();
  void nineAxisCsvOpensAndFuses();
  void unitlessCsvFusesWithTheUnitsChosen();
};

void FusionModeTest::broadTrialOpensIntoTheFusion() {
  Bench b;
  QVERIFY(b.open(trialPath(QString::fromLatin1(kVqf[0].trial))));
  // The IMU's channels, the gyroscope in its own chart.
  QCOMPARE(b.chartTitles(),
           (std::vector<QString>{QStringLiteral("Accelerometer"), QStringLiteral("Gyroscope"),
                                 QStringLiteral("Magnetometer")}));
  // A digital IMU: physical readings, the fusion chosen and offered.
  const pipeline::ProcessingOptions& o = b.workbench.processingState()->options();
  QCOMPARE(QString::fromStdString(o.profile.name), QStringLiteral("generic"));
  QVERIFY(o.mode == pipeline::Mode::kFusion);
  QVERIFY(offersFusion(b.panel()->modeBox()));
  QVERIFY(b.panel()->shownMode() == pipeline::Mode::kFusion);
  QCOMPARE(b.panel()->profileBox()->currentIndex(), 1);  // physical units
  QVERIFY(b.panel()->fusionFilterBox()->isVisible());
  QCOMPARE(b.panel()->fusionFilterBox()->currentText(), QStringLiteral("VQF"));
  QVERIFY(b.panel()->magnetometerBox()->isChecked());
  QVERIFY(b.workbench.processing()->blocker().isEmpty());  // no calibration needed
  QCOMPARE(b.window.views().calibration_status->text(),
           QStringLiteral("Calibration: None needed: the readings are in physical units"));

  // The result's charts: the fused orientation and the earth-frame acceleration.
  const auto run = b.workbench.processingState()->run();
  QVERIFY(run);
  const ResultChart* angles = run->plots->chart(QStringLiteral("angles"));
  QVERIFY(angles);
  QCOMPARE(angles->channels.title, QStringLiteral("Orientation (fused)"));
  QCOMPARE(angles->channels.channels.size(), std::size_t{3});
  QVERIFY(run->plots->chart(QStringLiteral("earth_acceleration")));
  QVERIFY(run->plots->chart(QStringLiteral("angular_rate")));
  // The roll/pitch/yaw curves are those of the quaternions (Z-Y-X), sampled through the run.
  const pipeline::ProcessingResult& r = *run->result;
  for (std::size_t i = 0; i < r.size(); i += 997) {
    const Attitude q = attitudeFromEulerDeg(r.roll_deg[i], r.pitch_deg[i], r.yaw_deg[i]);
    const double s = q.w * r.q_w[i] + q.x * r.q_x[i] + q.y * r.q_y[i] + q.z * r.q_z[i] < 0 ? -1 : 1;
    QVERIFY(std::abs(q.w - s * r.q_w[i]) < 1e-9 && std::abs(q.z - s * r.q_z[i]) < 1e-9);
  }
  // The 3-D view follows the fused quaternion at the focus time.
  const std::size_t i = r.size() / 2;
  const auto shown = b.workbench.tools()->attitudeAt(r.time.at(i));
  QVERIFY(shown);
  QCOMPARE(shown->w, r.q_w[i]);
  QCOMPARE(shown->z, r.q_z[i]);
  QVERIFY(b.panel()->errorGroup()->isVisible());

  // docs/screenshots/fusion-mode.png when GESTE_SCREENSHOT_DIR is set.
  const QString dir = qEnvironmentVariable("GESTE_SCREENSHOT_DIR");
  if (!dir.isEmpty()) {
    b.workbench.tools()->cursors()->setCursorA(100.0);  // the 3-D view at 100 s
    b.window.resize(1500, 1000);
    b.window.resizeDocks({b.window.views().work_dock}, {400}, Qt::Horizontal);
    QTest::qWait(600);  // layouts, deferred redraws
    QVERIFY(saveWidgetImage(&b.window, QDir(dir).filePath(QStringLiteral("fusion-mode.png"))));
  }
}

void FusionModeTest::errorTableIsTheCoresAndThePublishedFigures() {
  Bench b;
  for (const Published& p : kVqf) {
    const QString path = trialPath(QString::fromLatin1(p.trial));
    QVERIFY2(b.open(path), p.trial);
    const auto& score = b.workbench.evaluations()->score();
    QVERIFY2(score.has_value(), qPrintable(b.workbench.evaluations()->problem()));
    QVERIFY(!score->six_d);
    QCOMPARE(score->filter, QStringLiteral("vqf"));
    // The same call on the same options: the same numbers, to the last bit.
    const fusion::OrientationErrors core = coreScore(path);
    QCOMPARE(score->errors.total_rmse_deg, core.total_rmse_deg);
    QCOMPARE(score->errors.heading_rmse_deg, core.heading_rmse_deg);
    QCOMPARE(score->errors.inclination_rmse_deg, core.inclination_rmse_deg);
    QCOMPARE(score->errors.samples, core.samples);
    // The reference implementation's figures, within their rounding (±0.005°).
    QVERIFY2(std::abs(score->errors.total_rmse_deg - p.total_deg) <= 0.005, p.trial);
    QVERIFY2(std::abs(score->errors.heading_rmse_deg - p.heading_deg) <= 0.005, p.trial);
    QVERIFY2(std::abs(score->errors.inclination_rmse_deg - p.inclination_deg) <= 0.005, p.trial);
    // The table shows them, rounded as published.
    QCOMPARE(b.tableText(0), QStringLiteral("%1°").arg(p.total_deg, 0, 'f', 2));
    QCOMPARE(b.tableText(1), QStringLiteral("%1°").arg(p.heading_deg, 0, 'f', 2));
    QCOMPARE(b.tableText(2), QStringLiteral("%1°").arg(p.inclination_deg, 0, 'f', 2));
    QCOMPARE(b.tableText(3), QLocale().toString(static_cast<qulonglong>(core.samples)));
  }
}

void FusionModeTest::errorTableIsWhatGesteEvaluatePrints() {
  const QString path = trialPath(QString::fromLatin1(kVqf[3].trial));
  QProcess cli;
  cli.start(QStringLiteral(GESTE_CLI), {QStringLiteral("evaluate"), path, QStringLiteral("--json")});
  QVERIFY(cli.waitForFinished(kWaitMs));
  QCOMPARE(cli.exitCode(), 0);
  const QJsonObject json = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
  Bench b;
  QVERIFY(b.open(path));
  const auto& score = b.workbench.evaluations()->score();
  QVERIFY(score);
  // JSON carries the shortest round-trip decimal: the same doubles.
  QCOMPARE(score->errors.total_rmse_deg, json.value(QStringLiteral("total_rmse_deg")).toDouble());
  QCOMPARE(score->errors.heading_rmse_deg,
           json.value(QStringLiteral("heading_rmse_deg")).toDouble());
  QCOMPARE(score->errors.inclination_rmse_deg,
           json.value(QStringLiteral("inclination_rmse_deg")).toDouble());
  QCOMPARE(static_cast<qint64>(score->errors.samples),
           json.value(QStringLiteral("samples")).toInteger());
}

void FusionModeTest::sixDIsJudgedOnInclination() {
  const QString path = trialPath(QString::fromLatin1(kVqf[1].trial));
  Bench b;
  QVERIFY(b.open(path));
  b.panel()->magnetometerBox()->setChecked(false);  // 6D, as geste evaluate --6d
  QVERIFY(!b.workbench.processingState()->options().fusion.filter.use_magnetometer);
  QVERIFY(b.settle());
  QTRY_VERIFY_WITH_TIMEOUT(b.workbench.evaluations()->score() &&
                               b.workbench.evaluations()->score()->six_d,
                           kWaitMs);
  const auto& score = b.workbench.evaluations()->score();
  const fusion::OrientationErrors core = coreScore(path, /*six_d=*/true);
  QCOMPARE(score->errors.inclination_rmse_deg, core.inclination_rmse_deg);
  // VQF's 6D inclination is its 9D one (docs/accuracy.md: 0.87° on trial 09).
  QVERIFY(std::abs(score->errors.inclination_rmse_deg - kVqf[1].inclination_deg) <= 0.005);
  QCOMPARE(b.tableText(0), QStringLiteral("n/a (6D)"));
  QCOMPARE(b.tableText(1), QStringLiteral("n/a (6D)"));
  QCOMPARE(b.tableText(2), QStringLiteral("%1°").arg(kVqf[1].inclination_deg, 0, 'f', 2));
}

void FusionModeTest::medallionSessionIsNotOfferedTheFusion() {
  // The bundled medallion sample: ax..hz and vcc, no gyroscope.
  const QString medallion = QStringLiteral(GESTE_SOURCE_DATA_DIR "/static-poses.txt");
  {
    Bench b;
    QVERIFY(b.open(medallion));
    QVERIFY(!offersFusion(b.panel()->modeBox()));
    QCOMPARE(b.panel()->modeBox()->count(), 2);
    QVERIFY(!b.panel()->errorGroup()->isVisible());
  }
  // After a trial, the medallion's session leaves the fusion and the IMU's profile.
  Bench b;
  QVERIFY(b.open(trialPath(QString::fromLatin1(kVqf[2].trial))));
  QVERIFY(offersFusion(b.panel()->modeBox()));
  QVERIFY(b.open(medallion));
  const pipeline::ProcessingOptions& o = b.workbench.processingState()->options();
  QVERIFY(o.mode == pipeline::Mode::kStatic);
  QCOMPARE(QString::fromStdString(o.profile.name), QStringLiteral("medallion"));
  QVERIFY(!offersFusion(b.panel()->modeBox()));
  QVERIFY(b.panel()->shownMode() == pipeline::Mode::kStatic);
  QCOMPARE(b.panel()->profileBox()->currentIndex(), 0);  // medallion voltages
  QVERIFY(!b.workbench.evaluations()->hasReference());
  QVERIFY(!b.panel()->errorGroup()->isVisible());
}

void FusionModeTest::nineAxisCsvOpensAndFuses() {
  QTemporaryDir dir;
  const QString path = writeTurningSensor(dir.filePath(QStringLiteral("phone-9axis.csv")), true);
  QVERIFY(!path.isEmpty());
  Bench b;
  QVERIFY(b.open(path));
  QCOMPARE(b.chartTitles(),
           (std::vector<QString>{QStringLiteral("Accelerometer"), QStringLiteral("Gyroscope"),
                                 QStringLiteral("Magnetometer")}));
  QVERIFY(b.workbench.processingState()->options().mode == pipeline::Mode::kFusion);
  QCOMPARE(b.panel()->gyroUnitBox()->currentText(), QStringLiteral("From the file (deg/s)"));
  QVERIFY(!b.panel()->errorGroup()->isVisible());  // no optical truth in a CSV
  const auto run = b.workbench.processingState()->run();
  QVERIFY2(run, qPrintable(b.panel()->messageLabel()->text()));
  const pipeline::ProcessingResult& r = *run->result;
  QCOMPARE(r.size(), std::size_t{2000});
  const double worst_deg = worstTurnErrorDeg(r);
  QVERIFY2(worst_deg < 0.1, qPrintable(QString::number(worst_deg)));
  // Read as rad/s (the wrong unit chosen in the panel), the same rates turn 57× too fast.
  b.panel()->gyroUnitBox()->setCurrentIndex(1);
  QCOMPARE(QString::fromStdString(b.workbench.processingState()->options().fusion.units.gyr_unit),
           QStringLiteral("rad/s"));
  QVERIFY(b.settle());
  const auto wrong = b.workbench.processingState()->run();
  QVERIFY(wrong && wrong != run);
  double wrong_worst_deg = 0.0;
  for (std::size_t i = 0; i < wrong->result->size(); ++i) {
    const double yaw = std::remainder(kOmegaDps * wrong->result->time.at(i), 360.0);
    wrong_worst_deg = std::max(wrong_worst_deg,
                               std::abs(std::remainder(wrong->result->yaw_deg[i] - yaw, 360.0)));
  }
  QVERIFY2(wrong_worst_deg > 10.0, qPrintable(QString::number(wrong_worst_deg)));
}

void FusionModeTest::unitlessCsvFusesWithTheUnitsChosen() {
  QTemporaryDir dir;
  const QString path = writeTurningSensor(dir.filePath(QStringLiteral("logger.csv")), false);
  QVERIFY(!path.isEmpty());
  Bench b;
  QVERIFY(b.open(path));
  // No unit says what the readings are: the medallion's voltages stay the guess, the fusion is
  // offered (gx gy gz) but not chosen.
  QVERIFY(b.workbench.processingState()->options().mode == pipeline::Mode::kStatic);
  QVERIFY(offersFusion(b.panel()->modeBox()));
  QCOMPARE(b.panel()->gyroUnitBox()->currentText(), QStringLiteral("From the file (none: rad/s)"));
  // The user says: physical units, the fusion, rates in deg/s.
  b.panel()->profileBox()->setCurrentIndex(1);
  b.panel()->modeBox()->setCurrentIndex(
      b.panel()->modeBox()->findData(static_cast<int>(pipeline::Mode::kFusion)));
  b.panel()->gyroUnitBox()->setCurrentIndex(2);
  const pipeline::ProcessingOptions& o = b.workbench.processingState()->options();
  QCOMPARE(QString::fromStdString(o.profile.name), QStringLiteral("generic"));
  QCOMPARE(QString::fromStdString(o.fusion.units.gyr_unit), QStringLiteral("deg/s"));
  QVERIFY(b.settle());
  const auto run = b.workbench.processingState()->run();
  QVERIFY2(run && run->result->mode == pipeline::Mode::kFusion,
           qPrintable(b.panel()->messageLabel()->text()));
  const double worst_deg = worstTurnErrorDeg(*run->result);
  QVERIFY2(worst_deg < 0.1, qPrintable(QString::number(worst_deg)));
}

QTEST_MAIN(FusionModeTest)
#include "fusion_mode_test.moc"
