// ProcessingController + ProcessingState on the sample sessions: the workbench's numbers are
// core pipeline::process()'s on the same options (static and dynamic mode), the run happens
// off the GUI thread, a newer request cancels the older one, Cancel stops the pipeline for
// real (its ProgressCallback answers false), failures and blocks are values, and the plot
// data has one point per sample.
#include "ui/controllers/processing_controller.h"

#include <QSignalSpy>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <thread>

#include "ui/controllers/session_controller.h"
#include "ui/models/processing_state.h"
#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "core/pipeline/process.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 60000;  // generous for ASan; a passing test never waits this long

QString sample(const char* name) {
  return QStringLiteral(GESTE_SOURCE_DATA_DIR "/") + QLatin1String(name);
}

Calibration sampleCalibration() {
  auto c = readCalibrationFile(sample("calibration-tumble.truth-calibration.json").toStdString());
  if (!c) qFatal("%s", c.error().toString().c_str());
  return std::move(*c);
}

std::shared_ptr<const LoadedSession> load(const QString& path) {
  SessionController sessions;
  QSignalSpy loaded(&sessions, &SessionController::loaded);
  sessions.open(path);
  if (!loaded.wait(kWaitMs)) return nullptr;
  return sessions.current();
}

// Runs `controller` now and waits for its result.
std::shared_ptr<const ProcessedRun> runAndWait(ProcessingController& controller) {
  QSignalSpy finished(&controller, &ProcessingController::finished);
  controller.runNow();
  if (!finished.wait(kWaitMs)) return nullptr;
  return finished.last().at(0).value<std::shared_ptr<const ProcessedRun>>();
}

bool sameCurve(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Bit for bit (NaN where both have none): the same code on the same input.
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  }
  return true;
}

// A pipeline that takes `steps` × step_ms, honours cancellation, and records what it saw.
struct SlowProbe {
  std::atomic<int> started{0};
  std::atomic<int> cancelled{0};
  std::atomic<bool> off_gui_thread{true};
};
ProcessingController::Processor slowProcessor(std::shared_ptr<SlowProbe> probe, int steps,
                                              int step_ms) {
  const auto gui = std::this_thread::get_id();
  return [probe, steps, step_ms, gui](const Session& session,
                                      const pipeline::ProcessingOptions& options)
             -> Result<pipeline::ProcessingResult> {
    ++probe->started;
    if (std::this_thread::get_id() == gui) probe->off_gui_thread = false;
    for (int i = 1; i <= steps; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(step_ms));
      if (options.progress && !options.progress(static_cast<double>(i) / steps)) {
        ++probe->cancelled;
        return Error::cancelled();
      }
    }
    pipeline::ProcessingOptions plain = options;
    plain.progress = {};
    return pipeline::process(session, plain);
  };
}
}  // namespace

class ProcessingControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void archeryDrawGivesOneValuePerSample();
  void numbersEqualCoreProcessInStaticMode();
  void dynamicModeOnTheDynamicSession();
  void cutoffChangeGivesDifferentCurves();
  void runsOffTheGuiThread();
  void cancelStopsALongRun();
  void newerRequestCancelsTheOlder();
  void failureIsAValueAndClearsTheResult();
  void noCalibrationBlocksWithAReason();
  void optionEditsScheduleOneRun();

 private:
  std::shared_ptr<const LoadedSession> archery_;
  std::shared_ptr<const LoadedSession> dynamic_;
};

void ProcessingControllerTest::initTestCase() {
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  archery_ = load(sample("archery-draw.txt"));
  QVERIFY(archery_);
  dynamic_ = load(sample("dynamic-z.txt"));
  QVERIFY(dynamic_);
}

