#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

namespace geste::io {

namespace fs = std::filesystem;

Result<std::unique_ptr<AtomicFile>> AtomicFile::create(const std::string& path) {
  const fs::path target(path);
  if (target.filename().empty()) return Error::io(path, "is a folder name, not a file name");
  std::error_code ec;
  if (fs::is_directory(target, ec)) return Error::io(path, "is a folder, not a file");
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::unique_ptr<AtomicFile> out(new AtomicFile());
  out->path_ = path;
  std::random_device entropy;
  int last_errno = 0;
  for (int attempt = 0; attempt < 16 && out->file_ == nullptr; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp-%08x", static_cast<unsigned>(entropy()));
    // A leading dot keeps the temporary out of ordinary folder listings while it is written.
    std::string name = ".";  // (not "." + name: GCC 12 warns falsely about that form)
    name += target.filename().string();
    name += suffix;
    const fs::path temporary = folder / name;
    out->temporary_ = temporary.string();
    out->file_ = std::fopen(out->temporary_.c_str(), "wbx");  // x: never reuse a file
    last_errno = errno;
    if (out->file_ == nullptr && last_errno != EEXIST) break;
  }
  if (out->file_ == nullptr) {
    return Error::io(
        path, std::string("cannot create a file in its folder: ") + std::strerror(last_errno));
  }
  return out;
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
