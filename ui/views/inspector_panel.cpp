#include "ui/views/inspector_panel.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListView>
#include <QPushButton>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/controllers/tools_controller.h"
#include "ui/models/time_window.h"
#include "ui/views/cursor_style.h"
#include "ui/views/medallion_view.h"

namespace geste::app {

namespace {

QTableWidget* makeTable(const QStringList& headers, const QString& object_name) {
  auto* table = new QTableWidget(0, static_cast<int>(headers.size()));
  table->setObjectName(object_name);
  table->setHorizontalHeaderLabels(headers);
  table->verticalHeader()->setVisible(false);
  // The curve's name as wide as it needs, the numbers sharing the rest equally.
  // The numbers as wide as the widest (never cut); the curve's name takes what is left.
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table->horizontalHeader()->setMinimumSectionSize(36);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionMode(QAbstractItemView::NoSelection);
  table->setFocusPolicy(Qt::NoFocus);
  table->setWordWrap(false);
  table->setTextElideMode(Qt::ElideRight);  // a long name, never a number (those fit)
  // A point smaller than the panel's text: five columns of numbers in the panel's width.
  QFont small = table->font();
  small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1.0));
  table->setFont(small);
  table->horizontalHeader()->setFont(small);
  table->verticalHeader()->setDefaultSectionSize(QFontMetrics(small).height() + 4);
  table->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  table->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  table->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Expanding);
  return table;
}

// "ax (V)", coloured like its curve; the tooltip names its chart too.
QTableWidgetItem* curveItem(const CurveRef& curve) {
  const QString name = curve.unit.isEmpty()
                           ? curve.label
                           : InspectorPanel::tr("%1 (%2)").arg(curve.label, curve.unit);
  auto* item = new QTableWidgetItem(name);
  item->setForeground(curve.colour);
  item->setToolTip(curve.group.isEmpty() ? name
                                         : InspectorPanel::tr("%1 — %2").arg(name, curve.group));
  return item;
}

// Lays out the table's rows: a header row with the chart's title wherever the chart changes,
// then one row per curve. Returns the table row of each curve.
std::vector<int> layOutRows(QTableWidget* table, const std::vector<const CurveRef*>& curves) {
  std::vector<int> rows;
  rows.reserve(curves.size());
  int count = 0;
  const QString* last_group = nullptr;
  for (const CurveRef* curve : curves) {
    if (last_group == nullptr || *last_group != curve->group) ++count;
    last_group = &curve->group;
    rows.push_back(count++);
  }
  table->clearSpans();
  table->setRowCount(count);
  QFont bold = table->font();
  bold.setBold(true);
  last_group = nullptr;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (last_group != nullptr && *last_group == curves[i]->group) continue;
    last_group = &curves[i]->group;
    const int header = rows[i] - 1;
    auto* item = new QTableWidgetItem(curves[i]->group);
    item->setFont(bold);
    item->setToolTip(curves[i]->group);
    table->setItem(header, 0, item);
    for (int c = 1; c < table->columnCount(); ++c) table->setItem(header, c, nullptr);
    table->setSpan(header, 0, 1, table->columnCount());
  }
  return rows;
}

// Four significant digits fit five columns in the panel's width; the tooltip has ten.
constexpr int kTableDigits = 4;
constexpr int kTooltipDigits = 10;
// A table shows at least this many rows before it scrolls; taller as the dock grows.
constexpr int kMinTableRows = 6;

QTableWidgetItem* numberItem(std::optional<double> value) {
  auto* item =
      new QTableWidgetItem(value ? formatReading(*value, kTableDigits) : QObject::tr("—"));
  if (value) item->setToolTip(formatReading(*value, kTooltipDigits));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

// At least kMinTableRows rows tall (fewer when it has fewer), at most all its rows: the layout
// gives it what the dock has in between; past that it scrolls.
void fitHeight(QTableWidget* table) {
  int frame = table->horizontalHeader()->height() + 2 * table->frameWidth();
  if (table->horizontalScrollBar()->isVisible()) frame += table->horizontalScrollBar()->height();
  int least = frame;
  int all = frame;
  for (int r = 0; r < table->rowCount(); ++r) {
    if (r < kMinTableRows) least += table->rowHeight(r);
    all += table->rowHeight(r);
  }
  table->setMinimumHeight(least);
  table->setMaximumHeight(all);
}

QString colouredTag(const QColor& colour, const QString& text) {
  return QStringLiteral("<b style=\"color:%1\">%2</b>").arg(colour.name(), text.toHtmlEscaped());
}

}  // namespace

