// Safe files through the command line: verify and report refuse a missing
// file, a directory given as a file, a FIFO (without blocking), a device and
// a file over the size limit, with exit 65 and a message; report --out writes
// only inside the directory given, and all or nothing.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/report_files.hpp"
#include "support/test_support.hpp"

namespace dc::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string& small_derivation() {
  static const std::string path = source_path("tests/golden/small-derivation.toml");
  return path;
}

RunResult report_into(const std::string& out, const std::vector<std::string>& paths = {}) {
  std::vector<std::string> args{"report", "--no-pdf", "--out", out};
  args.insert(args.end(), paths.begin(), paths.end());
  if (paths.empty()) args.push_back(small_derivation());
  return run_derivcheck(args);
}

// ------------------------------------------------------------------ reading

struct BadPath {
  std::string path;
  std::string message;
};

std::vector<BadPath> bad_paths(const TempDir& dir) {
  const std::string fifo = dir / "pipe.toml";
  EXPECT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string big = dir / "big.toml";
  write_text(big, std::string((4u << 20) + 1, '#'));
  return {
      {dir / "absent.toml", "cannot read the file: No such file or directory"},
      {fifo, "this is a FIFO, not a regular file; derivations are read from regular files only"},
      {"/dev/null",
       "this is a character device, not a regular file; derivations are read from regular "
       "files only"},
      {big,
       "the file is 4194305 bytes, over the limit of 4194304 bytes (raise it with "
       "--max-file-bytes)"},
  };
}

TEST(HardeningFiles, VerifyRefusesWhatIsNotARegularFileOfAtMostTheLimit) {
  const TempDir dir;
  for (const auto& [path, message] : bad_paths(dir)) {
    const RunResult r = run_derivcheck({"verify", path});
    EXPECT_EQ(r.exit_code, 65) << path;
    EXPECT_EQ(r.err, path + ":1:1: error: " + message + "\n");
  }
}

TEST(HardeningFiles, ReportRefusesThemAndWritesNothing) {
  const TempDir dir;
  const std::string out = dir / "report";
  for (const auto& [path, message] : bad_paths(dir)) {
    const RunResult r = report_into(out, {small_derivation(), path});
    EXPECT_EQ(r.exit_code, 65) << path;
    EXPECT_THAT(r.err, HasSubstr(path + ":1:1: error: " + message + "\n"));
    EXPECT_THAT(r.err, HasSubstr("derivcheck report: not written"));
    EXPECT_FALSE(fs::exists(out)) << path;
  }
}

// A directory argument means its *.toml files; one that has none is bad
// input, and a directory or FIFO named *.toml inside it is not read as a
// file without saying so.
TEST(HardeningFiles, DirectoriesAreReadForTheirTomlFilesOnly) {
  const TempDir dir;
  const RunResult empty = run_derivcheck({"verify", dir.path()});
  EXPECT_EQ(empty.exit_code, 65);
  EXPECT_EQ(empty.err, dir.path() + ":1:1: error: no derivation files (*.toml) here\n");

  fs::create_directory(dir / "sub.toml");
  EXPECT_EQ(run_derivcheck({"verify", dir.path()}).exit_code, 65);

  ASSERT_EQ(::mkfifo((dir / "pipe.toml").c_str(), 0600), 0);
  fs::copy_file(small_derivation(), dir / "small.toml");
  const RunResult r = run_derivcheck({"verify", dir.path()});
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_EQ(r.err, dir.path() +
                       "/pipe.toml:1:1: error: this is a FIFO, not a regular file; derivations "
                       "are read from regular files only\n");
  EXPECT_THAT(r.out, HasSubstr("small.toml"));
}

// ------------------------------------------------------------------ writing

