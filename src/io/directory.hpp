#pragma once
// File operations relative to an open directory (openat, renameat, ...), so
// that a path is resolved once, when its directory is opened, and a symbolic
// link swapped in later cannot redirect a write. Used to write the report
// directory, the PDF's scratch directory and explain's figure.
//
// Functions that throw take `shown`, the path to name in the message; they
// throw io::Error ("SHOWN: strerror").

#include <string>
#include <vector>

#include "io/file_descriptor.hpp"

namespace dc::io {

/// What is at `name` in a directory, without following a symbolic link.
enum class EntryKind { missing, directory, symlink, regular, other };
[[nodiscard]] EntryKind entry_kind_at(int dir, const std::string& name, const std::string& shown);

/// The directory the user named (a symbolic link to it is followed: it is
/// the user's choice). Throws when it cannot be opened as a directory.
[[nodiscard]] FileDescriptor open_directory(const std::string& path);

/// The subdirectory `name` of `parent`, never through a symbolic link.
/// Invalid, with `error` set to the errno, when that fails (ENOENT when it
/// is missing; ENOTDIR when it is a file or a symbolic link).
struct OpenedDirectory {
  FileDescriptor fd;
  int error = 0;
};
[[nodiscard]] OpenedDirectory open_subdirectory_at(int parent, const std::string& name);

/// Creates the subdirectory `name` of `parent` if missing and opens it,
/// never through a symbolic link. Throws on failure.
[[nodiscard]] FileDescriptor make_subdirectory_at(int parent, const std::string& name,
                                                  const std::string& shown);

/// Creates a new directory `prefix` + a random suffix in `parent`, mode
/// 0700, that nobody could have made or predicted (mkdtemp on a directory
/// descriptor). `name` is set to its name. Throws on failure.
[[nodiscard]] FileDescriptor make_unique_directory_at(int parent, const std::string& prefix,
                                                      std::string& name, const std::string& shown);

/// Writes `content` to the new file `name` in `dir` (O_EXCL, O_NOFOLLOW:
/// never an existing file or link), mode 0644 less the umask, and syncs it
/// so that a rename over the old file never leaves a truncated one.
void write_new_file_at(int dir, const std::string& name, const std::string& content,
                       const std::string& shown);

/// The bytes of the regular file `name` in `dir`, not through a symbolic
/// link. Throws io::Error, or ReadError when reading fails.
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

/// Replaces the file at `path` with `content` whole, or leaves it as it was:
/// writes a new file of an unpredictable name beside it (never an existing
/// file or link), syncs it, and renames it over `path`. The directory of
/// `path` is the user's choice (a link to it is followed); a link at `path`
/// itself is replaced, not written through. Throws io::Error naming `path`.
void replace_file(const std::string& path, const std::string& content);

/// Replaces the file at `path` with `content` whole, or leaves it as it was:
/// writes a new file of an unpredictable name beside it (never an existing
/// file or link), syncs it, and renames it over `path`. The directory of
/// `path` is the user's choice (a link to it is followed); a link at `path`
/// itself is replaced, not written through. Throws io::Error naming `path`.
void replace_file(const std::string& path, const std::string& content);

}  // namespace dc::io
