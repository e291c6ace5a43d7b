#include "cli/pdf_build.hpp"

#include <cerrno>
#include <cstdlib>
#include <exception>
#include <fcntl.h>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;
#include <vector>

#include "io/directory.hpp"

namespace dc::cli {
namespace {

namespace fs = std::filesystem;

// Our environment for LaTeX and rsvg-convert, made reproducible: a date
// from SOURCE_DATE_EPOCH (the caller's, else 0) wherever a date is still
// written, and FORCE_SOURCE_DATE=1 so that TeX's \today and \time use it.
std::vector<std::string> reproducible_environment() {
  std::vector<std::string> environment;
  bool epoch = false;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (entry.rfind("FORCE_SOURCE_DATE=", 0) == 0) continue;
    epoch = epoch || entry.rfind("SOURCE_DATE_EPOCH=", 0) == 0;
    environment.push_back(entry);
  }
  if (!epoch) environment.emplace_back("SOURCE_DATE_EPOCH=0");
  environment.emplace_back("FORCE_SOURCE_DATE=1");
  return environment;
}

// Runs `argv` (found on PATH) with `directory` as its working directory,
// stdin, stdout and stderr on /dev/null and reproducible_environment(). No
// shell: each argument reaches the program as it is, whatever quotes or
// `$(...)` a path has. Returns the exit status, or -1 when the program could
// not be started or was killed.
int run_quietly(std::vector<std::string> argv, const io::FileDescriptor& directory) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> environment = reproducible_environment();
  std::vector<char*> envp;
  for (auto& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    // In the child only plain system calls until exec: nothing that allocates.
    const int null = ::open("/dev/null", O_RDWR);
    if (null < 0 || ::fchdir(directory.get()) != 0 || ::dup2(null, 0) < 0 || ::dup2(null, 1) < 0 ||
        ::dup2(null, 2) < 0) {
      ::_exit(127);
    }
    if (null > 2) ::close(null);
    ::execvpe(args[0], args.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A new directory under the temporary directory (TMPDIR), with a name that
// nobody can predict or make first (unlike /tmp/derivcheck-pdf-PID, which
// another user of a shared /tmp could plant as a link), removed with all in
// it however the PDF build ends.
class ScratchDirectory {
 public:
  ScratchDirectory()
      : parent_path_(fs::temp_directory_path().string()),
        parent_(io::open_directory(parent_path_)),
        fd_(io::make_unique_directory_at(parent_.get(), "derivcheck-pdf-", name_, parent_path_)) {}
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory() { io::remove_tree_at(parent_.get(), name_); }

  [[nodiscard]] const io::FileDescriptor& fd() const { return fd_; }
  [[nodiscard]] std::string path() const { return parent_path_ + "/" + name_; }

 private:
  std::string parent_path_;
  io::FileDescriptor parent_;
  std::string name_;
  io::FileDescriptor fd_;
};

}  // namespace

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? end : end - start);
    if (!dir.empty() && fs::exists(fs::path(dir) / program)) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

Pdf build_pdf(const report::ReportFiles& files, const std::string& out) {
  const std::string failed =
      "note: latexmk failed; no PDF (the LaTeX source is " + out + "/derivation.tex)\n";
  try {
    for (const char* program : {"latexmk", "rsvg-convert"}) {
      if (!on_path(program)) {
        return {std::nullopt, std::string("note: ") + program +
                                  " not found, so no PDF was built (install latexmk, "
                                  "texlive-latex-recommended, cm-super and librsvg2-bin to "
                                  "build it: scripts/setup --pdf)\n"};
      }
    }
    const ScratchDirectory scratch;
    const auto tex = files.find("derivation.tex");
    if (tex == files.end()) return {std::nullopt, failed};
    io::write_new_file_at(scratch.fd().get(), "derivation.tex", tex->second,
                          scratch.path() + "/derivation.tex");
    const std::string figures_shown = scratch.path() + "/figures";
    const io::FileDescriptor figures =
        io::make_subdirectory_at(scratch.fd().get(), "figures", figures_shown);
    for (const auto& [relative, content] : files) {
      const std::string prefix = "figures/";
      if (relative.rfind(prefix, 0) != 0 || !relative.ends_with(".svg")) continue;
      const std::string name = relative.substr(prefix.size());
      if (name.find('/') != std::string::npos) continue;
      io::write_new_file_at(figures.get(), name, content, figures_shown + "/" + name);
      const std::string pdf = prefix + name.substr(0, name.size() - 4) + ".pdf";
      // A figure that does not convert is a box with its name in the PDF.
      run_quietly({"rsvg-convert", "-f", "pdf", "-o", pdf, relative}, scratch.fd());
    }
    // The same bytes on every run: no dates, no trailer /ID, and none of the
    // figures' file names or metadata (pdfTeX's PTEX.* keys). A wrapper sets
    // them, so report/derivation.tex stays plain LaTeX.
    io::write_new_file_at(scratch.fd().get(), "reproducible.tex",
                          "\\pdfinfoomitdate=1\n\\pdftrailerid{}\n\\pdfsuppressptexinfo=-1\n"
                          "\\input{derivation.tex}\n",
                          scratch.path() + "/reproducible.tex");
    const int rc = run_quietly(
        {"latexmk", "-pdf", "-interaction=nonstopmode", "-jobname=derivation", "reproducible.tex"},
        scratch.fd());
    if (rc != 0 ||
        io::entry_kind_at(scratch.fd().get(), "derivation.pdf",
                          scratch.path() + "/derivation.pdf") != io::EntryKind::regular) {
      return {std::nullopt, failed};
    }
    return {
        io::read_file_at(scratch.fd().get(), "derivation.pdf", scratch.path() + "/derivation.pdf"),
        "wrote " + (fs::path(out) / "derivation.pdf").string() + "\n"};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("note: no PDF was built (") + e.what() + ")\n"};
  }
}

}  // namespace dc::cli
