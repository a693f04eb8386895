// The Feedback view and its controller: a preset run over a bundled sample gives exactly the
// decisions of the core's offline run (feedback::runOnSession, what `geste feedback` calls),
// whatever the block size or the feed plugged in; the decisions are listed and marked on the
// plots; the latency counters count every decision and block; a rule set with an error says
// where (through WorkbenchWords) and cannot run; the tone handed to the audio sink is the
// rule's (16-bit mono, its length, its pitch by zero crossings); without an audio device the
// view says so.
#include "ui/views/feedback_view.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QAudioDevice>
#include <QMediaDevices>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtEndian>
#include <QtTest>
#include <cmath>
#include <set>

#include "core/feedback/live_input.h"
#include "core/feedback/rules_json.h"
#include "core/io/session_reader.h"
#include "ui/controllers/feedback_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tone_output.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/markers.h"
#include "ui/models/option_words.h"
#include "ui/models/processing_state.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 30000;

QString sample(const char* name) {
  return QDir(QStringLiteral(GESTE_SOURCE_DATA_DIR)).filePath(QString::fromLatin1(name));
}

bool open(Workbench& wb, const char* name) {
  bool loaded = false;
  auto c = QObject::connect(wb.sessions(), &SessionController::loaded, [&] { loaded = true; });
  wb.sessions()->open(sample(name));
  const bool ok = QTest::qWaitFor([&] { return loaded; }, kWaitMs);
  QObject::disconnect(c);
  return ok && wb.processingState()->calibration().has_value();
}

bool runAndWait(FeedbackController* f, QPushButton* run = nullptr) {
  bool ended = false;
  auto a = QObject::connect(f, &FeedbackController::finished, [&] { ended = true; });
  auto b = QObject::connect(f, &FeedbackController::failed, [&] { ended = true; });
  bool started = true;
  if (run) {
    run->click();
  } else {
    started = f->run();
  }
  const bool ok = started && QTest::qWaitFor([&] { return ended; }, kWaitMs);
  QObject::disconnect(a);
  QObject::disconnect(b);
  return ok;
}

// The core's offline run of a preset on the same file and calibration.
std::vector<feedback::Decision> coreDecisions(const char* name, const Calibration& calibration,
                                              const char* preset) {
  auto session = io::readSession(sample(name).toStdString());
  if (!session) qFatal("%s", session.error().toString().c_str());
  auto rules = feedback::builtinPreset(preset);
  if (!rules) qFatal("%s", rules.error().toString().c_str());
  auto run = feedback::runOnSession(*session, calibration, SensorProfile::medallion(), *rules);
  if (!run) qFatal("%s", run.error().toString().c_str());
  return run->decisions;
}

bool sameDecisions(const std::vector<feedback::Decision>& a,
                   const std::vector<feedback::Decision>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].sameDecision(b[i])) return false;
  }
  return true;
}

// The pitch of 16-bit little-endian mono PCM from its rising zero crossings, interpolated
// between samples: (crossings − 1) periods between the first and the last.
double zeroCrossingHz(const QByteArray& pcm, double rate_hz) {
  const qsizetype n = pcm.size() / 2;
  auto at = [&](qsizetype i) { return qFromLittleEndian<qint16>(pcm.constData() + 2 * i); };
  double first = -1.0, last = -1.0;
  int crossings = 0;
  for (qsizetype i = 1; i < n; ++i) {
    const double y0 = at(i - 1), y1 = at(i);
    if (y0 < 0.0 && y1 >= 0.0) {
      const double t = (static_cast<double>(i - 1) + (-y0) / (y1 - y0)) / rate_hz;
      if (first < 0.0) first = t;
      last = t;
      ++crossings;
    }
  }
  return crossings > 1 ? (crossings - 1) / (last - first) : 0.0;
}
}  // namespace

class FeedbackViewTest : public QObject {
  Q_OBJECT

