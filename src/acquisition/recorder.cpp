#include "acquisition/recorder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "core/common/version.h"
#include "core/io/atomic_file.h"
#include "core/model/session.h"

namespace geste::acq {
namespace {

std::string errnoText(int error) { return std::strerror(error); }

struct BrokenDown {
  std::tm tm{};
  int millisecond = 0;
  long offset_s = 0;  // local offset from UTC [s]
};

BrokenDown breakDown(std::chrono::system_clock::time_point t, bool local) {
  using namespace std::chrono;
  const auto ms = duration_cast<milliseconds>(t.time_since_epoch()).count();
  std::time_t seconds = static_cast<std::time_t>(ms / 1000);
  int millisecond = static_cast<int>(ms % 1000);
  if (millisecond < 0) {
    millisecond += 1000;
    --seconds;
  }
  BrokenDown b;
  b.millisecond = millisecond;
  if (local) {
    localtime_r(&seconds, &b.tm);
    b.offset_s = b.tm.tm_gmtoff;
  } else {
    gmtime_r(&seconds, &b.tm);
  }
  return b;
}

std::string isoDateTime(const BrokenDown& b) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03d", b.tm.tm_year + 1900,
                b.tm.tm_mon + 1, b.tm.tm_mday, b.tm.tm_hour, b.tm.tm_min, b.tm.tm_sec,
                b.millisecond);
  return buf;
}

// Digits of the time column: 6 (NI MAX's) or more at rates where 1 µs does not resolve a step.
int timeDecimals(double rate_hz) {
  return std::clamp(static_cast<int>(std::ceil(std::log10(rate_hz))) + 2, 6, 12);
}

Status writeAll(int fd, const char* data, std::size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error::io(path, "cannot write the recording: " + errnoText(errno));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return {};
}

}  // namespace

std::string_view sessionFormatName(SessionFormat format) {
  return format == SessionFormat::kLvm ? "lvm" : "ni-text";
}

Result<SessionFormat> parseSessionFormat(std::string_view name) {
  if (name == "ni-text") return SessionFormat::kNiText;
  if (name == "lvm") return SessionFormat::kLvm;
  return Error::usage("--format: expected ni-text or lvm, found " + quoteFound(name));
}

std::string_view endReasonName(EndReason reason) {
  switch (reason) {
    case EndReason::kDuration: return "duration";
    case EndReason::kStopped: return "stopped";
    case EndReason::kDeviceLost: return "device-lost";
    case EndReason::kError: return "error";
    case EndReason::kSourceEnd: return "source-end";
  }
  return "error";
}

std::string sidecarPathFor(const std::string& session_path) { return session_path + ".meta.json"; }

std::string utcTimestamp(std::chrono::system_clock::time_point t) {
  return isoDateTime(breakDown(t, false)) + "Z";
}

std::string localTimestamp(std::chrono::system_clock::time_point t) {
  const BrokenDown b = breakDown(t, true);
  const long minutes = std::labs(b.offset_s) / 60;
  char zone[48];
  std::snprintf(zone, sizeof zone, "%c%02ld:%02ld", b.offset_s < 0 ? '-' : '+', minutes / 60,
                minutes % 60);
  return isoDateTime(b) + zone;
}

bool RecorderOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (value_decimals < -1 || value_decimals > 17) return fail("decimals must be in [-1, 17]");
  // The crash guarantee: nothing older than 100 ms may be only in this process.
  if (!(flush_interval_s > 0.0) || flush_interval_s > 0.1) {
    return fail("the flush interval must be in (0, 0.1] s");
  }
  if (!(sync_interval_s >= 0.0) || !std::isfinite(sync_interval_s)) {
    return fail("the sync interval must be a finite number of seconds >= 0");
  }
  if (!(sidecar_interval_s > 0.0) || !std::isfinite(sidecar_interval_s)) {
    return fail("the sidecar interval must be a positive number of seconds");
  }
  return true;
}

