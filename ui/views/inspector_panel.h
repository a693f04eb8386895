#pragma once
// The right panel (docs/workbench.md, "The main window"): Cursor A / B (their times, Δt,
// each visible curve's value at A and B and the difference), Range stats (mean, σ, min, max, RMS of every visible curve over the
// selected range), the 3-D medallion at the focus time, and the event markers (add at the
// cursor, rename in place, delete, go to). It shows what the ToolsController answers and
// sends the buttons back to it; it computes nothing.
//
// The tables list the curves under a header row per chart (its title), so "x (m/s²)" under
// "Calibrated acceleration (sensor frame)" says which x it is; the numbers' columns are as wide
// as their widest number (never cut), the names take the rest; the tables grow with the dock.

#include <QWidget>
#include <cstddef>
#include <vector>

class QLabel;
class QListView;
class QPushButton;
class QTableWidget;

namespace geste::app {

class MedallionView;
class ToolsController;

class InspectorPanel : public QWidget {
  Q_OBJECT

 public:
  explicit InspectorPanel(ToolsController* tools, QWidget* parent = nullptr);

  QTableWidget* cursorTable() const { return cursor_table_; }
  QTableWidget* rangeTable() const { return range_table_; }
  QLabel* cursorSummary() const { return cursor_summary_; }
  QLabel* rangeSummary() const { return range_summary_; }
  QListView* markerList() const { return marker_list_; }
  MedallionView* medallion() const { return medallion_; }
  // The id of the marker selected in the list (0: none).
  int selectedMarkerId() const;

  // The table row of the i-th curve of ToolsController::cursorReadouts() / rangeStats() (the
  // header rows of the charts come between); -1 when there is none.
  int cursorTableRow(std::size_t curve) const;
  int rangeTableRow(std::size_t curve) const;

  // Columns of the tables (tests read cells by these).
  enum CursorColumn { kCursorCurve, kCursorA, kCursorB, kCursorDelta, kCursorColumns };
  enum RangeColumn { kRangeCurve, kRangeMean, kRangeStd, kRangeMin, kRangeMax, kRangeRms,
                     kRangeColumns };

  void refreshCursors();
  void refreshRange();
  void refreshMedallion();

 private:
  QWidget* buildCursorSection();
  QWidget* buildRangeSection();
  QWidget* buildMedallionSection();
  QWidget* buildMarkerSection();
  void renameSelectedMarker();
  void deleteSelectedMarker();
  void goToSelectedMarker();
  void updateMarkerButtons();

  ToolsController* tools_;
  QLabel* cursor_summary_ = nullptr;
  QTableWidget* cursor_table_ = nullptr;
  QLabel* range_summary_ = nullptr;
  QTableWidget* range_table_ = nullptr;
  std::vector<int> cursor_rows_;  // table row of each curve
  std::vector<int> range_rows_;
  QPushButton* range_from_cursors_ = nullptr;
  MedallionView* medallion_ = nullptr;
  QLabel* medallion_caption_ = nullptr;
  QListView* marker_list_ = nullptr;
  QPushButton* rename_marker_ = nullptr;
  QPushButton* delete_marker_ = nullptr;
  QPushButton* goto_marker_ = nullptr;
};

}  // namespace geste::app
