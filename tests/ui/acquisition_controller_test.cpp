// AcquisitionController on the simulator source, checked against the batch simulator
// (sim::simulate, the same SampleStream): the volts the view receives are the simulator's bit
// for bit and none is missing, the measured rate is the simulator's, nothing is dropped, the
// calibrated acceleration has the simulator's gravity; a recording is written, reopened by
// the readers with as many rows as the controller counted and the simulator's volts, and opened
// in the analysis view in one call; stop and start twice; a replay ends by itself with every
// row; an unavailable device source fails with its one-line message.
#include "ui/controllers/acquisition_controller.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "acquisition/source_registry.h"
#include "ui/controllers/session_controller.h"
#include "ui/models/option_words.h"
#include "ui/models/processing_state.h"
#include "ui/workbench.h"
#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "core/sim/device.h"
#include "core/sim/simulator.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;
using State = AcquisitionController::State;

namespace {

constexpr int kWaitMs = 30000;  // a loaded 2-core machine under ASan; a pass never waits this
constexpr double kRateHz = 200.0;

// What the workbench's simulator streams: scenario static, seed 1, the samples' device 2007.
const sim::SimulatedSession& simulated() {
  static const sim::SimulatedSession session = [] {
    sim::ScenarioOptions o;
    o.scenario = sim::Scenario::kStatic;
    o.seed = 1;
    o.device_seed = 2007;
    o.rate_hz = kRateHz;
    auto r = sim::simulate(o);
    if (!r) qFatal("simulate: %s", r.error().toString().c_str());
    return std::move(*r);
  }();
  return session;
}

LiveSettings simulatorSettings(const QString& folder) {
  LiveSettings s;
  s.kind = QStringLiteral("simulator");
  s.argument = QStringLiteral("static");
  s.rate_hz = kRateHz;
  s.folder = folder;
  return s;
}

bool connectAndWait(AcquisitionController& c) {
  c.connectSource();
  return QTest::qWaitFor([&] { return c.state() != State::kConnecting; }, kWaitMs) &&
         c.state() == State::kConnected;
}

// Every volt the view received equals the batch simulator's at its index.
void checkVoltsAreTheSimulators(const AcquisitionController& c) {
  const LiveTrace& v = c.volts();
  const Session& truth = simulated().session;
  QCOMPARE(v.values.size(), std::size_t{7});
  for (std::size_t i = 0; i < v.time_s.size(); ++i) {
    const auto index = static_cast<std::size_t>(std::llround(v.time_s[i] * kRateHz));
    QVERIFY(index < truth.rows());
    for (std::size_t ch = 0; ch < 7; ++ch) {
      if (v.values[ch][i] != truth.channels[ch].values[index]) {
        QFAIL(qPrintable(QStringLiteral("sample %1 channel %2: %3 != %4")
                             .arg(index)
                             .arg(ch)
                             .arg(v.values[ch][i], 0, 'g', 17)
                             .arg(truth.channels[ch].values[index], 0, 'g', 17)));
      }
    }
  }
}

}  // namespace

class AcquisitionControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void simulatorSamplesArriveWithTheSimulatorsRateAndValues();
  void recordingIsReopenedWithTheSamplesCounted();
  void stopAndStartTwice();
  void replayEndsByItselfWithEveryRow();
  void unavailableDeviceSourceSaysWhatIsMissing();
  void settingsAreRefusedWhileConnected();
  void recordingWhereNoFolderCanBeMadeSaysSo();

 private:
  QTemporaryDir dir_;
};

void AcquisitionControllerTest::init() { QVERIFY(dir_.isValid()); }

