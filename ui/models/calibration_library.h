#pragma once
// The calibration library: a folder of calibration files (docs/cli.md's geste-calibration
// JSON), listed with their date, method and verdict so the operator picks "yesterday's
// ellipsoid, good" instead of hunting for a file. By default the folder is
// QStandardPaths::AppDataLocation/calibrations; the user can choose another (remembered in
// QSettings). Saving a computed calibration writes a new file into the folder.
//
// A file that does not read as a calibration stays listed, greyed, with its error: a library
// that silently drops a file would look like a lost calibration.

#include <QAbstractTableModel>
#include <QDateTime>
#include <QString>
#include <optional>
#include <vector>

#include "core/common/result.h"
#include "core/model/calibration.h"

namespace geste::app {

struct CalibrationEntry {
  QString path;
  QString file_name;
  QDateTime date;   // when it was made ("date" key), else its session's date, else the file's
  QString method;   // "ellipsoid", "extremum", "full", "truth", … ("" unknown)
  QString verdict;  // "good" | "usable" | "refuse" | "" (not recorded)
  QString error;    // why it could not be read ("" = readable)
  bool isReadable() const { return error.isEmpty(); }
};

class CalibrationLibrary : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kDate, kMethod, kVerdict, kFile, kColumnCount };

  explicit CalibrationLibrary(QObject* parent = nullptr);  // the remembered or default folder

  static QString defaultFolder();  // AppDataLocation/calibrations
  QString folder() const { return folder_; }
  // Lists `folder` (created when missing) and remembers it. Emits folderChanged.
  void setFolder(const QString& folder);
  void refresh();  // reads the folder again

  const std::vector<CalibrationEntry>& entries() const { return entries_; }
  // Row of the entry for `path` (-1 when not listed).
  int rowOf(const QString& path) const;
  // The calibration of a row, read again (the file may have changed since the listing).
  Result<Calibration> load(int row) const;

  // Writes `calibration` into the folder as `file_name` (made unique with -2, -3, … if it
  // exists; ".json" added if missing), then lists it. Returns the path written.
  Result<QString> add(const Calibration& calibration, const QString& file_name);
  // "calibration-2026-12-13-ellipsoid.json": a name that sorts by date and says the method.
  static QString suggestedFileName(const Calibration& calibration, const QDateTime& when);

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 signals:
  void folderChanged(const QString& folder);

 private:
  QString folder_;
  std::vector<CalibrationEntry> entries_;  // newest first
};

// Reads one calibration file into an entry (date, method, verdict, or the error).
CalibrationEntry readCalibrationEntry(const QString& path);
// "good" -> "Good", … in the user's language.
QString verdictText(const QString& verdict);

}  // namespace geste::app
