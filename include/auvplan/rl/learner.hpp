#pragma once
// The varying part of a training run: what chooses the exploring action and learns
// from each transition. rl::Trainer (trainer.hpp) is the one loop around it; DDPG
// (ddpg_trainer.hpp) and the value-based baselines (discrete_trainer.hpp) are learners.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/nn/mlp_spec.hpp"
#include "auvplan/rl/method.hpp"
#include "auvplan/rl/policy.hpp"

namespace auvplan::rl {

/// What a learner did, summed over the steps of an episode.
struct LearnStats {
  std::int64_t updates = 0;        // gradient steps or table updates
  double loss_sum = 0.0;           // critic / TD loss (squared TD error, or DQN's Huber loss)
  double q_sum = 0.0;              // Q(s, a) of the updated pairs (DDPG: each batch's mean)
  std::int64_t actor_updates = 0;  // steps that also updated an actor (DDPG's policy_delay)
  double actor_loss_sum = 0.0;
};

/// Where the run stands: completed episodes, env steps and gradient steps.
struct TrainClock {
  std::int64_t episode = 0;
  std::int64_t env_steps = 0;
  std::int64_t updates = 0;
};

/// One environment step as the learner sees it.
struct Transition {
  const Eigen::VectorXf& obs;
  const Eigen::VectorXf& action;  // env units
  double reward = 0.0;
  const Eigen::VectorXf& next_obs;
  bool terminated = false;
  bool non_finite = false;  // the env flagged the step; it must not be learned from
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual Method method() const noexcept = 0;

  /// An episode begins at `obs` (just reset).
  virtual void begin_episode(const TrainClock& clock, const Eigen::VectorXf& obs) = 0;
  /// The exploring action for `obs` (env units); `clock` counts what came before this step.
  virtual void explore(const Eigen::VectorXf& obs, const TrainClock& clock,
                       Eigen::VectorXf& action) = 0;
  /// Learns from the step just taken (`clock` counts it, not the updates it makes),
  /// adding what it did to `stats`. Returns false, with a one-line `message`, when an
  /// update went non-finite.
  virtual bool learn(const Transition& step, const TrainClock& clock, LearnStats& stats,
                     std::string& message) = 0;
  /// The exploration level in force after `env_steps` steps (noise sigma or epsilon).
  virtual double exploration(std::int64_t env_steps) const noexcept = 0;
  /// False when a network parameter is NaN/Inf (no checkpoint is written then).
  virtual bool parameters_finite() const noexcept = 0;

  /// A standalone copy of the current greedy or deterministic policy.
  virtual std::unique_ptr<Policy> make_policy() const = 0;
  /// The critic's architecture, none for a learner without one.
  virtual std::optional<nn::MlpSpec> critic_spec() const = 0;

  /// The learner's parts of Trainer's checkpoint record, in its order: the record's
  /// tags and action count, the episode statistics, the random streams (before the
  /// observation) and the learned state (networks, optimisers, memory pool; after the
  /// env's). load_* restore into a learner built from the same params; they throw
  /// auvplan::IoError through the reader on corrupt or foreign data.
  struct CheckpointLayout {
    const char* open_tag;
    const char* close_tag;
    int action_count;  // the env's action size, or the discrete set's size
  };
  virtual CheckpointLayout checkpoint_layout() const noexcept = 0;
  virtual void save_episode_stats(ByteWriter& out, const LearnStats& stats) const = 0;
  virtual LearnStats load_episode_stats(ByteReader& in) const = 0;
  virtual void save_streams(ByteWriter& out) const = 0;
  virtual void load_streams(ByteReader& in) = 0;
  virtual void save(ByteWriter& out) const = 0;
  virtual void load(ByteReader& in) = 0;
};

}  // namespace auvplan::rl
