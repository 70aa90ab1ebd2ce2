#pragma once
// The value-based baselines (tabular Q-learning, DQN) as a Learner of the one training
// loop (trainer.hpp): epsilon-greedy exploration over the agent's discrete action set
// and one learn() per transition.

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/discrete_agent.hpp"
#include "auvplan/rl/env.hpp"
#include "auvplan/rl/learner.hpp"
#include "auvplan/rl/potential_shaping.hpp"
#include "auvplan/rl/trainer.hpp"

namespace auvplan::rl {

/// Per step: with probability epsilon_at(t) (always while the agent warms up) an action
/// uniform over the discrete set, else the agent's greedy one; the transition goes to
/// agent.learn() unless the env flagged it non-finite.
class DiscreteLearner final : public Learner {
 public:
  /// `agent` must not be null. Throws ConfigError when `epsilon` is invalid.
  /// `shaping` (with the agent's discount `gamma`) shapes what the agent learns from.
  DiscreteLearner(std::unique_ptr<DiscreteAgent> agent, const EpsilonParams& epsilon,
                  std::uint64_t seed, const ShapingParams& shaping = {}, double gamma = 0.0);

  Method method() const noexcept override { return agent_->method(); }
  void begin_episode(const TrainClock& /*clock*/, const Eigen::VectorXf& /*obs*/) override {}
  void explore(const Eigen::VectorXf& obs, const TrainClock& clock,
               Eigen::VectorXf& action) override;
  bool learn(const Transition& step, const TrainClock& clock, LearnStats& stats,
             std::string& message) override;
  double exploration(std::int64_t env_steps) const noexcept override {
    return epsilon_at(epsilon_, env_steps);
  }
  // A non-finite update is reported by learn() as it happens.
  bool parameters_finite() const noexcept override { return true; }
  std::unique_ptr<Policy> make_policy() const override { return agent_->make_policy(); }
  std::optional<nn::MlpSpec> critic_spec() const override { return std::nullopt; }

  CheckpointLayout checkpoint_layout() const noexcept override;
  void save_episode_stats(ByteWriter& out, const LearnStats& stats) const override;
  LearnStats load_episode_stats(ByteReader& in) const override;
  void save_streams(ByteWriter& out) const override { out.rng(explore_rng_); }
  void load_streams(ByteReader& in) override { explore_rng_.restore(in.rng("exploration stream")); }
  void save(ByteWriter& out) const override { agent_->save(out); }
  void load(ByteReader& in) override { agent_->load(in); }

  const DiscreteAgent& agent() const noexcept { return *agent_; }

 private:
  std::unique_ptr<DiscreteAgent> agent_;
  EpsilonParams epsilon_;
  Rng explore_rng_;
  int chosen_ = 0;  // the discrete action explore() chose for the step learn() sees
  ShapingParams shaping_;
  double gamma_ = 0.0;
};

/// The training loop with a discrete learner; episode e starts from
/// env.reset(training_episode_seed(seed, e)).
class DiscreteTrainer final : public Trainer {
 public:
  /// `agent` must be built for `env`'s sizes and box (aborts otherwise); `env` must
  /// outlive the trainer. Throws ConfigError when `train` or `epsilon` is invalid.
  DiscreteTrainer(std::unique_ptr<DiscreteAgent> agent, const EpsilonParams& epsilon,
                  std::uint64_t seed, const TrainerParams& train, Env& env,
                  const ShapingParams& shaping = {}, double gamma = 0.0);

  const DiscreteAgent& agent() const noexcept {
    return static_cast<const DiscreteLearner&>(learner()).agent();
  }
  /// epsilon in force at the current step.
  double epsilon() const noexcept { return learner().exploration(env_steps()); }
};

}  // namespace auvplan::rl
