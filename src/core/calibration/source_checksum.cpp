#include "core/calibration/source_checksum.h"

#include <nettle/sha2.h>

#include <cerrno>
#include <cstdio>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace geste::calib {

namespace {

std::string hex(const unsigned char* digest, std::size_t size) {
  static const char* const kDigits = "0123456789abcdef";
  std::string out(2 * size, '0');
  for (std::size_t i = 0; i < size; ++i) {
    out[2 * i] = kDigits[digest[i] >> 4];
    out[2 * i + 1] = kDigits[digest[i] & 0x0f];
  }
  return out;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

std::string sha256Hex(std::string_view bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  unsigned char digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
  return hex(digest, SHA256_DIGEST_SIZE);
}

Result<std::string> fileSha256Hex(const std::string& path, const ProgressCallback& progress) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) return Error::io(path, std::string("cannot open for reading: ") + std::strerror(errno));
  long size = 0;
  if (std::fseek(file.get(), 0, SEEK_END) == 0) size = std::ftell(file.get());
  std::rewind(file.get());
  sha256_ctx ctx;
  sha256_init(&ctx);
  std::vector<unsigned char> buffer(1 << 20);
  std::size_t done = 0;
  while (true) {
    const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), file.get());
    if (n > 0) sha256_update(&ctx, n, buffer.data());
    done += n;
    if (size > 0 && !reportProgress(progress, std::min(1.0, static_cast<double>(done) /
                                                               static_cast<double>(size)))) {
      return Error::cancelled();
    }
    if (n < buffer.size()) break;
  }
  if (std::ferror(file.get())) return Error::io(path, "read error while computing its checksum");
  unsigned char digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
  return hex(digest, SHA256_DIGEST_SIZE);
}

}  // namespace geste::calib