TEST(HardeningFiles, ReportWritesOnlyInsideTheDirectoryGiven) {
  const TempDir dir;
  const std::string out = dir / "out";
  const RunResult r = report_into(out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(tree(dir.path()).count("out"), 1u);
  for (const auto& path : tree(dir.path())) EXPECT_EQ(path.rfind("out", 0), 0u) << path;
  const std::set<std::string> written = tree(out);
  EXPECT_TRUE(written.count("README.md"));
  EXPECT_TRUE(written.count("derivation.tex"));
  for (const auto& path : written) EXPECT_EQ(path.find(".derivcheck-staging"), std::string::npos);
}

// Replacing a file renames over it: a symbolic link in the report directory
// is replaced, and what it pointed to outside is left alone.
TEST(HardeningFiles, ReportReplacesASymbolicLinkInsteadOfWritingThroughIt) {
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string outside = dir / "outside.md";
  write_text(outside, "not the report's\n");
  fs::create_directory(out);
  fs::create_symlink(outside, out + "/README.md");
  ASSERT_EQ(report_into(out).exit_code, 0);
  EXPECT_EQ(read_text(outside), "not the report's\n");
  EXPECT_FALSE(fs::is_symlink(out + "/README.md"));
}

// A symbolic link where the report needs a directory (figures/) would take
// the figures outside --out: the report refuses it before writing anything,
// and leaves the link and where it points alone.
TEST(HardeningFiles, ReportDoesNotWriteThroughASymlinkedFiguresDirectory) {
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string outside = dir / "elsewhere";
  fs::create_directories(outside);
  fs::create_directory(out);
  write_text(out + "/README.md", "the old report\n");
  fs::create_symlink(outside, out + "/figures");
  const RunResult r = report_into(out);
  EXPECT_EQ(r.exit_code, 65) << r.out << r.err;
  EXPECT_EQ(r.err, "derivcheck report: error: " + out +
                       "/figures: is a symbolic link; the report is written only inside " + out +
                       ", so it does not follow it (remove the link)\n");
  EXPECT_TRUE(tree(outside).empty())
      << "report wrote " << tree(outside).size() << " files outside --out, into " << outside;
  EXPECT_TRUE(fs::is_symlink(out + "/figures"));
  EXPECT_EQ(read_text(out + "/README.md"), "the old report\n");
  EXPECT_EQ(tree(out), (std::set<std::string>{"README.md", "figures"}));
}

// A run that cannot write everything (here a regular file is where figures/
// must go) writes nothing: the old report stays as it was, and no staging
// directory is left behind.
TEST(HardeningFiles, FailedReportWriteLeavesTheOldReport) {
  const TempDir dir;
  const std::string out = dir / "out";
  fs::create_directory(out);
  write_text(out + "/README.md", "the old report\n");
  write_text(out + "/figures", "a file where the figures directory should be\n");
  const RunResult r = report_into(out);
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_EQ(r.err, "derivcheck report: error: " + out +
                       "/figures: is not a directory, and the report needs one there\n");
  EXPECT_EQ(read_text(out + "/README.md"), "the old report\n");
  EXPECT_EQ(tree(out), (std::set<std::string>{"README.md", "figures"}));
}

// A directory where the report writes a file is refused the same way.
TEST(HardeningFiles, ADirectoryWhereAReportFileGoesLeavesTheOldReport) {
  const TempDir dir;
  const std::string out = dir / "out";
  fs::create_directories(out + "/derivation.tex");
  write_text(out + "/README.md", "the old report\n");
  const RunResult r = report_into(out);
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_EQ(r.err, "derivcheck report: error: " + out +
                       "/derivation.tex: is a directory, where the report writes a file\n");
  EXPECT_EQ(read_text(out + "/README.md"), "the old report\n");
  EXPECT_EQ(tree(out), (std::set<std::string>{"README.md", "derivation.tex"}));
}

// A failure after the staging directory exists removes what was staged and
// replaces nothing: here two of the files would be "a" and "a/b", so staging
// the second fails.
TEST(HardeningFiles, AReportThatFailsWhileStagingLeavesNothingBehind) {
  const TempDir dir;
  const std::string out = dir / "out";
  fs::create_directory(out);
  write_text(out + "/README.md", "the old report\n");
  const report::ReportFiles files{{"README.md", "new\n"}, {"a", "file\n"}, {"a/b", "file\n"}};
  EXPECT_THROW(report::write_report(files, out), std::runtime_error);
  EXPECT_EQ(read_text(out + "/README.md"), "the old report\n");
  EXPECT_EQ(tree(out), (std::set<std::string>{"README.md"}));
}

TEST(HardeningFiles, ReportIntoARegularFileIsBadInput) {
  const TempDir dir;
  const std::string out = dir / "file";
  write_text(out, "x");
  const RunResult r = report_into(out);
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_THAT(r.err, HasSubstr("derivcheck report: error: "));
  EXPECT_EQ(read_text(out), "x");
}

// Old figures go; files the report did not write stay.
TEST(HardeningFiles, ReportRemovesOnlyItsOwnStaleFiles) {
  const TempDir dir;
  const std::string out = dir / "out";
  fs::create_directories(out + "/figures");
  write_text(out + "/figures/fig-99.svg", "<svg/>");
  write_text(out + "/notes.txt", "mine");
  ASSERT_EQ(report_into(out).exit_code, 0);
  EXPECT_FALSE(fs::exists(out + "/figures/fig-99.svg"));
  EXPECT_EQ(read_text(out + "/notes.txt"), "mine");
}

TEST(HardeningFiles, ReportCheckWritesNothing) {
  const TempDir dir;
  const std::string out = dir / "never";
  const RunResult r = run_derivcheck({"report", "--check", "--out", out, small_derivation()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("README.md (missing)"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace dc::test
