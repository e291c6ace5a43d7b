// report::write_report called directly: it writes only inside the directory
// given, through directory descriptors: a symbolic link where the report
// needs a directory stops it before the first write, one where a file goes
// is replaced, an old figure that is a link is removed without touching
// what it points to, and every byte of a large file arrives.

#include "report/report_files.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace dc::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The message write_report threw, or "" when it did not throw.
std::string write_error(const report::ReportFiles& files, const std::string& out) {
  try {
    report::write_report(files, out);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ReportFiles, ASymlinkedFiguresDirectoryStopsItBeforeAnyWrite) {
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string outside = dir / "outside";
  fs::create_directories(outside);
  fs::create_directory(out);
  fs::create_symlink(outside, out + "/figures");
  const report::ReportFiles files{{"README.md", "new\n"}, {"figures/x.svg", "<svg/>"}};
  EXPECT_EQ(write_error(files, out),
            out + "/figures: is a symbolic link; the report is written only inside " + out +
                ", so it does not follow it (remove the link)");
  EXPECT_TRUE(tree(outside).empty());
  EXPECT_EQ(tree(out), (std::set<std::string>{"figures"}));
  EXPECT_TRUE(fs::is_symlink(out + "/figures"));
}

TEST(ReportFiles, ASymlinkedNestedDirectoryIsRefusedTooAndNamed) {
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string outside = dir / "outside";
  fs::create_directories(outside);
  fs::create_directories(out + "/a");
  fs::create_symlink(outside, out + "/a/b");
  EXPECT_THAT(write_error({{"a/b/c.txt", "c"}}, out), HasSubstr(out + "/a/b: is a symbolic link"));
  EXPECT_TRUE(tree(outside).empty());
}

TEST(ReportFiles, AFileWhereANestedDirectoryGoesIsRefused) {
  const TempDir dir;
  const std::string out = dir / "out";
  fs::create_directories(out + "/a");
  write_text(out + "/a/b", "a file\n");
  EXPECT_EQ(write_error({{"README.md", "new\n"}, {"a/b/c.txt", "c"}}, out),
            out + "/a/b: is not a directory, and the report needs one there");
  EXPECT_EQ(tree(out), (std::set<std::string>{"a", "a/b"}));
}

TEST(ReportFiles, PathsOutsideTheDirectoryAreRefused) {
  const TempDir dir;
  const std::string out = dir / "out";
  for (const std::string bad : {"../x", "/x", "a//b", "./x", "a/", ""}) {
    EXPECT_THAT(write_error({{bad, "x"}}, out), HasSubstr("not a path inside")) << bad;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(tree(dir.path()), std::set<std::string>{});
}

TEST(ReportFiles, ASymlinkedFigureIsReplacedAndWhereItPointsIsLeftAlone) {
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string outside = dir / "outside.svg";
  write_text(outside, "not the report's\n");
  fs::create_directories(out + "/figures");
  fs::create_symlink(outside, out + "/figures/fig-01.svg");
  EXPECT_EQ(write_error({{"figures/fig-01.svg", "<svg/>"}}, out), "");
  EXPECT_EQ(read_text(outside), "not the report's\n");
  EXPECT_FALSE(fs::is_symlink(out + "/figures/fig-01.svg"));
  EXPECT_EQ(read_text(out + "/figures/fig-01.svg"), "<svg/>");
}

// An old figure goes, also when the report has no figures any more; one
// that is a link goes as a link; the user's other files stay.
TEST(ReportFiles, OldFiguresAreRemovedAndALinkAmongThemOnlyAsALink) {
  const TempDir dir;
  const std::string out = dir / "out";
  const std::string outside = dir / "outside.svg";
  write_text(outside, "not the report's\n");
  fs::create_directories(out + "/figures");
  write_text(out + "/figures/fig-01.svg", "<svg/>");
  fs::create_symlink(outside, out + "/figures/fig-02.svg");
  write_text(out + "/figures/mine.svg", "<svg/>");
  EXPECT_EQ(write_error({{"README.md", "new\n"}}, out), "");
  EXPECT_EQ(tree(out), (std::set<std::string>{"README.md", "figures", "figures/mine.svg"}));
  EXPECT_EQ(read_text(outside), "not the report's\n");
}

TEST(ReportFiles, NestedDirectoriesAreMadeAndLargeFilesWrittenWhole) {
  const TempDir dir;
  const std::string out = dir / "new/out";
  std::string big(9u << 20, 'x');
  for (std::size_t i = 0; i < big.size(); i += 4093) big[i] = static_cast<char>('a' + i % 26);
  EXPECT_EQ(write_error({{"a/b/c.bin", big}, {"d.txt", "d"}}, out), "");
  EXPECT_EQ(read_text(out + "/a/b/c.bin"), big);
  EXPECT_EQ(read_text(out + "/d.txt"), "d");
  EXPECT_EQ(tree(out), (std::set<std::string>{"a", "a/b", "a/b/c.bin", "d.txt"}));
}

TEST(ReportFiles, ARegularFileAsTheDirectoryIsAnError) {
  const TempDir dir;
  const std::string out = dir / "file";
  write_text(out, "x");
  EXPECT_EQ(write_error({{"README.md", "new\n"}}, out), out + ": Not a directory");
  EXPECT_EQ(read_text(out), "x");
}

}  // namespace
}  // namespace dc::test
