#include "ui/controllers/acquisition_controller.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QStandardPaths>
#include <QStorageInfo>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "acquisition/acquisition.h"
#include "acquisition/live_pipeline.h"
#include "acquisition/recorder.h"
#include "acquisition/simulator_source.h"
#include "acquisition/source_registry.h"
#include "core/model/calibration_json.h"
#include "core/sim/device.h"
#include "ui/controllers/session_controller.h"
#include "ui/models/option_words.h"
#include "ui/models/processing_state.h"

namespace geste::app {

namespace {

// The measured rate looks at the blocks of the last 2 s: long enough that the scheduling
// jitter of one block (a few ms) moves it by well under 1 %.
constexpr std::int64_t kRateWindowNs = 2'000'000'000;
constexpr double kMinRateSpanS = 0.5;

}  // namespace

// ---------------------------------------------------------------------------------------------
// The recorder thread: drains the recorder's ring always (so the ring never fills while
// nothing is recorded) and, while a recording is on, appends every block to an acq::Recorder
// that only this thread touches. The GUI arms and disarms it and reads its counters.

struct RecordRequest {
  std::string path;
  acq::RecordingInfo info;  // start_utc is set at the first block
  acq::RecorderOptions options;
};

struct RecordOutcome {
  QString path;
  bool created = true;  // false: the file could not be made (nothing of ours is there)
  std::optional<Error> error;  // the recording could not be made or failed on the disk
  acq::EndReason reason = acq::EndReason::kStopped;
};

class RecorderThread {
 public:
  RecorderThread(acq::Consumer& consumer, double rate_hz,
                 std::chrono::system_clock::time_point start_utc)
      : consumer_(consumer), rate_hz_(rate_hz), start_utc_(start_utc) {
    thread_ = std::thread([this] { run(); });
  }
  ~RecorderThread() {
    quit_.store(true, std::memory_order_release);
    if (thread_.joinable()) thread_.join();
  }

  // The thread ends once the acquisition has ended and the ring is drained (a recording
  // then ends with the stream's reason).
  void join() {
    if (thread_.joinable()) thread_.join();
  }

  void arm(RecordRequest request) {
    std::lock_guard lock(mutex_);
    request_ = std::move(request);
    disarm_ = false;
    recording_.store(true, std::memory_order_release);
  }
  void disarm() {
    std::lock_guard lock(mutex_);
    disarm_ = true;
  }
  bool recording() const { return recording_.load(std::memory_order_acquire); }
  std::uint64_t samples() const { return samples_.load(std::memory_order_relaxed); }
  std::vector<RecordOutcome> takeOutcomes() {
    std::lock_guard lock(mutex_);
    return std::exchange(outcomes_, {});
  }

 private:
  void run() {
    bool ended = false;
    while (!ended && !quit_.load(std::memory_order_acquire)) {
      control();
      const bool got = consumer_.waitPopWith(
          [&](const acq::Packet& p) {
            if (p.kind == acq::PacketKind::kBlock) {
              append(p.block);
              return;
            }
            if (acq::isFinal(p.event.kind)) {
              ended = true;
              finish(endReasonOf(p.event.kind), std::string(p.event.textView()));
              return;
            }
            if (recorder_) {
              acq::Event shifted = p.event;
              shifted.sample_index -= std::min(shifted.sample_index, offset_);
              recorder_->note(shifted);
            }
          },
          std::chrono::milliseconds(20));
      if (!got && consumer_.drained()) ended = true;
      if (recorder_) {
        if (Status s = recorder_->tick(); !s) fail(s.error());
      }
    }
    // The stream ended without its final event reaching us, or the controller is quitting.
    finish(acq::EndReason::kStopped, {});
  }

  static acq::EndReason endReasonOf(acq::EventKind kind) {
    switch (kind) {
      case acq::EventKind::kEnd: return acq::EndReason::kSourceEnd;
      case acq::EventKind::kDeviceLost: return acq::EndReason::kDeviceLost;
      case acq::EventKind::kError: return acq::EndReason::kError;
      default: return acq::EndReason::kStopped;
    }
  }

  // The GUI's requests, taken under the lock; the Recorder itself is touched outside it.
  void control() {
    bool disarm = false;
    {
      std::lock_guard lock(mutex_);
      if (request_ && !recorder_ && !pending_) pending_ = std::move(request_);
      request_.reset();
      disarm = std::exchange(disarm_, false);
    }
    if (disarm) {
      if (recorder_) {
        finish(acq::EndReason::kStopped, {});
      } else if (pending_) {  // stopped before its first block: nothing was created
        pending_.reset();
        recording_.store(false, std::memory_order_release);
      }
    }
  }

