#include "core/io/lvm_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/io/line_reader.h"
#include "core/io/lvm_parser.h"

namespace geste::io {

bool looksLikeLvm(std::string_view first_bytes) {
  if (first_bytes.substr(0, 3) == "\xEF\xBB\xBF") first_bytes.remove_prefix(3);
  return first_bytes.substr(0, 19) == "LabVIEW Measurement";
}

std::string lowerExtension(std::string_view path) {
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.rfind('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return {};
  std::string ext(path.substr(dot));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool isLvmFile(const std::string& path) {
  if (lowerExtension(path) == ".lvm") return true;
  // A file that cannot be opened is not LVM here: the delimited reader then says why, with
  // the file's name.
  std::string first(64, '\0');
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  first.resize(std::fread(first.data(), 1, first.size(), f));
  std::fclose(f);
  return looksLikeLvm(first);
}

Result<Session> readLvm(const std::string& path, const ReadOptions& options) {
  return lvm::readLvmStream(path, options, LineReaderOptions{});
}

Result<Session> lvm::readLvmStream(const std::string& path, const ReadOptions& options,
                                   const LineReaderOptions& line_options) {
  if (options.rate_hz && !(*options.rate_hz > 0.0 && std::isfinite(*options.rate_hz))) {
    return Error::usage("{rate_hz} must be a positive number of Hz");
  }
  auto opened = LineReader::open(path, line_options);
  if (!opened) return opened.error();
  LineReader& reader = **opened;
  const double size = static_cast<double>(reader.fileSize());
  if (!reportProgress(options.progress, 0.0)) return Error::cancelled();

  lvm::Parser parser(path, options);
  std::string_view line;
  // Progress every 64 KiB: often enough for a smooth bar, rare enough to cost nothing.
  constexpr std::size_t kProgressStepBytes = 64 * 1024;
  std::size_t next_report = kProgressStepBytes;
  while (reader.next(line)) {
    if (Status s = parser.feed(line, reader.lineNumber(), reader.lastLineUnterminated()); !s) {
      return s.error();
    }
    if (reader.bytesConsumed() >= next_report) {
      next_report = reader.bytesConsumed() + kProgressStepBytes;
      // min: a file still being written may grow past the size it had when opened.
      const double fraction = std::min(1.0, static_cast<double>(reader.bytesConsumed()) / size);
      if (!reportProgress(options.progress, fraction)) {
        return Error::cancelled();
      }
    }
  }
  if (reader.hasError()) return reader.error();
  auto session = parser.finish(reader.lineNumber());
  if (!session) return session;
  if (!reportProgress(options.progress, 1.0)) return Error::cancelled();
  return session;
}

}  // namespace geste::io
