#include "auvplan/rl/discrete_actions.hpp"

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

DiscreteActions::DiscreteActions(const ActionMap& map, int levels) : map_(map), levels_(levels) {
  AUVPLAN_CHECK(levels >= 3 && levels % 2 == 1, "DiscreteActions: levels must be odd and >= 3");
  const int dims = map.size();
  AUVPLAN_CHECK(dims >= 1 && dims <= 6, "DiscreteActions: 1 to 6 action dimensions");
  int count = 1;
  for (int d = 0; d < dims; ++d) count *= levels;
  units_.resize(dims, count);
  for (int i = 0; i < count; ++i) {
    int rest = i;
    for (int d = 0; d < dims; ++d, rest /= levels)
      units_(d, i) = -1.0f + 2.0f * static_cast<float>(rest % levels) / static_cast<float>(levels - 1);
  }
  const int mid = levels / 2;
  for (int d = 0, place = 1; d < dims; ++d, place *= levels) zero_ += mid * place;
}

}  // namespace auvplan::rl