  void append(const acq::Block& block) {
    if (pending_ && !recorder_) {
      // Sample 0 of the recording is this block's first scan.
      offset_ = block.first_sample_index;
      RecordRequest request = std::move(*pending_);
      pending_.reset();
      request.info.start_utc =
          start_utc_ + std::chrono::duration_cast<std::chrono::system_clock::duration>(
                           std::chrono::duration<double>(static_cast<double>(offset_) / rate_hz_));
      auto created = acq::Recorder::create(request.path, std::move(request.info), request.options);
      if (!created) {
        publish({QString::fromStdString(request.path), false, created.error(), acq::EndReason::kError});
        recording_.store(false, std::memory_order_release);
        return;
      }
      recorder_ = std::move(*created);
      samples_.store(0, std::memory_order_relaxed);
    }
    if (!recorder_) return;
    scratch_.copyFrom(block);
    scratch_.first_sample_index -= offset_;
    if (Status s = recorder_->append(scratch_); !s) {
      fail(s.error());
      return;
    }
    samples_.store(recorder_->samples(), std::memory_order_relaxed);
  }

  void fail(const Error& error) {
    if (!recorder_) return;
    (void)recorder_->finish(acq::EndReason::kError, error.toString());
    publish({QString::fromStdString(recorder_->path()), true, error, acq::EndReason::kError});
    recorder_.reset();
    recording_.store(false, std::memory_order_release);
  }

  void finish(acq::EndReason reason, const std::string& message) {
    pending_.reset();
    if (!recorder_) {
      recording_.store(false, std::memory_order_release);
      return;
    }
    const std::string kept = reason == acq::EndReason::kStopped ? std::string() : message;
    RecordOutcome outcome{QString::fromStdString(recorder_->path()), true, std::nullopt, reason};
    if (Status s = recorder_->finish(reason, kept); !s) outcome.error = s.error();
    samples_.store(recorder_->samples(), std::memory_order_relaxed);
    recorder_.reset();
    publish(std::move(outcome));
    recording_.store(false, std::memory_order_release);
  }

  void publish(RecordOutcome outcome) {
    std::lock_guard lock(mutex_);
    outcomes_.push_back(std::move(outcome));
  }

