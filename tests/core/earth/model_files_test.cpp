#include "core/earth/model_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace geste::earth {
namespace {

namespace fs = std::filesystem;

TEST(ModelFiles, TheBuildTreeFindsTheShippedModel) {
  ::unsetenv("GESTE_DATA_DIR");
  const auto folders = magneticModelSearchFolders();
  ASSERT_FALSE(folders.empty());
  EXPECT_EQ(folders.back(), (fs::path(GESTE_SOURCE_DATA_DIR) / "wmm").string());
  auto model = loadShippedMagneticModel();
  ASSERT_TRUE(model.ok()) << model.error().toString();
  EXPECT_EQ(model->name(), "WMM2025");
}

TEST(ModelFiles, GesteDataDirComesFirst) {
  const fs::path dir = fs::temp_directory_path() / ("geste-data-" + std::to_string(::getpid()));
  fs::create_directories(dir / "wmm");
  fs::copy_file(fs::path(GESTE_SOURCE_DATA_DIR) / "wmm" / "WMM2025.COF",
                dir / "wmm" / "WMM2025.COF", fs::copy_options::overwrite_existing);
  ::setenv("GESTE_DATA_DIR", dir.c_str(), 1);
  const auto folders = magneticModelSearchFolders();
  ASSERT_GE(folders.size(), 2u);
  EXPECT_EQ(folders.front(), (dir / "wmm").string());
  auto found = findDataFile(folders, kShippedMagneticModelFile);
  ASSERT_TRUE(found.ok());
  EXPECT_EQ(*found, (dir / "wmm" / "WMM2025.COF").string());
  ::unsetenv("GESTE_DATA_DIR");
  fs::remove_all(dir);
}

TEST(ModelFiles, AMissingFileNamesEveryPlaceSearched) {
  auto r = findDataFile({"/nonexistent/a", "/nonexistent/b"}, "WMM2025.COF");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kIo);
  EXPECT_EQ(r.error().toString(),
            "WMM2025.COF: not found (searched: /nonexistent/a/WMM2025.COF, "
            "/nonexistent/b/WMM2025.COF); set GESTE_DATA_DIR to the folder holding "
            "wmm/WMM2025.COF");
}

}  // namespace
}  // namespace geste::earth
