#include "ui/dialogs/import_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/models/import_settings.h"
#include "ui/models/option_words.h"

namespace geste::app {

namespace {

const char* const kCanonicalRoles[] = {"time", "ax", "ay", "az", "gx", "gy", "gz",
                                       "hx", "hy", "hz", "vcc", "-"};

QString formatName(const std::string& format) {
  if (format == "ni-text") return ImportDialog::tr("NI text");
  if (format == "lvm") return ImportDialog::tr("LabVIEW .lvm");
  if (format == "csv") return ImportDialog::tr("CSV");
  return QString::fromStdString(format);
}

QString delimiterText(char c) {
  switch (c) {
    case '\t':
      return ImportDialog::tr("tab");
    case ';':
      return ImportDialog::tr("semicolon ;");
    case ',':
      return ImportDialog::tr("comma ,");
    case ' ':
      return ImportDialog::tr("spaces");
    default:
      return QString(QChar::fromLatin1(c));
  }
}

QString timeText(const io::SessionPreview& p) {
  const auto column = [&p] {
    const std::size_t c = *p.time_column;
    const QString header = QString::fromStdString(p.columns[c].header);
    return header.isEmpty() ? ImportDialog::tr("column %1").arg(c + 1)
                            : ImportDialog::tr("column %1, “%2”").arg(c + 1).arg(header);
  };
  switch (p.time_source) {
    case io::TimeSource::kNamedColumn:
      return ImportDialog::tr("%1 (named so)").arg(column());
    case io::TimeSource::kDateTimes:
      return ImportDialog::tr("%1 (date-times)").arg(column());
    case io::TimeSource::kUniformFirst:
      return ImportDialog::tr("%1 (rises by a constant step)").arg(column());
    case io::TimeSource::kLvmX:
      return ImportDialog::tr("%1 (LabVIEW X values)").arg(column());
    case io::TimeSource::kLvmHeader:
      return ImportDialog::tr("from the header (X0 and Delta_X)");
    case io::TimeSource::kNone:
      break;
  }
  return ImportDialog::tr("none");
}

}  // namespace

ImportDialog::ImportDialog(const QString& path, const QString& note, QWidget* parent)
    : QDialog(parent), path_(path) {
  setObjectName(QStringLiteral("importDialog"));
  setWindowTitle(tr("Import %1").arg(QFileInfo(path).fileName()));
  auto* layout = new QVBoxLayout(this);
  if (!note.isEmpty()) {
    auto* why = new QLabel(note);
    why->setObjectName(QStringLiteral("importNote"));
    why->setWordWrap(true);
    QFont bold = why->font();
    bold.setBold(true);
    why->setFont(bold);
    layout->addWidget(why);
  }
  form_ = new QFormLayout;
  layout->addLayout(form_);
  problem_ = new QLabel;
  problem_->setObjectName(QStringLiteral("importProblem"));
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color: #b00020"));
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel |
                                  QDialogButtonBox::Reset);
  buttons_->button(QDialogButtonBox::Reset)->setText(tr("Detected mapping"));
  buttons_->button(QDialogButtonBox::Reset)->setToolTip(
      tr("Give every column the role the reader detected"));
  connect(buttons_, &QDialogButtonBox::accepted, this, &ImportDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &ImportDialog::reject);
  connect(buttons_->button(QDialogButtonBox::Reset), &QPushButton::clicked, this,
          &ImportDialog::resetToDetected);

  Result<io::SessionPreview> preview = io::previewSession(path_.toStdString());
  if (!preview) {
    problem_->setText(tr("This file cannot be read: %1")
                          .arg(WorkbenchWords::render(preview.error())));
    layout->addWidget(problem_);
    layout->addWidget(buttons_);
    buttons_->button(QDialogButtonBox::Open)->setEnabled(false);
    buttons_->button(QDialogButtonBox::Reset)->setEnabled(false);
    return;
  }
  preview_ = std::move(preview).value();
  buildSummary(form_);
  buildTable();
  layout->addWidget(table_, 1);
  layout->addWidget(problem_);
  layout->addWidget(buttons_);

  if (const auto remembered = ImportSettings().recall(path_, preview_->columns.size())) {
    setRoles(remembered->roles);
    if (remembered->rate_hz) rate_->setValue(*remembered->rate_hz);
    used_remembered_ = true;
  }
  validate();
  resize(820, 520);
}

