#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <random>
#include <sys/stat.h>

namespace geste::io {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTemporaryMark = ".tmp-";
constexpr std::size_t kHexDigits = 8;

// A name for the named temporary of `target`: ".NAME.tmp-XXXXXXXX".
std::string temporaryName(const fs::path& target, unsigned random) {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".tmp-%08x", random);
  // A leading dot keeps the temporary out of ordinary folder listings while it is written.
  std::string name = ".";  // (not "." + name: GCC 12 warns falsely about that form)
  name += target.filename().string();
  name += suffix;
  return name;
}

}  // namespace

bool AtomicFileOptions::isValid(std::string* why) const {
  if (std::isnan(stale_after_s)) {
    if (why) *why = "stale_after_s must be a number of seconds";
    return false;
  }
  return true;
}

bool AtomicFile::isTemporaryName(std::string_view name) {
  if (name.size() < 1 + 1 + kTemporaryMark.size() + kHexDigits || name.front() != '.') {
    return false;
  }
  const std::string_view tail = name.substr(name.size() - kHexDigits);
  if (!std::all_of(tail.begin(), tail.end(), [](char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
      })) {
    return false;
  }
  return name.substr(name.size() - kHexDigits - kTemporaryMark.size(), kTemporaryMark.size()) ==
         kTemporaryMark;
}

std::size_t AtomicFile::removeStaleTemporaries(const std::string& folder, double older_than_s) {
  if (!(older_than_s > 0.0)) return 0;
  const std::time_t now = std::time(nullptr);
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!isTemporaryName(name)) continue;
    struct stat st {};
    // lstat: a symbolic link of that name is not ours to follow.
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (st.st_uid != ::geteuid()) continue;
    if (std::difftime(now, st.st_mtime) < older_than_s) continue;
    if (::unlink(it->path().c_str()) == 0) ++removed;
  }
  return removed;
}

Result<std::unique_ptr<AtomicFile>> AtomicFile::create(const std::string& path,
                                                       const AtomicFileOptions& options) {
  if (std::string why; !options.isValid(&why)) return Error::usage(why);
  const fs::path target(path);
  if (target.filename().empty()) return Error::io(path, "is a folder name, not a file name");
  std::error_code ec;
  if (fs::is_directory(target, ec)) return Error::io(path, "is a folder, not a file");
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::unique_ptr<AtomicFile> out(new AtomicFile());
  out->path_ = path;
  out->folder_ = folder.string();
  removeStaleTemporaries(out->folder_, options.stale_after_s);
#if defined(O_TMPFILE)
  if (options.unnamed_temporary) {
    // The mode as open(2) would give a new file (umask applied), as the named one has.
    const int fd = ::open(out->folder_.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd >= 0) {
      out->file_ = ::fdopen(fd, "wb");
      if (out->file_ == nullptr) {
        ::close(fd);
      } else if (::access("/proc/self/fd", X_OK) != 0) {
        // Without /proc the file could not be linked in: the named temporary instead.
        std::fclose(out->file_);
        out->file_ = nullptr;
      } else {
        out->unnamed_ = true;
        return out;
      }
    }
    // EOPNOTSUPP, EISDIR or EINVAL: a file system or a kernel without O_TMPFILE; any other
    // reason (a missing folder, no permission) the named temporary reports below.
  }
#endif
  std::random_device entropy;
  int last_errno = 0;
  for (int attempt = 0; attempt < 16 && out->file_ == nullptr; ++attempt) {
    out->temporary_ = (folder / temporaryName(target, static_cast<unsigned>(entropy()))).string();
    out->file_ = std::fopen(out->temporary_.c_str(), "wbx");  // x: never reuse a file
    last_errno = errno;
    if (out->file_ == nullptr && last_errno != EEXIST) break;
  }
  if (out->file_ == nullptr) {
    out->temporary_.clear();
    return Error::io(
        path, std::string("cannot create a file in its folder: ") + std::strerror(last_errno));
  }
  return out;
}

Status AtomicFile::linkIn() {
  char proc[64];
  std::snprintf(proc, sizeof proc, "/proc/self/fd/%d", ::fileno(file_));
  if (::linkat(AT_FDCWD, proc, AT_FDCWD, path_.c_str(), AT_SYMLINK_FOLLOW) == 0) return {};
  if (errno != EEXIST) {
    return Error::io(path_, std::string("cannot create the file: ") + std::strerror(errno));
  }
  // The target exists: linkat never replaces, so a name for an instant, then the rename
  // that replaces atomically.
  std::random_device entropy;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::string name =
        (fs::path(folder_) / temporaryName(fs::path(path_), static_cast<unsigned>(entropy())))
            .string();
    if (::linkat(AT_FDCWD, proc, AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      temporary_ = name;
      return {};
    }
    if (errno != EEXIST) break;
  }
  return Error::io(path_, std::string("cannot create a file in its folder: ") +
                              std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!temporary_.empty()) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
    temporary_.clear();
  }
}

Status AtomicFile::write(std::string_view bytes) {
  if (file_ == nullptr) return Error::io(path_, "write after the file was closed");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    const int e = errno;
    discard();
    return Error::io(path_, std::string("cannot write: ") + std::strerror(e));
  }
  written_ += bytes.size();
#if defined(__linux__)
  // Write-behind: the disk starts on what is written while the rest is being formatted, so
  // the fsync of commit() waits for the last few MB instead of the whole file (80 MB: 50 ms of
  // fsync at the end otherwise). Only a hint: a failure here is reported by that fsync.
  if (written_ - started_ >= kWriteBehindBytes && std::fflush(file_) == 0) {
    ::sync_file_range(::fileno(file_), static_cast<off_t>(started_),
                      static_cast<off_t>(written_ - started_), SYNC_FILE_RANGE_WRITE);
    started_ = written_;
  }
#endif
  return {};
}

Status AtomicFile::commit() {
  if (file_ == nullptr) return Error::io(path_, "commit after the file was closed");
  bool ok = std::fflush(file_) == 0;
  int e = errno;
  if (ok && ::fsync(::fileno(file_)) != 0) {
    ok = false;
    e = errno;
  }
  if (ok && unnamed_) {
    // Linked in while the descriptor is open: /proc/self/fd names it only until the close.
    if (Status linked = linkIn(); !linked) {
      discard();
      return linked;
    }
    if (temporary_.empty()) {  // linked straight to the target
      const int closed = std::fclose(file_);
      file_ = nullptr;
      if (closed != 0) {
        // The bytes are synced; a close failing after fsync leaves a complete file.
        return Error::io(path_, std::string("cannot close: ") + std::strerror(errno));
      }
      committed_ = true;
      return {};
    }
  }
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (ok && closed != 0) {
    ok = false;
    e = errno;
  }
  if (!ok) {
    discard();
    return Error::io(path_, std::string("cannot write: ") + std::strerror(e));
  }
  std::error_code ec;
  fs::rename(temporary_, path_, ec);
  if (ec) {
    discard();
    return Error::io(path_, "cannot replace the file: " + ec.message());
  }
  temporary_.clear();
  committed_ = true;
  return {};
}

}  // namespace geste::io
