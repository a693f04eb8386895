#include "ui/dialogs/session_dialogs.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>

#include "ui/controllers/session_controller.h"
#include "ui/models/option_words.h"

namespace geste::app {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("SessionDialogs", text); }
}  // namespace

QString sessionFileFilter() {
  return tr("Sessions (*.txt *.lvm *.csv *.tsv *.dat *.hdf5 *.h5);;BROAD trials (*.hdf5 *.h5);;"
            "All files (*)");
}

void showOpenSessionDialog(QWidget* parent, SessionController* sessions) {
  auto* dialog = new QFileDialog(parent, tr("Open a session"), QString(), sessionFileFilter());
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setFileMode(QFileDialog::ExistingFile);
  QObject::connect(dialog, &QFileDialog::fileSelected, sessions, &SessionController::open);
  dialog->open();
}

QString adviceFor(const Error& error) {
  switch (error.kind) {
    case ErrorKind::kIo:
      return tr(
          "Check that the file exists, that you may read it, and that its disk is "
          "still connected.");
    case ErrorKind::kInput:
      return tr(
          "Geste reads NI text (.txt), LabVIEW .lvm and CSV sessions with one column per "
          "channel, and BROAD trials (HDF5: imu_acc, imu_gyr, imu_mag, opt_quat, movement). "
          "Open the file in a text editor at the line and column shown to see what is wrong. "
          "File > Import reads files without a time column or channel names.");
    case ErrorKind::kProcessing:
      return tr(
          "The file was read, but its contents cannot be plotted. Check the file, or "
          "report it with the message above.");
    case ErrorKind::kUsage:
    case ErrorKind::kCancelled:
      break;
  }
  return QString();
}

QMessageBox* showSessionError(QWidget* parent, const Error& error,
                              std::function<void()> skip_bad_rows) {
  const QString name = error.file.empty()
                           ? tr("the session")
                           : QFileInfo(QString::fromStdString(error.file)).fileName();
  auto* box = new QMessageBox(QMessageBox::Critical, tr("Could not open the session"),
                              tr("Could not open %1.").arg(name), QMessageBox::Ok, parent);
  box->setObjectName(QStringLiteral("sessionErrorBox"));
  box->setInformativeText(WorkbenchWords::render(error) + QStringLiteral("\n\n") +
                          adviceFor(error));
  if (skip_bad_rows) {
    // Offered, never done for the user: the rows left out are then listed in the session's
    // warnings and counted in the status line's summary.
    QPushButton* skip = box->addButton(tr("Skip damaged rows and open"), QMessageBox::AcceptRole);
    skip->setObjectName(QStringLiteral("skipBadRowsButton"));
    skip->setToolTip(
        tr("Leave out the rows that cannot be read, and open the rest. Each row left out is "
           "listed in the session's warnings."));
    QObject::connect(skip, &QPushButton::clicked, box, std::move(skip_bad_rows));
  }
  box->setTextInteractionFlags(Qt::TextSelectableByMouse);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  return box;
}

}  // namespace geste::app
