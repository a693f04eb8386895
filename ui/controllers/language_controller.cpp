#include "ui/controllers/language_controller.h"

#include <QActionGroup>
#include <QCoreApplication>
#include <QLibraryInfo>
#include <QGuiApplication>
#include <QLocale>
#include <QMenu>
#include <QPointer>
#include <QSettings>

namespace geste::app {
namespace {

const char* const kSettingsKey = "ui/language";

QString choiceName(LanguageController::Choice c) {
  switch (c) {
    case LanguageController::Choice::kEnglish: return QStringLiteral("en");
    case LanguageController::Choice::kFrench: return QStringLiteral("fr");
    case LanguageController::Choice::kSystem: break;
  }
  return QStringLiteral("system");
}

LanguageController::Choice choiceFrom(const QString& name) {
  if (name == QLatin1String("en")) return LanguageController::Choice::kEnglish;
  if (name == QLatin1String("fr")) return LanguageController::Choice::kFrench;
  return LanguageController::Choice::kSystem;
}

// See the header: the context asked, then its last component, then the namespace's and
// QObject's, so a string is found whatever context lupdate filed it under.
class ContextFallbackTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* disambiguation,
                    int n) const override {
    QString r = QTranslator::translate(context, source, disambiguation, n);
    if (!r.isEmpty() || context == nullptr) return r;
    const QByteArray full(context);
    const qsizetype colon = full.lastIndexOf("::");
    if (colon >= 0) {
      r = QTranslator::translate(full.mid(colon + 2).constData(), source, disambiguation, n);
      if (!r.isEmpty()) return r;
    }
    for (const char* fallback : {"geste::app", "QObject"}) {
      if (full == fallback) continue;
      r = QTranslator::translate(fallback, source, disambiguation, n);
      if (!r.isEmpty()) return r;
    }
    return r;
  }
};

}  // namespace

LanguageController* LanguageController::instance() {
  static QPointer<LanguageController> the;
  if (!the) the = new LanguageController(QCoreApplication::instance());
  return the;
}

LanguageController::LanguageController(QObject* parent)
    : QObject(parent), app_(std::make_unique<ContextFallbackTranslator>()) {}

QString LanguageController::systemLanguage() {
  return QLocale::system().language() == QLocale::French ? QStringLiteral("fr")
                                                         : QStringLiteral("en");
}

void LanguageController::applySaved() {
  choice_ = choiceFrom(QSettings().value(QString::fromLatin1(kSettingsKey)).toString());
  install(choice_ == Choice::kSystem ? systemLanguage() : choiceName(choice_));
}

void LanguageController::choose(Choice choice) {
  choice_ = choice;
  QSettings().setValue(QString::fromLatin1(kSettingsKey), choiceName(choice));
  install(choice == Choice::kSystem ? systemLanguage() : choiceName(choice));
  emit languageChanged(active_);
}

QLocale LanguageController::localeFor(const QString& language) {
  const QLocale system = QLocale::system();
  const QLocale::Language wanted = language == QLatin1String("fr") ? QLocale::French : QLocale::English;
  if (system.language() == wanted) return system;  // the user's own variant (fr_CA, en_GB…)
  return wanted == QLocale::French ? QLocale(QLocale::French, QLocale::France)
                                   : QLocale(QLocale::English, QLocale::UnitedKingdom);
}

void LanguageController::install(const QString& language) {
  QCoreApplication::removeTranslator(app_.get());
  QCoreApplication::removeTranslator(&qt_);
  active_ = language;
  // Numbers and dates in the language's own way (9,8100 · 21 déc. 2026); files never follow it.
  QLocale::setDefault(localeFor(language));
  // English is the source language: its .qm only carries plural forms, loaded all the same.
  if (app_->load(QStringLiteral(":/i18n/geste_%1.qm").arg(language))) {
    QCoreApplication::installTranslator(app_.get());
  }
  if (qt_.load(QStringLiteral("qtbase_%1").arg(language),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(&qt_);
  }
  // The window system appends this to window titles that do not end with it: in the language
  // of the titles, so the name is not said twice ("… — Atelier Geste — Geste workbench").
  if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) != nullptr) {
    QGuiApplication::setApplicationDisplayName(tr("Geste workbench"));
  }
}

QMenu* LanguageController::createMenu(QWidget* parent) {
  auto* menu = new QMenu(tr("&Language"), parent);
  menu->setObjectName(QStringLiteral("languageMenu"));
  auto* group = new QActionGroup(menu);
  const std::pair<Choice, QString> items[] = {
      {Choice::kSystem, tr("Follow the &system")},
      // Each language in its own name, so a user lost in the other one finds theirs.
      {Choice::kEnglish, QStringLiteral("&English")},
      {Choice::kFrench, QStringLiteral("&Français")},
  };
  for (const auto& [choice, text] : items) {
    QAction* action = menu->addAction(text);
    action->setCheckable(true);
    action->setChecked(choice == choice_);
    action->setData(choiceName(choice));
    group->addAction(action);
    connect(action, &QAction::triggered, this, [this, choice = choice] { this->choose(choice); });
  }
  return menu;
}

}  // namespace geste::app
