#include "auvplan/runs/policy_choice.hpp"

namespace auvplan::runs {

std::string to_string(PolicyChoice choice) {
  return choice == PolicyChoice::best ? "best" : "final";
}

bool parse_policy_choice(const std::string& text, PolicyChoice& out) {
  if (text == "best") {
    out = PolicyChoice::best;
  } else if (text == "final") {
    out = PolicyChoice::final;
  } else {
    return false;
  }
  return true;
}

}  // namespace auvplan::runs