void AcquisitionControllerTest::simulatorSamplesArriveWithTheSimulatorsRateAndValues() {
  ProcessingState state;
  SessionController sessions(test::failingLoader(Error::io("x", "unused")));
  AcquisitionController c(&state, &sessions);
  QVERIFY(c.setSettings(simulatorSettings(dir_.path())).ok());
  QVERIFY(connectAndWait(c));
  QCOMPARE(c.channelNames(), (QStringList{"ax", "ay", "az", "hx", "hy", "hz", "vcc"}));
  QVERIFY(c.deviceText().contains(QStringLiteral("200")));
  // The simulator's own calibration, as the batch simulator's device truth gives it.
  QVERIFY(c.simulatorTruth().has_value());
  const Calibration expected =
      sim::trueCalibration(simulated().truth.device, simulated().truth.gravity_mps2);
  QCOMPARE(QString::fromStdString(calibrationToJson(*c.simulatorTruth())),
           QString::fromStdString(calibrationToJson(expected)));
  state.setCalibration(*c.simulatorTruth(), {CalibrationSource::Kind::kFile, "truth.json", ""});

  QSignalSpy frames(&c, &AcquisitionController::frame);
  QVERIFY(c.start().ok());
  QCOMPARE(c.state(), State::kRunning);
  QVERIFY(c.pipelineNote().isEmpty());
  // 2.5 s of samples, and a measured rate over at least the 0.5 s it needs.
  QVERIFY(QTest::qWaitFor([&] { return c.counters().samples >= 500 && c.counters().rate_hz > 0; },
                          kWaitMs));
  const LiveCounters counters = c.counters();
  QVERIFY2(std::abs(counters.rate_hz - kRateHz) < 0.1 * kRateHz,
           qPrintable(QString::number(counters.rate_hz)));
  QCOMPARE(counters.configured_rate_hz, kRateHz);
  QCOMPARE(counters.dropped, std::uint64_t{0});
  QVERIFY(counters.disk_free_bytes > 0);
  QVERIFY(counters.buffer_fill >= 0.0 && counters.buffer_fill < 0.5);
  // One frame per timer tick, not per sample; the timer runs at 30 frames a second or more.
  QVERIFY(frames.count() > 0);
  QVERIFY(static_cast<std::uint64_t>(frames.count()) < counters.samples);
  QVERIFY(AcquisitionController::kFrameIntervalMs <= 1000 / 30);

  c.stop();
  QVERIFY(QTest::qWaitFor([&] { return c.state() == State::kConnected; }, kWaitMs));
  // Every scan read reached the view (10 s of history holds them all), with its own values.
  const std::uint64_t read = c.counters().samples;
  QCOMPARE(static_cast<std::uint64_t>(c.volts().time_s.size()), read);
  QCOMPARE(c.volts().time_s.front(), 0.0);
  checkVoltsAreTheSimulators(c);
  // The pipeline ran with the true calibration: |a| is the simulator's gravity when still.
  const LiveTrace& acc = c.acceleration();
  QVERIFY(acc.time_s.size() > 400);
  std::vector<double> norms(acc.values[3].begin(), acc.values[3].end());
  std::nth_element(norms.begin(), norms.begin() + norms.size() / 2, norms.end());
  QVERIFY2(std::abs(norms[norms.size() / 2] - simulated().truth.gravity_mps2) < 0.05,
           qPrintable(QString::number(norms[norms.size() / 2])));
  QVERIFY(c.lastSample().has_value());
  QVERIFY(std::isfinite(c.lastSample()->roll_deg));
  QVERIFY(c.still().has_value());
}

