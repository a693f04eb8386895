#pragma once
// Writes a Session as NI-style text, the layout NI MAX (English or French Windows) logs and
// that readSession reads back (the NI text reader is written for exactly this layout):
//
//   Task Name<TAB>Geste simulator            Nom de la tâche<TAB>Simulateur Geste
//   Date<TAB>2026-12-13                      Date<TAB>13/12/2026
//   Start Time<TAB>10:31:12.345              Heure de début<TAB>10:31:12,345
//   Sample Rate (Hz)<TAB>200                 Fréquence d'échantillonnage (Hz)<TAB>200
//   Channels<TAB>7                           Voies<TAB>7
//   (empty line)                             (empty line)
//   Time (s)<TAB>Ax (V)<TAB>...<TAB>Vcc (V)  Temps (s)<TAB>Ax (V)<TAB>...<TAB>Vcc (V)
//   0.000000<TAB>2.4512031<TAB>...           0,000000<TAB>2,4512031<TAB>...
//
// English: UTF-8, decimal point, LF. French: Windows-1252 bytes, decimal comma, CRLF.
// Numbers never go through the C/C++ locale (std::to_chars), so the bytes are the same on
// every machine; the date and time come from the options, so a file is reproducible.

#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::io {

enum class NiTextVariant {
  kEnglish,  // UTF-8, '.', LF
  kFrench,   // Windows-1252, ',', CRLF
};

struct NiTextWriteOptions {
  NiTextVariant variant = NiTextVariant::kEnglish;
  std::string task_name;  // UTF-8; "" = "Geste simulator" / "Simulateur Geste"
  int year = 2026;        // Date
  int month = 12;
  int day = 13;
  int hour = 10;          // Start Time
  int minute = 31;
  int second = 12;
  int millisecond = 345;
  // Digits after the decimal separator for the channel values; 7 carries a 16-bit ±10 V code
  // exactly (LSB ≈ 0.305 mV: re-quantizing the text gives back the code). −1 = the shortest
  // text that reads back as the same double.
  int value_decimals = 7;
  int time_decimals = 6;  // digits of the time column [s]
  ProgressCallback progress;  // fraction of rows written; false cancels (no file is left)

  bool isValid(std::string* why) const;
};

// Writes `session` to `path` atomically (atomic_file.h: a temporary in the same folder, then
// rename): on any failure `path` is untouched and no temporary is left behind.
Status writeNiText(const Session& session, const std::string& path,
                   const NiTextWriteOptions& options = {});

// The same bytes into a stream (tests, pipes).
Status writeNiText(const Session& session, std::ostream& out,
                   const NiTextWriteOptions& options = {});

// The pieces writeNiText is made of, for a writer that appends rows as they come (the
// recorder): the header block and names row of a file of `channels` (names and units; the
// values are not looked at) at `rate_hz`, and one data row appended to `out`. Values must be
// finite (the caller checks: a row is never written half).
std::string niTextHeader(std::span<const Channel> channels, double rate_hz,
                         const NiTextWriteOptions& options);
void appendNiTextRow(std::string& out, double time_s, std::span<const double> values,
                     const NiTextWriteOptions& options);

// `value` in fixed notation with `decimals` digits after `decimal` (−1: the shortest text that
// reads back as the same double), through std::to_chars (never the locale); "-0.000" is
// written "0.000". The LVM writer shares it.
void appendFixedNumber(std::string& out, double value, int decimals, char decimal);

// The column header of a channel: "Ax (V)" for the canonical names with unit V, else the
// channel's name with its unit in parentheses when it has one.
std::string niTextColumnHeader(const Channel& channel);

// UTF-8 → Windows-1252; characters it cannot encode (and invalid UTF-8) become '?'.
std::string utf8ToWindows1252(std::string_view utf8);

// The bytes in chunks of about 64 KiB, in order, to `sink` (the two writers above use it);
// stops at the first chunk the sink refuses and returns its error.
Status writeNiTextChunks(const Session& session, const NiTextWriteOptions& options,
                         const std::function<Status(std::string_view)>& sink);

}  // namespace geste::io
