#include "auvplan/rl/discrete_actions.hpp"

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

namespace {

// Level k of n odd levels in [-1, 1]; a single level is 0.
float level_value(int k, int n) {
  return n == 1 ? 0.0f : -1.0f + 2.0f * static_cast<float>(k) / static_cast<float>(n - 1);
}

}  // namespace

DiscreteActions::DiscreteActions(const ActionMap& map, std::vector<int> levels)
    : map_(map), levels_(std::move(levels)) {
  const int dims = map.size();
  AUVPLAN_CHECK(dims >= 1 && static_cast<int>(levels_.size()) == dims,
                "DiscreteActions: one level count per action dimension");
  int count = 1;
  for (int n : levels_) {
    AUVPLAN_CHECK(n >= 1 && n % 2 == 1 && n <= 9,
                  "DiscreteActions: level counts must be odd in [1, 9]");
    count *= n;
  }
  units_.resize(dims, count);
  for (int i = 0; i < count; ++i) {
    int rest = i;
    for (int d = 0; d < dims; ++d) {
      const int n = levels_[static_cast<std::size_t>(d)];
      units_(d, i) = level_value(rest % n, n);
      rest /= n;
    }
  }
  for (int d = 0, place = 1; d < dims; ++d) {
    const int n = levels_[static_cast<std::size_t>(d)];
    zero_ += (n / 2) * place;
    place *= n;
  }
}

}  // namespace auvplan::rl
