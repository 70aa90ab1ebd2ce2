#include "auvplan/rl/method.hpp"

#include <array>
#include <cstddef>
#include <string_view>

namespace auvplan::rl {

namespace {

// A stored code is the index in this table.
struct MethodEntry {
  Method method;
  std::string_view name;
};
constexpr std::array<MethodEntry, 3> kMethods = {{
    {Method::ddpg, "ddpg"},
    {Method::dqn, "dqn"},
    {Method::qlearning, "qlearning"},
}};

}  // namespace

std::string to_string(Method m) {
  for (const MethodEntry& e : kMethods)
    if (e.method == m) return std::string(e.name);
  return "?";
}

bool parse_method(const std::string& text, Method& out) {
  for (const MethodEntry& e : kMethods)
    if (text == e.name) return out = e.method, true;
  return false;
}

std::uint8_t method_code(Method m) noexcept {
  for (std::size_t i = 0; i < kMethods.size(); ++i)
    if (kMethods[i].method == m) return static_cast<std::uint8_t>(i);
  return 255;
}

std::optional<Method> method_from_code(std::uint8_t code) noexcept {
  if (code >= kMethods.size()) return std::nullopt;
  return kMethods[code].method;
}

}  // namespace auvplan::rl