  acq::Consumer& consumer_;
  double rate_hz_;
  std::chrono::system_clock::time_point start_utc_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  std::atomic<bool> recording_{false};
  std::atomic<std::uint64_t> samples_{0};
  // Guarded by mutex_.
  std::mutex mutex_;
  std::optional<RecordRequest> request_;
  bool disarm_ = false;
  std::vector<RecordOutcome> outcomes_;
  // This thread only.
  std::optional<RecordRequest> pending_;
  std::unique_ptr<acq::Recorder> recorder_;
  std::uint64_t offset_ = 0;
  acq::Block scratch_;
};

// ---------------------------------------------------------------------------------------------

bool LiveSettings::isValid(std::string* why) const {
  auto fail = [why](const QString& text) {
    if (why) *why = text.toStdString();
    return false;
  };
  if (kind.isEmpty()) return fail(AcquisitionController::tr("choose a source"));
  if (!(rate_hz >= 0.0) || !std::isfinite(rate_hz) || rate_hz > 1e6) {
    return fail(AcquisitionController::tr("the rate must be 0 (the source's own) to 1 MHz"));
  }
  if (!(block_period_s > 0.0) || block_period_s > 1.0) {
    return fail(AcquisitionController::tr("the block period must be above 0 and at most 1 s"));
  }
  if (!(speed >= 0.0) || !std::isfinite(speed)) {
    return fail(AcquisitionController::tr("the speed must be 0 (as fast as possible) or more"));
  }
  if (!(history_s >= 1.0) || history_s > 600.0) {
    return fail(AcquisitionController::tr("the plots keep 1 to 600 s"));
  }
  return true;
}

void LiveTrace::reset(QStringList curve_names, QStringList curve_units) {
  names = std::move(curve_names);
  units = std::move(curve_units);
  time_s.clear();
  values.assign(static_cast<std::size_t>(names.size()), {});
}

void LiveTrace::append(double t_s, const double* row) {
  time_s.push_back(t_s);
  for (std::size_t c = 0; c < values.size(); ++c) values[c].push_back(row[c]);
}

void LiveTrace::trimBefore(double t_s) {
  while (!time_s.empty() && time_s.front() < t_s) {
    time_s.pop_front();
    for (auto& v : values) v.pop_front();
  }
}

AcquisitionController::AcquisitionController(ProcessingState* processing,
                                             SessionController* sessions, QObject* parent)
    : QObject(parent), processing_(processing), sessions_(sessions), connect_job_(this) {
  timer_.setInterval(kFrameIntervalMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &AcquisitionController::tick);
  connect(&connect_job_, &BackgroundJob::failed, this, [this](const Error& error) {
    setState(State::kDisconnected);
    emit failed(error);
  });
  connect(&connect_job_, &BackgroundJob::cancelled, this,
          [this] { setState(State::kDisconnected); });
  // A calibration chosen while running reaches the pipeline at the next start (its filters
  // and state are made for one calibration).
  connect(processing_, &ProcessingState::calibrationChanged, this, [this] {
    if (state_ != State::kRunning) return;
    pipeline_note_ = tr("The calibration changed: it applies from the next Start.");
    emit frame();
  });
}

AcquisitionController::~AcquisitionController() {
  connect_job_.abandon();
  timer_.stop();
  if (acquisition_) acquisition_->requestStop();
  // The recorder ends its file with the stream's end (stopped) before anything goes.
  if (acquisition_) acquisition_->join();
  if (pipeline_) pipeline_->join();
  if (recorder_) recorder_->join();
  recorder_.reset();
  pipeline_.reset();
  acquisition_.reset();
}

Status AcquisitionController::setSettings(const LiveSettings& settings) {
  std::string why;
  if (!settings.isValid(&why)) return Error::usage(why);
  if (state_ != State::kDisconnected) {
    return Error::usage(tr("disconnect the source to change its settings").toStdString());
  }
  settings_ = settings;
  emit settingsChanged();
  return {};
}

QString AcquisitionController::recordingFolder() const {
  if (!settings_.folder.isEmpty()) return settings_.folder;
  return QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
      .filePath(tr("Geste recordings"));
}

bool AcquisitionController::isRecording() const { return recorder_ && recorder_->recording(); }

void AcquisitionController::setState(State state) {
  if (state == state_) return;
  state_ = state;
  emit stateChanged(state_);
}

namespace {

struct Connected {
  std::shared_ptr<acq::Acquisition> acquisition;
  std::optional<Calibration> simulator_truth;
};

}  // namespace

void AcquisitionController::connectSource() {
  if (state_ != State::kDisconnected) return;
  const LiveSettings s = settings_;
  acq::SourceRequest request;
  request.kind = s.kind.toStdString();
  request.argument = s.argument.toStdString();
  request.speed = s.speed;
  if (request.kind == "simulator") {
    request.options.emplace_back("device_seed", std::to_string(s.simulator_device_seed));
  }
  source_text_ = QString::fromStdString(request.text());
  const std::size_t ring = ring_packets_;
  const std::string missing_argument =
      tr("name the device, file or port to read in the box next to the source").toStdString();
  setState(State::kConnecting);
  std::function<Result<std::shared_ptr<Connected>>(const ProgressCallback&)> work =
      [request, s, ring, missing_argument](
          const ProgressCallback&) -> Result<std::shared_ptr<Connected>> {
    // What this machine lacks first (a driver, a library), then what the user left out: the
    // registry's own refusal of a missing argument names the command line's syntax.
    const acq::SourceRegistry& registry = acq::SourceRegistry::builtin();
    if (const acq::SourceFactory* f = registry.find(request.kind)) {
      if (f->available) {
        if (Status ok = f->available(); !ok) return ok.error();
      }
      if (f->needs_argument && request.argument.empty()) return Error::usage(missing_argument);
    }
    auto source = registry.create(request);
    if (!source) return source.error();
    auto* simulator = dynamic_cast<acq::SimulatorSource*>(source->get());
    acq::AcquisitionOptions options;
    options.ring_packets = ring;
    auto acquisition = acq::Acquisition::open(
        std::move(*source),
        [&s](const acq::Source& src) -> Result<acq::AcquisitionConfig> {
          acq::AcquisitionConfig config = src.defaultConfig();
          if (s.rate_hz > 0.0) config.rate_hz = s.rate_hz;
          config.block_period_s = s.block_period_s;
          return config;
        },
        options);
    if (!acquisition) return acquisition.error();
    auto out = std::make_shared<Connected>();
    // Read before the start: after it only the acquisition thread touches the source.
    if (simulator != nullptr && simulator->truth() != nullptr) {
      const sim::Truth& truth = *simulator->truth();
      out->simulator_truth = sim::trueCalibration(truth.device, truth.gravity_mps2);
    }
    out->acquisition = std::shared_ptr<acq::Acquisition>(std::move(*acquisition));
    return out;
  };
  connect_job_.start<std::shared_ptr<Connected>>(
      std::move(work),
      [this](std::shared_ptr<Connected> c) {
        simulator_truth_ = c->simulator_truth;
        onConnected(std::move(c->acquisition));
      },
      {"open this source", "opening the source failed", ""});
}

void AcquisitionController::onConnected(std::shared_ptr<acq::Acquisition> acquisition) {
  acquisition_ = std::move(acquisition);
  const acq::AppliedConfig& applied = acquisition_->applied();
  const acq::DeviceInfo& device = acquisition_->device();
  rate_hz_ = applied.rate_hz;
  channel_names_.clear();
  for (const std::string& name : applied.requested.channelNames()) {
    channel_names_ << QString::fromStdString(name);
  }
  warnings_.clear();
  for (const std::string& w : applied.warnings) warnings_ << WorkbenchWords::render(w);
  QStringList parts{QString::fromStdString(device.model)};
  if (!device.serial_number.empty()) {
    parts << tr("serial number %1").arg(QString::fromStdString(device.serial_number));
  }
  if (!device.description.empty()) parts << QString::fromStdString(device.description);
  parts << tr("%n channel(s)", nullptr, static_cast<int>(channel_names_.size()))
        << tr("%1 Hz").arg(QLocale().toString(rate_hz_, 'g', 6));
  device_text_ = parts.join(QStringLiteral(" · "));
  // The last run's counters stay on show until the next start.
  counters_.configured_rate_hz = rate_hz_;
  setState(State::kConnected);
  emit connected();
}

void AcquisitionController::disconnectSource() {
  if (state_ == State::kRunning) stop();
  connect_job_.abandon();
  acquisition_.reset();
  device_text_.clear();
  simulator_truth_.reset();
  setState(State::kDisconnected);
}

Status AcquisitionController::start() {
  if (state_ != State::kConnected || !acquisition_) {
    Error e = Error::usage(tr("connect a source first").toStdString());
    emit failed(e);
    return e;
  }
  acq::Acquisition& a = *acquisition_;
  view_ = &a.addConsumer("view");
  recorder_consumer_ = &a.addConsumer("recorder");

  // The live pipeline: the Processing section's options, in static mode with causal filters
  // (a live filter cannot look ahead), with the calibration in use.
  pipeline_.reset();
  pipeline_note_.clear();
  if (!processing_->calibration()) {
    pipeline_note_ = tr("No calibration in use: only the volts are shown. Load, compute or "
                        "choose one in the Calibration section, then start again.");
  } else {
    acq::LivePipelineOptions lo;
    lo.processing = processing_->options();
    lo.processing.progress = {};
    lo.processing.mode = pipeline::Mode::kStatic;
    lo.processing.filter.zero_phase = false;
    auto live = acq::LivePipeline::create(a, lo);
    if (live) {
      pipeline_ = std::move(*live);
    } else {
      pipeline_note_ = tr("No calibrated values: %1").arg(WorkbenchWords::render(live.error()));
    }
  }

  const QStringList units(channel_names_.size(), QStringLiteral("V"));
  volts_.reset(channel_names_, units);
  acc_.reset({QStringLiteral("ax"), QStringLiteral("ay"), QStringLiteral("az"),
              QStringLiteral("|a|")},
             QStringList(4, QStringLiteral("m/s²")));
  field_.reset({QStringLiteral("hx"), QStringLiteral("hy"), QStringLiteral("hz"),
                QStringLiteral("|h|")},
               QStringList(4, QString()));
  angles_.reset({tr("roll"), tr("pitch"), tr("yaw")}, QStringList(3, QStringLiteral("deg")));
  last_sample_.reset();
  still_.reset();
  rate_window_.clear();
  stream_end_.reset();
  frames_ = 0;
  latest_time_s_ = 0.0;
  counters_ = LiveCounters{};
  counters_.configured_rate_hz = rate_hz_;

  if (pipeline_) pipeline_->start();
  if (Status s = a.start(); !s) {
    pipeline_.reset();
    acquisition_.reset();
    setState(State::kDisconnected);
    emit failed(s.error());
    return s;
  }
  recorder_ = std::make_unique<RecorderThread>(*recorder_consumer_, rate_hz_, a.startUtc());
  timer_.start();
  setState(State::kRunning);
  emit started();
  return {};
}

void AcquisitionController::stop() {
  if (state_ != State::kRunning) return;
  finishRun(QString(), true);
}

void AcquisitionController::finishRun(const QString& reason, bool reconnect) {
  timer_.stop();
  acquisition_->requestStop();
  acquisition_->join();
  if (pipeline_) pipeline_->join();
  recorder_->join();  // ends a recording with the stream's end
  drainView();
  drainPipeline();
  updateCounters();
  pollRecorder();
  ++frames_;
  emit frame();
  recorder_.reset();
  pipeline_.reset();
  view_ = nullptr;
  recorder_consumer_ = nullptr;
  acquisition_.reset();
  setState(State::kDisconnected);
  emit stopped(reason);
  // An acquisition runs once: the source is opened again for the next start.
  if (reconnect) connectSource();
}

Result<QString> AcquisitionController::startRecording() {
  if (state_ != State::kRunning || !recorder_) {
    Error e = Error::usage(tr("start the acquisition first").toStdString());
    emit recordingFailed(e);
    return e;
  }
  if (recorder_->recording()) return counters_.recording_path;
  const QDir folder(recordingFolder());
  if (!folder.exists() && !QDir().mkpath(folder.absolutePath())) {
    Error e = Error::io(folder.absolutePath().toStdString(),
                        tr("cannot create the recordings' folder (choose another one)").toStdString());
    emit recordingFailed(e);
    return e;
  }
  // A name from the date, never one that exists (the recorder's O_EXCL guards the race).
  const QString stem =
      QStringLiteral("session-") + QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  QString path = folder.filePath(stem + QStringLiteral(".txt"));
  for (int n = 2; QFileInfo::exists(path) ||
                  QFileInfo::exists(QString::fromStdString(acq::sidecarPathFor(path.toStdString())));
       ++n) {
    path = folder.filePath(QStringLiteral("%1-%2.txt").arg(stem).arg(n));
  }

  const acq::Acquisition& a = *acquisition_;
  RecordRequest request;
  request.path = path.toStdString();
  acq::RecordingInfo& info = request.info;
  info.source = source_text_.toStdString();
  info.device = a.device();
  info.channels = a.applied().requested.channelNames();
  const std::vector<acq::ChannelConfig>& scan = a.applied().requested.channels;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const std::vector<std::string>& inputs = info.device.physical_channels;
    info.physical.push_back(!scan[i].physical.empty() || i >= inputs.size() ? scan[i].physical
                                                                            : inputs[i]);
    info.units.push_back("V");
  }
  info.ranges_V = a.applied().ranges_V;
  info.rate_hz = rate_hz_;
  info.warnings = a.applied().warnings;
  if (const auto& calibration = processing_->calibration()) {
    info.calibration = nlohmann::ordered_json::parse(calibrationToJson(*calibration));
    info.calibration_file = processing_->calibrationSource().path.toStdString();
  }
  request.options.format = acq::SessionFormat::kNiText;
  recorder_->arm(std::move(request));
  counters_.recording = true;
  counters_.recording_path = path;
  emit recordingStarted(path);
  return path;
}

