#include "ui/models/markers.h"

#include <QLocale>
#include <algorithm>

namespace geste::app {

namespace {
bool earlier(const Marker& a, const Marker& b) {
  return a.time_s < b.time_s || (a.time_s == b.time_s && a.id < b.id);
}
}  // namespace

MarkerModel::MarkerModel(QObject* parent) : QAbstractListModel(parent) {}

void MarkerModel::sortAndReset() {
  // A reset, not row moves: a marker list holds tens of entries, and a reset keeps the
  // model's contract trivially right whatever changed.
  beginResetModel();
  std::stable_sort(markers_.begin(), markers_.end(), earlier);
  endResetModel();
  emit markersChanged();
}

int MarkerModel::add(double time_s, const QString& name) {
  const int id = next_id_++;
  const QString trimmed = name.trimmed();
  markers_.push_back({id, trimmed.isEmpty() ? tr("Marker %1").arg(id) : trimmed, time_s});
  sortAndReset();
  return id;
}

bool MarkerModel::rename(int id, const QString& name) {
  const QString trimmed = name.trimmed();
  const int row = rowOf(id);
  if (row < 0 || trimmed.isEmpty()) return false;
  if (markers_[static_cast<std::size_t>(row)].name == trimmed) return true;
  markers_[static_cast<std::size_t>(row)].name = trimmed;
  emit dataChanged(index(row), index(row));
  emit markersChanged();
  return true;
}

bool MarkerModel::moveTo(int id, double time_s) {
  const int row = rowOf(id);
  if (row < 0) return false;
  markers_[static_cast<std::size_t>(row)].time_s = time_s;
  sortAndReset();
  return true;
}

bool MarkerModel::remove(int id) {
  const int row = rowOf(id);
  if (row < 0) return false;
  beginRemoveRows(QModelIndex(), row, row);
  markers_.erase(markers_.begin() + row);
  endRemoveRows();
  emit markersChanged();
  return true;
}

void MarkerModel::clear() {
  if (markers_.empty()) return;
  beginResetModel();
  markers_.clear();
  endResetModel();
  emit markersChanged();
}

void MarkerModel::setMarkers(std::vector<Marker> markers) {
  markers_ = std::move(markers);
  int largest = 0;
  for (Marker& m : markers_) {
    m.name = m.name.trimmed();
    if (m.name.isEmpty()) m.name = tr("Marker %1").arg(m.id);
    largest = std::max(largest, m.id);
  }
  next_id_ = largest + 1;
  sortAndReset();
}

std::optional<Marker> MarkerModel::find(int id) const {
  const int row = rowOf(id);
  if (row < 0) return std::nullopt;
  return markers_[static_cast<std::size_t>(row)];
}

int MarkerModel::rowOf(int id) const {
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    if (markers_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::optional<Marker> MarkerModel::nextAfter(double t_s) const {
  for (const Marker& m : markers_) {
    if (m.time_s > t_s) return m;
  }
  return std::nullopt;
}

std::optional<Marker> MarkerModel::previousBefore(double t_s) const {
  for (auto it = markers_.rbegin(); it != markers_.rend(); ++it) {
    if (it->time_s < t_s) return *it;
  }
  return std::nullopt;
}

int MarkerModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(markers_.size());
}

QVariant MarkerModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Marker& m = markers_[static_cast<std::size_t>(index.row())];
  switch (role) {
    case Qt::DisplayRole:
      return tr("%1 s — %2").arg(QLocale().toString(m.time_s, 'f', 3), m.name);
    case Qt::EditRole:
      return m.name;
    case Qt::ToolTipRole:
      return tr("Double-click to rename; Go to centres the plots on it");
    case kTimeRole:
      return m.time_s;
    case kIdRole:
      return m.id;
    default:
      return {};
  }
}

bool MarkerModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || role != Qt::EditRole || index.row() >= rowCount()) return false;
  return rename(markers_[static_cast<std::size_t>(index.row())].id, value.toString());
}

Qt::ItemFlags MarkerModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable;
}

}  // namespace geste::app
