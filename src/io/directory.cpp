#include "io/directory.hpp"

#include <cerrno>
#include <dirent.h>
#include <fcntl.h>
#include <limits>
#include <random>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include "io/regular_file.hpp"

namespace dc::io {
namespace {

[[noreturn]] void fail(const std::string& shown, int error) { throw Error(shown, error); }

constexpr int directory_flags = O_DIRECTORY | O_NOFOLLOW | O_RDONLY | O_CLOEXEC;

// Twelve letters from the kernel's generator: not guessable from the pid or time.
std::string random_suffix() {
  static constexpr char letters[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device random;
  std::string suffix;
  for (int i = 0; i < 12; ++i) suffix += letters[random() % (sizeof letters - 1)];
  return suffix;
}

}  // namespace

EntryKind entry_kind_at(int dir, const std::string& name, const std::string& shown) {
  struct stat st {};
  if (::fstatat(dir, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
    if (errno == ENOENT) return EntryKind::missing;
    fail(shown, errno);
  }
  if (S_ISDIR(st.st_mode)) return EntryKind::directory;
  if (S_ISLNK(st.st_mode)) return EntryKind::symlink;
  if (S_ISREG(st.st_mode)) return EntryKind::regular;
  return EntryKind::other;
}

FileDescriptor open_directory(const std::string& path) {
  FileDescriptor fd(::open(path.c_str(), O_DIRECTORY | O_RDONLY | O_CLOEXEC));
  if (!fd.valid()) fail(path, errno);
  return fd;
}

OpenedDirectory open_subdirectory_at(int parent, const std::string& name) {
  OpenedDirectory opened{FileDescriptor(::openat(parent, name.c_str(), directory_flags)), 0};
  if (!opened.fd.valid()) opened.error = errno;
  return opened;
}

FileDescriptor make_subdirectory_at(int parent, const std::string& name, const std::string& shown) {
  if (::mkdirat(parent, name.c_str(), 0755) != 0 && errno != EEXIST) fail(shown, errno);
  OpenedDirectory opened = open_subdirectory_at(parent, name);
  if (!opened.fd.valid()) fail(shown, opened.error);
  return std::move(opened.fd);
}

FileDescriptor make_unique_directory_at(int parent, const std::string& prefix, std::string& name,
                                        const std::string& shown) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    name = prefix + random_suffix();
    if (::mkdirat(parent, name.c_str(), 0700) == 0) {
      OpenedDirectory opened = open_subdirectory_at(parent, name);
      if (!opened.fd.valid()) {
        ::unlinkat(parent, name.c_str(), AT_REMOVEDIR);
        fail(shown + "/" + name, opened.error);
      }
      return std::move(opened.fd);
    }
    if (errno != EEXIST) fail(shown + "/" + name, errno);
  }
  fail(shown + "/" + prefix + "*", EEXIST);
}

void write_new_file_at(int dir, const std::string& name, const std::string& content,
                       const std::string& shown) {
  FileDescriptor fd(
      ::openat(dir, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644));
  if (!fd.valid()) fail(shown, errno);
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd.get(), data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(shown, errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd.get()) != 0) fail(shown, errno);
  // close() reports a write error that a network file system deferred.
  if (::close(fd.release()) != 0) fail(shown, errno);
}

std::string read_file_at(int dir, const std::string& name, const std::string& shown) {
  FileDescriptor fd(::openat(dir, name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  if (!fd.valid()) fail(shown, errno);
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) fail(shown, errno);
  if (!S_ISREG(st.st_mode)) fail(shown, EINVAL);
  return read_to_end(fd, shown, std::numeric_limits<std::size_t>::max());
}

void rename_at(int from_dir, const std::string& from, int to_dir, const std::string& to,
               const std::string& shown) {
  if (::renameat(from_dir, from.c_str(), to_dir, to.c_str()) != 0) fail(shown, errno);
}

void unlink_at(int dir, const std::string& name, const std::string& shown) {
  if (::unlinkat(dir, name.c_str(), 0) != 0) fail(shown, errno);
}

std::vector<std::string> list_directory(int dir, const std::string& shown) {
  // fdopendir takes the descriptor it is given: give it a copy. The copy
  // shares the read position, so start from the beginning.
  const int copy = ::fcntl(dir, F_DUPFD_CLOEXEC, 0);
  if (copy < 0) fail(shown, errno);
  DIR* stream = ::fdopendir(copy);
  if (stream == nullptr) {
    const int error = errno;
    ::close(copy);
    fail(shown, error);
  }
  ::rewinddir(stream);
  std::vector<std::string> names;
  errno = 0;
  while (const dirent* entry = ::readdir(stream)) {
    const std::string entry_name = entry->d_name;
    if (entry_name != "." && entry_name != "..") names.push_back(entry_name);
    errno = 0;
  }
  const int error = errno;
  ::closedir(stream);
  if (error != 0) fail(shown, error);
  return names;
}

void remove_tree_at(int parent, const std::string& name) noexcept {
  try {
    OpenedDirectory opened = open_subdirectory_at(parent, name);
    if (opened.fd.valid()) {
      for (const auto& entry : list_directory(opened.fd.get(), name)) {
        if (entry_kind_at(opened.fd.get(), entry, entry) == EntryKind::directory) {
          remove_tree_at(opened.fd.get(), entry);
        } else {
          ::unlinkat(opened.fd.get(), entry.c_str(), 0);
        }
      }
    }
    ::unlinkat(parent, name.c_str(), AT_REMOVEDIR);
  } catch (...) {
    // Best effort: a clean-up must not hide the error that caused it.
  }
}

void replace_file(const std::string& path, const std::string& content) {
  const std::size_t slash = path.rfind('/');
  const std::string directory =
      slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.empty()) fail(path, EISDIR);
  const FileDescriptor dir(::open(directory.c_str(), O_DIRECTORY | O_RDONLY | O_CLOEXEC));
  if (!dir.valid()) fail(path, errno);
  // Hidden, so that a listing or a glob of the directory passes it over.
  const std::string temporary = "." + name + "." + random_suffix() + ".tmp";
  try {
    write_new_file_at(dir.get(), temporary, content, path);
    rename_at(dir.get(), temporary, dir.get(), name, path);
  } catch (const Error&) {
    ::unlinkat(dir.get(), temporary.c_str(), 0);
    throw;
  }
}

}  // namespace dc::io
