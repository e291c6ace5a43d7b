// `derivcheck report` builds derivation.pdf with latexmk and rsvg-convert
// safely: in a fresh unpredictable scratch directory under TMPDIR, removed
// afterwards; from the generated files, not from what is in --out; with no
// shell, so a path's quotes and `$(...)` are only characters; and the PDF is
// placed like the other report files, replacing a link rather than writing
// through it. LaTeX is not installed here or in CI, so fake latexmk and
// rsvg-convert scripts stand in, and record what they were given.

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace dc::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string fake_pdf = "%PDF-1.4 fake, from the fake latexmk\n";

const std::string& small_derivation() {
  static const std::string path = source_path("tests/golden/small-derivation.toml");
  return path;
}

void write_script(const fs::path& path, const std::string& body) {
  write_text(path, "#!/bin/sh\nPATH=/usr/bin:/bin\nLC_ALL=C\nexport LC_ALL\n" + body);
  fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
}

// A test's world: bin/ with the fake tools (first on PATH, so a real LaTeX on
// a developer's machine does not matter; then /usr/bin and /bin, so that a
// command injected through a shell would run), record/ where they write
// what they saw, tmp/ as TMPDIR, cwd/ as the working directory.
class Fakes {
 public:
  enum class Latexmk { works, fails, absent };

  explicit Fakes(Latexmk latexmk = Latexmk::works)
      // Without a fake latexmk, bin/ alone: a real one must not be found.
      : path_(latexmk == Latexmk::absent ? dir_ / "bin" : dir_ / "bin" + ":/usr/bin:/bin") {
    for (const char* d : {"bin", "record", "tmp", "cwd"}) fs::create_directory(dir_ / d);
    const std::string record = dir_ / "record";
    write_script(dir_ / "bin/rsvg-convert",
                 "printf '%s ' \"$@\" >> '" + record +
                     "/rsvg-convert.args'\n"
                     "echo >> '" +
                     record +
                     "/rsvg-convert.args'\n"
                     "out=\n"
                     "while [ $# -gt 0 ]; do\n"
                     "  case \"$1\" in -o) out=\"$2\"; shift 2 ;; *) shift ;; esac\n"
                     "done\n"
                     "printf 'fake figure\\n' > \"$out\"\n");
    if (latexmk == Latexmk::absent) return;
    // It writes a PDF either way: a failing run's PDF must not be used.
    write_script(dir_ / "bin/latexmk", "pwd -P > '" + record +
                                           "/latexmk.cwd'\n"
                                           "printf '%s\\n' \"$@\" > '" +
                                           record +
                                           "/latexmk.args'\n"
                                           "cp derivation.tex '" +
                                           record +
                                           "/derivation.tex'\n"
                                           "ls figures > '" +
                                           record +
                                           "/figures.list'\n"
                                           "printf '" +
                                           std::string("%%PDF-1.4 fake, from the fake latexmk\\n") +
                                           "' > derivation.pdf\n"
                                           "exit " +
                                           (latexmk == Latexmk::fails ? "1" : "0") + "\n");
  }

  [[nodiscard]] RunResult report(const std::string& out,
                                 const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> args{"-C",
                                  dir_ / "cwd",
                                  "PATH=" + path_,
                                  "TMPDIR=" + (dir_ / "tmp"),
                                  DERIVCHECK_BINARY,
                                  "report",
                                  "--out",
                                  out};
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back(small_derivation());
    return run_binary("/usr/bin/env", args);
  }

  [[nodiscard]] std::string recorded(const std::string& name) const {
    return read_text(dir_ / ("record/" + name));
  }
  [[nodiscard]] std::string operator/(const std::string& name) const { return dir_ / name; }

 private:
  TempDir dir_;
  std::string path_;
};

