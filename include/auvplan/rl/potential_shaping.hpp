#pragma once
// Potential-based reward shaping (Ng, Harada and Russell 1999): the learner is trained on
//   r' = r + gamma (1 - d) Phi(s') - Phi(s),   Phi(s) = -scale * ||s[entries]||,
// which leaves the optimal policy of every start state unchanged (the shaped return of an
// episode is its return minus Phi(s_0), the same for every policy; Phi of a terminal state
// is 0, and a truncated episode bootstraps through Phi(s') as through Q). What it changes
// is how fast credit reaches an action: with entries the body-frame target of the AUV's
// `general` observation and scale = K1 / (1 - gamma), r' is scale times the step's
// progress towards the target, where (7) alone pays for progress only through the critic's
// bootstrap over hundreds of steps (docs/MODEL.md). Only what is learned from is shaped:
// logs, returns and evaluations keep the reward (20).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

struct ShapingParams {
  double scale = 0.0;        // >= 0; 0 = no shaping
  std::vector<int> entries;  // observation entries whose Euclidean norm Phi uses, distinct
};

/// Checks the fields ("<prefix>.scale", "<prefix>.entries[i]"); `observation_size` bounds
/// the entries. Returns all problems.
Issues validate(const ShapingParams& p, int observation_size, const std::string& prefix);

/// Phi(s) = -scale * ||s[entries]|| (0 when off).
double shaping_potential(const ShapingParams& p, const Eigen::VectorXf& obs) noexcept;

/// gamma (1 - terminated) Phi(s') - Phi(s): what shaping adds to a transition's reward.
double shaping_bonus(const ShapingParams& p, double gamma, const Eigen::VectorXf& obs,
                     const Eigen::VectorXf& next_obs, bool terminated) noexcept;

}  // namespace auvplan::rl
