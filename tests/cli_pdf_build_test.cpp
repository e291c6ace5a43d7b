// derivation.pdf with the real LaTeX (scripts/setup --pdf installs it): two
// runs a second apart, from different folders and scratch directories, give
// the same bytes, with no date, no trailer /ID, no path of the build machine
// and only outline fonts. Skipped where latexmk or rsvg-convert is absent
// (the default set-up and CI); tests/report_pdf_test.cpp covers the rest
// with fakes.

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli/pdf_build.hpp"
#include "support/test_support.hpp"

namespace dc::test {
namespace {

namespace fs = std::filesystem;

using cli::on_path;

RunResult report_in(const TempDir& world, const std::string& name) {
  for (const std::string d : {"cwd-", "tmp-"}) fs::create_directories(world / (d + name));
  return run_binary("/usr/bin/env",
                    {"-u", "SOURCE_DATE_EPOCH", "-C", world / ("cwd-" + name),
                     "TMPDIR=" + (world / ("tmp-" + name)), DERIVCHECK_BINARY, "report", "--out",
                     world / ("out-" + name), source_path("tests/golden/small-derivation.toml")});
}

TEST(PdfBuild, TwoRunsGiveTheSameBytes) {
  if (!on_path("latexmk") || !on_path("rsvg-convert")) {
    GTEST_SKIP() << "latexmk or rsvg-convert is not installed (scripts/setup --pdf)";
  }
  const TempDir world;
  const RunResult first = report_in(world, "first");
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a date would differ
  const RunResult second = report_in(world, "second-run");
  ASSERT_EQ(second.exit_code, 0) << second.out << second.err;

  const std::string pdf = read_text(world / "out-first/derivation.pdf");
  ASSERT_EQ(pdf.rfind("%PDF-", 0), 0U) << first.out;
  EXPECT_TRUE(pdf == read_text(world / "out-second-run/derivation.pdf"))
      << "the two PDFs differ (" << pdf.size() << " bytes the first)";
  for (const std::string& leak :
       {world.path(), std::string("derivcheck-pdf-"), std::string("/CreationDate"),
        std::string("/ModDate"), std::string("/ID ["), std::string("PTEX.")}) {
    EXPECT_EQ(pdf.find(leak), std::string::npos) << leak << " is in the PDF";
  }
}

TEST(PdfBuild, FontsAreOutlineFonts) {
  if (!on_path("latexmk") || !on_path("rsvg-convert") || !on_path("pdffonts")) {
    GTEST_SKIP() << "latexmk, rsvg-convert or pdffonts is not installed (scripts/setup --pdf)";
  }
  const TempDir world;
  const RunResult made = report_in(world, "fonts");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const RunResult fonts =
      run_binary("/usr/bin/env", {"pdffonts", world / "out-fonts/derivation.pdf"});
  ASSERT_EQ(fonts.exit_code, 0) << fonts.err;
  EXPECT_NE(fonts.out.find("Type 1"), std::string::npos) << fonts.out;
  EXPECT_EQ(fonts.out.find("Type 3"), std::string::npos) << "bitmap fonts:\n" << fonts.out;
}

}  // namespace
}  // namespace dc::test
