// The file helpers at the library's boundary: bounded input reads, folder locks, stale
// temporaries, and the early check that an output folder can be written.

#include "auvplan/io/files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "auvplan/core/error.hpp"
#include "support/files.hpp"

namespace auvplan::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string test_dir() { return test::fresh_test_dir("files"); }

std::string read_refusal(const std::string& path, std::uintmax_t max_bytes) {
  try {
    (void)read_file_bytes(path, max_bytes);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(BoundedRead, AFileOfExactlyTheBoundIsReadOneByteMoreIsRefusedByName) {
  const std::string dir = test_dir();
  const std::string path = dir + "/ten.bin";
  std::ofstream(path, std::ios::binary) << "0123456789";
  EXPECT_EQ(read_file_bytes(path, 10), "0123456789");
  EXPECT_EQ(read_refusal(path, 9), path + ": is 10 bytes; at most 9 are read");
  EXPECT_EQ(input_file_problem(path, 10), "");
}

TEST(BoundedRead, DevicesDirectoriesAndMissingFilesAreRefusedWithoutReading) {
  // /dev/zero would stream without end: it must be refused before the first byte.
  EXPECT_EQ(read_refusal("/dev/zero", kMaxInputFileBytes),
            "/dev/zero: is not a regular file (a device, pipe or socket); expected a file");
  const std::string dir = test_dir();
  EXPECT_EQ(read_refusal(dir, kMaxInputFileBytes), dir + ": is a directory, expected a file");
  EXPECT_THAT(read_refusal(dir + "/none", kMaxInputFileBytes),
              HasSubstr("none: cannot open the file for reading (No such file or directory)"));
}

TEST(BoundedRead, ACsvAboveItsBoundIsAConfigErrorNamingTheBound) {
  EXPECT_GT(kMaxInputFileBytes, kMaxCsvFileBytes);
  EXPECT_GT(kMaxCsvFileBytes, kMaxTextFileBytes);
  try {
    (void)read_csv("/dev/zero");
    FAIL() << "read /dev/zero as CSV";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/zero: is not a regular file"));
  }
}

TEST(OneLineErrors, LineBreaksAndControlCharactersInAMessageAreEscaped) {
  EXPECT_STREQ(IoError("a\nb\rc\x01"
                       "d\te")
                   .what(),
               "a\\nb\\rc\\x01d\te");
  const ConfigError located({LocatedIssue{"f.yaml", 2, 1, "k\ney", "unknown key"}});
  EXPECT_STREQ(located.what(), "f.yaml:2:1: k\\ney: unknown key");
  EXPECT_EQ(to_string(located.issues().front()), "f.yaml:2:1: k\\ney: unknown key");
  EXPECT_EQ(format_issues({{"a", "x"}, {"b", "y"}}), "a: x; b: y");
}

std::string refusal_of(const std::string& folder) {
  try {
    const FolderLock second(folder);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(FolderLock, ASecondHolderIsRefusedWithTheFirstOnesPidUntilItIsReleased) {
  const std::string dir = test_dir() + "/run";
  {
    const FolderLock first(dir);
    EXPECT_TRUE(fs::is_directory(dir)) << "the folder is made";
    EXPECT_EQ(test::file_bytes(dir + "/.lock"), std::to_string(::getpid()));
    EXPECT_THAT(refusal_of(dir), HasSubstr("run: in use by process " + std::to_string(::getpid()) +
                                           " (it holds " + dir + "/.lock)"));
  }
  EXPECT_EQ(refusal_of(dir), "") << "released with its holder";
}

TEST(FolderLock, OneThatCannotBeOpenedSaysWhy) {
  const std::string file = test_dir() + "/a_file";
  std::ofstream(file) << "x";
  try {
    const FolderLock lock(file);
    FAIL() << "a regular file locked as a folder";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("a_file: cannot create the directory"));
  }
}

TEST(StaleTemporaries, OnlyAtomicFileTemporariesAreRemovedAtAnyDepth) {
  const std::string dir = test_dir();
  fs::create_directories(dir + "/a/b");
  const std::vector<std::string> stale = {"/x.csv.tmp.123", "/a/policy.auvpol.tmp.9",
                                          "/a/b/checkpoint.ckpt.tmp.4242"};
  const std::vector<std::string> kept = {"/x.csv", "/notes.tmp.txt", "/a/.tmp.5", "/a/b/y.tmp.",
                                         "/a/b/z.tmp.12a"};
  for (const auto& f : stale) std::ofstream(dir + f) << "x";
  for (const auto& f : kept) std::ofstream(dir + f) << "x";
  EXPECT_EQ(remove_stale_temporaries(dir), 3);
  for (const auto& f : stale) EXPECT_FALSE(fs::exists(dir + f)) << f;
  for (const auto& f : kept) EXPECT_TRUE(fs::exists(dir + f)) << f;
  EXPECT_EQ(remove_stale_temporaries(dir + "/missing"), 0) << "no folder, nothing to do";
}

TEST(WritableDirectory, IsMadeAndProbedWithoutLeavingAFile) {
  const std::string dir = test_dir() + "/out/deeper";
  check_writable_directory(dir);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(fs::is_empty(dir)) << "the probe is removed";
  const std::string file = test_dir() + "/a_file";
  std::ofstream(file) << "x";
  try {
    check_writable_directory(file + "/out");
    FAIL() << "a folder under a regular file";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("a_file/out: cannot create the directory"));
  }
}

}  // namespace
}  // namespace auvplan::io
