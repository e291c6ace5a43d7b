// Reading derivation files from disk: only readable regular files of bounded
// size (FIFOs and devices refused without blocking), and the .toml files of a
// directory.

#include <filesystem>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "support/derivation_loading.hpp"
#include "support/test_support.hpp"

namespace dc::derivation {
namespace {

using namespace loader_test;
using ::testing::ElementsAre;

TEST(DerivationFileReading, RefusesAMissingFile) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/absent.toml";
  EXPECT_THAT(file_errors_of(path),
              ElementsAre(path + ":1:1: error: cannot read the file: No such file or directory"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationFileReading, RefusesADirectory) {
  const std::string dir = test::make_temp_dir();
  EXPECT_THAT(file_errors_of(dir),
              ElementsAre(dir + ":1:1: error: this is a directory, not a derivation file"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationFileReading, RefusesAFifoWithoutBlocking) {
  const std::string dir = test::make_temp_dir();
  const std::string fifo = dir + "/pipe.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(file_errors_of(fifo),
              ElementsAre(fifo + ":1:1: error: this is a FIFO, not a regular file; derivations "
                                 "are read from regular files only"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationFileReading, RefusesADevice) {
  EXPECT_THAT(file_errors_of("/dev/zero"),
              ElementsAre("/dev/zero:1:1: error: this is a character device, not a regular file; "
                          "derivations are read from regular files only"));
}

TEST(DerivationFileReading, RefusesAFileOverTheSizeLimitBeforeReadingIt) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/big.toml";
  write_file(path, std::string(101, '#'));
  LoadLimits limits;
  limits.max_file_bytes = 100;
  EXPECT_THAT(file_errors_of(path, limits),
              ElementsAre(path + ":1:1: error: the file is 101 bytes, over the limit of 100 bytes "
                                 "(raise it with --max-file-bytes)"));
  EXPECT_THAT(errors_of(std::string(101, '#'), limits),
              ElementsAre("t.toml:1:1: error: the file is 101 bytes, over the limit of 100 bytes "
                          "(raise it with --max-file-bytes)"));
  // The default limit is 4 MiB.
  write_file(path, std::string((4u << 20) + 1, '#'));
  EXPECT_THAT(file_errors_of(path),
              ElementsAre(path + ":1:1: error: the file is 4194305 bytes, over the limit of "
                                 "4194304 bytes (raise it with --max-file-bytes)"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationFileReading, RefusesAnUnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every file";
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/secret.toml";
  write_file(path, spherical_file);
  ASSERT_EQ(::chmod(path.c_str(), 0), 0);
  EXPECT_THAT(file_errors_of(path),
              ElementsAre(path + ":1:1: error: cannot open the file: Permission denied"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationFileReading, LoadsAFileByItsPathAsGiven) {
  const std::string dir = test::make_temp_dir();
  write_file(dir + "/s.toml", spherical_file);
  EXPECT_EQ(load_file(dir + "/s.toml").file, dir + "/s.toml");
  std::filesystem::remove_all(dir);
}

TEST(DerivationFileReading, ListsTheTomlFilesOfADirectorySorted) {
  const std::string dir = test::make_temp_dir();
  for (const char* name : {"b.toml", "a.toml", "c.txt", ".#lock.toml", "B.toml"}) {
    write_file(dir + "/" + name, "");
  }
  std::filesystem::create_directory(dir + "/sub.toml");
  write_file(dir + "/sub.toml/d.toml", "");
  EXPECT_THAT(derivation_files(dir),
              ElementsAre(dir + "/B.toml", dir + "/a.toml", dir + "/b.toml"));
  EXPECT_THAT(derivation_files(dir + "/"),
              ElementsAre(dir + "/B.toml", dir + "/a.toml", dir + "/b.toml"));
  EXPECT_THAT(derivation_files(dir + "/a.toml"), ElementsAre(dir + "/a.toml"));
  EXPECT_THAT(derivation_files(dir + "/missing.toml"), ElementsAre(dir + "/missing.toml"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dc::derivation
