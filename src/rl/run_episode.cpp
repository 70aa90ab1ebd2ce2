#include "auvplan/rl/run_episode.hpp"

#include <utility>

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

EpisodeResult run_episode(Env& env, const PolicyFn& policy, std::uint64_t seed, int max_steps) {
  AUVPLAN_CHECK(max_steps >= 1, "run_episode: max_steps must be >= 1, got " << max_steps);
  Eigen::VectorXf obs(env.observation_size());
  Eigen::VectorXf next_obs(env.observation_size());
  Eigen::VectorXf action(env.action_size());
  EpisodeResult result;
  env.reset(seed, obs);
  // Act, step, accumulate; the swap makes s' the next step's s without a copy.
  while (result.length < max_steps) {
    policy(obs, action);
    const StepOutcome out = env.step(action, next_obs);
    result.episode_return += out.reward;
    ++result.length;
    std::swap(obs, next_obs);
    if (out.done()) {
      result.terminated = out.terminated;
      result.truncated = out.truncated;
      result.non_finite = out.non_finite;
      return result;
    }
  }
  result.truncated = true;
  return result;
}

}  // namespace auvplan::rl