void AcquisitionController::stopRecording() {
  if (recorder_) recorder_->disarm();
}

void AcquisitionController::openLastRecording() {
  if (!last_recording_.isEmpty()) sessions_->open(last_recording_);
}

void AcquisitionController::tick() {
  if (!acquisition_) return;
  drainView();
  drainPipeline();
  pollRecorder();
  updateCounters();
  ++frames_;
  emit frame();
  // A stream that ended by itself (a replay's end, an unplug, an error): stop and say why.
  if (!acquisition_->running() && view_->drained()) {
    const std::optional<acq::Event> end = acquisition_->finalEvent();
    QString why;
    if (end && end->kind != acq::EventKind::kStopped) {
      why = QStringLiteral("%1: %2").arg(QString::fromStdString(std::string(acq::eventKindName(end->kind))),
                                         WorkbenchWords::render(end->textView()));
    }
    finishRun(why, true);
  }
}

void AcquisitionController::drainView() {
  if (!view_) return;
  const double fill = static_cast<double>(view_->waiting()) / static_cast<double>(view_->capacity());
  counters_.buffer_fill = fill;  // the fill of this moment, before the drain
  if (recorder_consumer_) {
    counters_.buffer_fill = std::max(counters_.buffer_fill,
                                     static_cast<double>(recorder_consumer_->waiting()) /
                                         static_cast<double>(recorder_consumer_->capacity()));
  }
  row_.resize(static_cast<std::size_t>(channel_names_.size()));
  while (view_->tryPopWith([&](const acq::Packet& p) {
    if (p.kind != acq::PacketKind::kBlock) return;
    const acq::Block& b = p.block;
    if (b.device_buffer_fill >= 0.0f) {
      counters_.buffer_fill = std::max(counters_.buffer_fill, static_cast<double>(b.device_buffer_fill));
    }
    for (std::uint32_t s = 0; s < b.scans; ++s) {
      for (std::uint32_t c = 0; c < b.channels && c < row_.size(); ++c) row_[c] = b.at(s, c);
      const double t = static_cast<double>(b.first_sample_index + s) / rate_hz_;
      volts_.append(t, row_.data());
      latest_time_s_ = std::max(latest_time_s_, t);
    }
    rate_window_.emplace_back(b.host_receive_ns, b.endSampleIndex());
  })) {
  }
  while (!rate_window_.empty() &&
         rate_window_.back().first - rate_window_.front().first > kRateWindowNs) {
    rate_window_.pop_front();
  }
  volts_.trimBefore(latest_time_s_ - settings_.history_s);
}

