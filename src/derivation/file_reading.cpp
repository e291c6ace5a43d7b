#include "derivation/file_reading.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "derivation/loader.hpp"
#include "derivation/problems.hpp"

namespace dc::derivation {
namespace detail {
namespace {

std::string not_regular(mode_t mode) {
  std::string kind = "not a regular file";
  if (S_ISDIR(mode)) return "this is a directory, not a derivation file";
  if (S_ISFIFO(mode)) kind = "a FIFO";
  if (S_ISCHR(mode)) kind = "a character device";
  if (S_ISBLK(mode)) kind = "a block device";
  if (S_ISSOCK(mode)) kind = "a socket";
  return "this is " + kind + ", not a regular file; derivations are read from regular files only";
}

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { ::close(fd_); }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

[[noreturn]] void fail_file(const std::string& path, const std::string& message) {
  throw LoadError({error_at(path, SourcePosition{1, 1}, message)});
}

std::string too_big(std::uintmax_t size, std::size_t limit) {
  return "the file is " + std::to_string(size) + " bytes, over the limit of " +
         std::to_string(limit) + " bytes (raise it with --max-file-bytes)";
}

std::string read_regular_file(const std::string& path, std::size_t max_bytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail_file(path, system_error("cannot read the file"));
  if (!S_ISREG(info.st_mode)) fail_file(path, not_regular(info.st_mode));
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    fail_file(path, too_big(static_cast<std::uintmax_t>(info.st_size), max_bytes));
  }
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) fail_file(path, system_error("cannot open the file"));
  if (::fstat(fd.get(), &info) != 0) fail_file(path, system_error("cannot read the file"));
  if (!S_ISREG(info.st_mode)) fail_file(path, not_regular(info.st_mode));

  std::string text;
  std::array<char, 1 << 16> buffer{};
  for (;;) {
    const ssize_t count = ::read(fd.get(), buffer.data(), buffer.size());
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) fail_file(path, system_error("cannot read the file"));
    if (count == 0) break;
    const auto bytes = static_cast<std::size_t>(count);
    if (text.size() + bytes > max_bytes) fail_file(path, too_big(text.size() + bytes, max_bytes));
    text.append(buffer.data(), bytes);
  }
  return text;
}

}  // namespace detail

std::vector<std::string> derivation_files(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) return {path};
  std::filesystem::directory_iterator entry(path, error);
  if (error) detail::fail_file(path, "cannot read the directory: " + error.message());
  const std::string prefix = path.ends_with('/') ? path : path + "/";
  std::vector<std::string> files;
  for (; entry != std::filesystem::directory_iterator(); entry.increment(error)) {
    if (error) detail::fail_file(path, "cannot read the directory: " + error.message());
    const std::string name = entry->path().filename().string();
    if (name.starts_with('.') || !name.ends_with(".toml")) continue;
    std::error_code type_error;
    if (entry->is_directory(type_error)) continue;
    files.push_back(prefix + name);
  }
  if (error) detail::fail_file(path, "cannot read the directory: " + error.message());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace dc::derivation