TEST(ReportPdf, PdfReplacesASymbolicLinkInsteadOfWritingThroughIt) {
  const Fakes fakes;
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string outside = dir / "outside.pdf";
  write_text(outside, "not the report's\n");
  fs::create_directories(out + "/figures");
  fs::create_symlink(outside, out + "/derivation.pdf");
  write_text(out + "/figures/fig-99.svg", "<svg/>");  // an old figure

  const RunResult r = fakes.report(out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(read_text(outside), "not the report's\n");
  EXPECT_FALSE(fs::is_symlink(out + "/derivation.pdf"));
  EXPECT_TRUE(fs::is_regular_file(out + "/derivation.pdf"));
  EXPECT_EQ(read_text(out + "/derivation.pdf"), fake_pdf);
  EXPECT_THAT(r.out, HasSubstr("wrote " + out + "/ (7 files)\nwrote " + out + "/derivation.pdf\n"));
  // The old figure still goes when the PDF is written with the report, and
  // `report --check` does not count the PDF.
  EXPECT_FALSE(fs::exists(out + "/figures/fig-99.svg"));
  for (const auto& path : tree(out)) EXPECT_EQ(path.find(".derivcheck-staging"), std::string::npos);
  const RunResult check = run_derivcheck({"report", "--check", "--out", out, small_derivation()});
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_THAT(check.out, HasSubstr("is current (7 files)"));
}

// Two quotes, so that a path pasted into '...' for a shell, as before, ends
// the quoting and runs the `$(...)` between them.
TEST(ReportPdf, AnOutPathWithQuotesAndACommandIsOnlyAPath) {
  const Fakes fakes;
  const TempDir dir;
  const std::string out = dir / "it's $(touch pwned) a 'report";
  const RunResult r = fakes.report(out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(read_text(out + "/derivation.pdf"), fake_pdf);
  EXPECT_TRUE(fs::is_regular_file(out + "/figures/fig-01.svg"));
  EXPECT_THAT(r.out, HasSubstr("wrote " + out + "/derivation.pdf\n"));
  for (const std::string& root : {dir.path(), fakes / "cwd", fakes / "tmp", fakes / "record"}) {
    for (const auto& path : tree(root)) {
      EXPECT_NE(fs::path(path).filename().string(), "pwned") << root << "/" << path;
    }
  }
  EXPECT_FALSE(fs::exists("pwned"));
  // rsvg-convert got its arguments as they are, relative to the scratch
  // directory.
  EXPECT_THAT(fakes.recorded("rsvg-convert.args"),
              HasSubstr("-f pdf -o figures/fig-01.pdf figures/fig-01.svg \n"));
}

TEST(ReportPdf, TheScratchDirectoryIsNewUnderTmpdirAndRemoved) {
  const Fakes fakes;
  const TempDir dir;
  const std::string out = dir / "out";
  const RunResult r = fakes.report(out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  std::string cwd = fakes.recorded("latexmk.cwd");
  ASSERT_FALSE(cwd.empty());
  cwd.pop_back();  // the newline
  const fs::path scratch(cwd);
  EXPECT_EQ(scratch.parent_path(), fs::canonical(fakes / "tmp"));
  const std::string name = scratch.filename().string();
  EXPECT_EQ(name.rfind("derivcheck-pdf-", 0), 0u) << name;
  EXPECT_FALSE(std::regex_match(name, std::regex("derivcheck-pdf-[0-9]+"))) << name;
  EXPECT_FALSE(fs::exists(scratch));
  EXPECT_TRUE(tree(fakes / "tmp").empty());
  EXPECT_EQ(fakes.recorded("latexmk.args"),
            "-pdf\n-interaction=nonstopmode\n-jobname=derivation\nreproducible.tex\n");
}

TEST(ReportPdf, AFailingLatexmkStillWritesTheReportWithoutAPdf) {
  const Fakes fakes(Fakes::Latexmk::fails);
  const TempDir dir;
  const std::string out = dir / "out";
  const RunResult r = fakes.report(out);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote " + out + "/ (7 files)\n"));
  EXPECT_THAT(r.out, HasSubstr("note: latexmk failed; no PDF (the LaTeX source is " + out +
                               "/derivation.tex)\n"));
  EXPECT_FALSE(fs::exists(out + "/derivation.pdf"));
  EXPECT_TRUE(fs::is_regular_file(out + "/README.md"));
  EXPECT_TRUE(fs::is_regular_file(out + "/derivation.tex"));
  EXPECT_TRUE(fs::is_regular_file(out + "/figures/fig-04.svg"));
  EXPECT_TRUE(tree(fakes / "tmp").empty());
}

TEST(ReportPdf, WithoutLatexmkTheReportIsWrittenAndSaysSo) {
  const Fakes fakes(Fakes::Latexmk::absent);
  const TempDir dir;
  const std::string out = dir / "out";
  const RunResult r = fakes.report(out);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("note: latexmk not found, so no PDF was built (install latexmk"));
  EXPECT_FALSE(fs::exists(out + "/derivation.pdf"));
  EXPECT_TRUE(fs::is_regular_file(out + "/derivation.tex"));
}

TEST(ReportPdf, NoPdfRunsNeitherTool) {
  const Fakes fakes;
  const TempDir dir;
  const std::string out = dir / "out";
  const RunResult r = fakes.report(out, {"--no-pdf"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, Not(HasSubstr("note:")));
  EXPECT_THAT(r.out, Not(HasSubstr("derivation.pdf")));
  EXPECT_TRUE(tree(fakes / "record").empty());
  EXPECT_FALSE(fs::exists(out + "/derivation.pdf"));
}

// LaTeX sees the generated derivation.tex and figures, written into the
// scratch directory from memory: not what --out held (a link to some other
// file, a stray SVG of the user's).
TEST(ReportPdf, LatexSeesTheGeneratedFilesNotWhatIsInOut) {
  const Fakes fakes;
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string other = dir / "other.tex";
  write_text(other, "\\documentclass{article}\\begin{document}other\\end{document}\n");
  fs::create_directories(out + "/figures");
  fs::create_symlink(other, out + "/derivation.tex");
  write_text(out + "/figures/mine.svg", "<svg/>");

  const RunResult r = fakes.report(out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string generated = read_text(out + "/derivation.tex");
  EXPECT_EQ(fakes.recorded("derivation.tex"), generated);
  EXPECT_EQ(generated.rfind("% Generated by derivcheck report", 0), 0u);
  EXPECT_EQ(read_text(other), "\\documentclass{article}\\begin{document}other\\end{document}\n");
  EXPECT_EQ(fakes.recorded("figures.list"),
            "fig-01.pdf\nfig-01.svg\nfig-02.pdf\nfig-02.svg\nfig-03.pdf\nfig-03.svg\n"
            "fig-04.pdf\nfig-04.svg\n");
  EXPECT_TRUE(fs::exists(out + "/figures/mine.svg"));  // the user's file stays
}

}  // namespace
}  // namespace dc::test