void AcquisitionControllerTest::recordingIsReopenedWithTheSamplesCounted() {
  Workbench workbench;  // the real readers
  AcquisitionController& c = *workbench.acquisitions();
  QVERIFY(c.setSettings(simulatorSettings(dir_.filePath(QStringLiteral("recordings")))).ok());
  QVERIFY(connectAndWait(c));
  QVERIFY(c.start().ok());
  QVERIFY(QTest::qWaitFor([&] { return c.counters().samples >= 40; }, kWaitMs));
  QSignalSpy finished(&c, &AcquisitionController::recordingFinished);
  auto path = c.startRecording();
  QVERIFY(path.ok());
  QVERIFY(path->startsWith(dir_.filePath(QStringLiteral("recordings/session-"))));
  QVERIFY(c.isRecording());
  QVERIFY(QTest::qWaitFor([&] { return c.counters().recorded_samples >= 200; }, kWaitMs));
  QVERIFY(c.counters().recording_s > 0.9);
  c.stopRecording();
  QVERIFY(finished.wait(kWaitMs));
  QCOMPARE(finished.at(0).at(0).toString(), *path);
  QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("stopped"));
  QVERIFY(QTest::qWaitFor([&] { return !c.isRecording(); }, kWaitMs));
  const std::uint64_t counted = c.counters().recorded_samples;
  QVERIFY(counted >= 200);
  QCOMPARE(c.lastRecording(), *path);
  QVERIFY(c.counters().recording_bytes > 0);
  c.stop();
  QVERIFY(QTest::qWaitFor([&] { return c.state() == State::kConnected; }, kWaitMs));

  // The readers open it, with the rows the controller counted, from t = 0, and the
  // simulator's volts from the sample where the recording began.
  auto read = io::readSession(path->toStdString(), {});
  QVERIFY2(read.ok(), read.ok() ? "" : read.error().toString().c_str());
  QCOMPARE(static_cast<std::uint64_t>(read->rows()), counted);
  QCOMPARE(read->time.at(0), 0.0);
  QVERIFY(std::abs(read->time.at(1) - 1.0 / kRateHz) < 1e-9);
  const Session& truth = simulated().session;
  std::size_t offset = truth.rows();
  for (std::size_t k = 0; k + 1 < truth.rows(); ++k) {
    bool same = true;
    for (std::size_t ch = 0; ch < 7 && same; ++ch) {
      same = std::abs(read->channels[ch].values[0] - truth.channels[ch].values[k]) < 1e-7 &&
             std::abs(read->channels[ch].values[1] - truth.channels[ch].values[k + 1]) < 1e-7;
    }
    if (same) {
      offset = k;
      break;
    }
  }
  QVERIFY2(offset >= 40 && offset < truth.rows(), "the recording's first rows are not the stream's");
  for (std::size_t row = 0; row < read->rows(); ++row) {
    for (std::size_t ch = 0; ch < 7; ++ch) {
      QVERIFY(std::abs(read->channels[ch].values[row] - truth.channels[ch].values[offset + row]) <
              1e-7);
    }
  }
  // The sidecar: complete, the samples counted, nothing dropped, the source named.
  QFile sidecar(*path + QStringLiteral(".meta.json"));
  QVERIFY(sidecar.open(QIODevice::ReadOnly));
  const QJsonObject meta = QJsonDocument::fromJson(sidecar.readAll()).object();
  QCOMPARE(meta.value(QStringLiteral("end_reason")).toString(), QStringLiteral("stopped"));
  QCOMPARE(static_cast<std::uint64_t>(meta.value(QStringLiteral("samples")).toInteger()), counted);
  QCOMPARE(meta.value(QStringLiteral("dropped")).toInteger(), 0);
  QCOMPARE(meta.value(QStringLiteral("source")).toString(), QStringLiteral("simulator:static"));

  // One call opens it in the analysis view.
  QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
  c.openLastRecording();
  QVERIFY(loaded.wait(kWaitMs));
  QVERIFY(workbench.sessions()->current() != nullptr);
  QCOMPARE(static_cast<std::uint64_t>(workbench.sessions()->current()->session->rows()), counted);
}

void AcquisitionControllerTest::stopAndStartTwice() {
  ProcessingState state;
  SessionController sessions(test::failingLoader(Error::io("x", "unused")));
  AcquisitionController c(&state, &sessions);
  QVERIFY(c.setSettings(simulatorSettings(dir_.path())).ok());
  QVERIFY(connectAndWait(c));
  for (int run = 0; run < 2; ++run) {
    QSignalSpy finished(&c, &AcquisitionController::recordingFinished);
    QVERIFY(c.start().ok());
    QVERIFY(QTest::qWaitFor([&] { return c.counters().samples >= 60; }, kWaitMs));
    // A recording still on when the acquisition stops ends with it, cleanly.
    QVERIFY(c.startRecording().ok());
    QVERIFY(QTest::qWaitFor([&] { return c.counters().recorded_samples >= 20; }, kWaitMs));
    c.stop();
    QVERIFY(finished.count() == 1 || finished.wait(kWaitMs));
    QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("stopped"));
    QVERIFY(QTest::qWaitFor([&] { return c.state() == State::kConnected; }, kWaitMs));
    // Each run starts at sample 0 with the simulator's values and loses nothing.
    QCOMPARE(c.volts().time_s.front(), 0.0);
    QCOMPARE(static_cast<std::uint64_t>(c.volts().time_s.size()), c.counters().samples);
    QCOMPARE(c.counters().dropped, std::uint64_t{0});
    checkVoltsAreTheSimulators(c);
    auto read = io::readSession(c.lastRecording().toStdString(), {});
    QVERIFY(read.ok());
    QCOMPARE(static_cast<std::uint64_t>(read->rows()), c.counters().recorded_samples);
  }
  // No calibration: the volts only, and the note says what to do.
  QVERIFY(!c.pipelineNote().isEmpty());
  QVERIFY(c.acceleration().empty());
  c.disconnectSource();
  QCOMPARE(c.state(), State::kDisconnected);
}

