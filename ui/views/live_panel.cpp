#include "ui/views/live_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "acquisition/source_registry.h"
#include "core/sim/scenario_options.h"
#include "ui/models/attitude_source.h"
#include "ui/models/option_words.h"
#include "ui/views/live_chart.h"
#include "ui/views/medallion_view.h"

namespace geste::app {

namespace {

const QString kRed = QStringLiteral("color: #b00020;");

QString sourceWord(const std::string& kind) {
  if (kind == "simulator") return LivePanel::tr("Simulator (no hardware)");
  if (kind == "replay") return LivePanel::tr("Replay of a session");
  if (kind == "labjack") return LivePanel::tr("LabJack U6 / U3 (USB)");
  if (kind == "nidaqmx") return LivePanel::tr("NI-DAQmx device");
  if (kind == "serial") return LivePanel::tr("Serial board (USB-CDC, UART)");
  return QString::fromStdString(kind);
}

QLabel* valueLabel(const QString& object_name, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName(object_name);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

QString clock(double seconds) {
  const auto total = static_cast<long long>(std::floor(std::max(0.0, seconds)));
  return QStringLiteral("%1:%2:%3")
      .arg(total / 3600, 2, 10, QLatin1Char('0'))
      .arg((total / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(total % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

QString byteSize(qint64 bytes) {
  if (bytes < 0) return LivePanel::tr("unknown");
  return QLocale().formattedDataSize(bytes, 1, QLocale::DataSizeSIFormat);
}

LivePanel::LivePanel(AcquisitionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  setObjectName(QStringLiteral("livePanel"));
  // The source and its settings, one row.
  source_ = new QComboBox(this);
  source_->setObjectName(QStringLiteral("liveSource"));
  for (const acq::SourceFactory& f : acq::SourceRegistry::builtin().factories()) {
    source_->addItem(sourceWord(f.kind), QString::fromStdString(f.kind));
    source_->setItemData(source_->count() - 1, QString::fromStdString(f.description),
                         Qt::ToolTipRole);
  }
  argument_ = new QComboBox(this);
  argument_->setObjectName(QStringLiteral("liveArgument"));
  argument_->setMinimumContentsLength(16);
  argument_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  browse_ = new QPushButton(tr("Browse…"), this);
  browse_->setToolTip(tr("Choose the session to replay"));
  rate_ = new QDoubleSpinBox(this);
  rate_->setObjectName(QStringLiteral("liveRate"));
  rate_->setRange(0.0, 100000.0);
  rate_->setDecimals(1);
  rate_->setSuffix(tr(" Hz"));
  rate_->setSpecialValueText(tr("the source's own"));
  rate_->setToolTip(tr("Scans per second of every channel (0: the source's own; a replay: the "
                       "file's)"));
  block_ = new QDoubleSpinBox(this);
  block_->setObjectName(QStringLiteral("liveBlock"));
  block_->setRange(0.5, 1000.0);
  block_->setDecimals(1);
  block_->setSuffix(tr(" ms"));
  block_->setToolTip(tr("Block period: how long a sample may wait in the device before it is "
                        "read (shorter: less latency, more overhead)"));
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName(QStringLiteral("liveSpeed"));
  speed_->setRange(0.0, 100.0);
  speed_->setDecimals(1);
  speed_->setSuffix(tr(" ×"));
  speed_->setSpecialValueText(tr("as fast as possible"));
  speed_->setToolTip(tr("The simulator and a replay: times real time (0: as fast as possible)"));
  auto* settings = new QHBoxLayout;
  settings->addWidget(new QLabel(tr("Source"), this));
  settings->addWidget(source_, 1);
  settings->addWidget(argument_, 1);
  settings->addWidget(browse_);
  settings->addWidget(new QLabel(tr("Rate"), this));
  settings->addWidget(rate_);
  settings->addWidget(new QLabel(tr("Block"), this));
  settings->addWidget(block_);
  speed_label_ = new QLabel(tr("Speed"), this);
  settings->addWidget(speed_label_);
  settings->addWidget(speed_);

  connect_ = new QPushButton(tr("Connect"), this);
  connect_->setObjectName(QStringLiteral("liveConnect"));
  start_ = new QPushButton(tr("Start"), this);
  start_->setObjectName(QStringLiteral("liveStart"));
  stop_ = new QPushButton(tr("Stop"), this);
  stop_->setObjectName(QStringLiteral("liveStop"));
  record_ = new QPushButton(tr("Record"), this);
  record_->setObjectName(QStringLiteral("liveRecord"));
  record_->setToolTip(tr("Record from now into a new session of the recordings' folder (its "
                         "name is the date; no file is ever overwritten)"));
  open_recording_ = new QPushButton(tr("Open recording"), this);
  open_recording_->setObjectName(QStringLiteral("liveOpenRecording"));
  open_recording_->setToolTip(tr("Open the last recording in the analysis view"));
  folder_ = new QLabel(this);
  folder_->setObjectName(QStringLiteral("liveFolder"));
  folder_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // A long path is cut rather than widening the panel (the tooltip says it whole).
  folder_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  folder_->setMinimumWidth(120);
  folder_button_ = new QPushButton(tr("Folder…"), this);
  folder_button_->setToolTip(tr("Choose where recordings go"));
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {connect_, start_, stop_, record_, open_recording_}) buttons->addWidget(b);
  buttons->addSpacing(12);
  buttons->addWidget(new QLabel(tr("Recordings:"), this));
  buttons->addWidget(folder_, 1);
  buttons->addWidget(folder_button_);

  device_ = valueLabel(QStringLiteral("liveDevice"), this);
  device_->setWordWrap(true);
  message_ = valueLabel(QStringLiteral("liveMessage"), this);
  message_->setWordWrap(true);
  note_ = valueLabel(QStringLiteral("liveNote"), this);
  note_->setWordWrap(true);

  // The plots, stacked.
  volts_chart_ = new LiveChart(tr("Volts (V)"), {}, {}, this);
  acc_chart_ = new LiveChart(tr("Calibrated acceleration (m/s²)"), {}, {}, this);
  field_chart_ = new LiveChart(tr("Calibrated magnetic field (normalised)"), {}, {}, this);
  angles_chart_ = new LiveChart(tr("Angles (deg)"), {}, {0, 2}, this);  // roll, yaw wrap
  auto* plots = new QVBoxLayout;
  plots->setSpacing(0);
  for (LiveChart* c : {volts_chart_, acc_chart_, field_chart_, angles_chart_}) {
    c->setSpan(controller_->settings().history_s);
    c->setTimeTitleVisible(c == angles_chart_);  // one time axis title, under the last
    plots->addWidget(c, c == volts_chart_ ? 5 : 4);  // room for the volts' seven names
  }

  // The right column: the angles, the medallion, the counters.
  angles_ = valueLabel(QStringLiteral("liveAngles"), this);
  QFont big = angles_->font();
  big.setPointSizeF(big.pointSizeF() * 1.4);
  big.setBold(true);
  angles_->setFont(big);
  still_ = valueLabel(QStringLiteral("liveStill"), this);
  medallion_ = new MedallionView(this);
  rate_value_ = valueLabel(QStringLiteral("liveRateValue"), this);
  dropped_value_ = valueLabel(QStringLiteral("liveDropped"), this);
  buffer_value_ = valueLabel(QStringLiteral("liveBuffer"), this);
  recording_value_ = valueLabel(QStringLiteral("liveRecording"), this);
  recording_value_->setWordWrap(true);
  disk_value_ = valueLabel(QStringLiteral("liveDisk"), this);
  latency_value_ = valueLabel(QStringLiteral("liveLatency"), this);
  auto* counters = new QFormLayout;
  counters->addRow(tr("Rate"), rate_value_);
  counters->addRow(tr("Dropped"), dropped_value_);
  counters->addRow(tr("Buffer"), buffer_value_);
  counters->addRow(tr("Latency p99"), latency_value_);
  counters->addRow(tr("Recording"), recording_value_);
  counters->addRow(tr("Disk free"), disk_value_);
  auto* attitude = new QGroupBox(tr("Live attitude"), this);
  auto* attitude_layout = new QVBoxLayout(attitude);
  angles_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  still_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  medallion_->setMinimumHeight(180);
  attitude_layout->addWidget(angles_);
  attitude_layout->addWidget(still_);
  attitude_layout->addWidget(medallion_, 1);
  auto* counters_box = new QGroupBox(tr("Counters"), this);
  counters_box->setLayout(counters);
  auto* side = new QVBoxLayout;
  side->addWidget(attitude, 1);
  side->addWidget(counters_box);
  auto* side_widget = new QWidget(this);
  side_widget->setLayout(side);
  side_widget->setFixedWidth(330);

  auto* body = new QHBoxLayout;
  body->addLayout(plots, 1);
  body->addWidget(side_widget);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(settings);
  layout->addLayout(buttons);
  layout->addWidget(device_);
  layout->addWidget(message_);
  layout->addWidget(note_);
  layout->addLayout(body, 1);

  // The widgets say the controller's settings; an edit goes back to it.
  const LiveSettings& s = controller_->settings();
  filling_ = true;
  source_->setCurrentIndex(std::max(0, source_->findData(s.kind)));
  fillArgument();
  rate_->setValue(s.rate_hz);
  block_->setValue(1000.0 * s.block_period_s);
  speed_->setValue(s.speed);
  filling_ = false;
  showFolder();

  connect(source_, &QComboBox::currentIndexChanged, this, [this] {
    if (filling_) return;
    fillArgument();
    applySettings();
  });
  connect(argument_, &QComboBox::currentTextChanged, this, [this] { applySettings(); });
  connect(rate_, &QDoubleSpinBox::valueChanged, this, [this] { applySettings(); });
  connect(block_, &QDoubleSpinBox::valueChanged, this, [this] { applySettings(); });
  connect(speed_, &QDoubleSpinBox::valueChanged, this, [this] { applySettings(); });
  connect(browse_, &QPushButton::clicked, this, &LivePanel::showReplayDialog);
  connect(folder_button_, &QPushButton::clicked, this, &LivePanel::showFolderDialog);
  connect(connect_, &QPushButton::clicked, this, [this] {
    showMessage(QString(), false);
    if (controller_->state() == AcquisitionController::State::kDisconnected) {
      controller_->connectSource();
    } else {
      controller_->disconnectSource();
    }
  });
  connect(start_, &QPushButton::clicked, controller_, [this] { (void)controller_->start(); });
  connect(stop_, &QPushButton::clicked, controller_, &AcquisitionController::stop);
  connect(record_, &QPushButton::clicked, this, [this] {
    if (controller_->isRecording()) {
      controller_->stopRecording();
    } else {
      (void)controller_->startRecording();
    }
    showState();
  });
  connect(open_recording_, &QPushButton::clicked, controller_,
          &AcquisitionController::openLastRecording);

  connect(controller_, &AcquisitionController::stateChanged, this, &LivePanel::showState);
  connect(controller_, &AcquisitionController::settingsChanged, this, &LivePanel::showFolder);
  connect(controller_, &AcquisitionController::frame, this, &LivePanel::showFrame);
  connect(controller_, &AcquisitionController::failed, this, &LivePanel::showError);
  connect(controller_, &AcquisitionController::recordingFailed, this, &LivePanel::showError);
  connect(controller_, &AcquisitionController::started, this, [this] { showMessage({}, false); });
  connect(controller_, &AcquisitionController::stopped, this, [this](const QString& reason) {
    if (!reason.isEmpty()) showMessage(tr("The stream ended: %1").arg(reason), true);
  });
  connect(controller_, &AcquisitionController::recordingStarted, this,
          [this](const QString&) { showState(); });
  connect(controller_, &AcquisitionController::recordingFinished, this,
          [this](const QString& path, const QString& reason) {
            showMessage(tr("Recorded %1 (end: %2). Open it in the analysis view with "
                           "\"Open recording\".")
                            .arg(QFileInfo(path).fileName(), reason),
                        false);
            showState();
          });
  showState();
  showFrame();
}

void LivePanel::fillArgument() {
  const bool was = filling_;
  filling_ = true;
  const std::string kind = source_->currentData().toString().toStdString();
  argument_->clear();
  argument_->setEditable(kind != "simulator");
  browse_->setVisible(kind == "replay");
  // Only the paced sources have a speed: a device samples at its own clock.
  const bool paced = kind == "simulator" || kind == "replay";
  speed_->setVisible(paced);
  speed_label_->setVisible(paced);
  showMessage(QString(), false);
  const acq::SourceFactory* f = acq::SourceRegistry::builtin().find(kind);
  if (kind == "simulator") {
    for (std::string_view name : sim::scenarioNames()) {
      argument_->addItem(QString::fromStdString(std::string(name)));
    }
    argument_->setToolTip(tr("The simulated movement"));
  } else if (f != nullptr) {
    argument_->setToolTip(QString::fromStdString(f->usage));
    // A device source that cannot work here says why at once, in one line.
    if (f->available) {
      if (Status ok = f->available(); !ok) {
        showError(ok.error());
      } else if (f->list_devices && kind != "replay") {
        if (auto devices = f->list_devices(); devices) {
          for (const acq::DeviceInfo& d : *devices) {
            argument_->addItem(QString::fromStdString(d.id));
            argument_->setItemData(argument_->count() - 1,
                                   QString::fromStdString(d.model + " " + d.description),
                                   Qt::ToolTipRole);
          }
        }
      }
    }
  }
  const LiveSettings& s = controller_->settings();
  if (s.kind.toStdString() == kind && !s.argument.isEmpty()) {
    const int i = argument_->findText(s.argument);
    if (i >= 0) {
      argument_->setCurrentIndex(i);
    } else if (argument_->isEditable()) {
      argument_->setEditText(s.argument);
    }
  } else if (kind == "simulator") {
    argument_->setCurrentIndex(std::max(0, argument_->findText(QStringLiteral("static"))));
  }
  filling_ = was;
}

void LivePanel::applySettings() {
  if (filling_) return;
  LiveSettings s = controller_->settings();
  s.kind = source_->currentData().toString();
  s.argument = argument_->currentText();
  s.rate_hz = rate_->value();
  s.block_period_s = block_->value() / 1000.0;
  s.speed = speed_->value();
  if (Status ok = controller_->setSettings(s); !ok) showError(ok.error());
}

void LivePanel::showReplayDialog() {
  auto* dialog = new QFileDialog(this, tr("Replay a session"), QString(),
                                 tr("Sessions (*.txt *.lvm *.csv);;All files (*)"));
  dialog->setObjectName(QStringLiteral("replayDialog"));
  dialog->setFileMode(QFileDialog::ExistingFile);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  connect(dialog, &QFileDialog::fileSelected, this,
          [this](const QString& path) { argument_->setEditText(path); });
  dialog->open();
}

void LivePanel::showFolderDialog() {
  auto* dialog = new QFileDialog(this, tr("Recordings' folder"), controller_->recordingFolder());
  dialog->setObjectName(QStringLiteral("recordingFolderDialog"));
  dialog->setFileMode(QFileDialog::Directory);
  dialog->setOption(QFileDialog::ShowDirsOnly);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& path) {
    LiveSettings s = controller_->settings();
    s.folder = path;
    if (Status ok = controller_->setSettings(s); !ok) showError(ok.error());
  });
  dialog->open();
}

void LivePanel::showFolder() {
  folder_->setText(controller_->recordingFolder());
  folder_->setToolTip(controller_->recordingFolder());
}

void LivePanel::showState() {
  using State = AcquisitionController::State;
  const State state = controller_->state();
  const bool disconnected = state == State::kDisconnected;
  const bool running = state == State::kRunning;
  const bool recording = controller_->isRecording();
  for (QWidget* w : std::initializer_list<QWidget*>{source_, argument_, browse_, rate_, block_,
                                                    speed_, folder_button_}) {
    w->setEnabled(disconnected);
  }
  connect_->setText(disconnected || state == State::kConnecting ? tr("Connect") : tr("Disconnect"));
  connect_->setEnabled(state == State::kDisconnected || state == State::kConnected);
  start_->setEnabled(state == State::kConnected);
  stop_->setEnabled(running);
  record_->setText(recording ? tr("Stop recording") : tr("Record"));
  record_->setEnabled(running);
  open_recording_->setEnabled(!controller_->lastRecording().isEmpty() && !recording);
  QString device;
  switch (state) {
    case State::kDisconnected: device = tr("Not connected"); break;
    case State::kConnecting: device = tr("Connecting…"); break;
    case State::kConnected: device = tr("Connected: %1").arg(controller_->deviceText()); break;
    case State::kRunning: device = tr("Running: %1").arg(controller_->deviceText()); break;
  }
  device_->setText(device);
}

void LivePanel::showFrame() {
  const LiveCounters& c = controller_->counters();
  const double end = controller_->latestTime();
  volts_chart_->show(controller_->volts(), end);
  acc_chart_->show(controller_->acceleration(), end);
  field_chart_->show(controller_->field(), end);
  angles_chart_->show(controller_->angles(), end);

  const QLocale locale;
  const QString warnings = controller_->warnings().join(QLatin1Char('\n'));
  note_->setText(controller_->pipelineNote() +
                 (warnings.isEmpty() || controller_->pipelineNote().isEmpty() ? QString()
                                                                               : QStringLiteral("\n")) +
                 warnings);
  note_->setVisible(!note_->text().isEmpty());
  if (const auto& s = controller_->lastSample()) {
    angles_->setText(tr("Roll %1°\nPitch %2°\nYaw %3°")
                         .arg(locale.toString(s->roll_deg, 'f', 1),
                              locale.toString(s->pitch_deg, 'f', 1),
                              locale.toString(s->yaw_deg, 'f', 1)));
    if (std::isfinite(s->q_w)) {
      medallion_->setAttitude(Attitude{s->q_w, s->q_x, s->q_y, s->q_z});
    } else {
      medallion_->setAttitude(std::nullopt);
    }
  } else {
    angles_->setText(tr("Roll —\nPitch —\nYaw —"));
    medallion_->setAttitude(std::nullopt);
  }
  const std::optional<bool> still = controller_->still();
  still_->setText(!still ? tr("Stillness: not known yet") : *still ? tr("Still") : tr("Moving"));

  rate_value_->setText(c.rate_hz > 0.0
                           ? tr("%1 Hz (set %2 Hz)")
                                 .arg(locale.toString(c.rate_hz, 'f', 1),
                                      locale.toString(c.configured_rate_hz, 'g', 6))
                           : tr("— (set %1 Hz)").arg(locale.toString(c.configured_rate_hz, 'g', 6)));
  dropped_value_->setText(tr("%1 samples").arg(locale.toString(qulonglong(c.dropped))));
  dropped_value_->setStyleSheet(c.dropped > 0 ? kRed : QString());
  dropped_value_->setToolTip(tr("device or link: %1 · recorder's buffer: %2 · display only: %3")
                                 .arg(locale.toString(qulonglong(c.device_dropped)),
                                      locale.toString(qulonglong(c.recorder_dropped)),
                                      locale.toString(qulonglong(c.display_dropped))));
  buffer_value_->setText(tr("%1 %").arg(locale.toString(100.0 * c.buffer_fill, 'f', 0)));
  buffer_value_->setStyleSheet(c.buffer_fill > 0.75 ? kRed : QString());
  latency_value_->setText(c.latency_p99_s > 0.0
                              ? tr("%1 ms").arg(locale.toString(1000.0 * c.latency_p99_s, 'f', 2))
                              : tr("—"));
  if (c.recording) {
    recording_value_->setText(tr("%1 · %2\n%3").arg(clock(c.recording_s), byteSize(c.recording_bytes),
                                                     QFileInfo(c.recording_path).fileName()));
  } else if (!c.recording_path.isEmpty()) {
    recording_value_->setText(tr("off (last %2)\n%1").arg(QFileInfo(c.recording_path).fileName(),
                                                          byteSize(c.recording_bytes)));
  } else {
    recording_value_->setText(tr("off"));
  }
  disk_value_->setText(byteSize(c.disk_free_bytes));
  // Under 1 GB left: an hour at 10 kHz would not fit.
  disk_value_->setStyleSheet(c.disk_free_bytes >= 0 && c.disk_free_bytes < 1'000'000'000 ? kRed
                                                                                         : QString());
}

void LivePanel::showError(const Error& error) { showMessage(WorkbenchWords::render(error), true); }

void LivePanel::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? kRed : QString());
  message_->setVisible(!text.isEmpty());
}

}  // namespace geste::app
