#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>

namespace fvp {
namespace fs = std::filesystem;
namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fvp_core_test_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(AtomicWrite, CreatesFoldersAndReplacesContents) {
  const fs::path file = scratch("replace") / "a" / "b.txt";
  writeTextAtomic(file, "one");
  writeTextAtomic(file, "two");
  EXPECT_EQ(readText(file), "two");
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator{}), 1);
}

TEST(AtomicWrite, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path file = scratch("fail") / "out.txt";
  writeTextAtomic(file, "kept");
  EXPECT_THROW(writeAtomic(file,
                           [](const fs::path& tmp) {
                             writeTextAtomic(tmp, "half");
                             throw Error(tmp, "interrupted");
                           }),
               Error);
  EXPECT_EQ(readText(file), "kept");
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator{}), 1);
}

// A rename would turn a FIFO, device or folder into a regular file.
TEST(AtomicWrite, RefusesToReplaceANonRegularFile) {
  const fs::path dir = scratch("special");
  fs::create_directories(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  for (const char* name : {"fifo", "folder"}) {
    EXPECT_THROW(writeTextAtomic(dir / name, "x"), Error) << name;
  }
  EXPECT_EQ(fs::status(dir / "fifo").type(), fs::file_type::fifo);
  EXPECT_TRUE(fs::is_directory(dir / "folder"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 2);
}

TEST(AtomicWrite, MissingFileIsNamed) {
  try {
    readText("/nonexistent/fvp/file.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), "/nonexistent/fvp/file.yaml");
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
}

}  // namespace
}  // namespace fvp