void ProcessingControllerTest::archeryDrawGivesOneValuePerSample() {
  ProcessingState state;
  ProcessingController controller(&state);
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  controller.setSession(archery_);
  const auto run = runAndWait(controller);
  QVERIFY(run);
  QCOMPARE(state.run(), run);
  QCOMPARE(state.result(), run->result);
  QCOMPARE(run->session, archery_);
  const std::size_t rows = archery_->session->time.size();
  QCOMPARE(run->result->size(), rows);
  QCOMPARE(run->result->roll_deg.size(), rows);
  QCOMPARE(run->result->acc_norm_mps2.size(), rows);
  // The charts: attitude, acceleration, field; each curve's pyramid has every sample.
  const ResultPlotData& plots = *run->plots;
  QVERIFY(plots.chart(QStringLiteral("angles")) != nullptr);
  QVERIFY(plots.chart(QStringLiteral("acceleration")) != nullptr);
  QVERIFY(plots.chart(QStringLiteral("field")) != nullptr);
  QVERIFY(plots.chart(QStringLiteral("earth_acceleration")) == nullptr);  // static mode
  for (const ResultChart& chart : plots.charts()) {
    for (const PlotChannel& channel : chart.channels.channels) {
      QCOMPARE(plots.values(channel.index).size(), rows);
      QCOMPARE(plots.pyramid(channel.index).size(), rows);
    }
  }
  // The reference under |G| is the options' g.
  QCOMPARE(*plots.chart(QStringLiteral("acceleration"))->reference, 9.81);
}

void ProcessingControllerTest::numbersEqualCoreProcessInStaticMode() {
  ProcessingState state;
  ProcessingController controller(&state);
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  state.setStaticMethod(attitude::StaticMethod::kWahba);
  pipeline::FilterOptions filter;
  filter.lowpass_hz = 3.0;
  filter.order = 4;
  filter.zero_phase = true;
  state.setFilter(filter);
  controller.setSession(archery_);
  const auto run = runAndWait(controller);
  QVERIFY(run);
  // The options as run are the state's; the core on the same options gives the same bits.
  QCOMPARE(run->options.filter.lowpass_hz, 3.0);
  QVERIFY(run->options.method == attitude::StaticMethod::kWahba);
  auto core = pipeline::process(*archery_->session, state.options());
  QVERIFY2(core.ok(), core.ok() ? "" : core.error().toString().c_str());
  const pipeline::ProcessingResult& gui = *run->result;
  QCOMPARE(gui.size(), core->size());
  QVERIFY(sameCurve(gui.roll_deg, core->roll_deg));
  QVERIFY(sameCurve(gui.pitch_deg, core->pitch_deg));
  QVERIFY(sameCurve(gui.yaw_deg, core->yaw_deg));
  QVERIFY(sameCurve(gui.acc_norm_mps2, core->acc_norm_mps2));
  QVERIFY(sameCurve(gui.field_norm, core->field_norm));
  QCOMPARE(gui.flags, core->flags);
  // And the charts show the result's own values, not a copy that could drift.
  const ResultPlotData& plots = *run->plots;
  const ResultChart& angles = *plots.chart(QStringLiteral("angles"));
  QCOMPARE(plots.values(angles.channels.channels[0].index).data(), gui.roll_deg.data());
}

void ProcessingControllerTest::dynamicModeOnTheDynamicSession() {
  ProcessingState state;
  ProcessingController controller(&state);
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  state.setMode(pipeline::Mode::kDynamic);
  state.setFreeAxis(attitude::FreeAxis::kZ);
  state.setStaticUntil(2.5);
  state.setMass(40.0);
  controller.setSession(dynamic_);
  const auto run = runAndWait(controller);
  QVERIFY2(run, controller.lastError() ? controller.lastError()->toString().c_str() : "no run");
  const pipeline::ProcessingResult& gui = *run->result;
  auto core = pipeline::process(*dynamic_->session, state.options());
  QVERIFY(core.ok());
  QCOMPARE(gui.size(), dynamic_->session->time.size());
  QVERIFY(!gui.theta_deg.empty());
  QVERIFY(sameCurve(gui.theta_deg, core->theta_deg));
  QVERIFY(sameCurve(gui.acc_earth_x_mps2, core->acc_earth_x_mps2));
  QVERIFY(sameCurve(gui.vel_x_mps, core->vel_x_mps));
  QVERIFY(sameCurve(gui.pos_y_m, core->pos_y_m));
  QVERIFY(sameCurve(gui.power_W, core->power_W));
  const ResultPlotData& plots = *run->plots;
  for (const char* id : {"earth_acceleration", "velocity", "position", "force", "power"}) {
    QVERIFY2(plots.chart(QString::fromLatin1(id)) != nullptr, id);
  }
  // The first push goes along the earth's x (data/README.md): it is far from flat.
  const auto [lo, hi] = std::minmax_element(gui.acc_earth_x_mps2.begin(), gui.acc_earth_x_mps2.end());
  QVERIFY(*hi - *lo > 1.0);
}

