#pragma once
// The training loop of the value-based baselines (tabular Q-learning, DQN) over any
// rl::Env: epsilon-greedy exploration over the agent's discrete action set, one
// learn() per transition, the same episode statistics, checkpoints and exact resume
// as the DDPG Trainer.

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <iosfwd>
#include <memory>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/discrete_agent.hpp"
#include "auvplan/rl/env.hpp"
#include "auvplan/rl/trainer.hpp"

namespace auvplan::rl {

/// Per step: with probability epsilon_at(t) (always while the agent warms up) an
/// action uniform over the discrete set, else the agent's greedy one; env.step; the
/// transition goes to agent.learn() unless the env flagged it non-finite. Episodes,
/// truncation, the stop flag and the checkpoint cadence follow Trainer. Episode e
/// starts from env.reset(training_episode_seed(seed, e)).
class DiscreteTrainer {
 public:
  using EpisodeCallback = std::function<void(const EpisodeStats&)>;
  using CheckpointCallback = std::function<void(const DiscreteTrainer&)>;

  /// `agent` must be built for `env`'s sizes and box (aborts otherwise); `env` must
  /// outlive the trainer. Throws ConfigError when `train` is invalid.
  DiscreteTrainer(std::unique_ptr<DiscreteAgent> agent, const EpsilonParams& epsilon, std::uint64_t seed,
                  const TrainerParams& train, Env& env);

  void set_episode_callback(EpisodeCallback cb) { on_episode_ = std::move(cb); }
  void set_checkpoint_callback(CheckpointCallback cb) { on_checkpoint_ = std::move(cb); }

  TrainResult run(const std::atomic<bool>* stop = nullptr);
  TrainResult advance(std::int64_t env_steps, const std::atomic<bool>* stop = nullptr);

  const DiscreteAgent& agent() const noexcept { return *agent_; }
  Env& env() noexcept { return env_; }
  const Env& env() const noexcept { return env_; }
  std::int64_t episodes() const noexcept { return episode_; }
  std::int64_t env_steps() const noexcept { return env_steps_; }
  std::int64_t updates() const noexcept { return updates_; }
  bool in_episode() const noexcept { return in_episode_; }
  bool budget_reached() const noexcept;
  /// epsilon in force at the current step.
  double epsilon() const noexcept { return epsilon_at(epsilon_, env_steps_); }

  /// As Trainer::save_checkpoint / load_checkpoint: counters, the episode in progress,
  /// the exploration stream, the env's mid-episode state and the agent.
  void save_checkpoint(std::ostream& out) const;
  void load_checkpoint(std::istream& in);

 private:
  bool step_once(std::string& message);
  int choose_action();
  void begin_episode();
  void end_episode(bool terminated, bool truncated, bool non_finite);
  bool checkpoint_safe() const noexcept { return !in_episode_ || env_.supports_state_io(); }
  double wall_seconds() const;

  std::unique_ptr<DiscreteAgent> agent_;
  EpsilonParams epsilon_;
  std::uint64_t seed_;
  TrainerParams train_;
  Env& env_;
  Rng explore_rng_;
  EpisodeCallback on_episode_;
  CheckpointCallback on_checkpoint_;

  std::int64_t episode_ = 0, env_steps_ = 0, updates_ = 0;
  bool in_episode_ = false;
  int episode_step_ = 0;
  double episode_return_ = 0.0;
  LearnStats episode_learn_;
  bool checkpoint_pending_ = false;
  double wall_before_ = 0.0;
  std::int64_t wall_start_ns_ = 0;
  Eigen::VectorXf obs_, next_obs_, action_;
};

}  // namespace auvplan::rl
