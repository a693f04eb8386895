#pragma once
// The header block of a text session: metadata lines as (key, value) pairs, and what the
// readers take from them — the sample rate, in any of the spellings loggers and spreadsheets
// use ("Sample Rate (Hz)", "Fréquence d'échantillonnage (Hz)", "Rate", "dt", "Delta_X", ...).

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/text_encoding.h"

namespace geste::io {

// A metadata line as (key, value), decoded to UTF-8: "# key: value" comments (what the CSV
// writer puts before the header), "key<delimiter>value", "key: value", "key = value", or the
// whole line as a key with an empty value.
std::pair<std::string, std::string> parseMetadataLine(std::string_view line, char delimiter,
                                                      TextEncoding encoding);

// Sample rates the readers accept, from a header or --rate [Hz].
inline constexpr double kMinRateHz = 1e-6;
inline constexpr double kMaxRateHz = 1e9;

struct HeaderRate {
  double rate_hz = 0.0;
  std::string key;  // as written
};

// The first metadata pair that gives a sample rate (or interval), parsed with the file's
// decimal separator (the other one is tried too: headers are often written by other code).
std::optional<HeaderRate> headerSampleRate(
    const std::vector<std::pair<std::string, std::string>>& metadata, char decimal);

// Seconds per unit of a time header's unit ("s" 1, "ms" 1e-3, "µs"/"us" 1e-6, "ns", "min",
// "h"); nullopt for a unit that is not one of time.
std::optional<double> timeUnitSeconds(std::string_view unit);

}  // namespace geste::io
