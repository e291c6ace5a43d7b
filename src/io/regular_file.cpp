#include "io/regular_file.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace dc::io {
namespace {

using Reason = ReadError::Reason;

FileType type_of(mode_t mode) {
  if (S_ISREG(mode)) return FileType::regular;
  if (S_ISDIR(mode)) return FileType::directory;
  if (S_ISFIFO(mode)) return FileType::fifo;
  if (S_ISCHR(mode)) return FileType::character_device;
  if (S_ISBLK(mode)) return FileType::block_device;
  if (S_ISSOCK(mode)) return FileType::socket;
  return FileType::other;
}

std::string worded(Reason reason, int error_number, FileType type, std::uintmax_t size,
                   std::size_t limit) {
  switch (reason) {
    case Reason::cannot_stat:
    case Reason::cannot_read:
      return std::string("cannot read the file: ") + std::strerror(error_number);
    case Reason::cannot_open:
      return std::string("cannot open the file: ") + std::strerror(error_number);
    case Reason::not_regular:
      return type == FileType::other
                 ? "this is not a regular file"
                 : std::string("this is ") + file_type_name(type) + ", not a regular file";
    case Reason::too_big:
      return "the file is " + std::to_string(size) + " bytes, over the limit of " +
             std::to_string(limit) + " bytes";
  }
  return "cannot read the file";
}

[[noreturn]] void fail(const std::string& path, Reason reason, int error_number = 0,
                       FileType type = FileType::regular, std::uintmax_t size = 0,
                       std::size_t limit = 0) {
  throw ReadError(path, reason, error_number, type, size, limit);
}

// A regular file of at most `max_bytes`, by what stat said of it.
void check(const std::string& path, const struct stat& info, std::size_t max_bytes) {
  if (!S_ISREG(info.st_mode)) fail(path, Reason::not_regular, 0, type_of(info.st_mode));
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > max_bytes) fail(path, Reason::too_big, 0, FileType::regular, size, max_bytes);
}

}  // namespace

const char* file_type_name(FileType type) {
  switch (type) {
    case FileType::regular:
      return "a regular file";
    case FileType::directory:
      return "a directory";
    case FileType::fifo:
      return "a FIFO";
    case FileType::character_device:
      return "a character device";
    case FileType::block_device:
      return "a block device";
    case FileType::socket:
      return "a socket";
    case FileType::other:
      break;
  }
  return "not a regular file";
}

ReadError::ReadError(std::string path, Reason reason, int error_number, FileType type,
                     std::uintmax_t size, std::size_t limit)
    : std::runtime_error(path + ": " + worded(reason, error_number, type, size, limit)),
      path_(std::move(path)),
      reason_(reason),
      error_number_(error_number),
      type_(type),
      size_(size),
      limit_(limit),
      message_(worded(reason, error_number, type, size, limit)) {}

std::string read_regular_file(const std::string& path, std::size_t max_bytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail(path, Reason::cannot_stat, errno);
  check(path, info, max_bytes);
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (!fd.valid()) fail(path, Reason::cannot_open, errno);
  if (::fstat(fd.get(), &info) != 0) fail(path, Reason::cannot_read, errno);
  check(path, info, max_bytes);
  return read_to_end(fd, path, max_bytes);
}

std::string read_to_end(const FileDescriptor& fd, const std::string& path, std::size_t max_bytes) {
  std::string text;
  std::array<char, 1 << 16> buffer{};
  for (;;) {
    const ssize_t count = ::read(fd.get(), buffer.data(), buffer.size());
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) fail(path, Reason::cannot_read, errno);
    if (count == 0) break;
    const auto bytes = static_cast<std::size_t>(count);
    // The file grew since fstat: refuse it rather than read without end.
    if (text.size() + bytes > max_bytes) {
      fail(path, Reason::too_big, 0, FileType::regular, text.size() + bytes, max_bytes);
    }
    text.append(buffer.data(), bytes);
  }
  return text;
}

}  // namespace dc::io
