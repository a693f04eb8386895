#include "ui/models/recent_files.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace geste::app {

namespace {
const QString kKey = QStringLiteral("recentFiles");
}

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {}

QStringList RecentFiles::files() const { return QSettings().value(kKey).toStringList(); }

void RecentFiles::store(const QStringList& files) {
  QSettings().setValue(kKey, files);
  emit changed();
}

void RecentFiles::add(const QString& path) {
  if (path.isEmpty()) return;
  const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
  QStringList list = files();
  list.removeAll(clean);
  list.prepend(clean);
  while (list.size() > kMaxEntries) list.removeLast();
  store(list);
}

int RecentFiles::pruneMissing() {
  const QStringList before = files();
  QStringList kept;
  for (const QString& f : before) {
    if (QFileInfo::exists(f)) kept << f;
  }
  const int dropped = static_cast<int>(before.size() - kept.size());
  if (dropped > 0) store(kept);
  return dropped;
}

void RecentFiles::clear() { store({}); }

}  // namespace geste::app
