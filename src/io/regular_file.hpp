#pragma once
// Reading a whole regular file within a byte limit, without ever blocking on
// a FIFO or a device that a path names (or is swapped for) by mistake.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "io/file_descriptor.hpp"

namespace dc::io {

/// What a path turned out to be.
enum class FileType { regular, directory, fifo, character_device, block_device, socket, other };

/// "a regular file", "a directory", "a FIFO", "a character device", ...
[[nodiscard]] const char* file_type_name(FileType type);

/// Why read_regular_file refused a file, with what the caller needs to word
/// it its own way (a derivation file, a JSON table).
class ReadError : public std::runtime_error {
 public:
  enum class Reason {
    cannot_stat,  ///< stat(2) failed: error_number()
    cannot_open,  ///< open(2) failed: error_number()
    cannot_read,  ///< fstat(2) or read(2) failed: error_number()
    not_regular,  ///< file_type() says what it is instead
    too_big,      ///< size() bytes (or more) against limit()
  };

  ReadError(std::string path, Reason reason, int error_number, FileType type, std::uintmax_t size,
            std::size_t limit);

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] Reason reason() const noexcept { return reason_; }
  [[nodiscard]] int error_number() const noexcept { return error_number_; }
  [[nodiscard]] FileType file_type() const noexcept { return type_; }
  [[nodiscard]] std::uintmax_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t limit() const noexcept { return limit_; }
  /// The problem without the path: "cannot read the file: No such file or
  /// directory", "this is a FIFO, not a regular file", "the file is 9 bytes,
  /// over the limit of 8 bytes". `what()` is "PATH: " and this.
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string path_;
  Reason reason_;
  int error_number_;
  FileType type_;
  std::uintmax_t size_;
  std::size_t limit_;
  std::string message_;
};

/// The bytes of the regular file at `path` (a symbolic link is followed: the
/// user named it), if there are at most `max_bytes`. Checks the type before
/// opening (opening a FIFO blocks) and opens without blocking in case the
/// path is replaced by one in between. Throws ReadError.
[[nodiscard]] std::string read_regular_file(const std::string& path, std::size_t max_bytes);

/// The rest of the open file `fd`, if there are at most `max_bytes` of it;
/// `path` names it in the ReadError thrown otherwise.
[[nodiscard]] std::string read_to_end(const FileDescriptor& fd, const std::string& path,
                                      std::size_t max_bytes);

}  // namespace dc::io
