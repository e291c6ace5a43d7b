// File operations relative to an open directory: they never go through a
// symbolic link below the directory opened, and replace_file puts a file in
// place whole.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/directory.hpp"
#include "support/test_support.hpp"

namespace dc::test {
namespace {

namespace fs = std::filesystem;

TEST(IoDirectory, WritesListsReadsRenamesAndUnlinks) {
  const std::string dir = make_temp_dir();
  const io::FileDescriptor top = io::open_directory(dir);
  io::write_new_file_at(top.get(), "a.txt", "alpha", dir + "/a.txt");
  EXPECT_EQ(read_text(dir + "/a.txt"), "alpha");
  EXPECT_EQ(io::read_file_at(top.get(), "a.txt", "a.txt"), "alpha");
  EXPECT_EQ(io::entry_kind_at(top.get(), "a.txt", "a.txt"), io::EntryKind::regular);
  EXPECT_EQ(io::entry_kind_at(top.get(), "none", "none"), io::EntryKind::missing);
  // O_EXCL: never over an existing file.
  EXPECT_THROW(io::write_new_file_at(top.get(), "a.txt", "again", "a.txt"), io::Error);
  io::rename_at(top.get(), "a.txt", top.get(), "b.txt", "b.txt");
  EXPECT_EQ(io::list_directory(top.get(), dir), std::vector<std::string>{"b.txt"});
  io::unlink_at(top.get(), "b.txt", "b.txt");
  EXPECT_TRUE(io::list_directory(top.get(), dir).empty());
}

TEST(IoDirectory, NeverGoesThroughALinkBelowTheDirectoryOpened) {
  const std::string dir = make_temp_dir();
  const std::string elsewhere = make_temp_dir();
  write_text(elsewhere + "/secret.txt", "secret");
  fs::create_directory_symlink(elsewhere, dir + "/sub");
  fs::create_symlink(elsewhere + "/secret.txt", dir + "/file.txt");
  const io::FileDescriptor top = io::open_directory(dir);
  EXPECT_EQ(io::entry_kind_at(top.get(), "sub", "sub"), io::EntryKind::symlink);
  const io::OpenedDirectory sub = io::open_subdirectory_at(top.get(), "sub");
  EXPECT_FALSE(sub.fd.valid());
  EXPECT_TRUE(sub.error == ENOTDIR || sub.error == ELOOP) << sub.error;
  EXPECT_THROW((void)io::make_subdirectory_at(top.get(), "sub", "sub"), io::Error);
  EXPECT_THROW((void)io::read_file_at(top.get(), "file.txt", "file.txt"), io::Error);
  EXPECT_THROW(io::write_new_file_at(top.get(), "file.txt", "x", "file.txt"), io::Error);
  EXPECT_EQ(read_text(elsewhere + "/secret.txt"), "secret");
}

TEST(IoDirectory, UniqueDirectoriesAreNewAndRemovedWhole) {
  const std::string dir = make_temp_dir();
  const io::FileDescriptor top = io::open_directory(dir);
  std::string first, second;
  {
    const io::FileDescriptor a = io::make_unique_directory_at(top.get(), "tmp-", first, dir);
    const io::FileDescriptor b = io::make_unique_directory_at(top.get(), "tmp-", second, dir);
    EXPECT_NE(first, second);
    EXPECT_EQ(first.rfind("tmp-", 0), 0u);
    EXPECT_EQ(fs::status(dir + "/" + first).permissions() & fs::perms::all, fs::perms::owner_all);
    const io::FileDescriptor inner = io::make_subdirectory_at(a.get(), "inner", "inner");
    io::write_new_file_at(inner.get(), "f.txt", "f", "f.txt");
  }
  io::remove_tree_at(top.get(), first);
  io::remove_tree_at(top.get(), second);
  EXPECT_TRUE(io::list_directory(top.get(), dir).empty());
}

TEST(IoDirectory, ErrorsNameThePathShown) {
  try {
    (void)io::open_directory("/nonexistent/dir");
    FAIL() << "opened";
  } catch (const io::Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir: No such file or directory");
    EXPECT_EQ(e.error_number(), ENOENT);
  }
}

TEST(IoDirectory, ReplaceFileReplacesWholeAndLeavesNoTemporary) {
  const std::string dir = make_temp_dir();
  const std::string path = dir + "/figure.svg";
  io::replace_file(path, "first");
  EXPECT_EQ(read_text(path), "first");
  io::replace_file(path, "second");
  EXPECT_EQ(read_text(path), "second");
  const io::FileDescriptor top = io::open_directory(dir);
  EXPECT_EQ(io::list_directory(top.get(), dir), std::vector<std::string>{"figure.svg"});
}

TEST(IoDirectory, ReplaceFileReplacesALinkRatherThanWritingThroughIt) {
  const std::string dir = make_temp_dir();
  const std::string elsewhere = make_temp_dir() + "/kept.txt";
  write_text(elsewhere, "kept");
  fs::create_symlink(elsewhere, dir + "/out.svg");
  io::replace_file(dir + "/out.svg", "new");
  EXPECT_EQ(read_text(elsewhere), "kept");
  EXPECT_FALSE(fs::is_symlink(dir + "/out.svg"));
  EXPECT_EQ(read_text(dir + "/out.svg"), "new");
}

TEST(IoDirectory, ReplaceFileFailsOnAMissingDirectoryNamingThePath) {
  const std::string path = make_temp_dir() + "/missing/out.svg";
  try {
    io::replace_file(path, "x");
    FAIL() << "written";
  } catch (const io::Error& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_EQ(e.error_number(), ENOENT);
  }
}

TEST(IoDirectory, ReplaceFileRefusesADirectoryInTheWay) {
  const std::string dir = make_temp_dir();
  fs::create_directory(dir + "/taken");
  EXPECT_THROW(io::replace_file(dir + "/taken", "x"), io::Error);
  const io::FileDescriptor top = io::open_directory(dir);
  EXPECT_EQ(io::list_directory(top.get(), dir), std::vector<std::string>{"taken"});
}

}  // namespace
}  // namespace dc::test
