#include "ui/dialogs/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>
#include <algorithm>

namespace geste::app {

QString suffixFor(ExportFormat format) {
  return format == ExportFormat::kMat ? QStringLiteral("mat") : QStringLiteral("csv");
}

ExportDialog::ExportDialog(const ExportCurves& curves, std::optional<TimeRange> range,
                           bool can_describe, QWidget* parent)
    : QDialog(parent),
      standard_(curves.standardColumns()),
      range_(range),
      curves_(new QListWidget(this)),
      whole_(new QRadioButton(tr("&Whole session"), this)),
      range_button_(new QRadioButton(this)),
      format_(new QComboBox(this)),
      metadata_(new QCheckBox(
          tr("&Describe the run first (calibration, filter, site, software version)"), this)),
      path_(new QLineEdit(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
  setObjectName(QStringLiteral("exportDialog"));
  setWindowTitle(tr("Export data"));

  for (const ExportCurve& c : curves.curves()) {
    const QString unit = c.unit.empty() ? QString() : QString::fromStdString(c.unit);
    const QString label =
        unit.isEmpty() || c.source == ExportCurve::Source::kRaw
            ? tr("%1 — %2").arg(curveDescription(c), QString::fromStdString(c.column))
            : tr("%1 [%2] — %3")
                  .arg(curveDescription(c), unit, QString::fromStdString(c.column));
    auto* item = new QListWidgetItem(label, curves_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(c.standard ? Qt::Checked : Qt::Unchecked);
    item->setData(Qt::UserRole, QString::fromStdString(c.column));
    columns_.push_back(c.column);
  }
  auto* standard = new QPushButton(tr("&Default columns"), this);
  standard->setToolTip(tr("The columns geste attitude or geste dynamic writes"));
  auto* all = new QPushButton(tr("&All"), this);
  auto* none = new QPushButton(tr("&None"), this);
  connect(standard, &QPushButton::clicked, this, [this] { selectColumns(standard_); });
  connect(all, &QPushButton::clicked, this, [this] { selectColumns(columns_); });
  connect(none, &QPushButton::clicked, this, [this] { selectColumns({}); });
  connect(curves_, &QListWidget::itemChanged, this, [this] { updateOk(); });

  auto* curve_box = new QGroupBox(tr("Curves"), this);
  auto* curve_layout = new QVBoxLayout(curve_box);
  curve_layout->addWidget(curves_);
  auto* curve_buttons = new QHBoxLayout;
  curve_buttons->addWidget(standard);
  curve_buttons->addWidget(all);
  curve_buttons->addWidget(none);
  curve_buttons->addStretch();
  curve_layout->addLayout(curve_buttons);

  const QLocale locale;
  range_button_->setText(
      range ? tr("Selected &range: %1 s to %2 s")
                  .arg(locale.toString(range->begin_s, 'f', 3),
                       locale.toString(range->end_s, 'f', 3))
            : tr("Selected &range (select one on the plots first)"));
  range_button_->setEnabled(range.has_value());
  (range ? range_button_ : whole_)->setChecked(true);
  auto* span_box = new QGroupBox(tr("Time span"), this);
  auto* span_layout = new QVBoxLayout(span_box);
  span_layout->addWidget(whole_);
  span_layout->addWidget(range_button_);

  format_->addItem(tr("CSV, comma and decimal point (as geste writes it)"),
                   static_cast<int>(ExportFormat::kCsvStandard));
  format_->addItem(tr("CSV for Excel in French: semicolon and decimal comma"),
                   static_cast<int>(ExportFormat::kCsvFrenchExcel));
  format_->addItem(tr("MATLAB / Octave (.mat)"), static_cast<int>(ExportFormat::kMat));
  connect(format_, &QComboBox::currentIndexChanged, this, [this] { onFormatChanged(); });
  metadata_->setEnabled(can_describe);
  if (!can_describe) metadata_->setToolTip(tr("Nothing has been processed yet"));

  auto* browse = new QPushButton(tr("&Browse…"), this);
  connect(browse, &QPushButton::clicked, this, [this] { this->browse(); });
  connect(path_, &QLineEdit::textChanged, this, [this] { updateOk(); });
  auto* path_row = new QHBoxLayout;
  path_row->addWidget(path_);
  path_row->addWidget(browse);

  auto* form = new QFormLayout;
  form->addRow(tr("&Format:"), format_);
  form->addRow(QString(), metadata_);
  auto* path_label = new QLabel(tr("&File:"), this);
  path_label->setBuddy(path_);  // a row of a layout gets no buddy from addRow
  form->addRow(path_label, path_row);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(curve_box, 1);
  layout->addWidget(span_box);
  layout->addLayout(form);
  layout->addWidget(buttons_);
  buttons_->button(QDialogButtonBox::Ok)->setText(tr("&Export"));
  connect(buttons_, &QDialogButtonBox::accepted, this, [this] { emitRequest(); });
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  resize(620, 640);
  updateOk();
}

ExportFormat ExportDialog::format() const {
  return static_cast<ExportFormat>(format_->currentData().toInt());
}

bool ExportDialog::withMetadata() const { return metadata_->isEnabled() && metadata_->isChecked(); }

CsvExportRequest ExportDialog::request() const {
  CsvExportRequest r;
  r.path = QFileInfo(path_->text().trimmed()).absoluteFilePath().toStdString();
  if (path_->text().trimmed().isEmpty()) r.path.clear();
  for (int i = 0; i < curves_->count(); ++i) {
    if (curves_->item(i)->checkState() == Qt::Checked) r.columns.push_back(columns_[i]);
  }
  if (range_button_->isChecked() && range_) r.range = range_;
  r.dialect = format() == ExportFormat::kCsvFrenchExcel ? io::frenchExcelCsvDialect()
                                                        : io::standardCsvDialect();
  return r;
}

void ExportDialog::setPath(const QString& path) { path_->setText(path); }

void ExportDialog::selectColumns(const std::vector<std::string>& columns) {
  for (int i = 0; i < curves_->count(); ++i) {
    const bool on = std::find(columns.begin(), columns.end(), columns_[i]) != columns.end();
    curves_->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
}

void ExportDialog::browse() {
  auto* dialog = new QFileDialog(this, tr("Export to"), path_->text());
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setDefaultSuffix(suffixFor(format()));
  dialog->setNameFilter(format() == ExportFormat::kMat ? tr("MATLAB files (*.mat)")
                                                       : tr("CSV files (*.csv)"));
  connect(dialog, &QFileDialog::fileSelected, this, &ExportDialog::setPath);
  dialog->open();
}

void ExportDialog::onFormatChanged() {
  // Keep the file name, change its suffix to the format's.
  const QString text = path_->text().trimmed();
  if (text.isEmpty()) return;
  const QFileInfo info(text);
  const QString suffix = suffixFor(format());
  if (info.suffix().compare(suffix, Qt::CaseInsensitive) == 0) return;
  setPath(info.path() + QLatin1Char('/') + info.completeBaseName() + QLatin1Char('.') + suffix);
}

void ExportDialog::updateOk() {
  std::string why;
  const bool ok = request().isValid(&why);
  QPushButton* button = buttons_->button(QDialogButtonBox::Ok);
  button->setEnabled(ok);
  button->setToolTip(ok ? QString() : QString::fromStdString(why));
}

void ExportDialog::emitRequest() {
  if (!request().isValid(nullptr)) return;
  emit exportRequested(request(), withMetadata(), format());
  accept();
}

}  // namespace geste::app
