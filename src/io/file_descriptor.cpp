#include "io/file_descriptor.hpp"

#include <cstring>
#include <unistd.h>

namespace dc::io {

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

FileDescriptor::~FileDescriptor() {
  if (fd_ >= 0) ::close(fd_);
}

int FileDescriptor::release() noexcept {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

Error::Error(const std::string& path, int error_number)
    : std::runtime_error(path + ": " + std::strerror(error_number)),
      path_(path),
      error_number_(error_number) {}

std::string Error::reason() const { return std::strerror(error_number_); }

}  // namespace dc::io
