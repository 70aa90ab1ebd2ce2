#pragma once
// Which of a run's two policies a caller means: the one training ended with, or the one
// that scored best on the run's validation set (train.eval_every_episodes).

#include <string>

namespace auvplan::runs {

enum class PolicyChoice { final, best };

/// "final" or "best".
std::string to_string(PolicyChoice choice);
/// Parses "final" or "best"; false otherwise, leaving `out` untouched.
bool parse_policy_choice(const std::string& text, PolicyChoice& out);

}  // namespace auvplan::runs