InspectorPanel::InspectorPanel(ToolsController* tools, QWidget* parent)
    : QWidget(parent), tools_(tools) {
  setObjectName(QStringLiteral("inspectorPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(buildCursorSection(), 3);
  layout->addWidget(buildRangeSection(), 3);
  layout->addWidget(buildMedallionSection());
  layout->addWidget(buildMarkerSection(), 1);
  layout->addStretch(1);

  CursorModel* cursors = tools_->cursors();
  connect(cursors, &CursorModel::cursorsChanged, this, &InspectorPanel::refreshCursors);
  connect(cursors, &CursorModel::rangeChanged, this, &InspectorPanel::refreshRange);
  connect(cursors, &CursorModel::cursorsChanged, this, &InspectorPanel::refreshRange);
  connect(cursors, &CursorModel::focusChanged, this, &InspectorPanel::refreshMedallion);
  connect(tools_, &ToolsController::curvesChanged, this, &InspectorPanel::refreshCursors);
  connect(tools_, &ToolsController::curvesChanged, this, &InspectorPanel::refreshRange);
  connect(tools_, &ToolsController::attitudeSourceChanged, this,
          &InspectorPanel::refreshMedallion);
  refreshCursors();
  refreshRange();
  refreshMedallion();
}

QWidget* InspectorPanel::buildCursorSection() {
  auto* box = new QGroupBox(tr("Cursors A / B"));
  auto* layout = new QVBoxLayout(box);
  cursor_summary_ = new QLabel;
  cursor_summary_->setObjectName(QStringLiteral("cursorSummary"));
  cursor_summary_->setWordWrap(true);
  cursor_summary_->setTextFormat(Qt::RichText);
  layout->addWidget(cursor_summary_);
  cursor_table_ = makeTable({tr("Curve"), tr("A"), tr("B"), tr("B − A")},
                            QStringLiteral("cursorTable"));
  layout->addWidget(cursor_table_);
  auto* buttons = new QHBoxLayout;
  auto* place_a = new QPushButton(tr("Place A"));
  place_a->setToolTip(tr("Put cursor A in the middle of the view (or click a chart; key A)"));
  auto* place_b = new QPushButton(tr("Place B"));
  place_b->setToolTip(tr("Put cursor B in the middle of the view (or Ctrl+click a chart; key B)"));
  auto* clear = new QPushButton(tr("Clear"));
  clear->setToolTip(tr("Remove both cursors and the selected range"));
  connect(place_a, &QPushButton::clicked, tools_, [this] { tools_->placeCursorA(); });
  connect(place_b, &QPushButton::clicked, tools_, [this] { tools_->placeCursorB(); });
  connect(clear, &QPushButton::clicked, tools_, &ToolsController::clearCursors);
  buttons->addWidget(place_a);
  buttons->addWidget(place_b);
  buttons->addWidget(clear);
  layout->addLayout(buttons);
  return box;
}

QWidget* InspectorPanel::buildRangeSection() {
  auto* box = new QGroupBox(tr("Range statistics"));
  auto* layout = new QVBoxLayout(box);
  range_summary_ = new QLabel;
  range_summary_->setObjectName(QStringLiteral("rangeSummary"));
  range_summary_->setWordWrap(true);
  layout->addWidget(range_summary_);
  range_table_ = makeTable({tr("Curve"), tr("Mean"), tr("σ"), tr("Min"), tr("Max"), tr("RMS")},
                           QStringLiteral("rangeTable"));
  range_table_->horizontalHeaderItem(kRangeStd)->setToolTip(
      tr("Standard deviation of the samples (divisor n, as numpy's std)"));
  layout->addWidget(range_table_);
  auto* buttons = new QHBoxLayout;
  range_from_cursors_ = new QPushButton(tr("Select A–B"));
  range_from_cursors_->setToolTip(tr("Select the range between cursors A and B"));
  auto* clear = new QPushButton(tr("Clear range"));
  connect(range_from_cursors_, &QPushButton::clicked, tools_,
          &ToolsController::selectRangeBetweenCursors);
  connect(clear, &QPushButton::clicked, tools_,
          [this] { tools_->cursors()->setRange(std::nullopt); });
  buttons->addWidget(range_from_cursors_);
  buttons->addWidget(clear);
  layout->addLayout(buttons);
  return box;
}

QWidget* InspectorPanel::buildMedallionSection() {
  auto* box = new QGroupBox(tr("Medallion"));
  auto* layout = new QVBoxLayout(box);
  medallion_ = new MedallionView;
  layout->addWidget(medallion_);
  medallion_caption_ = new QLabel;
  medallion_caption_->setObjectName(QStringLiteral("medallionCaption"));
  medallion_caption_->setWordWrap(true);
  medallion_caption_->setAlignment(Qt::AlignCenter);
  layout->addWidget(medallion_caption_);
  return box;
}

QWidget* InspectorPanel::buildMarkerSection() {
  auto* box = new QGroupBox(tr("Markers"));
  auto* layout = new QVBoxLayout(box);
  marker_list_ = new QListView;
  marker_list_->setObjectName(QStringLiteral("markerList"));
  marker_list_->setModel(tools_->markers());
  marker_list_->setEditTriggers(QAbstractItemView::DoubleClicked |
                                QAbstractItemView::EditKeyPressed);
  marker_list_->setMinimumHeight(60);
  layout->addWidget(marker_list_, 1);
  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add"));
  add->setToolTip(tr("Add a marker at cursor A, or in the middle of the view (key M)"));
  rename_marker_ = new QPushButton(tr("Rename"));
  delete_marker_ = new QPushButton(tr("Delete"));
  goto_marker_ = new QPushButton(tr("Go to"));
  goto_marker_->setToolTip(tr("Centre the plots on the marker and put cursor A on it"));
  connect(add, &QPushButton::clicked, tools_,
          [this] { tools_->addMarker(tools_->cursors()->cursorAS()); });
  connect(rename_marker_, &QPushButton::clicked, this, &InspectorPanel::renameSelectedMarker);
  connect(delete_marker_, &QPushButton::clicked, this, &InspectorPanel::deleteSelectedMarker);
  connect(goto_marker_, &QPushButton::clicked, this, &InspectorPanel::goToSelectedMarker);
  connect(marker_list_, &QListView::activated, this, &InspectorPanel::goToSelectedMarker);
  connect(marker_list_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &InspectorPanel::updateMarkerButtons);
  connect(tools_->markers(), &MarkerModel::modelReset, this, &InspectorPanel::updateMarkerButtons);
  connect(tools_->markers(), &MarkerModel::rowsRemoved, this, &InspectorPanel::updateMarkerButtons);
  for (QPushButton* b : {add, rename_marker_, delete_marker_, goto_marker_}) buttons->addWidget(b);
  layout->addLayout(buttons);
  updateMarkerButtons();
  return box;
}

int InspectorPanel::selectedMarkerId() const {
  const QModelIndex current = marker_list_->selectionModel()->currentIndex();
  if (!current.isValid() || !marker_list_->selectionModel()->isSelected(current)) return 0;
  return current.data(MarkerModel::kIdRole).toInt();
}

void InspectorPanel::updateMarkerButtons() {
  const bool selected = selectedMarkerId() != 0;
  for (QPushButton* b : {rename_marker_, delete_marker_, goto_marker_}) b->setEnabled(selected);
}

void InspectorPanel::renameSelectedMarker() {
  const QModelIndex current = marker_list_->selectionModel()->currentIndex();
  if (current.isValid()) marker_list_->edit(current);
}

void InspectorPanel::deleteSelectedMarker() {
  if (const int id = selectedMarkerId()) tools_->markers()->remove(id);
}

void InspectorPanel::goToSelectedMarker() {
  if (const int id = selectedMarkerId()) tools_->goToMarker(id);
}

void InspectorPanel::refreshCursors() {
  const CursorModel* c = tools_->cursors();
  const auto a = c->cursorAS();
  const auto b = c->cursorBS();
  if (!a && !b) {
    cursor_summary_->setText(
        tr("Click a chart to place cursor A, Ctrl+click for B; drag a cursor to move it."));
  } else {
    QStringList parts;
    if (a) parts << tr("%1 %2 s").arg(colouredTag(kCursorAColour, tr("A")), formatTimeS(*a));
    if (b) parts << tr("%1 %2 s").arg(colouredTag(kCursorBColour, tr("B")), formatTimeS(*b));
    if (const auto dt = c->deltaS()) {
      parts << (std::abs(*dt) > 0.0
                    ? tr("Δt %1 s (%2 Hz)")
                          .arg(formatTimeS(*dt), formatReading(1.0 / std::abs(*dt)))
                    : tr("Δt %1 s").arg(formatTimeS(*dt)));
    }
    cursor_summary_->setText(parts.join(QStringLiteral(" · ")));
  }
  const auto rows = tools_->cursorReadouts();
  std::vector<const CurveRef*> curves;
  for (const auto& row : rows) curves.push_back(&row.curve);
  cursor_rows_ = layOutRows(cursor_table_, curves);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const int r = cursor_rows_[i];
    cursor_table_->setItem(r, kCursorCurve, curveItem(row.curve));
    cursor_table_->setItem(r, kCursorA, numberItem(row.at_a));
    cursor_table_->setItem(r, kCursorB, numberItem(row.at_b));
    cursor_table_->setItem(r, kCursorDelta, numberItem(row.delta()));
  }
  fitHeight(cursor_table_);
  range_from_cursors_->setEnabled(a && b && *a != *b);
}

void InspectorPanel::refreshRange() {
  const auto range = tools_->cursors()->range();
  const auto rows = tools_->rangeStats();
  if (!range) {
    range_summary_->setText(tr("Shift+drag on a chart, or place A and B and press Select A–B."));
  } else {
    const std::size_t count = rows.empty() ? 0 : rows.front().stats.count;
    range_summary_->setText(tr("%1 s to %2 s · %3 s · %n samples", "", static_cast<int>(count))
                                .arg(formatTimeS(range->begin_s), formatTimeS(range->end_s),
                                     formatTimeS(range->spanS())));
  }
  std::vector<const CurveRef*> curves;
  for (const auto& row : rows) curves.push_back(&row.curve);
  range_rows_ = layOutRows(range_table_, curves);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const int r = range_rows_[i];
    const bool any = row.stats.count > 0;
    const auto v = [any](double x) { return any ? std::optional<double>(x) : std::nullopt; };
    range_table_->setItem(r, kRangeCurve, curveItem(row.curve));
    range_table_->setItem(r, kRangeMean, numberItem(v(row.stats.mean)));
    range_table_->setItem(r, kRangeStd, numberItem(v(row.stats.std)));
    range_table_->setItem(r, kRangeMin, numberItem(v(row.stats.min)));
    range_table_->setItem(r, kRangeMax, numberItem(v(row.stats.max)));
    range_table_->setItem(r, kRangeRms, numberItem(v(row.stats.rms)));
  }
  range_table_->setVisible(!rows.empty());
  fitHeight(range_table_);
}

int InspectorPanel::cursorTableRow(std::size_t curve) const {
  return curve < cursor_rows_.size() ? cursor_rows_[curve] : -1;
}

int InspectorPanel::rangeTableRow(std::size_t curve) const {
  return curve < range_rows_.size() ? range_rows_[curve] : -1;
}

void InspectorPanel::refreshMedallion() {
  const auto t = tools_->cursors()->focusS();
  const auto attitude = t ? tools_->attitudeAt(*t) : std::nullopt;
  medallion_->setAttitude(attitude);
  if (!tools_->hasAttitudeSource()) {
    medallion_caption_->setText(tr("No attitude: the medallion turns once the session has a "
                                   "result (a calibration, and no failure above the plots)."));
  } else if (!t) {
    medallion_caption_->setText(tr("Place cursor A to see the attitude at that time."));
  } else if (!attitude) {
    medallion_caption_->setText(tr("No attitude at %1 s.").arg(formatTimeS(*t)));
  } else {
    medallion_caption_->setText(tr("Attitude at %1 s").arg(formatTimeS(*t)));
  }
}

}  // namespace geste::app
