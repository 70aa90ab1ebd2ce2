#include "auvplan/rl/method.hpp"

#include "auvplan/core/enum_table.hpp"

namespace auvplan::rl {

namespace {
// A stored code is the index: never reorder, only append.
constexpr EnumTable<Method, 3> kMethods({{
    {Method::ddpg, "ddpg"},
    {Method::dqn, "dqn"},
    {Method::qlearning, "qlearning"},
}});
}  // namespace

std::string to_string(Method m) { return kMethods.name(m); }

bool parse_method(const std::string& text, Method& out) {
  const std::optional<Method> m = kMethods.parse(text);
  if (m) out = *m;
  return m.has_value();
}

std::uint8_t method_code(Method m) noexcept { return kMethods.code(m); }

std::optional<Method> method_from_code(std::uint8_t code) noexcept {
  return kMethods.from_code(code);
}

}  // namespace auvplan::rl
