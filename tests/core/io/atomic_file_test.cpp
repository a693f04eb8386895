#include "core/io/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io_test_support.h"

namespace geste::io {
namespace {

using test_support::slurp;

TEST(AtomicFile, CommitMakesTheWholeFileAppear) {
  testing::TempDir dir;
  const std::string path = dir.path("out.txt");
  {
    auto f = AtomicFile::create(path);
    ASSERT_TRUE(f.ok()) << f.error().toString();
    ASSERT_TRUE((*f)->write("hello ").ok());
    // While it is written, only a hidden temporary exists in the folder.
    EXPECT_FALSE(std::filesystem::exists(path));
    ASSERT_EQ(dir.entries().size(), 1u);
    EXPECT_EQ(dir.entries()[0].rfind(".out.txt.tmp-", 0), 0u);
    ASSERT_TRUE((*f)->write("world\n").ok());
    ASSERT_TRUE((*f)->commit().ok());
  }
  EXPECT_EQ(slurp(path), "hello world\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, WithoutCommitNothingIsLeftAndTheOldFileStays) {
  testing::TempDir dir;
  const std::string path = dir.write("keep.txt", "old\n");
  {
    auto f = AtomicFile::create(path);
    ASSERT_TRUE(f.ok());
    ASSERT_TRUE((*f)->write("half a new fi").ok());
  }  // an error path: the AtomicFile goes away uncommitted
  EXPECT_EQ(slurp(path), "old\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.txt"});
}

TEST(AtomicFile, CommitReplacesAnExistingFile) {
  testing::TempDir dir;
  const std::string path = dir.write("r.txt", "old\n");
  auto f = AtomicFile::create(path);
  ASSERT_TRUE(f.ok());
  ASSERT_TRUE((*f)->write("new\n").ok());
  ASSERT_TRUE((*f)->commit().ok());
  EXPECT_EQ(slurp(path), "new\n");
}

TEST(AtomicFile, MissingFolderOrAFolderAsTargetIsAnIoError) {
  auto missing = AtomicFile::create("/nonexistent/geste/out.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kIo);
  EXPECT_EQ(missing.error().file, "/nonexistent/geste/out.txt");
  testing::TempDir dir;
  std::filesystem::create_directories(dir.path("sub"));
  auto folder = AtomicFile::create(dir.path("sub"));
  ASSERT_FALSE(folder.ok());
  EXPECT_TRUE(testing::contains(folder.error().message, "folder"));
}

TEST(AtomicFile, RenameFailureLeavesNoTemporary) {
  // The target became a non-empty folder after the temporary was made: rename fails.
  testing::TempDir dir;
  const std::string path = dir.path("late");
  auto f = AtomicFile::create(path);
  ASSERT_TRUE(f.ok());
  ASSERT_TRUE((*f)->write("x").ok());
  std::filesystem::create_directories(dir.path("late/inner"));
  const Status s = (*f)->commit();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kIo);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"late"});
}

}  // namespace
}  // namespace geste::io
