#pragma once
// Key-path helpers shared by the world module's validate() functions.

#include <cstddef>
#include <string>

namespace auvplan::world::detail {

/// `key` followed by "[i]", e.g. indexed("size", 2) == "size[2]".
/// Built by appending: GCC 12 raises a false -Wrestrict (an error under -Werror)
/// on short-literal concatenations like "[" + std::to_string(i).
inline std::string indexed(std::string key, std::size_t i) {
  key += '[';
  key += std::to_string(i);
  key += ']';
  return key;
}

inline std::string bracket(std::size_t i) { return indexed(std::string(), i); }

}  // namespace auvplan::world::detail
