// io::FileDescriptor closes what it owns exactly once; io::Error keeps the
// path and errno apart from its text.

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>
#include <utility>

#include <gtest/gtest.h>

#include "io/file_descriptor.hpp"

namespace dc::test {
namespace {

bool is_open(int fd) { return ::fcntl(fd, F_GETFD) != -1; }

TEST(IoFileDescriptor, ClosesWhenItGoes) {
  int raw = -1;
  {
    const io::FileDescriptor fd(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    ASSERT_TRUE(fd.valid());
    raw = fd.get();
    EXPECT_TRUE(is_open(raw));
  }
  EXPECT_FALSE(is_open(raw));
}

TEST(IoFileDescriptor, MovingHandsOverOwnership) {
  io::FileDescriptor a(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  const int raw = a.get();
  io::FileDescriptor b(std::move(a));
  EXPECT_FALSE(a.valid());  // NOLINT(bugprone-use-after-move): moved-from is invalid
  EXPECT_EQ(b.get(), raw);
  io::FileDescriptor c;
  c = std::move(b);
  EXPECT_EQ(c.get(), raw);
  EXPECT_TRUE(is_open(raw));
  c = io::FileDescriptor();
  EXPECT_FALSE(is_open(raw));
}

TEST(IoFileDescriptor, ReleaseGivesUpOwnership) {
  io::FileDescriptor fd(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  const int raw = fd.release();
  EXPECT_FALSE(fd.valid());
  EXPECT_TRUE(is_open(raw));
  ::close(raw);
}

TEST(IoFileDescriptor, DefaultIsInvalid) {
  const io::FileDescriptor fd;
  EXPECT_FALSE(fd.valid());
  EXPECT_EQ(fd.get(), -1);
}

TEST(IoError, NamesThePathAndTheSystemsReason) {
  const io::Error e("dir/a:b.txt", ENOENT);
  EXPECT_STREQ(e.what(), "dir/a:b.txt: No such file or directory");
  EXPECT_EQ(e.path(), "dir/a:b.txt");
  EXPECT_EQ(e.error_number(), ENOENT);
  EXPECT_EQ(e.reason(), "No such file or directory");
}

}  // namespace
}  // namespace dc::test