 private slots:
  void presetRunGivesTheCoresDecisions_data();
  void presetRunGivesTheCoresDecisions();
  void anotherFeedGivesTheSameDecisions();
  void errorsSayWhereAndBlockTheRun();
  void toneHandedToTheSinkIsTheRules();
  void noAudioDeviceIsSaid();
  void aViewRemadeShowsTheSameState();
};

void FeedbackViewTest::presetRunGivesTheCoresDecisions_data() {
  QTest::addColumn<QString>("file");
  QTest::addColumn<QString>("preset");
  QTest::newRow("archery") << QStringLiteral("archery-draw.txt")
                           << QStringLiteral("archery-smooth-draw");
  QTest::newRow("bow") << QStringLiteral("archery-bow.txt") << QStringLiteral("jerk-alarm");
  QTest::newRow("lifting") << QStringLiteral("guided-lift.txt")
                           << QStringLiteral("lifting-velocity-loss");
}

void FeedbackViewTest::presetRunGivesTheCoresDecisions() {
  QFETCH(QString, file);
  QFETCH(QString, preset);
  Workbench wb;
  MainWindow window(&wb);
  FeedbackView* view = window.views().feedback_view;
  QVERIFY(view != nullptr);
  QVERIFY(open(wb, file.toUtf8().constData()));
  view->presetBox()->setCurrentIndex(view->presetBox()->findData(preset));
  FeedbackController* f = wb.feedback();
  QCOMPARE(f->presetName(), preset);
  QVERIFY(f->rules().has_value());
  QVERIFY(runAndWait(f, view->runButton()));
  QVERIFY2(f->result() != nullptr, f->lastError() ? f->lastError()->toString().c_str() : "");
  const auto& decisions = f->result()->decisions;
  QVERIFY(!decisions.empty());
  const auto core = coreDecisions(file.toUtf8().constData(), *wb.processingState()->calibration(),
                                  preset.toUtf8().constData());
  QVERIFY(sameDecisions(decisions, core));

  // Listed, one row each; marked on the plots, one marker per rule firing.
  QCOMPARE(view->decisions()->rowCount(), static_cast<int>(decisions.size()));
  std::set<std::pair<std::uint64_t, std::size_t>> firings;
  for (const auto& d : decisions) {
    if (d.kind != feedback::ActionKind::kSonify) firings.insert({d.sample, d.rule});
  }
  QCOMPARE(f->markerIds().size(), firings.size());
  QCOMPARE(wb.tools()->markers()->markers().size(), firings.size());
  for (int id : f->markerIds()) QVERIFY(wb.tools()->markers()->find(id).has_value());

  // Every decision was timed, every block too; the view says p50 and p99.
  QCOMPARE(f->result()->decision_latency.count(), static_cast<std::uint64_t>(decisions.size()));
  QCOMPARE(f->result()->block_latency.count(), f->result()->blocks);
  QCOMPARE(f->result()->samples, static_cast<std::uint64_t>(wb.sessions()->current()->session->rows()));
  QVERIFY(view->latencyLabel()->text().contains(QStringLiteral("p99")));

  // Clicking a decision puts cursor A on its sample.
  view->decisions()->selectRow(0);
  QCOMPARE(*wb.tools()->cursors()->cursorAS(), decisions.front().time_s);

  // A second run replaces the markers rather than adding to them.
  QVERIFY(runAndWait(f));
  QCOMPARE(wb.tools()->markers()->markers().size(), firings.size());
}

