#include "ui/models/import_settings.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QSettings>
#include <QStringList>
#include <QUrl>

namespace geste::app {

namespace {
// QSettings treats '/' and '\' in keys as groups: the pattern is percent-encoded.
QString keyFor(const QString& path) {
  return QStringLiteral("import/patterns/") +
         QString::fromLatin1(QUrl::toPercentEncoding(ImportSettings::patternFor(path)));
}
}  // namespace

QString ImportSettings::patternFor(const QString& path) {
  QString name = QFileInfo(path).fileName();
  static const QRegularExpression digits(QStringLiteral("[0-9]+"));
  name.replace(digits, QStringLiteral("*"));
  return name;
}

std::optional<ImportChoice> ImportSettings::recall(const QString& path,
                                                   std::size_t column_count) const {
  QSettings settings;
  settings.beginGroup(keyFor(path));
  const QStringList roles = settings.value(QStringLiteral("roles")).toStringList();
  if (roles.isEmpty() || static_cast<std::size_t>(roles.size()) != column_count) {
    return std::nullopt;
  }
  ImportChoice choice;
  for (const QString& role : roles) choice.roles.push_back(role.toStdString());
  const QVariant rate = settings.value(QStringLiteral("rateHz"));
  bool ok = false;
  const double hz = rate.toDouble(&ok);
  if (rate.isValid() && ok && hz > 0.0) choice.rate_hz = hz;
  return choice;
}

void ImportSettings::remember(const QString& path, const ImportChoice& choice) {
  QSettings settings;
  settings.beginGroup(keyFor(path));
  QStringList roles;
  for (const std::string& role : choice.roles) roles << QString::fromStdString(role);
  settings.setValue(QStringLiteral("roles"), roles);
  if (choice.rate_hz) {
    settings.setValue(QStringLiteral("rateHz"), *choice.rate_hz);
  } else {
    settings.remove(QStringLiteral("rateHz"));
  }
}

void ImportSettings::forget(const QString& path) { QSettings().remove(keyFor(path)); }

}  // namespace geste::app
