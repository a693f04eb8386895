// SessionController: loads off the GUI thread, reports progress that never goes back,
// cancels for real (the reader's ProgressCallback answers false), lets a newer file win, and
// turns every failure (an Error, an exception, an inconsistent session) into failed().
#include "ui/controllers/session_controller.h"

#include <QSignalSpy>
#include <QtTest>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 10000;  // generous for ASan; a passing test never waits this long
}

class SessionControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void loadSucceedsWithAPyramidPerChannel();
  void loadRunsOffTheGuiThread();
  void failureIsReportedWithTheReadersError();
  void cancelStopsTheReader();
  void progressNeverGoesBack();
  void newerOpenWins();
  void destroyingWhileLoadingIsSafe();
  void exceptionsBecomeErrors();
  void inconsistentSessionIsRefused();
  void defaultLoaderReportsAMissingFile();
};

void SessionControllerTest::loadSucceedsWithAPyramidPerChannel() {
  SessionController controller(test::fixedLoader(test::medallionSession(5000, 1000.0)));
  QSignalSpy started(&controller, &SessionController::loadingStarted);
  QSignalSpy loaded(&controller, &SessionController::loaded);
  QSignalSpy failed(&controller, &SessionController::failed);
  controller.open(QStringLiteral("/data/a.txt"));
  QVERIFY(controller.isLoading());
  QCOMPARE(started.count(), 1);
  QVERIFY(loaded.wait(kWaitMs));
  QCOMPARE(failed.count(), 0);
  QVERIFY(!controller.isLoading());
  const auto session = loaded.first().at(0).value<std::shared_ptr<const LoadedSession>>();
  QVERIFY(session);
  QCOMPARE(session, controller.current());
  QCOMPARE(session->session->source_path, std::string("/data/a.txt"));
  QCOMPARE(session->pyramids.size(), std::size_t{7});
  QCOMPARE(session->pyramids[3].size(), std::size_t{5000});
  // The pyramid indexes the shared session's own values, not a copy.
  QCOMPARE(session->pyramids[3].values().data(), session->session->channels[3].values.data());
}

void SessionControllerTest::loadRunsOffTheGuiThread() {
  auto gui = std::this_thread::get_id();
  auto reader_thread = std::make_shared<std::atomic<bool>>(false);
  SessionController controller(
      [gui, reader_thread](const std::string&, const io::ReadOptions&) -> Result<Session> {
        *reader_thread = std::this_thread::get_id() != gui;
        return test::medallionSession(10, 100.0);
      });
  QSignalSpy loaded(&controller, &SessionController::loaded);
  controller.open(QStringLiteral("x"));
  QVERIFY(loaded.wait(kWaitMs));
  QVERIFY(reader_thread->load());
}

void SessionControllerTest::failureIsReportedWithTheReadersError() {
  const Error error = Error::at("bad.txt", 12, 7, "a number", "\"abc\"");
  SessionController controller(test::failingLoader(error));
  QSignalSpy failed(&controller, &SessionController::failed);
  QSignalSpy loaded(&controller, &SessionController::loaded);
  controller.open(QStringLiteral("bad.txt"));
  QVERIFY(failed.wait(kWaitMs));
  QCOMPARE(loaded.count(), 0);
  const Error got = failed.first().at(0).value<Error>();
  QCOMPARE(got.toString(), std::string("bad.txt:12:7: expected a number, found \"abc\""));
  QVERIFY(!controller.current());
  QVERIFY(!controller.isLoading());
}

void SessionControllerTest::cancelStopsTheReader() {
  auto probe = std::make_shared<test::SlowLoaderProbe>();
  SessionController controller(
      test::slowLoader(test::medallionSession(100, 100.0), 2000, 5, probe));
  QSignalSpy progress(&controller, &SessionController::progress);
  QSignalSpy loaded(&controller, &SessionController::loaded);
  QSignalSpy failed(&controller, &SessionController::failed);
  QSignalSpy cancelled(&controller, &SessionController::cancelled);
  controller.open(QStringLiteral("slow.txt"));
  QVERIFY(progress.wait(kWaitMs));  // the reader is running
  controller.cancel();
  QCOMPARE(cancelled.count(), 1);
  QVERIFY(!controller.isLoading());
  QTRY_VERIFY_WITH_TIMEOUT(probe->observed_cancel.load(), kWaitMs);
  QTest::qWait(50);  // the worker's last posted call arrives and is dropped
  QCOMPARE(loaded.count(), 0);
  QCOMPARE(failed.count(), 0);
  QCOMPARE(cancelled.count(), 1);
  QVERIFY(!controller.current());
}

