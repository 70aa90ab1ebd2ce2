#pragma once
// The value-based learners (tabular Q-learning, DQN) behind one interface, so that one
// training loop (DiscreteTrainer) serves both: it explores epsilon-greedily over their
// discrete action set and hands every transition to learn().

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/nn/mlp_spec.hpp"
#include "auvplan/rl/discrete_actions.hpp"
#include "auvplan/rl/discrete_params.hpp"
#include "auvplan/rl/learner.hpp"
#include "auvplan/rl/policy.hpp"

namespace auvplan::rl {

class DiscreteAgent {
 public:
  virtual ~DiscreteAgent() = default;
  virtual Method method() const noexcept = 0;
  virtual const DiscreteActions& actions() const noexcept = 0;
  /// argmax_a Q(obs, a) (ties: the lowest index).
  virtual int greedy(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept = 0;
  /// True while actions should be uniform random whatever epsilon is (DQN's warmup).
  virtual bool warming_up(std::int64_t env_steps) const noexcept = 0;
  /// Learns from (s, a, r, s', terminated) after env step number env_steps (counted after
  /// the step); adds what it did to `stats`. Returns false when an update went non-finite.
  virtual bool learn(const Eigen::Ref<const Eigen::VectorXf>& obs, int action, double reward,
                     const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool terminated,
                     std::int64_t env_steps, LearnStats& stats) = 0;
  /// Complete learner state (tables or networks, optimiser, memory pool, random streams).
  virtual void save(ByteWriter& out) const = 0;
  /// Restores what save() wrote into an agent built from the same params and env;
  /// throws auvplan::IoError on a corrupt or foreign stream.
  virtual void load(ByteReader& in) = 0;
  /// A standalone copy of the greedy policy.
  virtual std::unique_ptr<Policy> make_policy() const = 0;
  /// The Q-network's architecture (DQN), none for a table.
  virtual std::optional<nn::MlpSpec> network_spec() const = 0;
};

/// The learner `params` describes for an env with these sizes and action box. Throws
/// auvplan::ConfigError listing every problem (including list sizes that do not fit the
/// observation).
std::unique_ptr<DiscreteAgent> make_dqn_agent(const DqnParams& params, int observation_size,
                                              const ActionMap& map);
std::unique_ptr<DiscreteAgent> make_qlearning_agent(const QLearningParams& params,
                                                    int observation_size, const ActionMap& map);

}  // namespace auvplan::rl
