#pragma once
// A recorded session: named channels with units on one time base, plus what the reader
// learned about the file (format, metadata, warnings). Readers fill it; everything else reads it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace geste {

// The medallion's canonical channel names, in the order a file without names is read.
inline constexpr std::array<std::string_view, 7> kMedallionChannels = {"ax", "ay", "az", "hx",
                                                                       "hy", "hz", "vcc"};

// Which reader made a session, or the simulator. The words of toString() are the ones JSON and
// messages print (docs/cli.md "geste info --json": "ni-text" | "lvm" | "csv"; "simulated").
enum class SessionFormat : std::uint8_t { kNiText, kLvm, kCsv, kSimulated };
std::string_view toString(SessionFormat format);
std::optional<SessionFormat> parseSessionFormat(std::string_view word);  // nullopt: unknown

struct Channel {
  std::string name;         // canonical ("ax" ... "vcc") when recognised, else the file's (UTF-8)
  std::string unit;         // "V", "m/s^2", ...; empty when the file does not say
  std::string source_name;  // the header text as written in the file (UTF-8); may be empty
  std::vector<double> values;
};

// Sample times: a uniform rate (the usual case, stored as two numbers) or explicit times.
class TimeBase {
 public:
  TimeBase() = default;
  static TimeBase uniform(double rate_hz, double start_s, std::size_t count);
  static TimeBase explicitTimes(std::vector<double> times_s);

  bool isUniform() const { return uniform_; }
  // The rate of a uniform time base [Hz]; nullopt when the times are explicit.
  std::optional<double> rateHz() const;
  std::size_t size() const { return uniform_ ? count_ : times_s_.size(); }
  double startS() const;
  double at(std::size_t i) const;  // time of sample i [s]
  // Length of the recording [s]: N samples at rate r last N / r (a 1-hour 1 kHz file of
  // 3 600 000 samples lasts 3600 s); explicit times use their mean step the same way.
  double durationS() const;
  // Mean sample interval [s] (0 with fewer than two samples).
  double meanStepS() const;
  const std::vector<double>& explicitTimesS() const { return times_s_; }
  std::vector<double> materialize() const;  // all times [s]

 private:
  bool uniform_ = true;
  double rate_hz_ = 0.0;
  double start_s_ = 0.0;
  std::size_t count_ = 0;
  std::vector<double> times_s_;
};

struct Session {
  std::string source_path;
  // toString(SessionFormat) of the reader (or the simulator) that made it. A string, not the
  // enum, so a door can name a session it derives (the workbench's results) in its own word.
  std::string format;
  TimeBase time;
  bool time_column = false;  // the file carried the time (a column, or LVM X0/Delta_X)
  std::vector<Channel> channels;
  std::vector<std::pair<std::string, std::string>> metadata;  // header block key/value, in order
  std::vector<std::string> warnings;
  // Damaged data rows the reader left out (io::ReadOptions::skip_bad_rows) [rows]; they are
  // listed in `warnings`.
  std::size_t skipped_rows = 0;

  std::size_t rows() const { return time.size(); }
  const Channel* find(std::string_view name) const;
  Channel* find(std::string_view name);
  std::vector<std::string> channelNames() const;
  // True when ax ay az hx hy hz are all present (vcc is optional).
  bool hasMedallionChannels() const;
};

}  // namespace geste
