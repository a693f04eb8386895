#include "core/io/session_reader.h"

#include "core/io/delimited_reader.h"
#include "core/io/header_metadata.h"
#include "core/io/lvm_parser.h"
#include "core/io/lvm_reader.h"

namespace geste::io {

bool ReadOptions::isValid(std::string* why) const {
  if (rate_hz && !(*rate_hz >= kMinRateHz && *rate_hz <= kMaxRateHz)) {
    if (why) *why = "{rate_hz} must be between 1e-6 and 1e9 Hz";
    return false;
  }
  if (threads < 0) {
    if (why) *why = "threads must be 0 (one per core) or a positive count";
    return false;
  }
  if (format == SessionFormat::kSimulated) {
    if (why) *why = "no reader makes simulated sessions (expected ni-text, lvm or csv)";
    return false;
  }
  return true;
}

Result<Session> readSession(const std::string& path, const ReadOptions& options) {
  if (std::string why; !options.isValid(&why)) return Error::usage(why);
  if (options.format == SessionFormat::kLvm) return readLvm(path, options);
  if (options.format) return readDelimitedText(path, options, options.format);
  if (isLvmFile(path)) return readLvm(path, options);
  return readDelimitedText(path, options);
}

Result<Session> readSessionBytes(std::string_view bytes, const std::string& name,
                                 const ReadOptions& options) {
  if (std::string why; !options.isValid(&why)) return Error::usage(why);
  DelimitedReadTuning tuning;
  tuning.lines.bytes = bytes;
  const bool lvm = options.format ? *options.format == SessionFormat::kLvm
                                  : (lowerExtension(name) == ".lvm" || looksLikeLvm(bytes));
  if (lvm) return lvm::readLvmStream(name, options, tuning.lines);
  return readDelimitedText(name, options, options.format, tuning);
}

}  // namespace geste::io
