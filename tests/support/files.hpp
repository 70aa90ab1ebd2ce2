#pragma once
// File helpers the tests share: a fresh folder per test and a file's bytes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace auvplan::test {

/// AUVPLAN_TEST_TMP/<group>/<current test name>, emptied.
inline std::string fresh_test_dir(const std::string& group) {
  const std::filesystem::path d = std::filesystem::path(AUVPLAN_TEST_TMP) / group /
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

/// The whole content of `path` ("" when it cannot be read).
inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace auvplan::test
