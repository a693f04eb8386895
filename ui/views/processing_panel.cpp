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
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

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

QGroupBox* group(const QString& title, QLayout* layout, QWidget* parent) {
  auto* box = new QGroupBox(title, parent);
  box->setLayout(layout);
  box->setFlat(true);
  return box;
}
}  // namespace

ProcessingPanel::ProcessingPanel(ProcessingState* state, ProcessingController* controller,
                                 QWidget* parent)
    : QWidget(parent),
      state_(state),
      controller_(controller),
      mode_(new QComboBox(this)),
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
      dynamic_rows_(new QWidget(this)) {
  mode_->addItem(tr("Static (inclinometer)"));
  mode_->addItem(tr("Dynamic (one free axis)"));
  mode_->setToolTip(tr("Static: the attitude of every sample, when only gravity acts. Dynamic: "
                       "the sensor turns about one of its axes only, and the motion's "
                       "acceleration, velocity and position are computed."));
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
  mode_form->addRow(tr("Method"), method_);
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
  mode_layout->addWidget(dynamic_rows_);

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
  layout->addWidget(group(tr("Site"), site_layout, this));
  layout->addWidget(group(tr("Filter (Butterworth low-pass)"), filter_form, this));
  layout->addWidget(group(tr("Load"), mass_form, this));

  refresh();
  connect(mode_, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  connect(method_, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  connect(axis_, &QComboBox::currentIndexChanged, this, &ProcessingPanel::apply);
  connect(interval_auto_, &QRadioButton::toggled, this, &ProcessingPanel::apply);
  for (QDoubleSpinBox* box : {until_s_, lowpass_, prefilter_, mass_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, &ProcessingPanel::apply);
  }
  connect(order_, &QSpinBox::valueChanged, this, &ProcessingPanel::apply);
  connect(zero_phase_, &QCheckBox::toggled, this, &ProcessingPanel::apply);
  connect(state_, &ProcessingState::optionsChanged, this,
          [this] { emit summaryChanged(summary()); });
  if (controller_ != nullptr) {
    connect(controller_, &ProcessingController::failed, this, &ProcessingPanel::showFailure);
    connect(controller_, &ProcessingController::blocked, this,
            [this](const QString& why) { showMessage(why, false); });
    connect(controller_, &ProcessingController::finished, this, &ProcessingPanel::clearMessage);
  }
}

void ProcessingPanel::refresh() {
  const pipeline::ProcessingOptions& o = state_->options();
  const QSignalBlocker blockers[] = {
      QSignalBlocker(mode_),    QSignalBlocker(method_),    QSignalBlocker(axis_),
      QSignalBlocker(interval_auto_), QSignalBlocker(interval_until_), QSignalBlocker(until_s_),
      QSignalBlocker(lowpass_), QSignalBlocker(prefilter_), QSignalBlocker(order_),
      QSignalBlocker(zero_phase_), QSignalBlocker(mass_)};
  mode_->setCurrentIndex(o.mode == pipeline::Mode::kDynamic ? 1 : 0);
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
  state_->setMode(mode_->currentIndex() == 1 ? pipeline::Mode::kDynamic : pipeline::Mode::kStatic);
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
  const bool dynamic = mode_->currentIndex() == 1;
  dynamic_rows_->setVisible(dynamic);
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
  if (o.mode == pipeline::Mode::kStatic) {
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
  if (o.filter.lowpass_hz > 0.0) {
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
  std::optional<Option> option = error.fixed_by;
  if (!option && !error.options().empty()) option = error.options().front();
  showMessage(option ? tr("Processing failed (%1): see the message above the plots.")
                           .arg(WorkbenchWords::name(*option))
                     : tr("Processing failed: see the message above the plots."),
              true);
}

void ProcessingPanel::clearMessage() { showMessage(QString(), false); }

}  // namespace geste::app
