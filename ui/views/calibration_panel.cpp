#include "ui/views/calibration_panel.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeView>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/controllers/calibration_controller.h"
#include "ui/views/progress_strip.h"
#include "ui/models/calibration_library.h"
#include "ui/models/processing_state.h"
#include "ui/models/option_words.h"

namespace geste::app {

namespace {

QLabel* wrappedLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

void setMuted(QLabel* label) {
  QPalette muted = label->palette();
  muted.setColor(QPalette::WindowText, muted.color(QPalette::Disabled, QPalette::WindowText));
  label->setPalette(muted);
}

QString verdictColour(calib::Verdict verdict) {
  switch (verdict) {
    case calib::Verdict::kGood:
      return QStringLiteral("#1b7a2f");
    case calib::Verdict::kUsable:
      return QStringLiteral("#a15c00");
    case calib::Verdict::kRefuse:
      return QStringLiteral("#b00020");
  }
  return QString();
}

QString sourceWord(CalibrationSource::Kind kind) {
  switch (kind) {
    case CalibrationSource::Kind::kNone:
      return QString();
    case CalibrationSource::Kind::kFile:
      return CalibrationPanel::tr("file");
    case CalibrationSource::Kind::kComputed:
      return CalibrationPanel::tr("computed here");
    case CalibrationSource::Kind::kLibrary:
      return CalibrationPanel::tr("library");
    case CalibrationSource::Kind::kSample:
      return CalibrationPanel::tr("sample");
  }
  return QString();
}
}  // namespace

QString calibrationSummary(const CalibrationController& controller) {
  const ProcessingState& state = *controller.state();
  const CalibrationSource& source = state.calibrationSource();
  if (!state.calibration() || source.kind == CalibrationSource::Kind::kNone) {
    // A digital IMU's readings are physical: a calibration file is optional there.
    if (!state.options().profile.ratiometric) {
      return CalibrationPanel::tr("None needed: the readings are in physical units");
    }
    return CalibrationPanel::tr("None: load, compute or choose one");
  }
  QString name = QFileInfo(source.path).fileName();
  if (name.isEmpty()) {
    name = CalibrationPanel::tr("from %1 (not saved)").arg(QFileInfo(source.session_path).fileName());
  }
  QStringList parts{name};
  const QString method = calibrationMethodName(*state.calibration());
  if (!method.isEmpty()) parts << method;
  const QString verdict = calibrationVerdict(*state.calibration());
  if (!verdict.isEmpty()) parts << verdictText(verdict);
  return CalibrationPanel::tr("%1 (%2)").arg(parts.join(QStringLiteral(" · ")),
                                             sourceWord(source.kind));
}

CalibrationPanel::CalibrationPanel(CalibrationController* controller, QWidget* parent)
    : QWidget(parent),
      controller_(controller),
      library_(controller->library()),
      current_(wrappedLabel(this)),
      note_(wrappedLabel(this)),
      error_(wrappedLabel(this)),
      load_(new QPushButton(tr("Load file…"), this)),
      method_(new QComboBox(this)),
      compute_(new QPushButton(tr("Compute…"), this)),
      progress_(new ProgressStrip({tr("Stop computing this calibration"), 0, 160}, this)),
      verdict_(wrappedLabel(this)),
      report_(wrappedLabel(this)),
      use_anyway_(new QPushButton(tr("Use anyway"), this)),
      save_(new QPushButton(tr("Save to library"), this)),
      save_as_(new QPushButton(tr("Save as…"), this)),
      library_view_(new QTreeView(this)),
      folder_(wrappedLabel(this)),
      folder_button_(new QPushButton(tr("Folder…"), this)),
      use_selected_(new QPushButton(tr("Use selected"), this)) {
  current_->setObjectName(QStringLiteral("calibrationCurrent"));
  error_->setObjectName(QStringLiteral("calibrationError"));
  error_->setStyleSheet(QStringLiteral("color: #b00020;"));
  error_->hide();
  setMuted(note_);
  note_->hide();
  load_->setToolTip(tr("Use a calibration file (geste-calibration JSON, as geste calibrate "
                       "writes)"));
  method_->addItem(tr("Ellipsoid (Eq. 6–7)"), static_cast<int>(calib::Method::kEllipsoid));
  method_->addItem(tr("Extremum (Eq. 4–5)"), static_cast<int>(calib::Method::kExtremum));
  method_->addItem(tr("Full 3×3 model"), static_cast<int>(calib::Method::kFull));
  method_->setToolTip(tr("How the calibration session is fitted: the ellipsoid suits a hand "
                         "tumble; the extremum method needs each axis held up and down; the "
                         "full model adds cross-axis terms"));
  compute_->setToolTip(tr("Compute a calibration from a calibration session (the sensor turned "
                          "slowly through every direction)"));
  progress_->follow(controller_->job());
  QFont bold = verdict_->font();
  bold.setBold(true);
  verdict_->setFont(bold);
  verdict_->setObjectName(QStringLiteral("calibrationVerdict"));
  verdict_->hide();
  report_->hide();
  use_anyway_->setToolTip(tr("Use this refused calibration all the same: its angles will be "
                             "wrong by as much as its residual says"));
  save_->setToolTip(tr("Write this calibration into the calibration library"));
  for (QWidget* w : {static_cast<QWidget*>(use_anyway_), static_cast<QWidget*>(save_),
                     static_cast<QWidget*>(save_as_)}) {
    w->hide();
  }
  library_view_->setModel(library_);
  library_view_->setRootIsDecorated(false);
  library_view_->setUniformRowHeights(true);
  library_view_->setAllColumnsShowFocus(true);
  library_view_->setSelectionMode(QAbstractItemView::SingleSelection);
  library_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  library_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  library_view_->setMinimumHeight(70);
  library_view_->setMaximumHeight(130);
  library_view_->header()->setStretchLastSection(true);
  library_view_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  library_view_->header()->setMinimumSectionSize(40);
  library_view_->setToolTip(tr("Double-click a calibration to use it"));
  setMuted(folder_);
  use_selected_->setEnabled(false);

  auto* load_row = new QHBoxLayout;
  load_row->addWidget(load_);
  load_row->addStretch(1);
  auto* compute_row = new QHBoxLayout;
  compute_row->addWidget(method_, 1);
  compute_row->addWidget(compute_);
  auto* save_row = new QHBoxLayout;
  save_row->addWidget(use_anyway_);
  save_row->addWidget(save_);
  save_row->addWidget(save_as_);
  save_row->addStretch(1);
  auto* library_row = new QHBoxLayout;
  library_row->addWidget(folder_button_);
  library_row->addWidget(use_selected_);
  library_row->addStretch(1);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->addWidget(current_);
  layout->addWidget(note_);
  layout->addWidget(error_);
  layout->addLayout(load_row);
  layout->addWidget(new QLabel(tr("From a calibration session:"), this));
  layout->addLayout(compute_row);
  layout->addWidget(progress_);
  layout->addWidget(verdict_);
  layout->addWidget(report_);
  layout->addLayout(save_row);
  auto* library_title = new QLabel(tr("Library:"), this);
  layout->addWidget(library_title);
  layout->addWidget(library_view_);
  library_empty_ = wrappedLabel(this);
  library_empty_->setText(tr("No calibration in this folder yet: save a computed one here, or "
                             "choose another folder."));
  setMuted(library_empty_);
  layout->addWidget(library_empty_);
  layout->addWidget(folder_);
  layout->addLayout(library_row);

  connect(load_, &QPushButton::clicked, this, &CalibrationPanel::showLoadDialog);
  connect(compute_, &QPushButton::clicked, this, &CalibrationPanel::showComputeDialog);
  connect(progress_, &ProgressStrip::cancelRequested, controller_,
          &CalibrationController::cancelCompute);
  connect(use_anyway_, &QPushButton::clicked, controller_, &CalibrationController::useComputed);
  connect(save_, &QPushButton::clicked, this, &CalibrationPanel::saveToLibrary);
  connect(save_as_, &QPushButton::clicked, this, &CalibrationPanel::showSaveAsDialog);
  connect(folder_button_, &QPushButton::clicked, this, &CalibrationPanel::showFolderDialog);
  connect(use_selected_, &QPushButton::clicked, this, &CalibrationPanel::useSelected);
  connect(library_view_, &QTreeView::doubleClicked, this, &CalibrationPanel::useSelected);
  if (library_ != nullptr) {
    connect(library_view_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] { use_selected_->setEnabled(library_view_->currentIndex().isValid()); });
    connect(library_, &CalibrationLibrary::modelReset, this, [this] {
      use_selected_->setEnabled(false);
      showLibraryRows();
    });
    connect(library_, &CalibrationLibrary::folderChanged, this, &CalibrationPanel::showFolder);
  } else {  // a controller without a library (tests, embedding): no library rows to show
    for (QWidget* w : {static_cast<QWidget*>(library_title), static_cast<QWidget*>(library_view_),
                       static_cast<QWidget*>(folder_), static_cast<QWidget*>(folder_button_),
                       static_cast<QWidget*>(use_selected_), static_cast<QWidget*>(save_),
                       static_cast<QWidget*>(library_empty_)}) {
      w->hide();
    }
  }