void AcquisitionControllerTest::replayEndsByItselfWithEveryRow() {
  const QString file = QStringLiteral(GESTE_SOURCE_DATA_DIR "/static-poses.txt");
  auto original = io::readSession(file.toStdString(), {});
  QVERIFY(original.ok());
  ProcessingState state;
  SessionController sessions(test::failingLoader(Error::io("x", "unused")));
  AcquisitionController c(&state, &sessions);
  LiveSettings s;
  s.kind = QStringLiteral("replay");
  s.argument = file;
  s.rate_hz = 0.0;  // the file's
  s.speed = 0.0;    // as fast as possible: a replay waits for its slowest consumer
  s.history_s = 600.0;
  QVERIFY(c.setSettings(s).ok());
  QVERIFY(connectAndWait(c));
  QSignalSpy stopped(&c, &AcquisitionController::stopped);
  QVERIFY(c.start().ok());
  QVERIFY(stopped.wait(kWaitMs));
  QVERIFY(stopped.at(0).at(0).toString().startsWith(QStringLiteral("end")));
  QCOMPARE(c.counters().samples, static_cast<std::uint64_t>(original->rows()));
  QCOMPARE(static_cast<std::uint64_t>(c.volts().time_s.size()),
           static_cast<std::uint64_t>(original->rows()));
  QCOMPARE(c.counters().dropped, std::uint64_t{0});
  for (std::size_t i = 0; i < original->rows(); i += 97) {
    QCOMPARE(c.volts().values[2][i], original->channels[2].values[i]);
  }
}

void AcquisitionControllerTest::unavailableDeviceSourceSaysWhatIsMissing() {
  ProcessingState state;
  SessionController sessions(test::failingLoader(Error::io("x", "unused")));
  AcquisitionController c(&state, &sessions);
  LiveSettings s;
  s.kind = QStringLiteral("nidaqmx");
  s.argument = QStringLiteral("Dev1");
  QVERIFY(c.setSettings(s).ok());
  const acq::SourceFactory* f = acq::SourceRegistry::builtin().find("nidaqmx");
  QVERIFY(f != nullptr);
  const Status available = f->available();
  if (available.ok()) QSKIP("NI-DAQmx is installed on this machine");
  QSignalSpy failed(&c, &AcquisitionController::failed);
  c.connectSource();
  QVERIFY(failed.count() == 1 || failed.wait(kWaitMs));
  QCOMPARE(c.state(), State::kDisconnected);
  const Error error = failed.at(0).at(0).value<Error>();
  QCOMPARE(error.message, available.error().message);
  QVERIFY(WorkbenchWords::render(error).contains(QStringLiteral("NI-DAQmx")));
  // Start without a source is refused with a word, not a crash.
  QVERIFY(!c.start().ok());
}

void AcquisitionControllerTest::settingsAreRefusedWhileConnected() {
  ProcessingState state;
  SessionController sessions(test::failingLoader(Error::io("x", "unused")));
  AcquisitionController c(&state, &sessions);
  LiveSettings bad = simulatorSettings(dir_.path());
  bad.rate_hz = -1.0;
  QVERIFY(!c.setSettings(bad).ok());
  QVERIFY(c.setSettings(simulatorSettings(dir_.path())).ok());
  QVERIFY(connectAndWait(c));
  QVERIFY(!c.setSettings(simulatorSettings(dir_.path())).ok());
  c.disconnectSource();
  QVERIFY(c.setSettings(simulatorSettings(dir_.path())).ok());
}

void AcquisitionControllerTest::recordingWhereNoFolderCanBeMadeSaysSo() {
  // The folder would be inside a regular file: refused with the folder's name, the run goes on.
  const QString file = dir_.filePath(QStringLiteral("not-a-folder"));
  QFile f(file);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.close();
  ProcessingState state;
  SessionController sessions(test::failingLoader(Error::io("x", "unused")));
  AcquisitionController c(&state, &sessions);
  QVERIFY(c.setSettings(simulatorSettings(file + QStringLiteral("/recordings"))).ok());
  QVERIFY(connectAndWait(c));
  QSignalSpy failed(&c, &AcquisitionController::recordingFailed);
  QVERIFY(!c.startRecording().ok());  // not running yet
  QVERIFY(c.start().ok());
  auto recorded = c.startRecording();
  QVERIFY(!recorded.ok());
  QVERIFY(recorded.error().file.find("not-a-folder") != std::string::npos);
  QCOMPARE(failed.count(), 2);
  QVERIFY(!c.isRecording());
  QCOMPARE(c.state(), State::kRunning);
  c.stop();
  QVERIFY(c.lastRecording().isEmpty());
}

QTEST_MAIN(AcquisitionControllerTest)
#include "acquisition_controller_test.moc"
