#pragma once
// The crash-safe recorder: a consumer that appends every block to a session file the readers
// open (NI text as NI MAX writes it, or LabVIEW .lvm) and keeps a JSON sidecar next to it
// (SESSION.meta.json, docs/acquisition.md "The sidecar"). Its guarantees:
//
// - Never overwrites: the session and the sidecar are created with O_EXCL; an existing path
//   is an error before anything is written.
// - Nothing older than flush_interval_s (25 ms) is only in this process: rows are handed to
//   the OS at least that often, so a killed recorder (SIGKILL, a crash) loses the last
//   25-50 ms (100 ms at most with the machine's scheduling delays); fdatasync at least every
//   sync_interval_s (100 ms) puts them on the disk against a power cut.
// - The file always ends on a whole row, even when the process dies inside a write: a row
//   never straddles a page boundary of the file (the row before is padded with spaces, which
//   every reader trims), and a write is cut by a fatal signal only at a page boundary, so
//   the LVM reader (which refuses a cut last line) opens a killed recording too.
// - The sidecar is rewritten atomically (temporary + rename) at least every
//   sidecar_interval_s and at every gap, so it is always whole; end_reason stays null until
//   finish(), which is how a reader tells an interrupted recording from a complete one.
// - The consumer's thread never waits for the disk: fdatasync and the sidecar's atomic
//   rewrite (whose fsync can take tens of ms) run on the recorder's own disk thread, so the
//   ring keeps draining while the disk is busy; only write(2) into the page cache is left on
//   the consumer's thread.
// - Gaps in the device's sample index (lost by the device, the link, or this recorder's own
//   ring) become entries of the sidecar's `gaps` with their time and size; the rows keep
//   their true times, so the file's time column shows the hole too.
//
// Called from one thread (the consumer's); no allocation per block once the row buffer has
// grown.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "acquisition/block.h"
#include "acquisition/source.h"
#include "core/common/result.h"
#include "core/io/lvm_writer.h"
#include "core/io/ni_text_writer.h"

namespace geste::acq {

enum class SessionFormat : std::uint8_t { kNiText, kLvm };
std::string_view sessionFormatName(SessionFormat format);  // "ni-text" | "lvm"
Result<SessionFormat> parseSessionFormat(std::string_view name);

// Why a recording ended: the sidecar's end_reason.
enum class EndReason : std::uint8_t {
  kDuration,    // the requested duration was reached
  kStopped,     // the user stopped it (Ctrl+C, the Stop button)
  kDeviceLost,  // the device was unplugged or stopped answering
  kError,       // the source or the recorder failed
  kSourceEnd,   // a finite source delivered everything (a replay reached its file's end)
};
// "duration" | "stopped" | "device-lost" | "error" | "source-end"
std::string_view endReasonName(EndReason reason);

// What the sidecar says about the recording, fixed at its start.
struct RecordingInfo {
  std::string source;  // the --source text: "simulator:static", "replay:FILE", "nidaqmx:Dev1"
  DeviceInfo device;
  std::vector<std::string> channels;  // names, in scan order ("ax" ... "vcc")
  std::vector<std::string> units;     // per channel ("V"); empty = "V"
  std::vector<std::string> physical;  // the device's inputs ("AIN0"); may be empty
  std::vector<double> ranges_V;       // per channel ± [V]; may be empty
  double rate_hz = 0.0;               // the applied scan rate [Hz]
  std::chrono::system_clock::time_point start_utc{};  // when sample 0 was taken
  // The calibration in use, as its JSON (what the workbench or --calibration loaded), with
  // the file it came from; absent: none.
  std::optional<nlohmann::ordered_json> calibration;
  std::string calibration_file;
  std::vector<std::string> warnings;  // e.g. the source's coercions (AppliedConfig::warnings)
};

struct RecorderOptions {
  SessionFormat format = SessionFormat::kNiText;
  io::NiTextVariant variant = io::NiTextVariant::kEnglish;  // NI text only
  int value_decimals = 7;  // digits of the volts; 7 carries a 16-bit ±10 V code; −1 shortest
  // Rows handed to the OS at least this often [s]: a write(2) costs a few µs, and half the
  // 100 ms budget is left for the consumer's own delays (block period, scheduling).
  double flush_interval_s = 0.025;
  double sync_interval_s = 0.1;      // fdatasync at least this often [s]; 0 = only at the end
  double sidecar_interval_s = 0.5;   // the sidecar rewritten at least this often [s]
  // Samples with index below this are recorded, then complete() is true (--duration).
  std::optional<std::uint64_t> end_sample_index;

