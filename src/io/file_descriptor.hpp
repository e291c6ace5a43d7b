#pragma once
// The one owned file descriptor of derivcheck, and the error every file
// operation of src/io throws.

#include <stdexcept>
#include <string>

namespace dc::io {

/// A file descriptor closed when it goes. Invalid (-1) when default-made,
/// moved from or released.
class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) noexcept : fd_(fd) {}
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.release()) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor();

  [[nodiscard]] int get() const noexcept { return fd_; }
  [[nodiscard]] bool valid() const noexcept { return fd_ >= 0; }
  /// Gives up ownership: the caller closes what this returns.
  int release() noexcept;

 private:
  int fd_ = -1;
};

/// A system call on `path` failed with `error_number` (an errno value).
/// `what()` is "PATH: strerror".
class Error : public std::runtime_error {
 public:
  Error(const std::string& path, int error_number);
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] int error_number() const noexcept { return error_number_; }
  /// strerror(error_number()): the message without the path.
  [[nodiscard]] std::string reason() const;

 private:
  std::string path_;
  int error_number_;
};

}  // namespace dc::io
