#pragma once
// Opening with a say in how the file is read: File > Import… (choose a file, then the
// ImportDialog), the same dialog offered by itself when a plain open fails only because the
// file has no time column and no rate (the window then shows no error box), and File > Open
// Recent (RecentFiles, fed by every session that loads, whoever opened it).

#include <QObject>
#include <QPointer>
#include <QString>
#include <QWidget>

#include "core/common/error.h"

class QMenu;

namespace geste::app {

class ImportDialog;
class RecentFiles;
class SessionController;

class ImportController : public QObject {
  Q_OBJECT

 public:
  explicit ImportController(SessionController* sessions, QObject* parent = nullptr);

  // The window the dialogs belong to (null: top-level dialogs).
  void setDialogParent(QWidget* window) { window_ = window; }

  RecentFiles* recent() const { return recent_; }
  // The import dialog shown now, if any.
  ImportDialog* dialog() const;

  // File > Import…: a file dialog, then the import dialog for the file chosen.
  void chooseAndImport();
  // The import dialog for `path` (window-modal); Open reads with its options.
  ImportDialog* showImportDialog(const QString& path, const QString& note = QString());
  // Fills `menu` with the recent files (missing ones pruned first) and "Clear the list".
  void fillRecentMenu(QMenu* menu);

  // True for the reader's error that only a rate would fix (delimited_reader.cpp).
  static bool needsRate(const Error& error);

 private:
  void onFailed(const Error& error);

  SessionController* sessions_;
  QPointer<QWidget> window_;
  RecentFiles* recent_;
  QString opening_;  // the path of the load running (loadingStarted)
  QPointer<ImportDialog> dialog_;
};

}  // namespace geste::app