Result<std::unique_ptr<Recorder>> Recorder::create(const std::string& path, RecordingInfo info,
                                                   const RecorderOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (info.channels.empty() || info.channels.size() > kMaxChannels) {
    return Error::usage("a recording needs 1 to " + std::to_string(kMaxChannels) + " channels");
  }
  if (!(info.rate_hz > 0.0) || !std::isfinite(info.rate_hz)) {
    return Error::usage("a recording needs a positive sample rate");
  }
  std::unique_ptr<Recorder> r(new Recorder());
  r->path_ = path;
  r->sidecar_path_ = sidecarPathFor(path);
  r->info_ = std::move(info);
  r->options_ = options;
  r->row_.resize(r->info_.channels.size());
  const long page = ::sysconf(_SC_PAGESIZE);
  r->page_bytes_ = page > 0 ? static_cast<std::size_t>(page) : 4096;

  // Never overwrite: both files are created exclusively, the sidecar first being checked so
  // that a refusal leaves nothing behind.
  std::error_code ec;
  if (std::filesystem::exists(r->sidecar_path_, ec)) {
    return Error::io(r->sidecar_path_, "the file exists: a recording never overwrites a file "
                                       "(choose another name or move it away)");
  }
  r->fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (r->fd_ < 0) {
    const int e = errno;
    if (e == EEXIST) {
      return Error::io(path, "the file exists: a recording never overwrites a file (choose "
                             "another name or move it away)");
    }
    return Error::io(path, "cannot create the recording: " + errnoText(e));
  }
  const int sidecar_fd =
      ::open(r->sidecar_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (sidecar_fd < 0) {
    const int e = errno;
    ::close(r->fd_);
    r->fd_ = -1;
    ::unlink(path.c_str());  // ours, and still empty
    return Error::io(r->sidecar_path_, e == EEXIST ? std::string("the file exists: a recording "
                                                                 "never overwrites a file")
                                                   : "cannot create the sidecar: " + errnoText(e));
  }
  ::close(sidecar_fd);

  // The header: the start as local time (what NI MAX writes), the rate, the channels.
  const BrokenDown local = breakDown(r->info_.start_utc, true);
  std::vector<Channel> channels;
  for (std::size_t c = 0; c < r->info_.channels.size(); ++c) {
    Channel ch;
    ch.name = r->info_.channels[c];
    ch.unit = c < r->info_.units.size() && !r->info_.units[c].empty() ? r->info_.units[c] : "V";
    channels.push_back(std::move(ch));
  }
  const int time_decimals = timeDecimals(r->info_.rate_hz);
  std::string header;
  if (options.format == SessionFormat::kNiText) {
    io::NiTextWriteOptions& ni = r->ni_;
    ni.variant = options.variant;
    ni.task_name = "geste record " + r->info_.source;
    ni.year = local.tm.tm_year + 1900;
    ni.month = local.tm.tm_mon + 1;
    ni.day = local.tm.tm_mday;
    ni.hour = local.tm.tm_hour;
    ni.minute = local.tm.tm_min;
    ni.second = std::min(local.tm.tm_sec, 60);
    ni.millisecond = local.millisecond;
    ni.value_decimals = options.value_decimals;
    ni.time_decimals = time_decimals;
    header = io::niTextHeader(channels, r->info_.rate_hz, ni);
  } else {
    io::LvmWriteOptions& lvm = r->lvm_;
    lvm.year = local.tm.tm_year + 1900;
    lvm.month = local.tm.tm_mon + 1;
    lvm.day = local.tm.tm_mday;
    lvm.hour = local.tm.tm_hour;
    lvm.minute = local.tm.tm_min;
    lvm.second = std::min(local.tm.tm_sec, 60);
    lvm.millisecond = local.millisecond;
    lvm.value_decimals = options.value_decimals;
    lvm.time_decimals = time_decimals;
    header = io::lvmHeader(channels, r->info_.rate_hz, lvm);
  }
  if (Status s = writeAll(r->fd_, header.data(), header.size(), path); !s) return s.error();
  r->file_bytes_ = header.size();
  ::fdatasync(r->fd_);
  const auto now = std::chrono::steady_clock::now();
  r->last_flush_ = r->last_sidecar_ = now;
  if (Status s = r->writeSidecarText(r->sidecar().dump(2) + "\n"); !s) return s.error();
  r->disk_ = std::thread([rec = r.get()] { rec->diskLoop(); });
  return r;
}

Recorder::~Recorder() {
  if (!finished_ && fd_ >= 0) (void)finish(EndReason::kError, "the recorder was closed without an end");
  stopDisk();
  if (fd_ >= 0) ::close(fd_);
}

void Recorder::diskLoop() {
  using Clock = std::chrono::steady_clock;
  const bool sync = options_.sync_interval_s > 0.0;
  const auto sync_every = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(sync ? options_.sync_interval_s : 1.0));
  auto next_sync = Clock::now() + sync_every;
  std::unique_lock<std::mutex> lock(disk_mutex_);
  while (!disk_stop_) {
    disk_wake_.wait_until(lock, next_sync, [this] { return disk_stop_ || sidecar_pending_; });
    if (disk_stop_) break;
    std::optional<std::string> text = std::move(sidecar_pending_);
    sidecar_pending_.reset();
    lock.unlock();
    std::optional<Error> error;
    if (sync && Clock::now() >= next_sync) {
      if (::fdatasync(fd_) != 0) {
        error = Error::io(path_, "cannot sync the recording: " + errnoText(errno));
      }
      next_sync = Clock::now() + sync_every;
    }
    if (text) {
      if (Status s = writeSidecarText(*text); !s) error = s.error();
    }
    lock.lock();
    if (error && !disk_error_) disk_error_ = std::move(error);
  }
}

