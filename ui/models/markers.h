#pragma once
// Named event markers ("Release", "Rep 3 start"): a time and a name each, kept in time
// order, shown as labelled vertical lines on every chart and listed in the right panel.
// A list model so the panel's view edits names in place (EditRole = the name).
//
// Markers have a stable id (never reused within a model), so a selection, an undo or a
// project file refers to a marker whatever its row after others were added before it.

#include <QAbstractListModel>
#include <QString>
#include <optional>
#include <vector>

namespace geste::app {

struct Marker {
  int id = 0;
  QString name;
  double time_s = 0.0;
  friend bool operator==(const Marker&, const Marker&) = default;
};

class MarkerModel : public QAbstractListModel {
  Q_OBJECT

 public:
  enum Role { kTimeRole = Qt::UserRole + 1, kIdRole };

  explicit MarkerModel(QObject* parent = nullptr);

  // Adds a marker; an empty name becomes "Marker N" (N = its id). Returns its id.
  int add(double time_s, const QString& name = QString());
  // False when there is no such marker or the name is empty (names are never blank).
  bool rename(int id, const QString& name);
  bool moveTo(int id, double time_s);
  bool remove(int id);
  void clear();
  // Replaces every marker (a project file being opened); ids are kept, the next new id is
  // past the largest.
  void setMarkers(std::vector<Marker> markers);

  const std::vector<Marker>& markers() const { return markers_; }  // in time order
  std::optional<Marker> find(int id) const;
  int rowOf(int id) const;  // -1 when absent
  // The first marker after / the last one before `t_s` (for "next / previous marker").
  std::optional<Marker> nextAfter(double t_s) const;
  std::optional<Marker> previousBefore(double t_s) const;

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

 signals:
  // Any change: added, renamed, moved, removed, replaced (the charts repaint their lines).
  void markersChanged();

 private:
  void sortAndReset();

  std::vector<Marker> markers_;
  int next_id_ = 1;
};

}  // namespace geste::app
