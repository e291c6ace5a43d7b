#include "derivation/file_reading.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "derivation/loader.hpp"
#include "derivation/problems.hpp"
#include "io/regular_file.hpp"

namespace dc::derivation {
namespace detail {
namespace {

// io's wording of why a file was refused, as a derivation file's error.
std::string loader_wording(const io::ReadError& e) {
  switch (e.reason()) {
    case io::ReadError::Reason::not_regular:
      if (e.file_type() == io::FileType::directory) {
        return "this is a directory, not a derivation file";
      }
      return e.message() + "; derivations are read from regular files only";
    case io::ReadError::Reason::too_big:
      return e.message() + " (raise it with --max-file-bytes)";
    default:
      return e.message();
  }
}

}  // namespace

[[noreturn]] void fail_file(const std::string& path, const std::string& message) {
  throw LoadError({error_at(path, SourcePosition{1, 1}, message)});
}

std::string too_big(std::uintmax_t size, std::size_t limit) {
  return "the file is " + std::to_string(size) + " bytes, over the limit of " +
         std::to_string(limit) + " bytes (raise it with --max-file-bytes)";
}

std::string read_regular_file(const std::string& path, std::size_t max_bytes) {
  try {
    return io::read_regular_file(path, max_bytes);
  } catch (const io::ReadError& e) {
    fail_file(path, loader_wording(e));
  }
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
