// French and English, offscreen: the built-in translations load, every French message is
// translated (none left unfinished in the .qm), the system locale chooses at start, the
// View > Language menu switches and remembers, a running window switches whole (no English
// string left in what it shows, the session and its result kept), numbers and dates follow
// the language, the title says the name once, and Help > About lists every library with a
// version.
#include <QAbstractButton>
#include <QAction>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDateEdit>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTextDocument>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#include "ui/controllers/language_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/processing_state.h"
#include "ui/views/processing_panel.h"
#include "ui/views/processing_panel_site.h"
#include "ui/views/work_panel.h"
#include "ui/controllers/session_controller.h"
#include "ui/dialogs/about_dialog.h"
#include "ui/views/inspector_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/result_plots.h"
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

QString withoutMnemonic(QString text) { return text.remove(QLatin1Char('&')); }

// The English texts of geste_fr.ts whose French differs: none may be seen once the window is
// French. Plain texts compare whole; texts with arguments ("%1 s to %2 s") become patterns
// when their own words are long enough to mean something.
struct EnglishTexts {
  QSet<QString> whole;
  std::vector<QRegularExpression> patterns;

  bool matches(const QString& shown) const {
    const QString text = withoutMnemonic(shown).trimmed();
    if (text.isEmpty()) return false;
    if (whole.contains(text)) return true;
    for (const QRegularExpression& p : patterns) {
      if (p.match(text).hasMatch()) return true;
    }
    return false;
  }
};

EnglishTexts englishTexts() {
  EnglishTexts out;
  QFile file(QStringLiteral(GESTE_SOURCE_DATA_DIR "/../resources/translations/geste_fr.ts"));
  if (!file.open(QIODevice::ReadOnly)) return out;
  QXmlStreamReader xml(&file);
  QString source;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    if (xml.name() == QLatin1String("source")) source = xml.readElementText();
    if (xml.name() != QLatin1String("translation")) continue;
    const bool numerus = xml.attributes().value(QLatin1String("type")).isEmpty() &&
                         source.contains(QLatin1String("%n"));
    const QString french = xml.readElementText(QXmlStreamReader::IncludeChildElements);
    const QString english = withoutMnemonic(source).trimmed();
    if (numerus || french.trimmed().isEmpty() || withoutMnemonic(french).trimmed() == english) continue;
    if (!english.contains(QLatin1Char('%'))) {
      out.whole.insert(english);
      continue;
    }
    const QStringList pieces = english.split(QRegularExpression(QStringLiteral("%[0-9]+")));
    int letters = 0;
    QStringList escaped;
    for (const QString& piece : pieces) {
      for (QChar c : piece) letters += c.isLetter() ? 1 : 0;
      escaped << QRegularExpression::escape(piece);
    }
    if (letters < 8) continue;
    out.patterns.emplace_back(QStringLiteral("^") + escaped.join(QStringLiteral(".+")) +
                              QStringLiteral("$"));
  }
  return out;
}

QString plain(const QString& text) {
  if (!Qt::mightBeRichText(text)) return text;
  QTextDocument document;
  document.setHtml(text);
  return document.toPlainText();
}

void addMenuTexts(const QMenu* menu, QStringList* out) {
  *out << menu->title();
  for (const QAction* action : menu->actions()) {
    if (action->isSeparator()) continue;
    if (action->menu() != nullptr) {
      addMenuTexts(action->menu(), out);
    } else {
      *out << action->text();
    }
  }
}

