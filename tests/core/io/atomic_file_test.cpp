#include "core/io/atomic_file.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utime.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <sstream>

#include "io_test_support.h"

namespace geste::io {
namespace {

using test_support::slurp;

AtomicFileOptions named() {
  AtomicFileOptions o;
  o.unnamed_temporary = false;
  return o;
}

// Whether `folder`'s file system makes unnamed files (O_TMPFILE), asked of the kernel.
bool hasUnnamedFiles(const std::string& folder) {
#if defined(O_TMPFILE)
  const int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY, 0600);
  if (fd < 0) return false;
  ::close(fd);
  return true;
#else
  (void)folder;
  return false;
#endif
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

void setAge(const std::string& path, double age_s) {
  const std::time_t t = std::time(nullptr) - static_cast<std::time_t>(age_s);
  struct utimbuf times {t, t};
  ASSERT_EQ(::utime(path.c_str(), &times), 0);
}

TEST(AtomicFile, CommitMakesTheWholeFileAppear) {
  testing::TempDir dir;
  const std::string path = dir.path("out.txt");
  {
    auto f = AtomicFile::create(path, named());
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

TEST(AtomicFile, UnnamedTemporaryLeavesNoNameWhileWritten) {
  testing::TempDir dir;
  if (!hasUnnamedFiles(dir.path(""))) GTEST_SKIP() << "no O_TMPFILE on this file system";
  const std::string path = dir.write("u.txt", "old\n");
  {
    auto f = AtomicFile::create(path);
    ASSERT_TRUE(f.ok()) << f.error().toString();
    EXPECT_TRUE((*f)->unnamed());
    EXPECT_TRUE((*f)->temporaryPath().empty());
    ASSERT_TRUE((*f)->write("new\n").ok());
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"u.txt"});  // nothing beside it
    ASSERT_TRUE((*f)->commit().ok());
  }
  EXPECT_EQ(slurp(path), "new\n");  // replaced over an existing target
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"u.txt"});
  {
    auto f = AtomicFile::create(dir.path("fresh.txt"));
    ASSERT_TRUE(f.ok());
    ASSERT_TRUE((*f)->write("first\n").ok());
    ASSERT_TRUE((*f)->commit().ok());  // linked straight in
  }
  EXPECT_EQ(slurp(dir.path("fresh.txt")), "first\n");
  EXPECT_EQ(sorted(dir.entries()), (std::vector<std::string>{"fresh.txt", "u.txt"}));
  {
    auto f = AtomicFile::create(dir.path("dropped.txt"));
    ASSERT_TRUE(f.ok());
    ASSERT_TRUE((*f)->write("never committed").ok());
  }
  EXPECT_EQ(sorted(dir.entries()), (std::vector<std::string>{"fresh.txt", "u.txt"}));
}

// A writer killed half-way (a child process that exits without committing, as a killed
// `geste ... -o FILE` does): nothing is left with the unnamed temporary; the named one stays
// and the next write in the folder removes it once it is stale.
TEST(AtomicFile, AKilledWriterLeavesNothingOrAStaleFileTheNextWriteRemoves) {
  testing::TempDir dir;
  for (const bool unnamed : {true, false}) {
    if (unnamed && !hasUnnamedFiles(dir.path(""))) continue;
    const std::string path = dir.path("killed.csv");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      AtomicFileOptions o;
      o.unnamed_temporary = unnamed;
      auto f = AtomicFile::create(path, o);
      if (f.ok()) (void)(*f)->write("half a file");
      ::_exit(f.ok() ? 0 : 3);  // no destructor, no commit: as a kill
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_EQ(WEXITSTATUS(status), 0);
    const std::vector<std::string> left = dir.entries();
    if (unnamed) {
      EXPECT_TRUE(left.empty());
      continue;
    }
    ASSERT_EQ(left.size(), 1u);
    EXPECT_TRUE(AtomicFile::isTemporaryName(left[0])) << left[0];
    // Young, it may be another writer's: kept.
    { ASSERT_TRUE(AtomicFile::create(dir.path("other.csv"), named()).ok()); }
    EXPECT_EQ(dir.entries(), left);
    setAge(dir.path(left[0]), 2 * 86400.0);
    { ASSERT_TRUE(AtomicFile::create(dir.path("other.csv")).ok()); }
    EXPECT_TRUE(dir.entries().empty());
  }
}

TEST(AtomicFile, OnlyOurStaleTemporariesInTheTargetsFolderAreRemoved) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir.path("sub"));
  const std::vector<std::string> names = {
      ".a.csv.tmp-0123abcd",  // ours, old: removed
      ".b.csv.tmp-89abcdef",  // ours, young: kept
      "c.csv.tmp-01234567",   // no leading dot: not ours
      ".d.csv.tmp-0123abc",   // 7 digits: not ours
      ".e.csv.tmp-0123ABCD",  // upper case: not ours
      ".f.csv.tmp-0123abcdx", // more after the digits: not ours
      "sub/.g.csv.tmp-0123abcd"};  // ours, old, but in another folder: kept
  for (const std::string& n : names) {
    dir.write(n, "x");
    if (n != ".b.csv.tmp-89abcdef") setAge(dir.path(n), 25 * 3600.0);
  }
  EXPECT_TRUE(AtomicFile::isTemporaryName(".a.csv.tmp-0123abcd"));
  EXPECT_FALSE(AtomicFile::isTemporaryName(".d.csv.tmp-0123abc"));
  EXPECT_FALSE(AtomicFile::isTemporaryName("c.csv.tmp-01234567"));
  auto f = AtomicFile::create(dir.path("out.csv"), named());
  ASSERT_TRUE(f.ok());
  ASSERT_TRUE((*f)->commit().ok());
  std::vector<std::string> want = {".b.csv.tmp-89abcdef", ".d.csv.tmp-0123abc",
                                   ".e.csv.tmp-0123ABCD", ".f.csv.tmp-0123abcdx",
                                   "c.csv.tmp-01234567",  "out.csv", "sub"};
  std::vector<std::string> got = dir.entries();
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  EXPECT_TRUE(std::filesystem::exists(dir.path("sub/.g.csv.tmp-0123abcd")));
}

}  // namespace
}  // namespace geste::io