void FeedbackViewTest::anotherFeedGivesTheSameDecisions() {
  Workbench wb;
  QVERIFY(open(wb, "archery-draw.txt"));
  FeedbackController* f = wb.feedback();
  QVERIFY(f->loadPreset(QStringLiteral("archery-smooth-draw")));
  QVERIFY(runAndWait(f));
  QVERIFY(f->result() != nullptr);
  const std::vector<feedback::Decision> blocks_of_2 = f->result()->decisions;

  // A feed of its own (what a live source plugs in), in blocks of 7 samples.
  int made = 0;
  f->setFeedFactory([&made](std::shared_ptr<const Session> session,
                            const std::optional<Calibration>& calibration,
                            const SensorProfile& profile, SessionFeedOptions options)
                        -> Result<std::unique_ptr<FeedbackFeed>> {
    ++made;
    options.block_samples = 7;
    auto feed = SessionFeed::create(std::move(session), calibration, profile, options);
    if (!feed) return feed.error();
    return std::unique_ptr<FeedbackFeed>(std::move(*feed));
  });
  QVERIFY(runAndWait(f));
  QCOMPARE(made, 1);
  QVERIFY(f->result() != nullptr);
  QVERIFY(sameDecisions(f->result()->decisions, blocks_of_2));
  const std::uint64_t rows = wb.sessions()->current()->session->rows();
  QCOMPARE(f->result()->blocks, (rows + 6) / 7);
}

void FeedbackViewTest::errorsSayWhereAndBlockTheRun() {
  Workbench wb;
  MainWindow window(&wb);
  FeedbackView* view = window.views().feedback_view;
  QVERIFY(open(wb, "archery-draw.txt"));
  FeedbackController* f = wb.feedback();
  QString text = f->rulesText();
  const qsizetype at = text.indexOf(QStringLiteral("\"above\""));
  QVERIFY(at > 0);
  text.replace(at, 7, QStringLiteral("\"over\""));
  view->editor()->setPlainText(text);
  QVERIFY(!f->rules().has_value());
  QVERIFY(f->rulesError().has_value());
  const QString shown = view->validationLabel()->text();
  QCOMPARE(shown, WorkbenchWords::render(*f->rulesError()));
  QVERIFY2(shown.contains(QStringLiteral("rules[0].when[1].test")), qPrintable(shown));
  QVERIFY(shown.contains(QStringLiteral("over")));
  QCOMPARE(view->presetBox()->currentIndex(), 0);  // "(edited)"
  QVERIFY(!view->saveButton()->isEnabled());
  QVERIFY(!f->blocker().isEmpty());
  view->runButton()->click();
  QVERIFY(!f->job()->isRunning());
  QVERIFY(view->errorLabel()->isVisibleTo(view));

  // A file with the same mistake is named in the error; a good one can be saved and read.
  QTemporaryDir dir;
  const QString bad = dir.filePath(QStringLiteral("bad.json"));
  {
    QFile out(bad);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(text.toUtf8());
  }
  QVERIFY(f->loadRulesFile(bad));
  QVERIFY(f->rulesError().has_value());
  QVERIFY(QString::fromStdString(f->rulesError()->toString()).contains(QStringLiteral("bad.json")));
  QVERIFY(f->loadPreset(QStringLiteral("holds-minimum")));
  const QString good = dir.filePath(QStringLiteral("good.json"));
  QVERIFY(f->saveRulesFile(good));
  auto back = feedback::readRuleSetFile(good.toStdString());
  QVERIFY(back.ok());
  QCOMPARE(back->name, std::string("holds-minimum"));
  QVERIFY(f->blocker().isEmpty());
}

