#pragma once
// File > Open Recent (QSettings "recentFiles"): the last sessions opened, newest first, at
// most kMaxEntries, each once (absolute, cleaned paths, so "./a.txt" and "a.txt" are one).
// Files that no longer exist are pruned when the list is read for the menu, not when they
// fail to open: a disconnected drive should not wipe the list.

#include <QObject>
#include <QStringList>

namespace geste::app {

class RecentFiles : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxEntries = 10;

  explicit RecentFiles(QObject* parent = nullptr);

  QStringList files() const;  // newest first, as stored
  void add(const QString& path);
  // Drops the entries whose file is gone; returns how many.
  int pruneMissing();
  void clear();

 signals:
  void changed();

 private:
  void store(const QStringList& files);
};

}  // namespace geste::app