void ImportDialog::buildSummary(QFormLayout* form) {
  const io::SessionPreview& p = *preview_;
  const auto add = [&](const QString& field, const QString& label, const QString& text) {
    auto* value = new QLabel(text);
    value->setObjectName(QStringLiteral("detected_") + field);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value->setWordWrap(true);
    form->addRow(label, value);
  };
  add(QStringLiteral("format"), tr("Format:"), formatName(std::string(toString(p.format))));
  add(QStringLiteral("encoding"), tr("Encoding:"),
      p.bom ? tr("%1 (with a byte-order mark)").arg(QString::fromStdString(p.encoding))
            : QString::fromStdString(p.encoding));
  add(QStringLiteral("delimiter"), tr("Delimiter:"), delimiterText(p.delimiter));
  add(QStringLiteral("decimal"), tr("Decimal separator:"),
      p.decimal == ',' ? tr("comma ,") : tr("point ."));
  add(QStringLiteral("header"), tr("Header:"),
      p.names_line > 0
          ? tr("%n line(s) of metadata, names on line %1, data from line %2", "",
               static_cast<int>(p.metadata.size()))
                .arg(p.names_line)
                .arg(p.first_data_line)
          : tr("no names row, data from line %1").arg(p.first_data_line));
  add(QStringLiteral("time"), tr("Time column:"), timeText(p));
  QString rate_text;
  if (p.rate_hz) {
    rate_text = tr("%1 Hz").arg(QLocale().toString(*p.rate_hz, 'g', 6));
  } else if (p.needs_rate) {
    rate_text = tr("unknown: give it below");
  } else {
    rate_text = tr("irregular (the file's own times are used)");
  }
  add(QStringLiteral("rate"), tr("Rate:"), rate_text);
  QStringList warnings;
  for (const std::string& w : p.naming_warnings) warnings << WorkbenchWords::render(w);
  if (!warnings.isEmpty()) {
    add(QStringLiteral("warnings"), tr("Names:"), warnings.join(QLatin1Char('\n')));
  }

  rate_ = new QDoubleSpinBox;
  rate_->setObjectName(QStringLiteral("importRate"));
  rate_->setDecimals(3);
  rate_->setRange(0.0, 1e6);
  rate_->setSuffix(tr(" Hz"));
  rate_->setSpecialValueText(tr("not given"));
  rate_->setValue(p.header_rate_hz.value_or(0.0));
  rate_->setToolTip(tr("The sample rate of a file without a time column (the CLI's --rate)"));
  rate_note_ = new QLabel;
  rate_note_->setWordWrap(true);
  auto* rate_row = new QWidget;
  auto* rate_layout = new QHBoxLayout(rate_row);
  rate_layout->setContentsMargins(0, 0, 0, 0);
  rate_layout->addWidget(rate_);
  rate_layout->addWidget(rate_note_, 1);
  form->addRow(tr("Sample rate:"), rate_row);
  connect(rate_, &QDoubleSpinBox::valueChanged, this, &ImportDialog::validate);
}

