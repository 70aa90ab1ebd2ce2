#pragma once
// File helpers the tests share: the checkout's folders, a fresh folder per test, a file's
// bytes and the temporaries of atomic writes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace auvplan::test {

/// The checkout and its configs/ folder.
inline const std::string kSource = AUVPLAN_SOURCE_DIR;
inline const std::string kConfigs = kSource + "/configs";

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

/// AUVPLAN_TEST_TMP/<group>/<name>, emptied: for tests that name their folder themselves.
inline std::filesystem::path scratch_dir(const std::string& group, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(AUVPLAN_TEST_TMP) / group / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Whether `dir` still holds an atomic write's temporary (NAME.tmp.<pid>).
inline bool has_temporary(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

}  // namespace auvplan::test