void ProcessingControllerTest::cutoffChangeGivesDifferentCurves() {
  ProcessingState state;
  ProcessingController controller(&state);
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  controller.setSession(archery_);
  const auto unfiltered = runAndWait(controller);
  QVERIFY(unfiltered);
  pipeline::FilterOptions filter = state.options().filter;
  filter.lowpass_hz = 1.0;
  state.setFilter(filter);
  const auto filtered = runAndWait(controller);
  QVERIFY(filtered);
  QVERIFY(filtered != unfiltered);
  QCOMPARE(filtered->result->roll_deg.size(), unfiltered->result->roll_deg.size());
  QVERIFY(!sameCurve(filtered->result->roll_deg, unfiltered->result->roll_deg));
  // A 1 Hz low-pass smooths the still and slow stretches: the largest step between two
  // samples it filtered shrinks (the moving samples keep their raw angles, flagged).
  const std::vector<std::uint8_t>& flags = filtered->result->flags;
  QVERIFY(std::count_if(flags.begin(), flags.end(), [](std::uint8_t f) {
            return (f & pipeline::kFlagUnfiltered) == 0;
          }) > 100);
  const auto spread = [&flags](const std::vector<double>& v) {
    double worst = 0.0;
    for (std::size_t i = 1; i < v.size(); ++i) {
      if (((flags[i] | flags[i - 1]) & pipeline::kFlagUnfiltered) != 0) continue;
      worst = std::max(worst, std::abs(v[i] - v[i - 1]));
    }
    return worst;
  };
  QVERIFY(spread(filtered->result->roll_deg) < spread(unfiltered->result->roll_deg));
}

void ProcessingControllerTest::runsOffTheGuiThread() {
  ProcessingState state;
  auto probe = std::make_shared<SlowProbe>();
  ProcessingController controller(&state, slowProcessor(probe, 3, 5));
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  controller.setSession(archery_);
  QSignalSpy finished(&controller, &ProcessingController::finished);
  controller.runNow();
  QVERIFY(controller.isRunning());  // runNow returned before the pipeline did
  QVERIFY(finished.wait(kWaitMs));
  QVERIFY(probe->off_gui_thread);
}

void ProcessingControllerTest::cancelStopsALongRun() {
  ProcessingState state;
  auto probe = std::make_shared<SlowProbe>();
  ProcessingController controller(&state, slowProcessor(probe, 2000, 5));  // 10 s if not stopped
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  controller.setSession(archery_);
  QSignalSpy progress(&controller, &ProcessingController::progress);
  QSignalSpy cancelled(&controller, &ProcessingController::cancelled);
  QSignalSpy finished(&controller, &ProcessingController::finished);
  controller.runNow();
  QVERIFY(progress.wait(kWaitMs));  // it is running and reporting
  controller.cancel();
  QCOMPARE(cancelled.count(), 1);
  QVERIFY(!controller.isBusy());
  QTRY_COMPARE_WITH_TIMEOUT(probe->cancelled.load(), 1, kWaitMs);  // the pipeline stopped
  QTest::qWait(50);
  QCOMPARE(finished.count(), 0);
  QVERIFY(state.run() == nullptr);
  // Progress never went back within the run.
  for (int i = 1; i < progress.count(); ++i) {
    QVERIFY(progress.at(i).at(0).toDouble() >= progress.at(i - 1).at(0).toDouble());
  }
}