void ImportDialog::buildTable() {
  const io::SessionPreview& p = *preview_;
  const int columns = static_cast<int>(p.columns.size());
  table_ = new QTableWidget(static_cast<int>(p.rows.size()) + 1, columns);
  table_->setObjectName(QStringLiteral("importTable"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  QStringList headers;
  for (int c = 0; c < columns; ++c) {
    const QString h = QString::fromStdString(p.columns[static_cast<std::size_t>(c)].header);
    headers << (h.isEmpty() ? tr("Column %1").arg(c + 1) : h);
  }
  table_->setHorizontalHeaderLabels(headers);
  QStringList row_labels{tr("Role")};
  for (const io::PreviewRow& row : p.rows) row_labels << tr("line %1").arg(row.line);
  table_->setVerticalHeaderLabels(row_labels);

  for (int c = 0; c < columns; ++c) {
    const io::PreviewColumn& column = p.columns[static_cast<std::size_t>(c)];
    auto* box = new QComboBox;
    box->setEditable(true);  // any channel name, as --columns allows
    box->setObjectName(QStringLiteral("role_%1").arg(c));
    for (const char* role : kCanonicalRoles) box->addItem(QString::fromLatin1(role));
    const QString detected = QString::fromStdString(column.role);
    if (box->findText(detected) < 0) box->insertItem(0, detected);
    box->setCurrentText(detected);
    box->setToolTip(column.recognised ? tr("Recognised from the column's name")
                                      : tr("Not recognised by name: check it"));
    connect(box, &QComboBox::currentTextChanged, this, &ImportDialog::validate);
    table_->setCellWidget(0, c, box);
    role_boxes_.push_back(box);
    for (std::size_t r = 0; r < p.rows.size(); ++r) {
      const io::PreviewRow& row = p.rows[r];
      const std::size_t k = static_cast<std::size_t>(c);
      const double v = k < row.values.size() ? row.values[k] : std::nan("");
      const QString raw = k < row.cells.size() ? QString::fromStdString(row.cells[k]) : QString();
      // As parsed: the number the reader will see, in the user's locale; the file's text in
      // the tooltip, so a wrong decimal separator shows at once.
      auto* item = new QTableWidgetItem(std::isnan(v) ? QString() : QLocale().toString(v, 'g', 10));
      item->setToolTip(tr("In the file: %1").arg(raw));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(static_cast<int>(r) + 1, c, item);
    }
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setMinimumSectionSize(70);
}

std::vector<std::string> ImportDialog::roles() const {
  std::vector<std::string> out;
  for (const QComboBox* box : role_boxes_) {
    out.push_back(box->currentText().trimmed().toStdString());
  }
  return out;
}

void ImportDialog::setRoles(const std::vector<std::string>& roles) {
  for (std::size_t c = 0; c < role_boxes_.size() && c < roles.size(); ++c) {
    role_boxes_[c]->setCurrentText(QString::fromStdString(roles[c]));
  }
  validate();
}

void ImportDialog::resetToDetected() {
  if (!preview_) return;
  std::vector<std::string> detected;
  for (const io::PreviewColumn& c : preview_->columns) detected.push_back(c.role);
  setRoles(detected);
  rate_->setValue(preview_->header_rate_hz.value_or(0.0));
}

QComboBox* ImportDialog::roleBox(int column) const {
  return column >= 0 && column < static_cast<int>(role_boxes_.size())
             ? role_boxes_[static_cast<std::size_t>(column)]
             : nullptr;
}

QPushButton* ImportDialog::openButton() const { return buttons_->button(QDialogButtonBox::Open); }

QString ImportDialog::detectedText(const QString& field) const {
  const auto* label = findChild<QLabel*>(QStringLiteral("detected_") + field);
  return label != nullptr ? label->text() : QString();
}

bool ImportDialog::rateNeeded() const {
  if (!preview_) return false;
  for (const std::string& role : roles()) {
    if (role == "time") return false;
  }
  return !preview_->header_rate_hz.has_value();
}

std::optional<io::ReadOptions> ImportDialog::readOptions(QString* why) const {
  const auto fail = [why](const QString& reason) -> std::optional<io::ReadOptions> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  if (!preview_) return fail(tr("The file cannot be read."));
  const std::vector<std::string> chosen = roles();
  const Result<ColumnSpec> spec = io::columnSpecFromRoles(chosen);
  if (!spec) return fail(WorkbenchWords::message(spec.error()));
  io::ReadOptions options;
  std::vector<std::string> detected;
  for (const io::PreviewColumn& c : preview_->columns) detected.push_back(c.role);
  // The detected roles are what the reader does anyway: passed or not, the same session. Only
  // a correction becomes --columns, so a project file records a mapping only when there is one.
  if (chosen != detected) options.columns = *spec;
  if (rate_->value() > 0.0 && !(preview_->header_rate_hz &&
                                rate_->value() == *preview_->header_rate_hz)) {
    bool has_time = false;
    for (const std::string& role : chosen) has_time = has_time || role == "time";
    if (!has_time) options.rate_hz = rate_->value();
  }
  if (rateNeeded() && !options.rate_hz) {
    return fail(tr("No column is the time and the file gives no rate: give the sample rate."));
  }
  return options;
}

void ImportDialog::validate() {
  if (!preview_) return;
  const bool need = rateNeeded();
  // A rate means something only without a time column (the reader uses the file's times).
  rate_->setEnabled(std::none_of(role_boxes_.begin(), role_boxes_.end(), [](const QComboBox* b) {
    return b->currentText().trimmed() == QStringLiteral("time");
  }));
  rate_note_->setText(need ? tr("needed: no column is the time") : QString());
  QString why;
  const bool ok = readOptions(&why).has_value();
  problem_->setText(ok ? QString() : why);
  problem_->setVisible(!ok);
  openButton()->setEnabled(ok);
}

void ImportDialog::accept() {
  const auto options = readOptions();
  if (!options) return;
  ImportChoice choice;
  choice.roles = roles();
  if (options->rate_hz) choice.rate_hz = options->rate_hz;
  ImportSettings().remember(path_, choice);
  QDialog::accept();
}

}  // namespace geste::app