  bool isValid(std::string* why) const;
};

// One hole in the recorded sample index.
struct RecordedGap {
  std::uint64_t first_index = 0;  // the first missing sample
  double time_s = 0.0;        // its time [s]
  std::uint64_t samples = 0;  // how many are missing
  bool overrun = false;       // this recorder's ring was full (else: the device or link)
};

class Recorder {
 public:
  // Creates SESSION and SESSION.meta.json (both must not exist; the folder must), writes the
  // header and the first sidecar. Errors (kIo): the path exists, the folder is not writable.
  static Result<std::unique_ptr<Recorder>> create(const std::string& path, RecordingInfo info,
                                                  const RecorderOptions& options);
  // Finishes with kError ("the recorder was closed without an end") if finish() was not
  // called, so the file and the sidecar are always left consistent.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Appends the block's scans (those below end_sample_index). A jump of first_sample_index
  // is recorded as a gap; a jump of the sequence number with it marks the gap an overrun.
  // A scan with a non-finite value is left out (a gap of one sample, warned once).
  Status append(const Block& block);
  // A non-final event (gap, overflow, warning): kept in the sidecar's `events`.
  void note(const Event& event);
  // Writes out what is due now: rows (flush_interval_s), fdatasync, the sidecar.
  Status tick();
  // The end_sample_index has been reached.
  bool complete() const { return complete_; }
  // Writes everything, syncs, closes the file and writes the final sidecar. Idempotent.
  Status finish(EndReason reason, std::string_view message = {});

  const std::string& path() const { return path_; }
  const std::string& sidecarPath() const { return sidecar_path_; }
  std::uint64_t samples() const { return samples_; }  // rows written (or pending)
  std::uint64_t droppedSamples() const { return dropped_; }
  const std::vector<RecordedGap>& gaps() const { return gaps_; }
  // The current sidecar object (what was or will be written next).
  nlohmann::ordered_json sidecar() const;

 private:
  Recorder() = default;
  Status appendRow(std::uint64_t index, const double* values, std::size_t channels);
  Status writePending(bool all);
  Status writeSidecarText(const std::string& text);
  void handSidecarToDisk();
  void diskLoop();
  void stopDisk();
  void addGap(std::uint64_t from, std::uint64_t to, bool overrun);

  std::string path_, sidecar_path_;
  RecordingInfo info_;
  RecorderOptions options_;
  io::NiTextWriteOptions ni_;
  io::LvmWriteOptions lvm_;
  int fd_ = -1;
  std::size_t page_bytes_ = 4096;
  std::string pending_;          // bytes not yet written, the last row last
  std::size_t last_row_begin_ = 0;  // where the last row starts in pending_ (npos-like: size)
  bool has_last_row_ = false;
  std::uint64_t file_bytes_ = 0;  // written + pending
  std::vector<double> row_;
  std::uint64_t samples_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t next_index_ = 0;
  std::optional<std::uint64_t> last_sequence_;
  std::vector<RecordedGap> gaps_;
  std::uint64_t non_finite_ = 0;
  nlohmann::ordered_json events_ = nlohmann::ordered_json::array();
  bool complete_ = false;
  bool finished_ = false;
  std::optional<EndReason> end_reason_;
  std::string end_message_;
  std::chrono::system_clock::time_point end_utc_{};
  std::chrono::steady_clock::time_point last_flush_, last_sidecar_;
  bool sidecar_dirty_ = false;
  // The disk thread: fdatasync every sync_interval_s and the sidecar snapshots handed over
  // by tick(). The mutex guards the three fields below it (none is on the rows' path).
  std::thread disk_;
  std::mutex disk_mutex_;
  std::condition_variable disk_wake_;
  bool disk_stop_ = false;
  std::optional<std::string> sidecar_pending_;
  std::optional<Error> disk_error_;
};

// "SESSION.meta.json".
std::string sidecarPathFor(const std::string& session_path);
// UTC as "YYYY-MM-DDTHH:MM:SS.mmmZ" and local time as "YYYY-MM-DDTHH:MM:SS.mmm+HH:MM".
std::string utcTimestamp(std::chrono::system_clock::time_point t);
std::string localTimestamp(std::chrono::system_clock::time_point t);

}  // namespace geste::acq
