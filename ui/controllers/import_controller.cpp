#include "ui/controllers/import_controller.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>

#include "ui/controllers/session_controller.h"
#include "ui/dialogs/import_dialog.h"
#include "ui/dialogs/session_dialogs.h"
#include "ui/models/recent_files.h"
#include "core/io/hdf5/broad_reader.h"

namespace geste::app {

ImportController::ImportController(SessionController* sessions, QObject* parent)
    : QObject(parent), sessions_(sessions), recent_(new RecentFiles(this)) {
  connect(sessions_, &SessionController::loadingStarted, this,
          [this](const QString& path) { opening_ = path; });
  connect(sessions_, &SessionController::loaded, recent_,
          [this](const auto& s) { recent_->add(QString::fromStdString(s->session->source_path)); });
  connect(sessions_, &SessionController::failed, this, &ImportController::onFailed);
}

ImportDialog* ImportController::dialog() const { return dialog_.data(); }

bool ImportController::needsRate(const Error& error) {
  return error.kind == ErrorKind::kUsage && error.fixed_by == Option::kRateHz;
}

void ImportController::chooseAndImport() {
  auto* files = new QFileDialog(window_, tr("Import a session"), QString(),
                                sessionFileFilter());
  files->setAttribute(Qt::WA_DeleteOnClose);
  files->setFileMode(QFileDialog::ExistingFile);
  connect(files, &QFileDialog::fileSelected, this, [this](const QString& p) {
    // An HDF5 trial has no columns to map: its datasets say what each is.
    if (io::looksLikeHdf5(p.toStdString())) {
      sessions_->open(p);
    } else {
      showImportDialog(p);
    }
  });
  files->open();
}

ImportDialog* ImportController::showImportDialog(const QString& path, const QString& note) {
  if (dialog_) dialog_->close();
  auto* dialog = new ImportDialog(path, note, window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, sessions_, [this, dialog] {
    if (const auto options = dialog->readOptions()) sessions_->openWith(dialog->path(), *options);
  });
  dialog_ = dialog;
  dialog->open();
  return dialog;
}

void ImportController::onFailed(const Error& error) {
  if (!needsRate(error) || opening_.isEmpty()) return;
  // An error box would only say "give the rate": the import dialog asks for it and shows the
  // rows it applies to.
  showImportDialog(opening_, tr("This file has no time column and its header gives no sample "
                                "rate. Give the rate at which it was recorded, check the "
                                "columns, then open it."));
}

void ImportController::fillRecentMenu(QMenu* menu) {
  menu->clear();
  recent_->pruneMissing();
  const QStringList files = recent_->files();
  for (int i = 0; i < files.size(); ++i) {
    const QFileInfo info(files[i]);
    // "&1 static-poses.txt — /home/coach/data": the number is the menu's accelerator.
    const QString text = i < 9 ? tr("&%1 %2 — %3") : tr("%1 %2 — %3");
    QAction* open = menu->addAction(
        text.arg(i + 1).arg(info.fileName(), QDir::toNativeSeparators(info.path())));
    const QString path = files[i];
    connect(open, &QAction::triggered, sessions_, [this, path] { sessions_->open(path); });
  }
  if (files.isEmpty()) menu->addAction(tr("No recent sessions"))->setEnabled(false);
  menu->addSeparator();
  QAction* clear = menu->addAction(tr("&Clear the list"));
  clear->setEnabled(!files.isEmpty());
  connect(clear, &QAction::triggered, recent_, &RecentFiles::clear);
}

}  // namespace geste::app