void ProcessingControllerTest::newerRequestCancelsTheOlder() {
  ProcessingState state;
  auto probe = std::make_shared<SlowProbe>();
  ProcessingController controller(&state, slowProcessor(probe, 200, 5));
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  controller.setSession(archery_);
  QSignalSpy finished(&controller, &ProcessingController::finished);
  QSignalSpy progress(&controller, &ProcessingController::progress);
  controller.runNow();
  QVERIFY(progress.wait(kWaitMs));
  pipeline::FilterOptions filter = state.options().filter;
  filter.lowpass_hz = 2.0;
  state.setFilter(filter);
  controller.runNow();  // supersedes the first
  QTRY_COMPARE_WITH_TIMEOUT(probe->cancelled.load(), 1, kWaitMs);
  QVERIFY(finished.wait(kWaitMs));
  QTest::qWait(50);
  QCOMPARE(finished.count(), 1);
  QCOMPARE(probe->started.load(), 2);
  QCOMPARE(state.run()->options.filter.lowpass_hz, 2.0);  // the newer options' result
}

void ProcessingControllerTest::failureIsAValueAndClearsTheResult() {
  ProcessingState state;
  ProcessingController controller(&state);
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  controller.setSession(archery_);
  QVERIFY(runAndWait(controller));
  QVERIFY(state.run());
  controller.setProcessor([](const Session&, const pipeline::ProcessingOptions&)
                              -> Result<pipeline::ProcessingResult> {
    return Error::processing("no still period found before 1.0 s");
  });
  QSignalSpy failed(&controller, &ProcessingController::failed);
  controller.runNow();
  QVERIFY(failed.wait(kWaitMs));
  QCOMPARE(failed.first().at(0).value<Error>().message, std::string("no still period found before 1.0 s"));
  QVERIFY(controller.lastError().has_value());
  QVERIFY(state.run() == nullptr);  // the old curves are not this choice's answer
  controller.setProcessor([](const Session&, const pipeline::ProcessingOptions&)
                              -> Result<pipeline::ProcessingResult> {
    throw std::runtime_error("boom");
  });
  QSignalSpy failed_again(&controller, &ProcessingController::failed);
  controller.runNow();
  QVERIFY(failed_again.wait(kWaitMs));  // an exception becomes an Error, not a crash
  QVERIFY(QString::fromStdString(failed_again.first().at(0).value<Error>().message).contains(QStringLiteral("boom")));
}

void ProcessingControllerTest::noCalibrationBlocksWithAReason() {
  ProcessingState state;
  ProcessingController controller(&state);
  QSignalSpy blocked(&controller, &ProcessingController::blocked);
  QSignalSpy started(&controller, &ProcessingController::started);
  controller.runNow();
  QCOMPARE(blocked.count(), 1);
  QVERIFY(blocked.first().at(0).toString().contains(QStringLiteral("Open a session")));
  controller.setSession(archery_);
  controller.runNow();
  QCOMPARE(blocked.count(), 2);
  QVERIFY(blocked.last().at(0).toString().contains(QStringLiteral("calibration")));
  QCOMPARE(started.count(), 0);
  QVERIFY(state.run() == nullptr);
}

void ProcessingControllerTest::optionEditsScheduleOneRun() {
  ProcessingState state;
  ProcessingController controller(&state);
  controller.setDebounceMs(30);
  state.setCalibration(sampleCalibration(), {CalibrationSource::Kind::kFile, {}, {}});
  controller.setSession(archery_);
  QSignalSpy started(&controller, &ProcessingController::started);
  QSignalSpy finished(&controller, &ProcessingController::finished);
  QSignalSpy changed(&state, &ProcessingState::optionsChanged);
  // Ten quick edits (a spin box's arrows held down) start one run, of the last value.
  for (int i = 1; i <= 10; ++i) {
    pipeline::FilterOptions filter = state.options().filter;
    filter.lowpass_hz = 1.0 + 0.1 * i;
    state.setFilter(filter);
  }
  state.setFilter(state.options().filter);  // no change: no signal
  QCOMPARE(changed.count(), 10);
  QVERIFY(controller.isPending());
  QVERIFY(finished.wait(kWaitMs));
  QCOMPARE(started.count(), 1);
  QCOMPARE(state.run()->options.filter.lowpass_hz, 2.0);
}

QTEST_MAIN(ProcessingControllerTest)
#include "processing_controller_test.moc"
