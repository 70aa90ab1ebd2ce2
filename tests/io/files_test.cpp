// The file helpers at the library's boundary: folder locks, stale temporaries, and the
// early check that an output folder can be written.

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