void AcquisitionController::drainPipeline() {
  if (!pipeline_) return;
  pipeline::LiveSample s;
  while (pipeline_->samples().tryPop(s)) {
    const double acc[4] = {s.acc_mps2.x(), s.acc_mps2.y(), s.acc_mps2.z(), s.acc_norm_mps2};
    const double field[4] = {s.field.x(), s.field.y(), s.field.z(), s.field_norm};
    const double angles[3] = {s.roll_deg, s.pitch_deg, s.yaw_deg};
    acc_.append(s.time_s, acc);
    field_.append(s.time_s, field);
    angles_.append(s.time_s, angles);
    last_sample_ = s;
  }
  pipeline::StillVerdict v;
  while (pipeline_->still().tryPop(v)) still_ = v.still;
  const double from = latest_time_s_ - settings_.history_s;
  acc_.trimBefore(from);
  field_.trimBefore(from);
  angles_.trimBefore(from);
}

void AcquisitionController::pollRecorder() {
  if (!recorder_) return;
  for (RecordOutcome& o : recorder_->takeOutcomes()) {
    if (o.error) {
      emit recordingFailed(*o.error);
      if (!o.created) {  // nothing was written: no file to show or open
        counters_.recording_path.clear();
        continue;
      }
    }
    last_recording_ = o.path;
    emit recordingFinished(o.path, QString::fromStdString(std::string(acq::endReasonName(o.reason))));
  }
}

