#pragma once
// AcquisitionController: the workbench's live acquisition (docs/acquisition.md, "In the
// workbench"). It opens a source of acq::SourceRegistry::builtin() (the simulator and the
// replay need no hardware; a device source that cannot be opened says in one line what is
// missing), runs its acquisition thread, the live pipeline (the core's static mode run
// incrementally with the calibration of ProcessingState: calibrated values, roll/pitch/yaw,
// still verdicts) and a recorder thread writing through the crash-safe acq::Recorder, and
// publishes what the live panel shows.
//
//   acquisition thread --ring--> recorder thread (acq::Recorder while recording)
//                      --ring--> live pipeline thread --ring of LiveSample--+
//                      --ring--> (raw volts) -----------------------------+--> GUI timer
//
// The GUI never gets a signal per sample: a QTimer on the GUI thread (kFrameInterval, 40 per
// second) pops the view's rings into the history (the last history_s seconds of every curve,
// kept here so a view re-made on a language change shows the same curves), computes the
// counters, and emits frame() once. A slow GUI loses only display samples of its own rings,
// counted and shown; the recorder and the pipeline have rings of their own.
//
// The recorder runs on its own thread rather than the GUI timer's: a GUI busy for a moment
// (a window rebuilt, a big redraw) would otherwise hold the rows back past the recorder's
// 100 ms crash promise, and write(2) may block on a busy disk. A recording starts at the next
// block after Record: its sample 0 is that block's first scan (the file's time starts at 0,
// its start_utc is the acquisition's start plus that scan's time).
//
// Life cycle: disconnected --connectSource()--> connecting --> connected --start()--> running
// --stop()--> connected (the source is opened again, ready for the next start: an
// acquisition runs once) --disconnectSource()--> disconnected. A stream that ends by itself
// (a replay's end, an unplugged device, an error) stops the same way and says why.
// Connecting runs on a BackgroundJob: a serial board is waited for up to 2 s.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "ui/controllers/background_job.h"
#include "core/common/error.h"
#include "core/model/calibration.h"
#include "core/pipeline/live_static.h"

namespace geste::acq {
class Acquisition;
class Consumer;
class LivePipeline;
}  // namespace geste::acq

namespace geste::app {

class ProcessingState;
class SessionController;
class RecorderThread;

// What the user chose in the live panel.
struct LiveSettings {
  QString kind = QStringLiteral("simulator");  // a SourceRegistry kind
  // What follows the kind: the simulator's scenario ("" = static), the replay's file, a
  // LabJack serial number, a DAQmx device ("Dev1"), a serial port.
  QString argument;
  double rate_hz = 200.0;          // scan rate [Hz]; 0 = the source's own (a replay: the file's)
  double block_period_s = 0.002;   // the latency the source aims at [s] (AcquisitionConfig)
  double speed = 1.0;              // simulator and replay: times real time [-]
  // The simulator's medallion: 2007 is the bundled samples' device, so
  // data/calibration-tumble.truth-calibration.json is its true calibration.
  std::uint64_t simulator_device_seed = 2007;
  QString folder;                  // where recordings go ("" = the default folder)
  double history_s = 10.0;         // seconds of every curve kept for the scrolling plots [s]

  bool isValid(std::string* why) const;
};

// The counters of the live panel (docs/workbench.md: always visible, a loss turns red).
struct LiveCounters {
  double rate_hz = 0.0;           // measured over the last ~2 s of blocks [Hz]; 0 = not yet
  double configured_rate_hz = 0.0;  // what the device applies [Hz]
  std::uint64_t samples = 0;      // scans read since the start
  // Samples lost anywhere: by the device or its link (gaps, overflows), or refused by the
  // recorder's, the pipeline's or the view's full ring. 0 on a healthy run.
  std::uint64_t dropped = 0;
  std::uint64_t device_dropped = 0;     // of which by the device or its link
  std::uint64_t recorder_dropped = 0;   // of which the recorder's ring refused
  std::uint64_t display_dropped = 0;    // of which only the display lost (view rings)
  double buffer_fill = 0.0;       // the fullest ring or device buffer, 0..1
  bool recording = false;
  QString recording_path;
  std::uint64_t recorded_samples = 0;  // rows of the recording so far
  double recording_s = 0.0;       // recorded_samples / rate [s]
  qint64 recording_bytes = 0;     // the file's size on the disk [B]
  qint64 disk_free_bytes = -1;    // left in the recordings' folder [B]; -1 unknown
  double latency_p99_s = 0.0;     // block arrival -> attitude available, 99th percentile [s]
};

// The last history_s seconds of a few curves on one time base (stream time [s]).
struct LiveTrace {
  QStringList names;
  QStringList units;
  std::deque<double> time_s;
  std::vector<std::deque<double>> values;  // one per name, as long as time_s

  void reset(QStringList curve_names, QStringList curve_units);
  void append(double t_s, const double* row);
  void trimBefore(double t_s);
  bool empty() const { return time_s.empty(); }
};

class AcquisitionController : public QObject {
  Q_OBJECT

 public:
  enum class State { kDisconnected, kConnecting, kConnected, kRunning };
  Q_ENUM(State)

