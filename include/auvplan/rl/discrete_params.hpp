#pragma once
// Hyperparameters of the value-based baselines of the paper's Fig. 13: tabular
// Q-learning (Watkins 1992) on a discretised observation and DQN (Mnih et al. 2015)
// on the Eigen MLP, both over one discrete set of actions (discrete_actions.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/nn/activation.hpp"
#include "auvplan/rl/ddpg_params.hpp"
#include "auvplan/rl/method.hpp"
#include "auvplan/rl/potential_shaping.hpp"

namespace auvplan::rl {

/// Upper bounds of the tabular learner's table (checked before it is built; replay pools
/// and batches share DDPG's kMaxReplayCapacity and kMaxBatchSize): at most 2 x 10^7 cells,
/// and at most 2^30 stored values (cells x actions, 4 GiB of floats).
inline constexpr std::int64_t kMaxQStates = 20'000'000;
inline constexpr std::int64_t kMaxQValues = std::int64_t{1} << 30;

/// epsilon-greedy exploration, annealed linearly over environment steps:
/// eps(t) = end + (start - end) * max(0, 1 - t / decay_steps). Off at evaluation.
struct EpsilonParams {
  double start = 1.0;                 // in [0, 1]
  double end = 0.05;                  // in [0, start]
  std::int64_t decay_steps = 100000;  // env steps from start to end, >= 1
};

/// The value of eps after `env_steps` steps.
double epsilon_at(const EpsilonParams& p, std::int64_t env_steps) noexcept;

/// DQN with a target network, experience replay and (by default) the double-DQN
/// target of van Hasselt et al. 2016: y = r + gamma (1 - d) Q'(s', argmax_a Q(s', a)).
/// The loss is Huber on the taken action's Q (Mnih et al. 2015's error clipping).
struct DqnParams {
  // Values per action dimension (one entry per dimension, each odd in [1, 9]; 1 holds that
  // axis at 0; see DiscreteActions). 3 on each of the AUV's four axes: 81 actions.
  std::vector<int> action_levels = {3, 3, 3, 3};
  std::vector<int> hidden = {128, 128};  // widths of the Q-network's hidden layers, each >= 1
  nn::Activation hidden_activation = nn::Activation::relu;
  int batch_size = 64;          // >= 1
  double gamma = 0.99;          // [0, 1]
  double lr = 5e-4;             // Adam step size, (0, 1]
  double tau = 0.005;           // soft target update per gradient step, (0, 1] (1 = hard copy)
  bool double_q = true;         // the double-DQN target; false = max_a Q'(s', a)
  double huber_delta = 1.0;     // > 0
  double reward_scale = 1.0;    // the memory pool stores reward_scale * r, > 0
  double max_grad_norm = 10.0;  // global gradient-norm clip, >= 0; 0 = off
  std::int64_t replay_capacity = 200000;  // >= 1
  std::int64_t warmup_steps = 2000;  // env steps of uniform random actions before any update, >= 0
  int update_every = 1;              // env steps between blocks of gradient steps, >= 1
  int gradient_steps = 1;            // gradient steps per block, >= 1
  EpsilonParams epsilon;
  std::uint64_t seed = 0;  // seeds initialisation, exploration and replay sampling
  ShapingParams shaping;   // potential-based shaping of what is learned from (off by default)
};

/// Tabular Q-learning: Q(s, a) += alpha (r + gamma (1 - d) max_a' Q(s', a') - Q(s, a)),
/// s the cell of a regular grid over the observation. Entry i of the observation is cut
/// into bins[i] equal cells over [low[i], high[i]] (values outside fall into the end
/// cells); bins[i] = 1 ignores the entry. The three lists have the observation's size,
/// checked when the learner is built for an environment.
struct QLearningParams {
  std::vector<int> action_levels = {3, 3, 3, 3};  // as DqnParams::action_levels
  double alpha = 0.1;                             // learning rate, (0, 1]
  double gamma = 0.99;                            // [0, 1]
  double reward_scale = 1.0;                      // > 0
  double initial_q = 0.0;               // value of a state-action pair never updated, finite
  std::vector<int> bins;                // per observation entry, each >= 1
  std::vector<double> low;              // per observation entry
  std::vector<double> high;             // per observation entry, each > low
  std::int64_t max_states = 2'000'000;  // visited cells the table may hold, in [1, kMaxQStates]
  EpsilonParams epsilon;
  std::uint64_t seed = 0;  // seeds exploration
  ShapingParams shaping;   // potential-based shaping of what is learned from (off by default)
};

Issues validate(const EpsilonParams& p, const std::string& prefix);
Issues validate(const DqnParams& p, const std::string& prefix = "dqn");
Issues validate(const QLearningParams& p, const std::string& prefix = "qlearning");
/// action_levels against the action size (the part validate() cannot know).
Issues validate_for_actions(const std::vector<int>& action_levels, int action_size,
                            const std::string& prefix);
/// The per-entry lists against the observation size (the part validate() cannot know).
Issues validate_for_observation(const QLearningParams& p, int observation_size,
                                const std::string& prefix = "qlearning");

}  // namespace auvplan::rl
