#pragma once
// DQN (Mnih et al. 2015) on the Eigen MLP: a Q-network with one output per discrete
// action, a soft-updated target copy, a memory pool and Adam, with the double-DQN
// target (van Hasselt et al. 2016) and the Huber loss on the taken action's value.

#include <Eigen/Core>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/nn/adam.hpp"
#include "auvplan/nn/mlp.hpp"
#include "auvplan/rl/discrete_agent.hpp"
#include "auvplan/rl/replay_buffer.hpp"

namespace auvplan::rl {

/// What one gradient step measured.
struct DqnUpdate {
  double loss = 0.0;    // mean Huber loss over the batch
  double mean_q = 0.0;  // mean Q(s, a) of the batch's actions, before the step
  bool finite = true;
};

class DqnAgent final : public DiscreteAgent {
 public:
  /// Throws ConfigError listing every problem of `params`.
  DqnAgent(const DqnParams& params, int observation_size, const ActionMap& map);

  Method method() const noexcept override { return Method::dqn; }
  const DiscreteActions& actions() const noexcept override { return actions_; }
  int greedy(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept override;
  bool warming_up(std::int64_t env_steps) const noexcept override {
    return env_steps < params_.warmup_steps;
  }
  bool learn(const Eigen::Ref<const Eigen::VectorXf>& obs, int action, double reward,
             const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool terminated,
             std::int64_t env_steps, LearnStats& stats) override;
  void save(ByteWriter& out) const override;
  void load(ByteReader& in) override;
  std::unique_ptr<Policy> make_policy() const override;
  std::optional<nn::MlpSpec> network_spec() const override { return q_.spec(); }

  /// One gradient step on a batch whose action row holds action indices. No allocation
  /// after the first call.
  DqnUpdate update(const Batch& batch);
  /// The mean Huber loss of `q` (a network of this agent's shape) against the targets
  /// y = r + gamma (1 - d) Q'(s', a*) of this agent's target network, a* chosen by `q`
  /// (double DQN) or by Q' itself; y is held fixed, as in the update. Writes dL/dtheta
  /// into `grad` when it is given.
  double td_loss(const Batch& batch, const nn::Mlp& q, nn::Mlp::Grad* grad);
  double td_loss(const Batch& batch, nn::Mlp::Grad* grad) { return td_loss(batch, q_, grad); }
  const nn::Mlp& network() const noexcept { return q_; }
  const nn::Mlp& target_network() const noexcept { return target_; }
  const ReplayBuffer& replay() const noexcept { return replay_; }

 private:
  void compute_targets(const Batch& batch, const nn::Mlp& q);

  DqnParams params_;
  DiscreteActions actions_;
  nn::Mlp q_, target_;
  nn::Adam adam_;
  ReplayBuffer replay_;
  Rng sample_rng_;
  Batch batch_;
  nn::MlpWorkspace ws_, ws_next_, ws_target_, ws_act_;
  nn::Mlp::Grad grad_;
  Eigen::MatrixXf dq_;             // M x B, dL/dQ (non-zero at the taken actions only)
  Eigen::VectorXf y_;              // B, TD targets
  Eigen::VectorXf values_;         // M, one state's action values
  Eigen::VectorXf stored_action_;  // 1
  double last_mean_q_ = 0.0;
};

}  // namespace auvplan::rl