void AcquisitionController::updateCounters() {
  if (!acquisition_) return;
  LiveCounters& c = counters_;
  const acq::AcquisitionStats stats = acquisition_->stats();
  c.samples = stats.next_sample_index;
  c.device_dropped = stats.device_gap_samples;
  c.recorder_dropped = recorder_consumer_ ? recorder_consumer_->droppedSamples() : 0;
  c.display_dropped = (view_ ? view_->droppedSamples() : 0) +
                      (pipeline_ ? pipeline_->viewOverruns() : 0);
  if (pipeline_) c.display_dropped += pipeline_->droppedBlocks();
  c.dropped = c.device_dropped + c.recorder_dropped + c.display_dropped;
  if (rate_window_.size() >= 2) {
    const double span_s = 1e-9 * static_cast<double>(rate_window_.back().first -
                                                     rate_window_.front().first);
    if (span_s >= kMinRateSpanS) {
      c.rate_hz = static_cast<double>(rate_window_.back().second - rate_window_.front().second) /
                  span_s;
    }
  }
  c.latency_p99_s = pipeline_ ? pipeline_->latency().quantile(0.99) : 0.0;
  c.recording = recorder_ && recorder_->recording();
  if (recorder_) {
    c.recorded_samples = recorder_->samples();
    c.recording_s = rate_hz_ > 0.0 ? static_cast<double>(c.recorded_samples) / rate_hz_ : 0.0;
  }
  if (!c.recording_path.isEmpty()) c.recording_bytes = QFileInfo(c.recording_path).size();
  const QStorageInfo storage(QDir(recordingFolder()).exists() ? recordingFolder() : QDir::homePath());
  c.disk_free_bytes = storage.isValid() ? storage.bytesAvailable() : -1;
}

}  // namespace geste::app