  ProcessingState* state = controller_->state();
  connect(state, &ProcessingState::calibrationChanged, this, &CalibrationPanel::showCurrent);
  // The profile decides whether "none" is a problem (an IMU session switches it).
  connect(state, &ProcessingState::optionsChanged, this, [this] {
    current_->setText(tr("In use: %1").arg(summary()));
    emit summaryChanged(summary());
  });
  connect(controller_, &CalibrationController::noteChanged, note_, [this](const QString& note) {
    note_->setText(note);
    note_->setVisible(!note.isEmpty());
  });
  connect(controller_, &CalibrationController::loadFailed, this, &CalibrationPanel::showError);
  connect(controller_, &CalibrationController::computeStarted, this,
          &CalibrationPanel::computeStarted);
  connect(controller_, &CalibrationController::computeFinished, this,
          [this](const auto& computed) { showComputed(*computed); });
  connect(controller_, &CalibrationController::computeFailed, this, [this](const Error& e) {
    computeEnded();
    showError(e);
  });
  connect(controller_, &CalibrationController::computeCancelled, this,
          &CalibrationPanel::computeEnded);
  connect(controller_, &CalibrationController::saved, this,
          [this] { showComputed(*controller_->computed()); });
  connect(controller_, &CalibrationController::computedDismissed, this, [this] {
    for (QWidget* w : {static_cast<QWidget*>(verdict_), static_cast<QWidget*>(report_),
                       static_cast<QWidget*>(use_anyway_), static_cast<QWidget*>(save_),
                       static_cast<QWidget*>(save_as_)}) {
      w->hide();
    }
  });

