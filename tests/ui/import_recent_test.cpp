// File > Open Recent: newest first, each file once, at most ten, missing files pruned when the
// menu is built (not when they fail), every session that loads added whoever opened it, and a
// menu entry that opens its file.
#include <QAction>
#include <QDir>
#include <QFile>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "ui/controllers/import_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/models/recent_files.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 20000;
}

class ImportRecentTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init() { QSettings().clear(); }
  void newestFirstEachOnce();
  void keepsTheTenNewest();
  void pruneDropsOnlyMissingFiles();
  void loadedSessionsAreAddedAndTheMenuOpensThem();

 private:
  QString touch(const QString& name) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) f.write("x\n");
    return path;
  }
  QTemporaryDir dir_;
};

void ImportRecentTest::initTestCase() {
  test::useOwnSettings();
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("import_recent_test"));
  QVERIFY(dir_.isValid());
}

void ImportRecentTest::newestFirstEachOnce() {
  RecentFiles recent;
  const QString a = touch(QStringLiteral("a.txt"));
  const QString b = touch(QStringLiteral("b.txt"));
  recent.add(a);
  recent.add(b);
  recent.add(dir_.filePath(QStringLiteral("sub/../a.txt")));  // the same file, another spelling
  QCOMPARE(recent.files(), (QStringList{a, b}));
  recent.add(QString());
  QCOMPARE(recent.files().size(), 2);
}

void ImportRecentTest::keepsTheTenNewest() {
  RecentFiles recent;
  QStringList added;
  for (int i = 0; i < 13; ++i) added.prepend(touch(QStringLiteral("f%1.txt").arg(i)));
  for (auto it = added.crbegin(); it != added.crend(); ++it) recent.add(*it);
  QCOMPARE(recent.files(), added.mid(0, RecentFiles::kMaxEntries));
}

void ImportRecentTest::pruneDropsOnlyMissingFiles() {
  RecentFiles recent;
  const QString kept = touch(QStringLiteral("kept.txt"));
  const QString gone = touch(QStringLiteral("gone.txt"));
  recent.add(kept);
  recent.add(gone);
  QVERIFY(QFile::remove(gone));
  QCOMPARE(recent.files().size(), 2);  // not pruned until asked
  QCOMPARE(recent.pruneMissing(), 1);
  QCOMPARE(recent.files(), QStringList{kept});
  recent.clear();
  QVERIFY(recent.files().isEmpty());
}

void ImportRecentTest::loadedSessionsAreAddedAndTheMenuOpensThem() {
  const QDir data(QStringLiteral(GESTE_SOURCE_DATA_DIR));
  const QString first = data.filePath(QStringLiteral("static-poses.txt"));
  const QString second = data.filePath(QStringLiteral("guided-lift.txt"));
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  int loads = 0;
  QObject::connect(workbench.sessions(), &SessionController::loaded, [&loads] { ++loads; });
  workbench.sessions()->open(first);
  QTRY_COMPARE_WITH_TIMEOUT(loads, 1, kWaitMs);
  workbench.sessions()->open(second);
  QTRY_COMPARE_WITH_TIMEOUT(loads, 2, kWaitMs);
  const QStringList files = workbench.imports()->recent()->files();
  QCOMPARE(files, (QStringList{QFileInfo(second).absoluteFilePath(),
                               QFileInfo(first).absoluteFilePath()}));

  auto* menu = window.findChild<QMenu*>(QStringLiteral("recentMenu"));
  QVERIFY(menu);
  workbench.imports()->fillRecentMenu(menu);
  const QList<QAction*> actions = menu->actions();
  QVERIFY(actions.size() >= 2);
  QCOMPARE(actions[0]->text(), QStringLiteral("&1 guided-lift.txt — %1")
                                   .arg(QDir::toNativeSeparators(QFileInfo(second).path())));
  actions[1]->trigger();  // static-poses.txt again
  QTRY_COMPARE_WITH_TIMEOUT(loads, 3, kWaitMs);
  QCOMPARE(QString::fromStdString(workbench.sessions()->current()->session->source_path), first);
  QCOMPARE(workbench.imports()->recent()->files().front(), QFileInfo(first).absoluteFilePath());
}

QTEST_MAIN(ImportRecentTest)
#include "import_recent_test.moc"
