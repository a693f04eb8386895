#include "ui/models/calibration_library.h"

#include <QBrush>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QPalette>
#include <QSettings>
#include <QStandardPaths>
#include <algorithm>

#include "ui/models/processing_state.h"
#include "core/model/calibration_json.h"
#include "ui/models/option_words.h"

namespace geste::app {

namespace {

const QString kFolderKey = QStringLiteral("calibration/libraryFolder");

QString extraText(const ExtraJson& extra, const char* key) {
  return QString::fromStdString(extraString(extra, key));
}

QDateTime parseDate(const QString& text) {
  if (text.isEmpty()) return {};
  QDateTime t = QDateTime::fromString(text, Qt::ISODateWithMs);
  if (!t.isValid()) t = QDateTime::fromString(text, Qt::ISODate);
  if (!t.isValid()) {
    const QDate d = QDate::fromString(text.left(10), Qt::ISODate);
    if (d.isValid()) t = d.startOfDay();
  }
  return t;
}

}  // namespace

QString verdictText(const QString& verdict) {
  if (verdict == QLatin1String("good")) return CalibrationLibrary::tr("Good");
  if (verdict == QLatin1String("usable")) return CalibrationLibrary::tr("Usable");
  if (verdict == QLatin1String("refuse")) return CalibrationLibrary::tr("Refused");
  return verdict;
}

CalibrationEntry readCalibrationEntry(const QString& path) {
  CalibrationEntry e;
  const QFileInfo info(path);
  e.path = info.absoluteFilePath();
  e.file_name = info.fileName();
  e.date = info.lastModified();
  auto calibration = readCalibrationFile(path.toStdString());
  if (!calibration) {
    e.error = WorkbenchWords::render(calibration.error());
    return e;
  }
  e.method = calibrationMethodName(*calibration);
  e.verdict = calibrationVerdict(*calibration);
  for (const char* key : {"date", "created_utc", "session_date"}) {
    const QDateTime t = parseDate(extraText(calibration->extra, key));
    if (t.isValid()) {
      e.date = t;
      break;
    }
  }
  return e;
}

CalibrationLibrary::CalibrationLibrary(QObject* parent) : QAbstractTableModel(parent) {
  const QString remembered = QSettings().value(kFolderKey).toString();
  folder_ = remembered.isEmpty() ? defaultFolder() : remembered;
  refresh();
}

QString CalibrationLibrary::defaultFolder() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("calibrations"));
}

void CalibrationLibrary::setFolder(const QString& folder) {
  folder_ = QDir(folder).absolutePath();
  QSettings().setValue(kFolderKey, folder_);
  refresh();
  emit folderChanged(folder_);
}

void CalibrationLibrary::refresh() {
  beginResetModel();
  entries_.clear();
  QDir dir(folder_);
  if (dir.exists()) {
    const QStringList files =
        dir.entryList({QStringLiteral("*.json")}, QDir::Files | QDir::Readable, QDir::Name);
    for (const QString& name : files) entries_.push_back(readCalibrationEntry(dir.filePath(name)));
    std::stable_sort(entries_.begin(), entries_.end(),
                     [](const CalibrationEntry& a, const CalibrationEntry& b) {
                       return a.date > b.date;
                     });
  }
  endResetModel();
}

int CalibrationLibrary::rowOf(const QString& path) const {
  const QString wanted = QFileInfo(path).absoluteFilePath();
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].path == wanted) return static_cast<int>(i);
  }
  return -1;
}

Result<Calibration> CalibrationLibrary::load(int row) const {
  if (row < 0 || row >= rowCount()) return Error::usage("no calibration chosen in the library");
  return readCalibrationFile(entries_[static_cast<std::size_t>(row)].path.toStdString());
}

QString CalibrationLibrary::suggestedFileName(const Calibration& calibration,
                                              const QDateTime& when) {
  QString method = calibrationMethodName(calibration);
  if (method.isEmpty()) method = QStringLiteral("calibration");
  return QStringLiteral("calibration-%1-%2.json")
      .arg(when.toString(QStringLiteral("yyyy-MM-dd-HHmm")), method);
}

Result<QString> CalibrationLibrary::add(const Calibration& calibration, const QString& file_name) {
  QDir dir(folder_);
  if (!dir.mkpath(QStringLiteral("."))) {
    return Error::io(folder_.toStdString(), "cannot create the calibration library folder");
  }
  QString base = QFileInfo(file_name).fileName();
  if (!base.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) base += QStringLiteral(".json");
  QString path = dir.filePath(base);
  const QString stem = base.left(base.size() - 5);
  for (int k = 2; QFileInfo::exists(path); ++k) {
    path = dir.filePath(QStringLiteral("%1-%2.json").arg(stem).arg(k));
  }
  if (Status s = writeCalibrationFile(path.toStdString(), calibration); !s) return s.error();
  refresh();
  return path;
}

int CalibrationLibrary::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(entries_.size());
}

int CalibrationLibrary::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant CalibrationLibrary::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const CalibrationEntry& e = entries_[static_cast<std::size_t>(index.row())];
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case kDate:
        return QLocale().toString(e.date, QLocale::ShortFormat);
      case kMethod:
        return e.isReadable() ? e.method : tr("unreadable");
      case kVerdict:
        return verdictText(e.verdict);
      case kFile:
        return e.file_name;
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) return e.isReadable() ? e.path : e.error;
  if (role == Qt::ForegroundRole && !e.isReadable()) {
    return QPalette().brush(QPalette::Disabled, QPalette::Text);
  }
  return {};
}

QVariant CalibrationLibrary::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kDate:
      return tr("Date");
    case kMethod:
      return tr("Method");
    case kVerdict:
      return tr("Verdict");
    case kFile:
      return tr("File");
    default:
      return {};
  }
}

}  // namespace geste::app