void Recorder::stopDisk() {
  if (!disk_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(disk_mutex_);
    disk_stop_ = true;
  }
  disk_wake_.notify_one();
  disk_.join();
}

void Recorder::addGap(std::uint64_t from, std::uint64_t to, bool overrun) {
  if (to <= from) return;
  if (!gaps_.empty()) {
    RecordedGap& last = gaps_.back();
    if (last.first_index + last.samples == from && last.overrun == overrun) {
      last.samples += to - from;  // adjacent holes of one cause are one gap
      dropped_ += to - from;
      sidecar_dirty_ = true;
      return;
    }
  }
  gaps_.push_back({from, static_cast<double>(from) / info_.rate_hz, to - from, overrun});
  dropped_ += to - from;
  sidecar_dirty_ = true;
}

Status Recorder::appendRow(std::uint64_t index, const double* values, std::size_t channels) {
  for (std::size_t c = 0; c < channels; ++c) {
    if (!std::isfinite(values[c])) {
      if (non_finite_++ == 0) {
        info_.warnings.push_back("samples with a value that is not a finite number were left out "
                                 "(first at t = " +
                                 std::to_string(static_cast<double>(index) / info_.rate_hz) +
                                 " s); they are counted in gaps");
      }
      addGap(index, index + 1, false);
      return {};
    }
    row_[c] = values[c];
  }
  const std::size_t begin = pending_.size();
  const double time_s = static_cast<double>(index) / info_.rate_hz;
  if (options_.format == SessionFormat::kNiText) {
    io::appendNiTextRow(pending_, time_s, row_, ni_);
  } else {
    io::appendLvmRow(pending_, time_s, row_, lvm_);
  }
  const std::size_t row_bytes = pending_.size() - begin;
  // Keep rows off the page boundaries: when this row would straddle one, the previous row
  // (still pending: the last row is always held back) is padded with spaces up to it.
  const std::size_t in_page = static_cast<std::size_t>(file_bytes_ % page_bytes_);
  if (in_page != 0 && in_page + row_bytes > page_bytes_ && has_last_row_ &&
      row_bytes <= page_bytes_) {
    const std::size_t pad = page_bytes_ - in_page;
    const bool crlf = options_.format == SessionFormat::kNiText &&
                      options_.variant == io::NiTextVariant::kFrench;
    const std::size_t eol_at = begin - (crlf ? 2 : 1);  // the previous row's line end
    pending_.insert(eol_at, pad, ' ');
    file_bytes_ += pad;
  }
  last_row_begin_ = pending_.size() - row_bytes;
  has_last_row_ = true;
  file_bytes_ += row_bytes;
  ++samples_;
  return {};
}

Status Recorder::append(const Block& block) {
  if (finished_ || complete_) return {};
  const std::size_t channels = info_.channels.size();
  if (block.channels != channels) {
    return Error::processing("a block of " + std::to_string(block.channels) +
                             " channels reached a recording of " + std::to_string(channels));
  }
  const std::uint64_t end = options_.end_sample_index.value_or(UINT64_MAX);
  if (block.first_sample_index > next_index_) {
    const bool overrun = last_sequence_ && block.sequence != *last_sequence_ + 1;
    addGap(next_index_, std::min(block.first_sample_index, end), overrun);
    next_index_ = block.first_sample_index;
  }
  last_sequence_ = block.sequence;
  for (std::uint32_t s = 0; s < block.scans; ++s) {
    const std::uint64_t index = block.first_sample_index + s;
    if (index < next_index_) continue;  // already recorded (never from a well-behaved source)
    if (index >= end) break;
    if (Status st = appendRow(index, block.volts.data() + static_cast<std::size_t>(s) * channels,
                              channels);
        !st) {
      return st;
    }
    next_index_ = index + 1;
  }
  if (next_index_ >= end) complete_ = true;
  return {};
}

void Recorder::note(const Event& event) {
  nlohmann::ordered_json e;
  e["kind"] = std::string(eventKindName(event.kind));
  e["time_s"] = static_cast<double>(event.sample_index) / info_.rate_hz;
  e["samples"] = event.samples;
  e["text"] = std::string(event.textView());
  if (event.device_code != 0) e["device_code"] = event.device_code;
  events_.push_back(std::move(e));
  sidecar_dirty_ = true;
}

Status Recorder::writePending(bool all) {
  const std::size_t n = all || !has_last_row_ ? pending_.size() : last_row_begin_;
  if (n == 0) return {};
  if (Status s = writeAll(fd_, pending_.data(), n, path_); !s) return s;
  pending_.erase(0, n);
  if (all) has_last_row_ = false;
  last_row_begin_ = 0;
  return {};
}

