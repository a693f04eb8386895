#include "ui/views/processing_panel.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QHeaderView>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/controllers/evaluation_controller.h"
#include "ui/controllers/processing_controller.h"
#include "ui/models/processing_state.h"
#include "ui/views/processing_panel_site.h"
#include "ui/models/option_words.h"

namespace geste::app {

namespace {

QDoubleSpinBox* spinBox(double min, double max, int decimals, double step, const QString& suffix,
                        QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);  // one run per edit, not one per keystroke
  return box;
}

constexpr pipeline::Mode kModes[] = {pipeline::Mode::kStatic, pipeline::Mode::kDynamic,
                                     pipeline::Mode::kFusion};
constexpr fusion::FilterKind kFilters[] = {fusion::FilterKind::kVqf,
                                           fusion::FilterKind::kVqfOffline,
                                           fusion::FilterKind::kMadgwick,
                                           fusion::FilterKind::kMahony};
constexpr pipeline::GyroCalibrationMode kGyroCalibrations[] = {
    pipeline::GyroCalibrationMode::kNone, pipeline::GyroCalibrationMode::kBias,
    pipeline::GyroCalibrationMode::kFull};
// The gyro unit choices: "" is the file's own (rad/s when it says none), as without --gyr-unit.
const char* const kGyroUnits[] = {"", "rad/s", "deg/s"};

template <class T, std::size_t N>
int indexOf(const T (&values)[N], T value) {
  for (std::size_t i = 0; i < N; ++i) {
    if (values[i] == value) return static_cast<int>(i);
  }
  return 0;
}

QGroupBox* group(const QString& title, QLayout* layout, QWidget* parent) {
  auto* box = new QGroupBox(title, parent);
  box->setLayout(layout);
  box->setFlat(true);
  return box;
}
}  // namespace

