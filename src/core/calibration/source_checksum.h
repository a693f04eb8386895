#pragma once
// The SHA-256 of a calibration's source session, written into the calibration file so that a
// calibration can be traced to the exact bytes it was made from (and a re-run on a different
// file noticed). Computed with nettle (Debian's nettle-dev, the small GnuTLS crypto library):
// a well-kept implementation rather than a hand-written one, and a real cryptographic digest
// rather than a fast non-cryptographic hash, because a checksum in a file people archive should
// mean "these exact bytes" (docs/calibration.md).

#include <string>
#include <string_view>

#include "core/common/progress.h"
#include "core/common/result.h"

namespace geste::calib {

// Lower-case hex SHA-256 of the file's bytes. Errors (kIo) naming the file when it cannot be
// read; kCancelled when `progress` says stop.
Result<std::string> fileSha256Hex(const std::string& path, const ProgressCallback& progress = {});

// Lower-case hex SHA-256 of `bytes`.
std::string sha256Hex(std::string_view bytes);

}  // namespace geste::calib
