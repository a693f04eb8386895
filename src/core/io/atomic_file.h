#pragma once
// A file that appears whole or not at all (docs/cli.md: "never a partial output file left
// behind"). Bytes go to a fresh temporary in the target's folder — the same file system, so the
// final rename is atomic — which is flushed to disk and renamed over the target by commit().
// Destroying an AtomicFile that was not committed (an error, a cancel) removes the temporary
// and leaves the target as it was.
// Rejected: writing the target in place (a crash or a full disk leaves half a file), and a
// temporary in /tmp (a rename across file systems is a copy, and can fail half-way).

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace geste::io {

class AtomicFile {
 public:
  // Creates the temporary next to `path`; an Error (kIo) naming `path` when the folder does
  // not exist or is not writable.
  static Result<std::unique_ptr<AtomicFile>> create(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  Status write(std::string_view bytes);
  // Flushes, syncs, closes and renames the temporary over the target. After a failure the
  // temporary is gone and the target untouched.
  Status commit();

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return temporary_; }

 private:
  AtomicFile() = default;
  void discard();

  std::string path_;
  std::string temporary_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
  // Bytes written, and those whose write-back to the disk has been started [bytes].
  std::size_t written_ = 0;
  std::size_t started_ = 0;
  static constexpr std::size_t kWriteBehindBytes = std::size_t{8} << 20;
};

}  // namespace geste::io