  // How often the views are fed: 40 frames a second (≥ 30 with a late tick) [ms].
  static constexpr int kFrameIntervalMs = 25;

  AcquisitionController(ProcessingState* processing, SessionController* sessions,
                        QObject* parent = nullptr);
  ~AcquisitionController() override;  // stops everything, ends a recording cleanly

  const LiveSettings& settings() const { return settings_; }
  // Used at the next connect (refused while connected: the source is opened with them).
  Status setSettings(const LiveSettings& settings);
  // The recordings' folder: settings().folder, or Documents/Geste recordings.
  QString recordingFolder() const;

  State state() const { return state_; }
  bool isRecording() const;

  // Opens and configures the source (on a worker). connected() or failed(error).
  void connectSource();
  void disconnectSource();
  // Starts the acquisition, the live pipeline (when a calibration is in use) and the
  // recorder thread. Errors are emitted as failed() and returned.
  Status start();
  // Stops everything (a recording ends with "stopped"), then opens the source again.
  void stop();
  // Records from the next block into a new file of the folder, named by the date and never
  // reused (session-YYYYMMDD-HHMMSS[-N].txt, NI text). Returns the path.
  Result<QString> startRecording();
  void stopRecording();
  // The last finished recording ("" before the first), and opening it in the analysis view.
  QString lastRecording() const { return last_recording_; }
  void openLastRecording();

  // What the source is once connected: "medallion simulator · scenario static · 7 channels ·
  // 200 Hz"; "" when disconnected.
  QString deviceText() const { return device_text_; }
  QStringList channelNames() const { return channel_names_; }
  // Why there are no calibrated values (no calibration, the pipeline refused the options),
  // or what applies only at the next start; "" when the pipeline runs with the calibration.
  QString pipelineNote() const { return pipeline_note_; }
  // The source's coercions (a rate rounded to the device's clock) and other warnings.
  QStringList warnings() const { return warnings_; }
  // The simulator's true calibration once connected to it (from its device truth), else none.
  const std::optional<Calibration>& simulatorTruth() const { return simulator_truth_; }

  const LiveCounters& counters() const { return counters_; }
  const LiveTrace& volts() const { return volts_; }            // the channels [V]
  const LiveTrace& acceleration() const { return acc_; }       // ax ay az |a| [m/s²]
  const LiveTrace& field() const { return field_; }            // hx hy hz |h| [normalised]
  const LiveTrace& angles() const { return angles_; }          // roll pitch yaw [deg]
  // The newest sample of the pipeline and the newest still verdict.
  const std::optional<pipeline::LiveSample>& lastSample() const { return last_sample_; }
  std::optional<bool> still() const { return still_; }
  // Frames published since the start, and the stream time of the newest sample [s].
  std::uint64_t frames() const { return frames_; }
  double latestTime() const { return latest_time_s_; }

  // The view's own ring sizes, for tests of a stalled display (packets).
  void setRingPackets(std::size_t packets) { ring_packets_ = packets; }

 signals:
  void stateChanged(geste::app::AcquisitionController::State state);
  void settingsChanged();
  void connected();
  void started();
  void stopped(const QString& reason);  // "" for a stop asked by the user
  void failed(const geste::Error& error);
  void frame();                          // new samples and counters, at most every 25 ms
  void recordingStarted(const QString& path);
  void recordingFinished(const QString& path, const QString& end_reason);
  void recordingFailed(const geste::Error& error);

 private:
  void setState(State state);
  void onConnected(std::shared_ptr<acq::Acquisition> acquisition);
  void tick();
  void drainView();
  void drainPipeline();
  void pollRecorder();
  void updateCounters();
  void finishRun(const QString& reason, bool reconnect);

  ProcessingState* processing_;
  SessionController* sessions_;
  LiveSettings settings_;
  State state_ = State::kDisconnected;
  BackgroundJob connect_job_;
  QTimer timer_;
  std::size_t ring_packets_ = 1024;

  std::shared_ptr<acq::Acquisition> acquisition_;
  acq::Consumer* view_ = nullptr;
  acq::Consumer* recorder_consumer_ = nullptr;
  std::unique_ptr<acq::LivePipeline> pipeline_;
  std::unique_ptr<RecorderThread> recorder_;
  double rate_hz_ = 0.0;
  QString source_text_;

  QString device_text_;
  QStringList channel_names_;
  QString pipeline_note_;
  QStringList warnings_;
  std::optional<Calibration> simulator_truth_;
  QString last_recording_;

  LiveCounters counters_;
  LiveTrace volts_, acc_, field_, angles_;
  std::optional<pipeline::LiveSample> last_sample_;
  std::optional<bool> still_;
  std::uint64_t frames_ = 0;
  double latest_time_s_ = 0.0;
  // (host receive time [ns], one past the block's last sample index) of the last ~2 s.
  std::deque<std::pair<std::int64_t, std::uint64_t>> rate_window_;
  std::uint64_t view_gap_samples_ = 0;  // index jumps the view saw from its own overruns
  std::optional<std::uint64_t> view_next_index_, view_last_sequence_;
  std::optional<Error> stream_end_;     // a final event other than a stop
  std::vector<double> row_;
};

}  // namespace geste::app
