// io::read_regular_file reads a regular file whole within its limit and
// refuses, without blocking, a FIFO, a device, a directory, a missing file
// and one over the limit, saying which.

#include <filesystem>
#include <string>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "io/regular_file.hpp"
#include "support/test_support.hpp"

namespace dc::test {
namespace {

using Reason = io::ReadError::Reason;

io::ReadError refusal(const std::string& path, std::size_t max_bytes) {
  try {
    (void)io::read_regular_file(path, max_bytes);
  } catch (const io::ReadError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was read";
  return io::ReadError(path, Reason::cannot_read, 0, io::FileType::regular, 0, 0);
}

TEST(IoRegularFile, ReadsTheWholeFileUpToTheLimit) {
  const std::string path = make_temp_dir() + "/a.txt";
  const std::string content = std::string(70000, 'x') + "\n\0end";
  write_text(path, content);
  EXPECT_EQ(io::read_regular_file(path, content.size()), content);
  write_text(path, "");
  EXPECT_EQ(io::read_regular_file(path, 0), "");
}

TEST(IoRegularFile, FollowsALinkTheUserNamed) {
  const std::string dir = make_temp_dir();
  write_text(dir + "/target.txt", "linked");
  std::filesystem::create_symlink(dir + "/target.txt", dir + "/link.txt");
  EXPECT_EQ(io::read_regular_file(dir + "/link.txt", 100), "linked");
}

TEST(IoRegularFile, RefusesAFileOverTheLimit) {
  const std::string path = make_temp_dir() + "/big.txt";
  write_text(path, "123456789");
  const io::ReadError e = refusal(path, 8);
  EXPECT_EQ(e.reason(), Reason::too_big);
  EXPECT_EQ(e.size(), 9u);
  EXPECT_EQ(e.limit(), 8u);
  EXPECT_EQ(e.path(), path);
  EXPECT_EQ(e.message(), "the file is 9 bytes, over the limit of 8 bytes");
  EXPECT_EQ(std::string(e.what()), path + ": " + e.message());
}

TEST(IoRegularFile, RefusesAMissingFile) {
  const io::ReadError e = refusal(make_temp_dir() + "/absent.txt", 100);
  EXPECT_EQ(e.reason(), Reason::cannot_stat);
  EXPECT_EQ(e.error_number(), ENOENT);
  EXPECT_EQ(e.message(), "cannot read the file: No such file or directory");
}

TEST(IoRegularFile, RefusesAFifoWithoutBlocking) {
  const std::string fifo = make_temp_dir() + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const io::ReadError e = refusal(fifo, 100);
  EXPECT_EQ(e.reason(), Reason::not_regular);
  EXPECT_EQ(e.file_type(), io::FileType::fifo);
  EXPECT_EQ(e.message(), "this is a FIFO, not a regular file");
}

TEST(IoRegularFile, RefusesADeviceAndADirectory) {
  const io::ReadError device = refusal("/dev/null", 100);
  EXPECT_EQ(device.file_type(), io::FileType::character_device);
  EXPECT_EQ(device.message(), "this is a character device, not a regular file");
  const io::ReadError directory = refusal(make_temp_dir(), 100);
  EXPECT_EQ(directory.file_type(), io::FileType::directory);
  EXPECT_EQ(directory.message(), "this is a directory, not a regular file");
}

TEST(IoRegularFile, NamesEveryFileType) {
  EXPECT_STREQ(io::file_type_name(io::FileType::regular), "a regular file");
  EXPECT_STREQ(io::file_type_name(io::FileType::block_device), "a block device");
  EXPECT_STREQ(io::file_type_name(io::FileType::socket), "a socket");
  EXPECT_STREQ(io::file_type_name(io::FileType::other), "not a regular file");
}

}  // namespace
}  // namespace dc::test