void Recorder::handSidecarToDisk() {
  std::string text = sidecar().dump(2) + "\n";
  {
    std::lock_guard<std::mutex> lock(disk_mutex_);
    sidecar_pending_ = std::move(text);  // an older snapshot not yet written is replaced
  }
  disk_wake_.notify_one();
  last_sidecar_ = std::chrono::steady_clock::now();
  sidecar_dirty_ = false;
}

Status Recorder::tick() {
  if (finished_) return {};
  {
    std::lock_guard<std::mutex> lock(disk_mutex_);
    if (disk_error_) return *disk_error_;
  }
  const auto now = std::chrono::steady_clock::now();
  using Seconds = std::chrono::duration<double>;
  if (Seconds(now - last_flush_).count() >= options_.flush_interval_s) {
    if (Status s = writePending(false); !s) return s;
    last_flush_ = now;
  }
  if (sidecar_dirty_ || Seconds(now - last_sidecar_).count() >= options_.sidecar_interval_s) {
    handSidecarToDisk();
  }
  return {};
}

Status Recorder::finish(EndReason reason, std::string_view message) {
  if (finished_) return {};
  finished_ = true;
  stopDisk();  // nothing else touches the file from here
  end_reason_ = reason;
  end_message_ = std::string(message);
  end_utc_ = std::chrono::system_clock::now();
  Status written = writePending(true);
  if (written && disk_error_) written = *disk_error_;
  if (::fdatasync(fd_) != 0 && written) {
    written = Error::io(path_, "cannot sync the recording: " + errnoText(errno));
  }
  if (::close(fd_) != 0 && written) {
    written = Error::io(path_, "cannot close the recording: " + errnoText(errno));
  }
  fd_ = -1;
  if (!written && reason != EndReason::kError) {
    end_reason_ = EndReason::kError;
    end_message_ = written.error().toString();
  }
  Status sidecar = writeSidecarText(this->sidecar().dump(2) + "\n");
  return written ? sidecar : written;
}

nlohmann::ordered_json Recorder::sidecar() const {
  using nlohmann::ordered_json;
  ordered_json j;
  // The keys of the contract (docs/cli.md), in its order, then the additions.
  j["source"] = info_.source;
  j["device"] = info_.device.model;
  j["rate_hz"] = info_.rate_hz;
  j["channels"] = info_.channels;
  j["start_utc"] = utcTimestamp(info_.start_utc);
  j["samples"] = samples_;
  j["dropped"] = dropped_;
  ordered_json gaps = ordered_json::array();
  for (const RecordedGap& g : gaps_) {
    ordered_json o;
    o["time_s"] = g.time_s;
    o["samples"] = g.samples;
    o["cause"] = g.overrun ? "overrun" : "device";
    gaps.push_back(std::move(o));
  }
  j["gaps"] = std::move(gaps);
  j["end_reason"] = end_reason_ ? ordered_json(std::string(endReasonName(*end_reason_))) : nullptr;
  j["software"] = std::string("geste ") + kVersion;

  j["format"] = "geste-recording";
  j["version"] = 1;
  j["session"] = std::filesystem::path(path_).filename().string();
  j["session_format"] = std::string(sessionFormatName(options_.format));
  j["device_id"] = info_.device.id;
  j["serial_number"] = info_.device.serial_number;
  j["device_description"] = info_.device.description;
  j["physical_channels"] = info_.physical;
  std::vector<std::string> units;
  for (std::size_t c = 0; c < info_.channels.size(); ++c) {
    units.push_back(c < info_.units.size() && !info_.units[c].empty() ? info_.units[c] : "V");
  }
  j["units"] = units;
  j["ranges_V"] = info_.ranges_V;
  j["start_local"] = localTimestamp(info_.start_utc);
  j["calibration"] = info_.calibration ? *info_.calibration : ordered_json(nullptr);
  j["calibration_file"] =
      info_.calibration_file.empty() ? ordered_json(nullptr) : ordered_json(info_.calibration_file);
  j["duration_s"] = static_cast<double>(next_index_) / info_.rate_hz;
  j["events"] = events_;
  j["warnings"] = info_.warnings;
  j["end_message"] = end_message_.empty() ? ordered_json(nullptr) : ordered_json(end_message_);
  j["end_utc"] = end_reason_ ? ordered_json(utcTimestamp(end_utc_)) : ordered_json(nullptr);
  j["updated_utc"] = utcTimestamp(std::chrono::system_clock::now());
  return j;
}

Status Recorder::writeSidecarText(const std::string& text) {
  auto file = io::AtomicFile::create(sidecar_path_);
  if (!file) return file.error();
  if (Status s = (*file)->write(text); !s) return s;
  return (*file)->commit();
}

}  // namespace geste::acq
