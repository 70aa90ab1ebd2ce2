#pragma once
// Which learner made a policy or trains a run: the one name and the one stored
// code of each method, from one table.

#include <cstdint>
#include <optional>
#include <string>

namespace auvplan::rl {

/// DDPG (Algorithm 1) and the value-based baselines of Fig. 13.
enum class Method { ddpg, dqn, qlearning };

/// "ddpg", "dqn", "qlearning".
std::string to_string(Method m);
/// Parses to_string()'s words; returns false (and leaves `out` alone) otherwise.
bool parse_method(const std::string& text, Method& out);

/// The byte that stands for `m` in policy and checkpoint files: 0 ddpg, 1 dqn, 2 qlearning.
std::uint8_t method_code(Method m) noexcept;
/// The method a stored byte stands for, none for an unknown code.
std::optional<Method> method_from_code(std::uint8_t code) noexcept;

}  // namespace auvplan::rl
