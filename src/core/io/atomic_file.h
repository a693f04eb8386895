#pragma once
// A file that appears whole or not at all (docs/cli.md: "never a partial output file left
// behind"). Bytes go to a temporary in the target's folder — the same file system, so the
// final step is atomic — which is flushed to disk and put in place by commit(). Destroying an
// AtomicFile that was not committed (an error, a cancel) drops the temporary and leaves the
// target as it was.
//
// The temporary has no name where the file system allows it (Linux O_TMPFILE: ext4, xfs,
// btrfs, tmpfs): a process killed while writing then leaves nothing at all behind, and
// commit() links the finished file in (linkat through /proc/self/fd; when the target exists,
// linked to a named temporary for an instant and renamed over it). Elsewhere (NFS, FUSE, an
// old kernel, no /proc) it is the named temporary ".NAME.tmp-XXXXXXXX" (8 hex digits) beside
// the target, renamed over it. A kill leaves that one behind, so create() removes this
// program's stale ones: files of that pattern in the target's folder, owned by the user,
// older than AtomicFileOptions::stale_after_s. Never elsewhere, never younger (another geste
// may be writing it), never another user's.
// Rejected: writing the target in place (a crash or a full disk leaves half a file), and a
// temporary in /tmp (a rename across file systems is a copy, and can fail half-way).

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace geste::io {

struct AtomicFileOptions {
  // Use an unnamed temporary where the file system has O_TMPFILE; false forces the named one
  // (the tests of the fallback).
  bool unnamed_temporary = true;
  // Named temporaries of ours older than this are removed from the target's folder by
  // create() [s]; <= 0 removes none.
  double stale_after_s = 86400.0;

  bool isValid(std::string* why) const;
};

class AtomicFile {
 public:
  // Creates the temporary next to `path`; an Error (kIo) naming `path` when the folder does
  // not exist or is not writable.
  static Result<std::unique_ptr<AtomicFile>> create(const std::string& path,
                                                    const AtomicFileOptions& options = {});
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  Status write(std::string_view bytes);
  // Flushes, syncs, closes and puts the temporary in place of the target. After a failure
  // the temporary is gone and the target untouched.
  Status commit();

  const std::string& path() const { return path_; }
  // The named temporary's path; empty while the temporary has no name.
  const std::string& temporaryPath() const { return temporary_; }
  bool unnamed() const { return unnamed_; }

  // True for a name create() gives its named temporaries: ".NAME.tmp-" and 8 hex digits.
  static bool isTemporaryName(std::string_view file_name);
  // Removes the stale named temporaries of `folder` (see above); returns how many.
  static std::size_t removeStaleTemporaries(const std::string& folder, double older_than_s);

 private:
  AtomicFile() = default;
  void discard();
  Status linkIn();

  std::string path_;
  std::string folder_;
  std::string temporary_;
  std::FILE* file_ = nullptr;
  bool unnamed_ = false;
  bool committed_ = false;
  // Bytes written, and those whose write-back to the disk has been started [bytes].
  std::size_t written_ = 0;
  std::size_t started_ = 0;
  static constexpr std::size_t kWriteBehindBytes = std::size_t{8} << 20;
};

}  // namespace geste::io
