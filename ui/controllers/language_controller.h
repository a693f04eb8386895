#pragma once
// The workbench's language: English or French (resources/translations/geste_*.ts, built into
// the app as :/i18n/geste_*.qm), following the system locale unless the user chose one in
// View > Language (remembered in QSettings "ui/language"). Qt's own strings (standard
// buttons, file dialogs) come from Qt's qtbase_*.qm when installed.
//
// One instance per application (instance(), parented to the QCoreApplication): main.cpp
// applies the saved choice before the window is built, so every label is created in the
// chosen language. A choice made later installs the new translators at once; the window
// rebuilds itself in the new language (MainWindow, on QEvent::LanguageChange), and every
// dialog and message opened afterwards is in it. Numbers and dates follow the language too
// (QLocale::setDefault: the system's own variant when it speaks that language, else fr_FR or
// en_GB).
//
// lupdate (Qt 6.4) does not understand `namespace geste::app {`: it files a class's strings
// under "MainWindow" where tr() asks for "geste::app::MainWindow", and a file's own tr()
// helper under "geste::app". The app's translator therefore falls back from the context asked
// to its last component, then to "geste::app" and "QObject" — rather than rewriting every
// file's namespaces or hand-editing contexts after each lupdate.
//
// Files never follow the language: they always keep the contracts of docs/cli.md.

#include <QLocale>
#include <QObject>
#include <QString>
#include <QTranslator>
#include <memory>

class QMenu;
class QWidget;

namespace geste::app {

class LanguageController : public QObject {
  Q_OBJECT

 public:
  enum class Choice { kSystem, kEnglish, kFrench };

  static LanguageController* instance();

  Choice choice() const { return choice_; }
  // The language in use: "en" or "fr".
  QString activeLanguage() const { return active_; }
  // The language the system locale gives: "fr" for any French locale, else "en".
  static QString systemLanguage();
  // The locale numbers and dates follow in `language` ("fr", "en").
  static QLocale localeFor(const QString& language);

  // Reads the saved choice and installs its translators (main.cpp, before the window).
  void applySaved();
  // A choice from the menu: saved, installed, languageChanged emitted.
  void choose(Choice choice);

  // View > Language: "Follow the system", "English", "Français" (exclusive, checked).
  QMenu* createMenu(QWidget* parent);

 signals:
  void languageChanged(const QString& language);

 private:
  explicit LanguageController(QObject* parent);
  void install(const QString& language);

  Choice choice_ = Choice::kSystem;
  QString active_ = QStringLiteral("en");
  std::unique_ptr<QTranslator> app_;  // a ContextFallbackTranslator (the .cpp)
  QTranslator qt_;
};

}  // namespace geste::app