void FeedbackViewTest::toneHandedToTheSinkIsTheRules() {
  Workbench wb;
  MainWindow window(&wb);
  FeedbackView* view = window.views().feedback_view;
  FeedbackController* f = wb.feedback();
  QVERIFY(f->loadPreset(QStringLiteral("archery-smooth-draw")));
  QVERIFY(view->testToneButton()->isEnabled());
  const auto tones = f->toneRules();
  QVERIFY(!tones.empty());
  const feedback::Rule& rule = f->rules()->rules[static_cast<std::size_t>(tones.front().first)];
  feedback::ToneAction tone;
  for (const auto& a : rule.actions) {
    if (a.kind == feedback::ActionKind::kTone) tone = a.tone;
  }
  QByteArray handed;
  QAudioFormat format;
  f->toneOutput()->setSink([&](const QByteArray& pcm, const QAudioFormat& fmt) -> Status {
    handed = pcm;
    format = fmt;
    return {};
  });
  view->toneRuleBox()->setCurrentIndex(0);
  view->testToneButton()->click();
  QVERIFY(!f->toneError().has_value());
  QCOMPARE(format.sampleFormat(), QAudioFormat::Int16);
  QCOMPARE(format.channelCount(), 1);
  QCOMPARE(format.sampleRate(), 48000);
  QCOMPARE(handed.size(), 2 * static_cast<qsizetype>(std::lround(tone.duration_s * 48000.0)));
  QCOMPARE(handed, f->toneOutput()->lastPcm());
  const double hz = zeroCrossingHz(handed, 48000.0);
  QVERIFY2(std::abs(hz - tone.frequency_hz) < 0.005 * tone.frequency_hz, qPrintable(QString::number(hz)));
  // Its loudness is the rule's volume (the peak of the sine, past the fades).
  qint16 peak = 0;
  for (qsizetype i = 0; i < handed.size() / 2; ++i) {
    peak = std::max<qint16>(peak, qFromLittleEndian<qint16>(handed.constData() + 2 * i));
  }
  QVERIFY(std::abs(peak - tone.volume * 32767.0) < 0.01 * 32767.0);

  // Another pitch: the jerk alarm's short high beep.
  QVERIFY(f->loadPreset(QStringLiteral("jerk-alarm")));
  const auto alarm = f->toneRules();
  QVERIFY(!alarm.empty());
  QVERIFY(f->playTestTone(alarm.front().first));
  double alarm_hz = 0.0;
  for (const auto& a : f->rules()->rules[static_cast<std::size_t>(alarm.front().first)].actions) {
    if (a.kind == feedback::ActionKind::kTone) alarm_hz = a.tone.frequency_hz;
  }
  QVERIFY(std::abs(zeroCrossingHz(handed, 48000.0) - alarm_hz) < 0.005 * alarm_hz);
  QVERIFY(!f->playTestTone(99));  // no such rule: a value, not a crash
  QVERIFY(f->toneError().has_value());
}

void FeedbackViewTest::noAudioDeviceIsSaid() {
  Workbench wb;
  MainWindow window(&wb);
  FeedbackView* view = window.views().feedback_view;
  FeedbackController* f = wb.feedback();
  if (!QMediaDevices::audioOutputs().isEmpty()) {
    QVERIFY(view->audioLabel()->text().contains(f->toneOutput()->deviceName()));
    return;
  }
  QVERIFY(!f->toneOutput()->hasDevice());
  QVERIFY(view->audioLabel()->text().contains(QStringLiteral("No audio output")));
  view->testToneButton()->click();
  QVERIFY(f->toneError().has_value());
  QVERIFY(view->audioLabel()->text().contains(QStringLiteral("no audio output device")));
  QVERIFY(!f->toneOutput()->lastPcm().isEmpty());  // made, only not played
}

void FeedbackViewTest::aViewRemadeShowsTheSameState() {
  Workbench wb;
  QVERIFY(open(wb, "guided-lift.txt"));
  FeedbackController* f = wb.feedback();
  QVERIFY(f->loadPreset(QStringLiteral("lifting-velocity-loss")));
  QVERIFY(runAndWait(f));
  QVERIFY(f->result() != nullptr);
  FeedbackView first(f);
  FeedbackView second(f);
  QCOMPARE(second.editor()->toPlainText(), f->rulesText());
  QCOMPARE(second.presetBox()->currentData().toString(), QStringLiteral("lifting-velocity-loss"));
  QCOMPARE(second.decisions()->rowCount(), static_cast<int>(f->result()->decisions.size()));
  QCOMPARE(second.latencyLabel()->text(), first.latencyLabel()->text());
}

QTEST_MAIN(FeedbackViewTest)
#include "feedback_view_test.moc"