// Every text the window shows now: labels, buttons, group and dock titles, table cells and
// headers, the menus, the charts' titles, axis titles and legends.
QStringList visibleTexts(const MainWindow& window) {
  QStringList out;
  for (const QAction* a : window.menuBar()->actions()) {
    if (a->menu() != nullptr) addMenuTexts(a->menu(), &out);
  }
  for (const QWidget* w : window.findChildren<QWidget*>()) {
    if (!w->isVisible()) continue;
    if (const auto* label = qobject_cast<const QLabel*>(w)) out << plain(label->text());
    if (const auto* button = qobject_cast<const QAbstractButton*>(w)) out << button->text();
    if (const auto* group = qobject_cast<const QGroupBox*>(w)) out << group->title();
    if (const auto* dock = qobject_cast<const QDockWidget*>(w)) out << dock->windowTitle();
    if (const auto* combo = qobject_cast<const QComboBox*>(w)) out << combo->currentText();
    if (const auto* table = qobject_cast<const QTableWidget*>(w)) {
      for (int c = 0; c < table->columnCount(); ++c) {
        if (table->horizontalHeaderItem(c)) out << table->horizontalHeaderItem(c)->text();
      }
      for (int r = 0; r < table->rowCount(); ++r) {
        for (int c = 0; c < table->columnCount(); ++c) {
          if (table->item(r, c)) out << table->item(r, c)->text();
        }
      }
    }
    if (const auto* view = qobject_cast<const QChartView*>(w)) {
      const QChart* chart = view->chart();
      out << chart->title();
      for (const QAbstractAxis* axis : chart->axes()) out << axis->titleText();
      for (const QLegendMarker* m : chart->legend()->markers()) out << m->label();
    }
  }
  return out;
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
  void aRunningWindowSwitchesWhole();
  void aboutListsEveryLibraryWithAVersion();
};

void I18nTest::initTestCase() {
  QCoreApplication::setOrganizationName(QStringLiteral("GesteTest"));
  QCoreApplication::setApplicationName(QStringLiteral("i18n_test"));
  QSettings().clear();
}

void I18nTest::cleanup() {
  QSettings().clear();
  LanguageController::instance()->choose(LanguageController::Choice::kEnglish);
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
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

void I18nTest::aRunningWindowSwitchesWhole() {
  const EnglishTexts english = englishTexts();
  QVERIFY(english.whole.size() > 100);
  Workbench workbench;
  MainWindow window(&workbench);
  window.resize(1400, 900);
  window.show();
  QSignalSpy finished(workbench.processing(), &ProcessingController::finished);
  workbench.sessions()->open(QStringLiteral(GESTE_SOURCE_DATA_DIR "/archery-draw.txt"));
  QVERIFY(finished.wait(30000));
  workbench.tools()->placeCursorA(9.0);
  workbench.tools()->placeCursorB(11.0);
  QVERIFY(workbench.tools()->selectRangeBetweenCursors());
  QTest::qWait(50);
  // Before: English is seen (the check finds what it looks for).
  QStringList before;
  for (const QString& text : visibleTexts(window)) {
    if (english.matches(text)) before << text;
  }
  QVERIFY(before.size() > 20);

  QMenu* language = window.findChild<QMenu*>(QStringLiteral("languageMenu"));
  QVERIFY(language != nullptr);
  for (QAction* a : language->actions()) {
    if (a->data().toString() == QLatin1String("fr")) a->trigger();
  }
  QTRY_COMPARE(window.actions().open->text(), QStringLiteral("&Ouvrir…"));
  QTest::qWait(100);  // the new charts' first layout
  QStringList left;
  for (const QString& text : visibleTexts(window)) {
    if (english.matches(text)) left << text;
  }
  QVERIFY2(left.isEmpty(), qPrintable(left.join(QStringLiteral(" | "))));
  // The work is still there: the session, its result, the cursors and the range.
  QVERIFY(workbench.processingState()->run() != nullptr);
  QVERIFY(window.views().result_plots->chart(QStringLiteral("angles")) != nullptr);
  QCOMPARE(workbench.tools()->cursors()->cursorAS(), std::optional<double>(9.0));
  QVERIFY(workbench.tools()->cursors()->range().has_value());
  QVERIFY(window.views().inspector->rangeTable()->rowCount() > 0);
  // Numbers and dates the French way; the title says the name once.
  const SiteEditor* site = window.views().work_panel->processingPanel()->site();
  QVERIFY2(site->gravityBox()->text().contains(QLatin1Char(',')), qPrintable(site->gravityBox()->text()));
  QVERIFY(site->dateEdit()->text().contains(QLocale(QLocale::French).monthName(
      site->dateEdit()->date().month(), QLocale::ShortFormat)));
  QCOMPARE(QGuiApplication::applicationDisplayName(), QStringLiteral("Atelier Geste"));
  QCOMPARE(window.windowTitle(), QStringLiteral("archery-draw.txt — Atelier Geste"));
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
