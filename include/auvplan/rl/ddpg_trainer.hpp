#pragma once
// DDPG as a Learner of the one training loop (trainer.hpp), following DdpgParams'
// schedule (see its comment). Per step:
//   1. action: uniform in the box during a `uniform` warmup, else the agent's noisy
//      action (23);
//   2. the transition (s, a, r, s', done = terminated) goes into the memory pool unless
//      the env flagged it non-finite; s' is folded into the normaliser;
//   3. when gradient steps are allowed and t mod update_every == 0: gradient_steps
//      times, sample N transitions uniformly and run DdpgAgent::update.

#include <Eigen/Core>
#include <cstdint>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/ddpg_agent.hpp"
#include "auvplan/rl/ddpg_params.hpp"
#include "auvplan/rl/learner.hpp"
#include "auvplan/rl/replay_buffer.hpp"
#include "auvplan/rl/trainer.hpp"

namespace auvplan::rl {

class DdpgLearner final : public Learner {
 public:
  /// Builds the agent and the memory pool for `env`'s sizes and action box. Throws
  /// auvplan::ConfigError listing every problem of `ddpg`.
  DdpgLearner(const DdpgParams& ddpg, const Env& env);

  Method method() const noexcept override { return Method::ddpg; }
  void begin_episode(const TrainClock& clock, const Eigen::VectorXf& obs) override;
  void explore(const Eigen::VectorXf& obs, const TrainClock& clock,
               Eigen::VectorXf& action) override;
  bool learn(const Transition& step, const TrainClock& clock, LearnStats& stats,
             std::string& message) override;
  double exploration(std::int64_t /*env_steps*/) const noexcept override {
    return agent_.noise().sigma();
  }
  bool parameters_finite() const noexcept override { return agent_.parameters_finite(); }
  std::unique_ptr<Policy> make_policy() const override;
  std::optional<nn::MlpSpec> critic_spec() const override { return agent_.critic().spec(); }

  CheckpointLayout checkpoint_layout() const noexcept override;
  void save_episode_stats(ByteWriter& out, const LearnStats& stats) const override;
  LearnStats load_episode_stats(ByteReader& in) const override;
  void save_streams(ByteWriter& out) const override;
  void load_streams(ByteReader& in) override;
  void save(ByteWriter& out) const override;
  void load(ByteReader& in) override;

  /// True when gradient steps are allowed at `clock` (warmup over, pool holds a batch).
  bool updates_allowed(const TrainClock& clock) const noexcept;
  const DdpgAgent& agent() const noexcept { return agent_; }
  DdpgAgent& agent() noexcept { return agent_; }
  const ReplayBuffer& replay() const noexcept { return replay_; }
  const DdpgParams& params() const noexcept { return ddpg_; }

 private:
  DdpgParams ddpg_;
  DdpgAgent agent_;
  ReplayBuffer replay_;
  Batch batch_;
  Rng sample_rng_;
  Rng warmup_rng_;
};

/// The training loop with a DDPG learner, seeded by DdpgParams::seed.
class DdpgTrainer final : public Trainer {
 public:
  /// Throws auvplan::ConfigError listing every problem of both params structs.
  DdpgTrainer(const DdpgParams& ddpg, const TrainerParams& train, Env& env);

  const DdpgLearner& ddpg() const noexcept { return static_cast<const DdpgLearner&>(learner()); }
  DdpgLearner& ddpg() noexcept { return static_cast<DdpgLearner&>(learner()); }
  const DdpgAgent& agent() const noexcept { return ddpg().agent(); }
  DdpgAgent& agent() noexcept { return ddpg().agent(); }
  const ReplayBuffer& replay() const noexcept { return ddpg().replay(); }
  const DdpgParams& ddpg_params() const noexcept { return ddpg().params(); }
  /// True when gradient steps are allowed now (warmup over, pool holds a batch).
  bool updates_allowed() const noexcept {
    return ddpg().updates_allowed({episodes(), env_steps(), updates()});
  }
};

}  // namespace auvplan::rl
