#include "auvplan/world/hull.hpp"

#include "auvplan/core/validate.hpp"
#include "world/key_path.hpp"

namespace auvplan::world {

Issues validate(const HullParams& hull) {
  Issues issues;
  IssueSink sink(issues);
  for (std::size_t i = 0; i < 3; ++i)
    sink.positive(detail::indexed("size", i), hull.size[static_cast<Eigen::Index>(i)]);
  return issues;
}

double half_diagonal(const HullParams& hull) noexcept { return 0.5 * hull.size.norm(); }

}  // namespace auvplan::world