  showCurrent();
  showFolder();
}

QString CalibrationPanel::summary() const { return calibrationSummary(*controller_); }

QPushButton* CalibrationPanel::cancelButton() const { return progress_->cancelButton(); }

void CalibrationPanel::showCurrent() {
  current_->setText(tr("In use: %1").arg(summary()));
  clearError();
  if (controller_->computed()) showComputed(*controller_->computed());
  emit summaryChanged(summary());
}

void CalibrationPanel::showError(const Error& error) {
  error_->setText(tr("%1\nCorrect the file, or load, compute or choose another calibration.")
                      .arg(WorkbenchWords::render(error)));
  error_->show();
}

void CalibrationPanel::clearError() {
  error_->clear();
  error_->hide();
}

void CalibrationPanel::computeStarted() {
  clearError();
  compute_->setEnabled(false);
  verdict_->setText(tr("Computing…"));
  verdict_->setStyleSheet(QString());
  verdict_->show();
  report_->hide();
  for (QWidget* w : {static_cast<QWidget*>(use_anyway_), static_cast<QWidget*>(save_),
                     static_cast<QWidget*>(save_as_)}) {
    w->hide();
  }
}

void CalibrationPanel::computeEnded() {
  compute_->setEnabled(true);
  if (!controller_->computed()) {
    verdict_->hide();
  } else {
    showComputed(*controller_->computed());
  }
}

