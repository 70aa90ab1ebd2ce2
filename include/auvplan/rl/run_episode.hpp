#pragma once
// Runs one evaluation episode of a policy in an environment.

#include <Eigen/Core>
#include <cstdint>
#include <functional>

#include "auvplan/rl/env.hpp"

namespace auvplan::rl {

/// How one episode went.
struct EpisodeResult {
  double episode_return = 0.0;  // undiscounted sum of rewards
  int length = 0;               // steps taken
  bool terminated = false;      // ended in a true terminal state
  bool truncated = false;       // cut by the env's time limit or by run_episode's max_steps
  bool non_finite = false;      // ended because the state or reward became NaN/Inf
};

/// A policy: reads the observation (observation_size()) and writes the action
/// (action_size()). It should not allocate if the episode is to stay allocation-free.
using PolicyFn = std::function<void(const Eigen::Ref<const Eigen::VectorXf>& obs,
                                    Eigen::Ref<Eigen::VectorXf> action)>;

/// Resets `env` with `seed`, then steps it with `policy` until the episode is
/// terminated or truncated, or `max_steps` (>= 1) steps have been taken (then
/// truncated is set), and returns the outcome. Allocates two observation
/// vectors and one action vector per call, nothing per step.
EpisodeResult run_episode(Env& env, const PolicyFn& policy, std::uint64_t seed,
                          int max_steps = 1'000'000);

}  // namespace auvplan::rl
