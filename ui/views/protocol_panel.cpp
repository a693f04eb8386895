#include "ui/views/protocol_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "ui/controllers/protocol_controller.h"
#include "ui/models/option_words.h"
#include "ui/views/progress_strip.h"
#include "ui/views/wheel_guard.h"

namespace geste::app {

namespace {

constexpr double kNoStartMarker = -1.0;  // the start-signal box's "none"

QLabel* wrappedLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

QDoubleSpinBox* spinBox(double low, double high, int decimals, double step, const QString& suffix,
                        QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

ProtocolPanel::ProtocolPanel(ProtocolController* controller, QWidget* parent)
    : QWidget(parent),
      controller_(controller),
      protocol_(new QComboBox(this)),
      form_(new QFormLayout),
      mass_(spinBox(0.0, 1000.0, 1, 2.5, tr(" kg"), this)),
      axis_(new QComboBox(this)),
      min_hold_(spinBox(0.0, 60.0, 2, 0.5, tr(" s"), this)),
      max_jerk_(spinBox(0.1, 10000.0, 1, 1.0, tr(" m/s³"), this)),
      start_marker_(spinBox(kNoStartMarker, 1e6, 3, 0.1, tr(" s"), this)),
      bow_(new QPushButton(this)),
      bow_calibration_(new QPushButton(this)),
      run_(new QPushButton(tr("&Run"), this)),
      progress_(new ProgressStrip({tr("Stop this protocol run; the table shown stays"), 0, 120},
                                  this)),
      error_(wrappedLabel(this)),
      table_(new QTableWidget(this)),
      summary_(wrappedLabel(this)),
      athlete_(new QLineEdit(this)),
      language_(new QComboBox(this)),
      export_(new QPushButton(tr("Export &table…"), this)),
      report_(new QPushButton(tr("Re&port…"), this)) {
  protocol_->setObjectName(QStringLiteral("protocolBox"));
  protocol_->addItem(tr("Weight training (guided bar)"),
                     static_cast<int>(protocols::Protocol::kLifting));
  protocol_->addItem(tr("Archery"), static_cast<int>(protocols::Protocol::kArchery));
  protocol_->addItem(tr("Holds (gymnastics)"), static_cast<int>(protocols::Protocol::kHolds));
  protocol_->addItem(tr("Cyclic sport"), static_cast<int>(protocols::Protocol::kCyclic));
  mass_->setSpecialValueText(tr("none (no force or power)"));
  mass_->setToolTip(tr("The load moved: bar and plates. Force and power need it."));
  axis_->addItem(tr("Earth vertical"), -1);
  axis_->addItem(tr("Sensor x"), 0);
  axis_->addItem(tr("Sensor y"), 1);
  axis_->addItem(tr("Sensor z"), 2);
  axis_->setToolTip(tr("The direction of the bar's guide: the vertical, or the sensor axis "
                       "that lies along it"));
  min_hold_->setToolTip(tr("A hold counts when it lasts at least this long"));
  max_jerk_->setToolTip(tr("A draw is smooth when the jerk RMS of its last second stays "
                           "below this (lower is smoother)"));
  bow_calibration_->setToolTip(tr("The bow medallion's own calibration; without one, the "
                                  "processing's calibration is used for both"));
  start_marker_->setSpecialValueText(tr("none"));
  start_marker_->setToolTip(tr("The time of the start signal, in session time: adds the "
                               "reaction time"));
  bow_->setToolTip(tr("A second medallion on the bow: aligned on the release shock, it adds "
                      "the hand − bow differential"));

  form_->addRow(tr("Protocol"), protocol_);
  form_->addRow(tr("Load mass"), mass_);
  form_->addRow(tr("Guide"), axis_);
  form_->addRow(tr("Minimum hold"), min_hold_);
  form_->addRow(tr("Smooth draw up to"), max_jerk_);
  form_->addRow(tr("Bow sensor"), bow_);
  form_->addRow(tr("Bow calibration"), bow_calibration_);
  form_->addRow(tr("Start signal"), start_marker_);

  run_->setObjectName(QStringLiteral("runProtocol"));
  run_->setToolTip(tr("Analyse the opened session with this protocol"));
  progress_->setText(tr("Analysing…"));
  progress_->follow(controller_->job());
  error_->setObjectName(QStringLiteral("protocolError"));
  error_->setStyleSheet(QStringLiteral("color: #b00020;"));
  error_->hide();

  table_->setObjectName(QStringLiteral("protocolTable"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->setToolTip(tr("Click a row: the plots zoom there and cursors A and B mark it"));
  table_->setMinimumHeight(160);

  athlete_->setPlaceholderText(tr("Athlete (printed on the report)"));
  language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
  language_->addItem(QStringLiteral("Français"), QStringLiteral("fr"));
  language_->setCurrentIndex(QLocale().language() == QLocale::French ? 1 : 0);
  language_->setToolTip(tr("The report's language (whatever the workbench's)"));
  export_->setToolTip(tr("Write the table as CSV: every column, as geste protocol -o writes it"));
  report_->setToolTip(tr("Write the coach's one-page report: PDF or HTML"));

  auto* run_row = new QHBoxLayout;
  run_row->addWidget(run_);
  run_row->addWidget(progress_, 1);
  auto* report_row = new QHBoxLayout;
  report_row->addWidget(athlete_, 1);
  report_row->addWidget(language_);
  auto* out_row = new QHBoxLayout;
  out_row->addWidget(export_);
  out_row->addWidget(report_);
  out_row->addStretch(1);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form_);
  layout->addLayout(run_row);
  layout->addWidget(error_);
  layout->addWidget(table_, 1);
  layout->addWidget(summary_);
  layout->addLayout(report_row);
  layout->addLayout(out_row);

  // The panel sits in a dock that may scroll: the wheel changes nothing unfocused.
  (new WheelGuard(this))->guardChildrenOf(this);

  connect(protocol_, &QComboBox::currentIndexChanged, this, [this] { applyOptions(); });
  connect(axis_, &QComboBox::currentIndexChanged, this, [this] { applyOptions(); });
  for (QDoubleSpinBox* box : {mass_, min_hold_, max_jerk_, start_marker_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] { applyOptions(); });
  }
  connect(bow_, &QPushButton::clicked, this, &ProtocolPanel::chooseBow);
  connect(bow_calibration_, &QPushButton::clicked, this, &ProtocolPanel::chooseBowCalibration);
  connect(run_, &QPushButton::clicked, controller_, [this] {
    if (!controller_->run()) {
      error_->setText(controller_->blocker());
      error_->show();
    }
  });
  connect(progress_, &ProgressStrip::cancelRequested, controller_, &ProtocolController::cancel);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    const QList<QTableWidgetItem*> selected = table_->selectedItems();
    if (!selected.isEmpty()) controller_->showRow(selected.front()->row());
  });
  connect(export_, &QPushButton::clicked, this, &ProtocolPanel::exportTable);
  connect(report_, &QPushButton::clicked, this, &ProtocolPanel::writeReport);
  connect(controller_, &ProtocolController::optionsChanged, this, &ProtocolPanel::showOptions);
  connect(controller_, &ProtocolController::outcomeChanged, this, &ProtocolPanel::showOutcome);
  connect(controller_, &ProtocolController::reportWritten, this, [this](const QString& path) {
    emit message(tr("Report written to %1").arg(path));
  });
  connect(controller_, &ProtocolController::failed, this, [this](const Error& e) {
    error_->setText(WorkbenchWords::render(e));
    error_->show();
  });
  refresh();
}

void ProtocolPanel::refresh() {
  showOptions();
  showOutcome();
}

void ProtocolPanel::showOptions() {
  showing_ = true;
  const protocols::ProtocolRunOptions& o = controller_->options();
  protocol_->setCurrentIndex(protocol_->findData(static_cast<int>(o.protocol)));
  mass_->setValue(o.lifting.mass_kg.value_or(0.0));
  axis_->setCurrentIndex(axis_->findData(o.lifting.guide_sensor_axis.value_or(-1)));
  min_hold_->setValue(o.holds.min_hold_s);
  max_jerk_->setValue(o.archery.max_smooth_jerk_rms_mps3);
  start_marker_->setValue(o.cyclic.start_marker_s.value_or(kNoStartMarker));
  const QString bow = QFileInfo(controller_->bowPath()).fileName();
  bow_->setText(bow.isEmpty() ? tr("None: choose a session…") : bow);
  const QString bow_calibration = QFileInfo(controller_->bowCalibrationPath()).fileName();
  bow_calibration_->setText(bow_calibration.isEmpty() ? tr("The processing's: choose a file…")
                                                      : bow_calibration);
  const bool lifting = o.protocol == protocols::Protocol::kLifting;
  const bool archery = o.protocol == protocols::Protocol::kArchery;
  form_->setRowVisible(mass_, lifting);
  form_->setRowVisible(axis_, lifting);
  form_->setRowVisible(min_hold_, o.protocol == protocols::Protocol::kHolds);
  form_->setRowVisible(max_jerk_, archery);
  form_->setRowVisible(bow_, archery);
  form_->setRowVisible(bow_calibration_, archery && !controller_->bowPath().isEmpty());
  form_->setRowVisible(start_marker_, o.protocol == protocols::Protocol::kCyclic);
  showing_ = false;
}

void ProtocolPanel::applyOptions() {
  if (showing_) return;
  protocols::ProtocolRunOptions o = controller_->options();
  o.protocol = static_cast<protocols::Protocol>(protocol_->currentData().toInt());
  o.lifting.mass_kg = mass_->value() > 0.0 ? std::optional<double>(mass_->value()) : std::nullopt;
  const int axis = axis_->currentData().toInt();
  o.lifting.guide_sensor_axis = axis >= 0 ? std::optional<int>(axis) : std::nullopt;
  o.holds.min_hold_s = min_hold_->value();
  o.archery.max_smooth_jerk_rms_mps3 = max_jerk_->value();
  o.cyclic.start_marker_s = start_marker_->value() > kNoStartMarker
                                ? std::optional<double>(start_marker_->value())
                                : std::nullopt;
  controller_->setOptions(o);
}

void ProtocolPanel::showOutcome() {
  const auto& outcome = controller_->outcome();
  const bool has = outcome != nullptr;
  export_->setEnabled(has);
  report_->setEnabled(has);
  if (const auto& error = controller_->lastError()) {
    error_->setText(WorkbenchWords::render(*error));
    error_->show();
  } else {
    error_->clear();
    error_->hide();
  }
  const QSignalBlocker block(table_);
  table_->clear();
  table_->setRowCount(0);
  table_->setColumnCount(0);
  summary_->clear();
  if (!has) {
    summary_->setText(controller_->blocker().isEmpty()
                          ? tr("Choose the protocol and Run: one row per rep, shot, hold or "
                               "cycle.")
                          : controller_->blocker());
    return;
  }
  const protocols::ProtocolTable& t = outcome->table;
  table_->setColumnCount(static_cast<int>(t.columns.size()));
  table_->setRowCount(static_cast<int>(t.rows.size()));
  QStringList headers;
  for (const protocols::TableColumn& c : t.columns) headers << protocolHeaderText(c);
  table_->setHorizontalHeaderLabels(headers);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      auto* item = new QTableWidgetItem(protocolCellText(t.columns[c], t.rows[r][c]));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(static_cast<int>(r), static_cast<int>(c), item);
    }
  }
  table_->resizeColumnsToContents();
  const QLocale locale;
  QStringList lines;
  for (const protocols::SummaryValue& s : outcome->summary) {
    if (!std::isfinite(s.value)) continue;
    QString value = locale.toString(s.value, 'g', 4);
    if (!s.unit.empty()) value += QLatin1Char(' ') + QString::fromStdString(s.unit);
    lines << QStringLiteral("%1: %2").arg(QString::fromStdString(s.key), value);
  }
  QString text = lines.join(QStringLiteral(" · "));
  for (const std::string& w : outcome->warnings) {
    text += QStringLiteral("\n⚠ ") + WorkbenchWords::render(w);
  }
  summary_->setText(text);
}

void ProtocolPanel::chooseBow() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("The bow's session"), QFileInfo(controller_->bowPath()).path(),
      tr("Sessions (*.txt *.lvm *.csv);;All files (*)"));
  // Cancel clears it: the pair is optional and a button is the only way to drop it.
  controller_->setBowPath(path);
}

void ProtocolPanel::chooseBowCalibration() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("The bow medallion's calibration"), QFileInfo(controller_->bowPath()).path(),
      tr("Calibrations (*.json);;All files (*)"));
  // Cancel goes back to the processing's calibration.
  controller_->setBowCalibrationPath(path);
}

void ProtocolPanel::exportTable() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the table"), QString(),
                                                    tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  if (Status s = controller_->exportCsv(path); !s) {
    error_->setText(WorkbenchWords::render(s.error()));
    error_->show();
    return;
  }
  emit message(tr("Table written to %1").arg(path));
}

void ProtocolPanel::writeReport() {
  const QString path = QFileDialog::getSaveFileName(this, tr("The coach's report"), QString(),
                                                    tr("PDF (*.pdf);;HTML (*.html)"));
  if (path.isEmpty()) return;
  controller_->writeReport(path, athlete_->text(), language_->currentData().toString());
}

}  // namespace geste::app
