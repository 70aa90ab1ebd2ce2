#include "auvplan/rl/potential_shaping.hpp"

#include <cmath>
#include <set>

#include "auvplan/core/validate.hpp"

namespace auvplan::rl {

Issues validate(const ShapingParams& p, int observation_size, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  s.non_negative("scale", p.scale);
  if (p.scale > 0 && p.entries.empty())
    s.add("entries", "must name at least one observation entry when scale > 0");
  std::set<int> seen;
  for (std::size_t i = 0; i < p.entries.size(); ++i) {
    const int e = p.entries[i];
    const std::string key = "entries[" + std::to_string(i) + "]";
    if (e < 0 || e >= observation_size)
      s.add(key, "must be an observation entry in [0, " + std::to_string(observation_size - 1) +
                     "], got " + std::to_string(e));
    else if (!seen.insert(e).second)
      s.add(key, "repeats entry " + std::to_string(e) + "; each entry counts once");
  }
  return issues;
}

double shaping_potential(const ShapingParams& p, const Eigen::VectorXf& obs) noexcept {
  if (p.scale <= 0) return 0.0;
  double sq = 0.0;
  for (int e : p.entries) sq += static_cast<double>(obs(e)) * static_cast<double>(obs(e));
  return -p.scale * std::sqrt(sq);
}

double shaping_bonus(const ShapingParams& p, double gamma, const Eigen::VectorXf& obs,
                     const Eigen::VectorXf& next_obs, bool terminated) noexcept {
  if (p.scale <= 0) return 0.0;
  const double next = terminated ? 0.0 : shaping_potential(p, next_obs);
  return gamma * next - shaping_potential(p, obs);
}

}  // namespace auvplan::rl
