#include "core/earth/model_files.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace geste::earth {
namespace fs = std::filesystem;

std::vector<std::string> magneticModelSearchFolders() {
  std::vector<std::string> folders;
  if (const char* env = std::getenv("GESTE_DATA_DIR"); env != nullptr && *env != '\0') {
    folders.push_back((fs::path(env) / "wmm").string());
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.has_parent_path()) {
    folders.push_back((exe.parent_path() / ".." / "share" / "geste" / "wmm").lexically_normal()
                          .string());
  }
#ifdef GESTE_SOURCE_DATA_DIR
  folders.push_back((fs::path(GESTE_SOURCE_DATA_DIR) / "wmm").string());
#endif
  return folders;
}

Result<std::string> findDataFile(const std::vector<std::string>& folders,
                                 std::string_view file_name) {
  std::string searched;
  for (const std::string& folder : folders) {
    const fs::path candidate = fs::path(folder) / fs::path(std::string(file_name));
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    searched += (searched.empty() ? "" : ", ") + candidate.string();
  }
  Error e = Error::io(std::string(file_name),
                      "not found (searched: " + (searched.empty() ? "nowhere" : searched) +
                          "); set GESTE_DATA_DIR to the folder holding wmm/" +
                          std::string(file_name));
  return e;
}

Result<MagneticModel> loadShippedMagneticModel() {
  auto path = findDataFile(magneticModelSearchFolders(), kShippedMagneticModelFile);
  if (!path) return path.error();
  return MagneticModel::readCof(*path);
}

}  // namespace geste::earth