ProcessingPanel::ProcessingPanel(ProcessingState* state, ProcessingController* controller,
                                 EvaluationController* evaluations, QWidget* parent)
    : QWidget(parent),
      state_(state),
      controller_(controller),
      evaluations_(evaluations),
      mode_(new QComboBox(this)),
      profile_(new QComboBox(this)),
      method_(new QComboBox(this)),
      axis_(new QComboBox(this)),
      interval_auto_(new QRadioButton(tr("Automatic (first still period)"), this)),
      interval_until_(new QRadioButton(tr("From the start until"), this)),
      until_s_(spinBox(0.0, 1e6, 2, 0.5, tr(" s"), this)),
      site_(new SiteEditor(state, this)),
      lowpass_(spinBox(0.0, 1000.0, 2, 0.5, tr(" Hz"), this)),
      prefilter_(spinBox(0.0, 1000.0, 2, 0.5, tr(" Hz"), this)),
      order_(new QSpinBox(this)),
      zero_phase_(new QCheckBox(tr("Zero phase (forward and backward)"), this)),
      mass_(spinBox(0.0, 10000.0, 2, 0.5, tr(" kg"), this)),
      message_(new QLabel(this)),
      dynamic_rows_(new QWidget(this)),
      method_row_(new QWidget(this)),
      fusion_rows_(new QWidget(this)),
      fusion_filter_(new QComboBox(this)),
      use_magnetometer_(new QCheckBox(tr("Magnetometer heading (9D)"), this)),
      gyro_calibration_(new QComboBox(this)),
      gyro_unit_(new QComboBox(this)),
      kinematics_(new QCheckBox(tr("Velocity and position"), this)),
      error_group_(nullptr),
      error_table_(new QTableWidget(4, 2, this)),
      error_note_(new QLabel(this)) {
  fillModes();
  mode_->setToolTip(tr("Static: the attitude of every sample, when only gravity acts. Dynamic: "
                       "the sensor turns about one of its axes only, and the motion's "
                       "acceleration, velocity and position are computed. 9-axis fusion "
                       "(sessions with a gyroscope): free 3-D motion, the gyroscope integrated "
                       "and corrected by the accelerometer and the magnetometer."));
  profile_->addItem(tr("Medallion voltages"));
  profile_->addItem(tr("Physical units (IMU)"));
  profile_->setToolTip(tr("Medallion voltages: ratiometric readings turned into physical ones by "
                          "a calibration. Physical units: a digital IMU's readings (m/s², rad/s "
                          "or deg/s, µT), used as they are (the CLI's --profile generic)"));
  fusion_filter_->addItem(tr("VQF"));
  fusion_filter_->addItem(tr("VQF offline (forward and backward)"));
  fusion_filter_->addItem(tr("Madgwick"));
  fusion_filter_->addItem(tr("Mahony"));
  fusion_filter_->setToolTip(tr("The orientation filter, with its published default parameters. "
                                "VQF offline runs VQF forward and backward over the recording: "
                                "no lag, recordings only."));
  use_magnetometer_->setToolTip(tr("On: the heading follows magnetic north (9D). Off: gyroscope "
                                   "and accelerometer only (6D), roll and pitch absolute, the "
                                   "yaw relative to the start"));
  gyro_calibration_->addItem(tr("None"));
  gyro_calibration_->addItem(tr("Bias at rest"));
  gyro_calibration_->addItem(tr("Bias, scale, misalignment"));
  gyro_calibration_->setToolTip(tr("Gyroscope calibration from this recording's still periods "
                                   "before the filter: none (the rates as read; VQF and Mahony "
                                   "estimate the bias anyway), the bias at rest, or the bias, "
                                   "scale and misalignment from six poses or more"));
  gyro_unit_->addItem(tr("From the file"));
  gyro_unit_->addItem(tr("rad/s"));
  gyro_unit_->addItem(tr("deg/s"));
  gyro_unit_->setToolTip(tr("The gyroscope channels' unit when the file does not say it, or "
                            "says it wrong"));
  kinematics_->setToolTip(tr("Integrate the earth-frame acceleration into velocity and "
                             "position, with zero-velocity updates at the still periods: drifts "
                             "between stops"));
  method_->addItem(tr("TRIAD"));
  method_->addItem(tr("Wahba (least squares)"));
  method_->setToolTip(tr("How gravity and the field give the attitude (in dynamic mode: of the "
                         "static interval)"));
  for (const char* axis : {"x", "y", "z"}) axis_->addItem(tr("Sensor %1 axis").arg(QLatin1String(axis)));
  axis_->setToolTip(tr("The one sensor axis the motion turns about"));
  auto* interval = new QButtonGroup(this);
  interval->addButton(interval_auto_);
  interval->addButton(interval_until_);
  until_s_->setToolTip(tr("The sensor is still from the start of the session until this time"));
  for (QDoubleSpinBox* box : {lowpass_, prefilter_}) {
    box->setSpecialValueText(tr("Off"));
    box->setMinimum(0.0);
  }
  lowpass_->setToolTip(tr("Butterworth low-pass of the results: the angles in static mode, the "
                          "earth-frame acceleration in dynamic mode (velocity and position "
                          "integrate the unfiltered acceleration)"));
  prefilter_->setToolTip(tr("Butterworth low-pass of the calibrated readings before the "
                            "attitude is computed"));
  order_->setRange(1, 10);
  order_->setKeyboardTracking(false);
  order_->setToolTip(tr("Butterworth order (both filters)"));
  zero_phase_->setToolTip(tr("Forward and backward: no delay, as the report's figures. Off: "
                             "forward only, as a live display would show"));
  mass_->setSpecialValueText(tr("None"));
  mass_->setToolTip(tr("The athlete's or the load's mass: force and power in dynamic mode"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->setObjectName(QStringLiteral("processingMessage"));
  message_->hide();

  auto* mode_form = new QFormLayout;
  mode_form->addRow(tr("Mode"), mode_);
  mode_form->addRow(tr("Sensor"), profile_);
  auto* method_form = new QFormLayout(method_row_);
  method_form->setContentsMargins(0, 0, 0, 0);
  method_form->addRow(tr("Method"), method_);
  auto* fusion_form = new QFormLayout(fusion_rows_);
  fusion_form->setContentsMargins(0, 0, 0, 0);
  fusion_form->addRow(tr("Filter"), fusion_filter_);
  fusion_form->addRow(use_magnetometer_);
  fusion_form->addRow(tr("Gyro calibration"), gyro_calibration_);
  fusion_form->addRow(tr("Gyro unit"), gyro_unit_);
  fusion_form->addRow(kinematics_);
  auto* dynamic_form = new QFormLayout(dynamic_rows_);
  dynamic_form->setContentsMargins(0, 0, 0, 0);
  dynamic_form->addRow(tr("Free axis"), axis_);
  auto* until_row = new QHBoxLayout;
  until_row->addWidget(interval_until_);
  until_row->addWidget(until_s_, 1);
  auto* interval_box = new QVBoxLayout;
  interval_box->addWidget(interval_auto_);
  interval_box->addLayout(until_row);
  dynamic_form->addRow(tr("Still at"), interval_box);
  auto* mode_layout = new QVBoxLayout;
  mode_layout->addLayout(mode_form);
  mode_layout->addWidget(method_row_);
  mode_layout->addWidget(dynamic_rows_);
  mode_layout->addWidget(fusion_rows_);

  // The error table: one row per error, RMSE in degrees, as `geste evaluate` prints them.
  error_table_->setObjectName(QStringLiteral("orientationErrorTable"));
  error_table_->setHorizontalHeaderLabels({tr("Error (RMSE)"), tr("Value")});
  error_table_->verticalHeader()->hide();
  error_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  error_table_->setSelectionMode(QAbstractItemView::ContiguousSelection);
  error_table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  error_table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  error_table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  error_table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  const QString row_names[4] = {tr("Total"), tr("Heading"), tr("Inclination"),
                                tr("Samples scored")};
  for (int r = 0; r < 4; ++r) {
    error_table_->setItem(r, 0, new QTableWidgetItem(row_names[r]));
    auto* value = new QTableWidgetItem;
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    error_table_->setItem(r, 1, value);
  }
  error_table_->resizeRowsToContents();
  int table_height = error_table_->horizontalHeader()->sizeHint().height() +
                     2 * error_table_->frameWidth();
  for (int r = 0; r < 4; ++r) table_height += error_table_->rowHeight(r);
  error_table_->setFixedHeight(table_height);
  error_note_->setObjectName(QStringLiteral("orientationErrorNote"));
  error_note_->setWordWrap(true);
  error_note_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* error_layout = new QVBoxLayout;
  error_layout->addWidget(error_table_);
  error_layout->addWidget(error_note_);

  auto* site_layout = new QVBoxLayout;
  site_layout->addWidget(site_);

  auto* filter_form = new QFormLayout;
  filter_form->addRow(tr("Results"), lowpass_);
  filter_form->addRow(tr("Readings"), prefilter_);
  filter_form->addRow(tr("Order"), order_);
  filter_form->addRow(zero_phase_);

  auto* mass_form = new QFormLayout;
  mass_form->addRow(tr("Mass"), mass_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->addWidget(message_);
  layout->addWidget(group(tr("Mode"), mode_layout, this));
  error_group_ = group(tr("Error against the optical truth"), error_layout, this);
  error_group_->setObjectName(QStringLiteral("orientationErrorGroup"));
  layout->addWidget(error_group_);
  site_group_ = group(tr("Site"), site_layout, this);
  layout->addWidget(site_group_);
  layout->addWidget(group(tr("Filter (Butterworth low-pass)"), filter_form, this));
  layout->addWidget(group(tr("Load"), mass_form, this));

  refresh();
  connect(mode_, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  connect(method_, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  connect(profile_, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  connect(axis_, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  connect(interval_auto_, &QRadioButton::toggled, this, &ProcessingPanel::apply);
  for (QDoubleSpinBox* box : {until_s_, lowpass_, prefilter_, mass_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, &ProcessingPanel::apply);
  }
  connect(order_, &QSpinBox::valueChanged, this, &ProcessingPanel::apply);
  connect(zero_phase_, &QCheckBox::toggled, this, &ProcessingPanel::apply);
  for (QComboBox* box : {fusion_filter_, gyro_calibration_, gyro_unit_}) {
    connect(box, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  }
  for (QCheckBox* box : {use_magnetometer_, kinematics_}) {
    connect(box, &QCheckBox::toggled, this, &ProcessingPanel::apply);
  }
  connect(state_, &ProcessingState::optionsChanged, this,
          [this] { emit summaryChanged(summary()); });
  if (controller_ != nullptr) {
    connect(controller_, &ProcessingController::failed, this, &ProcessingPanel::showFailure);
    connect(controller_, &ProcessingController::blocked, this,
            [this](const QString& why) { showMessage(why, false); });
    connect(controller_, &ProcessingController::finished, this, &ProcessingPanel::clearMessage);
    connect(controller_, &ProcessingController::sessionChanged, this, &ProcessingPanel::refresh);
  }
  if (evaluations_ != nullptr) {
    connect(evaluations_, &EvaluationController::scoreChanged, this,
            &ProcessingPanel::refreshErrors);
  }
  refreshErrors();
}

void ProcessingPanel::fillModes() {
  const QSignalBlocker blocker(mode_);
  const auto session = controller_ != nullptr ? controller_->session() : nullptr;
  const bool gyro = session && hasGyroscope(*session->session);
  // Offered only when it can run; kept while it is the option (a project asked for it).
  const bool fusion = gyro || state_->options().mode == pipeline::Mode::kFusion;
  mode_->clear();
  mode_->addItem(tr("Static (inclinometer)"), static_cast<int>(pipeline::Mode::kStatic));
  mode_->addItem(tr("Dynamic (one free axis)"), static_cast<int>(pipeline::Mode::kDynamic));
  if (fusion) mode_->addItem(tr("9-axis fusion"), static_cast<int>(pipeline::Mode::kFusion));
  mode_->setCurrentIndex(std::max(0, mode_->findData(static_cast<int>(state_->options().mode))));
  const Channel* gx = session ? session->session->find("gx") : nullptr;
  gyro_unit_->setItemText(0, gx != nullptr && !gx->unit.empty()
                                 ? tr("From the file (%1)").arg(QString::fromStdString(gx->unit))
                                 : tr("From the file (none: rad/s)"));
  use_magnetometer_->setEnabled(!session || session->session->find("hx") != nullptr);
}

pipeline::Mode ProcessingPanel::shownMode() const {
  const QVariant mode = mode_->currentData();
  return mode.isValid() ? static_cast<pipeline::Mode>(mode.toInt()) : pipeline::Mode::kStatic;
}

void ProcessingPanel::refreshErrors() {
  const bool shown = evaluations_ != nullptr && evaluations_->hasReference();
  error_group_->setVisible(shown);
  if (!shown) return;
  const auto& score = evaluations_->score();
  const QLocale locale;
  const auto degrees = [&locale](double v) { return tr("%1°").arg(locale.toString(v, 'f', 2)); };
  QString values[4];
  if (score) {
    const fusion::OrientationErrors& e = score->errors;
    values[0] = score->six_d ? tr("n/a (6D)") : degrees(e.total_rmse_deg);
    values[1] = score->six_d ? tr("n/a (6D)") : degrees(e.heading_rmse_deg);
    values[2] = degrees(e.inclination_rmse_deg);
    values[3] = locale.toString(static_cast<qulonglong>(e.samples));
  }
  for (int r = 0; r < 4; ++r) error_table_->item(r, 1)->setText(values[r]);
  if (!evaluations_->problem().isEmpty()) {
    error_note_->setText(tr("Not scored: %1").arg(evaluations_->problem()));
  } else if (!score) {
    error_note_->setText(tr("Scoring…"));
  } else {
    error_note_->setText(
        tr("%1 against the trial's optical orientation, over the samples the benchmark scores "
           "(magnetic north, nothing fitted), as geste evaluate computes it%2.")
            .arg(score->filter, score->six_d ? tr("; 6D is judged on inclination") : QString()));
  }
}

void ProcessingPanel::refresh() {
  const pipeline::ProcessingOptions& o = state_->options();
  const QSignalBlocker blockers[] = {
      QSignalBlocker(mode_),    QSignalBlocker(method_),    QSignalBlocker(axis_),
      QSignalBlocker(interval_auto_), QSignalBlocker(interval_until_), QSignalBlocker(until_s_),
      QSignalBlocker(lowpass_), QSignalBlocker(prefilter_), QSignalBlocker(order_),
      QSignalBlocker(zero_phase_), QSignalBlocker(mass_), QSignalBlocker(fusion_filter_),
      QSignalBlocker(use_magnetometer_), QSignalBlocker(gyro_calibration_),
      QSignalBlocker(gyro_unit_), QSignalBlocker(kinematics_), QSignalBlocker(profile_)};
  profile_->setCurrentIndex(o.profile.ratiometric ? 0 : 1);
  fillModes();
  fusion_filter_->setCurrentIndex(indexOf(kFilters, o.fusion.filter.filter));
  use_magnetometer_->setChecked(o.fusion.filter.use_magnetometer);
  gyro_calibration_->setCurrentIndex(indexOf(kGyroCalibrations, o.fusion.gyro_calibration));
  {
    int unit = 0;
    for (int i = 0; i < 3; ++i) {
      if (o.fusion.units.gyr_unit == kGyroUnits[i]) unit = i;
    }
    gyro_unit_->setCurrentIndex(unit);
  }
  kinematics_->setChecked(o.fusion.kinematics);
  method_->setCurrentIndex(o.method == attitude::StaticMethod::kWahba ? 1 : 0);
  axis_->setCurrentIndex(static_cast<int>(o.dynamic.axis));
  interval_auto_->setChecked(!o.dynamic.static_until_s);
  interval_until_->setChecked(o.dynamic.static_until_s.has_value());
  until_s_->setValue(o.dynamic.static_until_s.value_or(2.0));
  lowpass_->setValue(o.filter.lowpass_hz);
  prefilter_->setValue(o.filter.prefilter_hz);
  order_->setValue(o.filter.order);
  zero_phase_->setChecked(o.filter.zero_phase);
  mass_->setValue(o.mass_kg.value_or(0.0));
  site_->refresh();
  enableForMode();
  emit summaryChanged(summary());
}

void ProcessingPanel::apply() {
  enableForMode();
  state_->setMode(shownMode());
  state_->setProfile(profile_->currentIndex() == 1 ? SensorProfile::generic()
                                                   : SensorProfile::medallion());
  pipeline::FusionModeOptions fusion = state_->options().fusion;
  fusion.filter.filter = kFilters[std::max(0, fusion_filter_->currentIndex())];
  fusion.filter.use_magnetometer = use_magnetometer_->isChecked();
  fusion.gyro_calibration = kGyroCalibrations[std::max(0, gyro_calibration_->currentIndex())];
  fusion.units.gyr_unit = kGyroUnits[std::max(0, gyro_unit_->currentIndex())];
  fusion.kinematics = kinematics_->isChecked();
  state_->setFusion(fusion);
  state_->setStaticMethod(method_->currentIndex() == 1 ? attitude::StaticMethod::kWahba
                                                       : attitude::StaticMethod::kTriad);
  state_->setFreeAxis(static_cast<attitude::FreeAxis>(axis_->currentIndex()));
  state_->setStaticUntil(interval_until_->isChecked() ? std::optional<double>(until_s_->value())
                                                      : std::nullopt);
  pipeline::FilterOptions filter = state_->options().filter;
  filter.lowpass_hz = lowpass_->value();
  filter.prefilter_hz = prefilter_->value();
  filter.order = order_->value();
  filter.zero_phase = zero_phase_->isChecked();
  state_->setFilter(filter);
  state_->setMass(mass_->value() > 0.0 ? std::optional<double>(mass_->value()) : std::nullopt);
}

void ProcessingPanel::enableForMode() {
  const bool dynamic = shownMode() == pipeline::Mode::kDynamic;
  const bool fusion = shownMode() == pipeline::Mode::kFusion;
  dynamic_rows_->setVisible(dynamic);
  fusion_rows_->setVisible(fusion);
  method_row_->setVisible(!fusion);
  lowpass_->setEnabled(!fusion);  // the fusion's outputs are the filter's own
  // The fusion needs no Earth references: the filter finds gravity and north in the data.
  site_group_->setVisible(!fusion);
  until_s_->setEnabled(interval_until_->isChecked());
  mass_->setEnabled(dynamic);
  const bool filtered = lowpass_->value() > 0.0 || prefilter_->value() > 0.0;
  order_->setEnabled(filtered);
  zero_phase_->setEnabled(filtered);
}

QString ProcessingPanel::summary() const {
  const pipeline::ProcessingOptions& o = state_->options();
  const QLocale locale;
  QStringList parts;
  if (o.mode == pipeline::Mode::kFusion) {
    const std::string_view filter = fusion::filterName(o.fusion.filter.filter);
    parts << tr("9-axis fusion, %1 %2")
                 .arg(QString::fromLatin1(filter.data(), static_cast<int>(filter.size())),
                      o.fusion.filter.use_magnetometer ? tr("9D") : tr("6D"));
  } else if (o.mode == pipeline::Mode::kStatic) {
    parts << (o.method == attitude::StaticMethod::kWahba ? tr("Static, Wahba") : tr("Static, TRIAD"));
  } else {
    parts << tr("Dynamic about %1").arg(QString::fromLatin1(attitude::freeAxisName(o.dynamic.axis).data(), 1));
  }
  auto references = state_->resolvedReferences();
  if (references) {
    parts << tr("g %1 m/s², %2°")
                 .arg(locale.toString(references->gravity_mps2, 'f', 2),
                      locale.toString(references->inclination_deg, 'f', 0));
  }
  if (o.filter.lowpass_hz > 0.0 && o.mode != pipeline::Mode::kFusion) {
    parts << tr("low-pass %1 Hz, order %2")
                 .arg(locale.toString(o.filter.lowpass_hz, 'g', 4))
                 .arg(o.filter.order);
  } else if (o.filter.prefilter_hz > 0.0) {
    parts << tr("readings low-pass %1 Hz, order %2")
                 .arg(locale.toString(o.filter.prefilter_hz, 'g', 4))
                 .arg(o.filter.order);
  } else {
    parts << tr("no filter");
  }
  if (o.mode == pipeline::Mode::kDynamic && o.mass_kg) {
    parts << tr("%1 kg").arg(locale.toString(*o.mass_kg, 'g', 5));
  }
  return parts.join(QStringLiteral(" · "));
}

void ProcessingPanel::showMessage(const QString& text, bool is_error) {
  message_->setText(text);
  message_->setStyleSheet(is_error ? QStringLiteral("color: #b00020;") : QString());
  message_->setVisible(!text.isEmpty());
}

void ProcessingPanel::showFailure(const Error& error) {
  // The whole message and its fixes are in the banner over the plots, where the user looks;
  // here only its short form, beside the settings it is about.
  const std::optional<Option> option = WorkbenchWords::settingOf(error);
  showMessage(option ? tr("Processing failed (%1): see the message above the plots.")
                           .arg(WorkbenchWords::name(*option))
                     : tr("Processing failed: see the message above the plots."),
              true);
}

void ProcessingPanel::clearMessage() { showMessage(QString(), false); }

}  // namespace geste::app