void SessionControllerTest::progressNeverGoesBack() {
  SessionController controller(
      test::slowLoader(test::medallionSession(1000, 100.0), 100, 1, nullptr, /*jitter=*/true));
  QSignalSpy progress(&controller, &SessionController::progress);
  QSignalSpy loaded(&controller, &SessionController::loaded);
  controller.open(QStringLiteral("jittery.txt"));
  QVERIFY(loaded.wait(kWaitMs));
  QVERIFY(progress.count() >= 10);
  double last = 0.0;
  for (const QList<QVariant>& args : progress) {
    const double f = args.at(0).toDouble();
    QVERIFY(f > last);
    QVERIFY(f <= 1.0);
    last = f;
  }
  QCOMPARE(last, 1.0);
}

void SessionControllerTest::newerOpenWins() {
  auto probe = std::make_shared<test::SlowLoaderProbe>();
  const auto slow = test::slowLoader(test::medallionSession(100, 100.0), 2000, 5, probe);
  const auto quick = test::fixedLoader(test::genericSession(50, 2, 10.0));
  SessionController controller(
      [slow, quick](const std::string& path, const io::ReadOptions& options) {
        return path == "first.txt" ? slow(path, options) : quick(path, options);
      });
  QSignalSpy loaded(&controller, &SessionController::loaded);
  QSignalSpy cancelled(&controller, &SessionController::cancelled);
  QSignalSpy progress(&controller, &SessionController::progress);
  controller.open(QStringLiteral("first.txt"));
  QVERIFY(progress.wait(kWaitMs));
  controller.open(QStringLiteral("second.txt"));
  QVERIFY(loaded.wait(kWaitMs));
  QTRY_VERIFY_WITH_TIMEOUT(probe->observed_cancel.load(), kWaitMs);
  QTest::qWait(50);
  QCOMPARE(loaded.count(), 1);
  QCOMPARE(cancelled.count(), 0);  // superseded silently
  QCOMPARE(controller.current()->session->source_path, std::string("second.txt"));
}

void SessionControllerTest::destroyingWhileLoadingIsSafe() {
  auto probe = std::make_shared<test::SlowLoaderProbe>();
  {
    SessionController controller(
        test::slowLoader(test::medallionSession(100, 100.0), 100000, 1, probe));
    QSignalSpy progress(&controller, &SessionController::progress);
    controller.open(QStringLiteral("endless.txt"));
    QVERIFY(progress.wait(kWaitMs));
  }  // the destructor cancels and waits for the worker
  QVERIFY(probe->observed_cancel.load());
  QTest::qWait(20);  // no posted call may reach the dead controller
}

void SessionControllerTest::exceptionsBecomeErrors() {
  SessionController controller([](const std::string&, const io::ReadOptions&) -> Result<Session> {
    throw std::runtime_error("disk on fire");
  });
  QSignalSpy failed(&controller, &SessionController::failed);
  controller.open(QStringLiteral("x.txt"));
  QVERIFY(failed.wait(kWaitMs));
  const Error got = failed.first().at(0).value<Error>();
  QVERIFY(QString::fromStdString(got.toString()).contains(QStringLiteral("disk on fire")));
  QCOMPARE(got.file, std::string("x.txt"));
}

void SessionControllerTest::inconsistentSessionIsRefused() {
  Session bad = test::medallionSession(100, 100.0);
  bad.channels[2].values.resize(99);  // a reader bug must not become an out-of-bounds read
  SessionController controller(test::fixedLoader(bad));
  QSignalSpy failed(&controller, &SessionController::failed);
  controller.open(QStringLiteral("x.txt"));
  QVERIFY(failed.wait(kWaitMs));
  const Error got = failed.first().at(0).value<Error>();
  QCOMPARE(got.kind, ErrorKind::kProcessing);
  QVERIFY(QString::fromStdString(got.message).contains(QStringLiteral("\"az\" has 99 values")));

  Session backwards = test::medallionSession(4, 100.0);
  backwards.time = TimeBase::explicitTimes({0.0, 0.2, 0.1, 0.3});
  SessionController second(test::fixedLoader(backwards));
  QSignalSpy failed2(&second, &SessionController::failed);
  second.open(QStringLiteral("y.txt"));
  QVERIFY(failed2.wait(kWaitMs));
  QVERIFY(QString::fromStdString(failed2.first().at(0).value<Error>().message)
              .contains(QStringLiteral("backwards at sample 3")));
}

void SessionControllerTest::defaultLoaderReportsAMissingFile() {
  SessionController controller;  // io::readSession
  QSignalSpy failed(&controller, &SessionController::failed);
  controller.open(QStringLiteral("/nonexistent/geste/session.txt"));
  QVERIFY(failed.wait(kWaitMs));
  const Error got = failed.first().at(0).value<Error>();
  QVERIFY(QString::fromStdString(got.toString())
              .contains(QStringLiteral("/nonexistent/geste/session.txt")));
}

QTEST_GUILESS_MAIN(SessionControllerTest)
#include "session_controller_test.moc"
