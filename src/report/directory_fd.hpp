#pragma once
// File operations relative to an open directory (openat, renameat, ...), so
// that a path is resolved once, when its directory is opened, and a symbolic
// link swapped in later cannot redirect a write. Used to write the report
// directory and the PDF's scratch directory.
//
// Functions that throw take `shown`, the path to name in the message; they
// throw std::runtime_error("SHOWN: strerror").

#include <string>
#include <vector>

namespace dc::report {

/// An owned file descriptor, closed when it goes.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) noexcept : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(other.release()) {}
  Fd& operator=(Fd&& other) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd();

  [[nodiscard]] int get() const noexcept { return fd_; }
  [[nodiscard]] bool valid() const noexcept { return fd_ >= 0; }
  int release() noexcept;

 private:
  int fd_ = -1;
};

/// What is at `name` in a directory, without following a symbolic link.
enum class EntryKind { missing, directory, symlink, regular, other };
[[nodiscard]] EntryKind entry_kind_at(int dir, const std::string& name, const std::string& shown);

/// The directory the user named (a symbolic link to it is followed: it is
/// the user's choice). Throws when it cannot be opened as a directory.
[[nodiscard]] Fd open_directory(const std::string& path);

/// The subdirectory `name` of `parent`, never through a symbolic link.
/// Invalid, with `error` set to the errno, when that fails (ENOENT when it
/// is missing; ENOTDIR when it is a file or a symbolic link).
struct OpenedDirectory {
  Fd fd;
  int error = 0;
};
[[nodiscard]] OpenedDirectory open_subdirectory_at(int parent, const std::string& name);

/// Creates the subdirectory `name` of `parent` if missing and opens it,
/// never through a symbolic link. Throws on failure.
[[nodiscard]] Fd make_subdirectory_at(int parent, const std::string& name,
                                      const std::string& shown);

/// Creates a new directory `prefix` + a random suffix in `parent`, mode
/// 0700, that nobody could have made or predicted (mkdtemp on a directory
/// descriptor). `name` is set to its name. Throws on failure.
[[nodiscard]] Fd make_unique_directory_at(int parent, const std::string& prefix, std::string& name,
                                          const std::string& shown);

/// Writes `content` to the new file `name` in `dir` (O_EXCL, O_NOFOLLOW:
/// never an existing file or link), mode 0644 less the umask, and syncs it
/// so that a rename over the old file never leaves a truncated one.
void write_new_file_at(int dir, const std::string& name, const std::string& content,
                       const std::string& shown);

/// The bytes of the regular file `name` in `dir`, not through a symbolic link.
[[nodiscard]] std::string read_file_at(int dir, const std::string& name, const std::string& shown);

/// renameat(2): replaces whatever file or link is at the destination, whole.
void rename_at(int from_dir, const std::string& from, int to_dir, const std::string& to,
               const std::string& shown);

/// unlinkat(2) of a file or symbolic link (never what the link points to).
void unlink_at(int dir, const std::string& name, const std::string& shown);

/// The names in `dir`, without "." and "..".
[[nodiscard]] std::vector<std::string> list_directory(int dir, const std::string& shown);

/// Removes the directory `name` of `parent` and everything below it, never
/// following a symbolic link; errors are ignored (for clean-up on any exit).
void remove_tree_at(int parent, const std::string& name) noexcept;

}  // namespace dc::report
