#include "core/io/session_reader.h"

namespace geste::io {

Result<Session> readSession(const std::string& path, const ReadOptions& options) {
  (void)options;
  return Error::io(path, "no reader yet");
}

}  // namespace geste::io
