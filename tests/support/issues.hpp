#pragma once
// Whether a validation names a key.

#include <algorithm>
#include <string>

#include "auvplan/core/error.hpp"

namespace auvplan::test {

/// Whether one of `issues` is about exactly `path`.
inline bool has_issue(const Issues& issues, const std::string& path) {
  return std::any_of(issues.begin(), issues.end(), [&](const Issue& i) { return i.path == path; });
}

}  // namespace auvplan::test
