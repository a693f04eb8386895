#include "core/io/session_reader.h"

#include "core/io/delimited_reader.h"
#include "core/io/header_metadata.h"
#include "core/io/lvm_reader.h"

namespace geste::io {
namespace {

std::string lowerExtension(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The first bytes of the file (without a UTF-8 byte-order mark); empty when it cannot be read
// (the reader then reports why, with the file's name).
std::string firstBytes(const std::string& path, std::size_t count) {
  std::string out;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    out.resize(count);
    out.resize(std::fread(out.data(), 1, count, f));
    std::fclose(f);
  }
  if (std::string_view(out).substr(0, 3) == kUtf8Bom) out.erase(0, 3);
  return out;
}

}  // namespace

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
  if (options.format == "lvm") return readLvm(path, options);
  if (!options.format.empty()) return readDelimitedText(path, options, options.format);
  // An .lvm name or the LVM signature: the LabVIEW Measurement reader (a .txt saved by
  // LabVIEW's "Write To Measurement File" is LVM inside, whatever its name).
  if (lowerExtension(path) == ".lvm" || looksLikeLvm(firstBytes(path, 64))) {
    return readLvm(path, options);
  }
  return readDelimitedText(path, options);
}

}  // namespace geste::io