void CalibrationPanel::showComputed(const ComputedCalibration& computed) {
  compute_->setEnabled(true);
  const calib::CalibrationReport& report = computed.report;
  const QString session = QFileInfo(computed.session_path).fileName();
  verdict_->setText(tr("%1: %2").arg(session, verdictWord(report.verdict)));
  verdict_->setStyleSheet(QStringLiteral("color: %1;").arg(verdictColour(report.verdict)));
  verdict_->show();
  report_->setText(reportText(report, controller_->state()->options().profile.field_polarity));
  report_->show();
  const CalibrationSource& source = controller_->state()->calibrationSource();
  const bool in_use = source.kind == CalibrationSource::Kind::kComputed &&
                      source.session_path == computed.session_path;
  use_anyway_->setVisible(report.verdict == calib::Verdict::kRefuse && !in_use);
  save_->setVisible(computed.saved_path.isEmpty() && library_ != nullptr);
  save_as_->setVisible(computed.saved_path.isEmpty());
}

void CalibrationPanel::saveToLibrary() {
  auto saved = controller_->saveComputedToLibrary();
  if (!saved) showError(saved.error());
}

void CalibrationPanel::useSelected() {
  const QModelIndex index = library_view_->currentIndex();
  if (!index.isValid()) return;
  (void)controller_->useLibraryEntry(index.row());  // an error shows through loadFailed
}

void CalibrationPanel::showLibraryRows() {
  if (library_ == nullptr) return;
  const bool empty = library_->rowCount() == 0;
  library_view_->setVisible(!empty);
  use_selected_->setVisible(!empty);
  library_empty_->setVisible(empty);
}

void CalibrationPanel::showFolder() {
  if (library_ == nullptr) return;
  showLibraryRows();
  folder_->setText(tr("Folder: %1").arg(QDir::toNativeSeparators(library_->folder())));
  folder_->setToolTip(library_->folder());
}

void CalibrationPanel::showLoadDialog() {
  auto* dialog = new QFileDialog(window(), tr("Load a calibration"), QString(),
                                 tr("Calibration files (*.json);;All files (*)"));
  dialog->setObjectName(QStringLiteral("loadCalibrationDialog"));
  dialog->setFileMode(QFileDialog::ExistingFile);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::fileSelected, controller_,
          [this](const QString& path) { (void)controller_->loadFile(path); });
  dialog->open();
}

void CalibrationPanel::showComputeDialog() {
  auto* dialog = new QFileDialog(window(), tr("Compute a calibration from a session"), QString(),
                                 tr("Sessions (*.txt *.lvm *.csv);;All files (*)"));
  dialog->setObjectName(QStringLiteral("computeCalibrationDialog"));
  dialog->setFileMode(QFileDialog::ExistingFile);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::fileSelected, controller_, [this](const QString& path) {
    controller_->compute(path, static_cast<calib::Method>(method_->currentData().toInt()));
  });
  dialog->open();
}

void CalibrationPanel::showFolderDialog() {
  if (library_ == nullptr) return;
  auto* dialog = new QFileDialog(window(), tr("Calibration library folder"), library_->folder());
  dialog->setObjectName(QStringLiteral("calibrationFolderDialog"));
  dialog->setFileMode(QFileDialog::Directory);
  dialog->setOption(QFileDialog::ShowDirsOnly);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::fileSelected, library_, &CalibrationLibrary::setFolder);
  dialog->open();
}

void CalibrationPanel::showSaveAsDialog() {
  auto* dialog = new QFileDialog(window(), tr("Save the calibration"),
                                 library_ != nullptr ? library_->folder() : QString(),
                                 tr("Calibration files (*.json)"));
  dialog->setObjectName(QStringLiteral("saveCalibrationDialog"));
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setDefaultSuffix(QStringLiteral("json"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& path) {
    auto saved = controller_->saveComputedAs(path);
    if (!saved) showError(saved.error());
  });
  dialog->open();
}

}  // namespace geste::app
