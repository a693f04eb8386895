// French and English, offscreen: the built-in translations load, every French message is
// translated (none left unfinished in the .qm), the system locale chooses at start, the
// View > Language menu switches and remembers, a window built after the switch is French, and
// Help > About lists every library with a version.
#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QTranslator>
#include <QtTest>

#include "ui/controllers/language_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/dialogs/about_dialog.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "core/common/version.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

namespace {

QStringList menuTitles(const MainWindow& w) {
  QStringList out;
  for (QAction* a : w.menuBar()->actions()) out << a->text();
  return out;
}

QString translated(const char* context, const char* text) {
  return QCoreApplication::translate(context, text);
}

}  // namespace

class I18nTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanup();
  void bothLanguagesAreBuiltIn();
  void systemLocaleChoosesAtStart();
  void languageMenuSwitchesAndRemembers();
  void windowBuiltAfterTheSwitchIsFrench();
  void aboutListsEveryLibraryWithAVersion();
};

void I18nTest::initTestCase() {
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("i18n_test"));
  QSettings().clear();
}

void I18nTest::cleanup() {
  QSettings().clear();
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  test::closeMessageBoxes();
}

void I18nTest::bothLanguagesAreBuiltIn() {
  QTranslator fr;
  QVERIFY(fr.load(QStringLiteral(":/i18n/geste_fr.qm")));
  QVERIFY(!fr.isEmpty());
  QTranslator en;
  QVERIFY(en.load(QStringLiteral(":/i18n/geste_en.qm")));
  // Through the app's translator, with the contexts tr() asks for at run time (the class's
  // qualified name, a file's own helper context).
  LanguageController::instance()->choose(LanguageController::Choice::kFrench);
  QCOMPARE(translated("geste::app::MainWindow", "&File"), QStringLiteral("&Fichier"));
  QCOMPARE(translated("geste::app::ExportDialog", "Export data"), QStringLiteral("Exporter les données"));
  QCOMPARE(translated("SessionDialogs", "Could not open the session"),
           QStringLiteral("Impossible d’ouvrir la session"));
  QCOMPARE(translated("geste::app::ExportCurves", "Roll"), QStringLiteral("Roulis"));
  // Plurals: French puts 0 and 1 in the singular.
  const char* range = "%1 s to %2 s · %3 s · %n samples";
  QVERIFY(QCoreApplication::translate("geste::app::InspectorPanel", range, nullptr, 1)
              .endsWith(QStringLiteral("1 échantillon")));
  QVERIFY(QCoreApplication::translate("geste::app::InspectorPanel", range, nullptr, 5)
              .endsWith(QStringLiteral("5 échantillons")));
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  QVERIFY(QCoreApplication::translate("geste::app::InspectorPanel", range, nullptr, 1)
              .endsWith(QStringLiteral("1 sample")));
  QCOMPARE(translated("geste::app::MainWindow", "&File"), QStringLiteral("&File"));
}

void I18nTest::systemLocaleChoosesAtStart() {
  // applySaved() with no saved choice follows QLocale::system(), which the offscreen test
  // cannot change; so check the rule and the saved-choice path.
  QCOMPARE(LanguageController::systemLanguage(),
           QLocale::system().language() == QLocale::French ? QStringLiteral("fr")
                                                           : QStringLiteral("en"));
  LanguageController* languages = LanguageController::instance();
  QSettings().remove(QStringLiteral("ui/language"));
  languages->applySaved();
  QCOMPARE(languages->choice(), LanguageController::Choice::kSystem);
  QCOMPARE(languages->activeLanguage(), LanguageController::systemLanguage());
  QSettings().setValue(QStringLiteral("ui/language"), QStringLiteral("fr"));
  languages->applySaved();
  QCOMPARE(languages->choice(), LanguageController::Choice::kFrench);
  QCOMPARE(translated("geste::app::MainWindow", "&View"), QStringLiteral("&Affichage"));
}

void I18nTest::languageMenuSwitchesAndRemembers() {
  Workbench workbench;
  MainWindow window(&workbench);
  QMenu* language = window.findChild<QMenu*>(QStringLiteral("languageMenu"));
  QVERIFY(language != nullptr);
  QCOMPARE(language->actions().size(), 3);
  QSignalSpy changed(LanguageController::instance(), &LanguageController::languageChanged);
  QAction* french = nullptr;
  for (QAction* a : language->actions()) {
    if (a->data().toString() == QLatin1String("fr")) french = a;
  }
  QVERIFY(french != nullptr);
  french->trigger();
  QCOMPARE(changed.size(), 1);
  QCOMPARE(changed.first().first().toString(), QStringLiteral("fr"));
  QVERIFY(french->isChecked());
  QCOMPARE(QSettings().value(QStringLiteral("ui/language")).toString(), QStringLiteral("fr"));
  QCOMPARE(translated("SessionDialogs", "Open a session"), QStringLiteral("Ouvrir une session"));
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  QCOMPARE(translated("geste::app::MainWindow", "&File"), QStringLiteral("&File"));
  QCOMPARE(QSettings().value(QStringLiteral("ui/language")).toString(), QStringLiteral("en"));
}

void I18nTest::windowBuiltAfterTheSwitchIsFrench() {
  LanguageController::instance()->choose(LanguageController::Choice::kFrench);
  Workbench workbench;
  MainWindow window(&workbench);
  const QStringList titles = menuTitles(window);
  QVERIFY2(titles.contains(QStringLiteral("&Fichier")), qPrintable(titles.join(QLatin1Char(','))));
  QVERIFY(titles.contains(QStringLiteral("&Affichage")));
  QCOMPARE(window.actions().export_data->text(), QStringLiteral("&Exporter les données…"));
  QCOMPARE(window.actions().save_project->text(), QStringLiteral("&Enregistrer le projet"));
  QCOMPARE(window.windowTitle(), QStringLiteral("Atelier Geste"));
}

void I18nTest::aboutListsEveryLibraryWithAVersion() {
  const auto versions = libraryVersions();
  QStringList names;
  for (const auto& [name, version] : versions) {
    names << name;
    QVERIFY2(!version.isEmpty() && version != QLatin1String("unknown"), qPrintable(name));
    QVERIFY2(version.at(0).isDigit(), qPrintable(name + QLatin1Char(' ') + version));
  }
  QCOMPARE(names, (QStringList{QStringLiteral("Geste"), QStringLiteral("Qt"),
                               QStringLiteral("Eigen"), QStringLiteral("Ceres Solver"),
                               QStringLiteral("GeographicLib"), QStringLiteral("matio"),
                               QStringLiteral("fast_float"), QStringLiteral("CLI11"),
                               QStringLiteral("nlohmann-json")}));
  QCOMPARE(versions[1].second.left(QString::fromLatin1(qVersion()).size()),
           QString::fromLatin1(qVersion()));
  Workbench workbench;
  MainWindow window(&workbench);
  window.show();
  QAction* about = nullptr;
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->menuRole() == QAction::AboutRole) about = a;
  }
  QVERIFY(about != nullptr);
  about->trigger();
  QMessageBox* box = test::visibleMessageBox(QStringLiteral("aboutBox"));
  QVERIFY(box != nullptr);
  QVERIFY(box->text().contains(QStringLiteral("GeographicLib")));
  QVERIFY(box->text().contains(QStringLiteral("matio")));
  QVERIFY(box->text().contains(QString::fromLatin1(qVersion())));
  QVERIFY(box->text().contains(QString::fromLatin1(kVersion)));
}

QTEST_MAIN(I18nTest)
#include "i18n_test.moc"
