#pragma once
// The greedy policies of the value-based baselines, pi(s) = argmax_a Q(s, a), as
// standalone objects that `evaluate` runs (no exploration).

#include <Eigen/Core>

#include "auvplan/nn/mlp.hpp"
#include "auvplan/rl/discrete_actions.hpp"
#include "auvplan/rl/policy.hpp"
#include "auvplan/rl/q_table.hpp"

namespace auvplan::rl {

/// DQN's greedy policy: the Q-network (observation -> one value per action).
class DqnPolicy final : public Policy {
 public:
  /// Aborts unless q maps to actions.size() values.
  DqnPolicy(nn::Mlp q, DiscreteActions actions);
  int observation_size() const noexcept override { return q_.input_size(); }
  int action_size() const noexcept override { return actions_.map().size(); }
  const ActionMap& actions() const noexcept override { return actions_.map(); }
  void act(const Eigen::Ref<const Eigen::VectorXf>& obs,
           Eigen::Ref<Eigen::VectorXf> action) noexcept override;
  /// The greedy action's index (ties: the lowest).
  int choose(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept;
  const nn::Mlp& network() const noexcept { return q_; }
  const DiscreteActions& discrete_actions() const noexcept { return actions_; }

  Method method() const noexcept override { return Method::dqn; }
  PolicyContract contract() const override;
  /// u32 A, i32 action levels[A], then the Q-network in nn::MlpT::save's format.
  void save_payload(ByteWriter& out) const override;
  static std::unique_ptr<Policy> load_payload(const PolicyContract& contract, ByteReader& payload);

 private:
  nn::Mlp q_;
  DiscreteActions actions_;
  nn::MlpWorkspace ws_;
  Eigen::VectorXf values_;
};

/// Tabular Q-learning's greedy policy. A cell never visited in training has no
/// knowledge behind it: the policy then applies no thrust (DiscreteActions::zero_index).
class QTablePolicy final : public Policy {
 public:
  /// Aborts unless the table has actions.size() actions.
  QTablePolicy(StateGrid grid, QTable table, DiscreteActions actions);
  int observation_size() const noexcept override { return grid_.dimensions(); }
  int action_size() const noexcept override { return actions_.map().size(); }
  const ActionMap& actions() const noexcept override { return actions_.map(); }
  void act(const Eigen::Ref<const Eigen::VectorXf>& obs,
           Eigen::Ref<Eigen::VectorXf> action) noexcept override;
  int choose(const Eigen::Ref<const Eigen::VectorXf>& obs) const noexcept;
  const StateGrid& grid() const noexcept { return grid_; }
  const QTable& table() const noexcept { return table_; }
  const DiscreteActions& discrete_actions() const noexcept { return actions_; }

  Method method() const noexcept override { return Method::qlearning; }
  PolicyContract contract() const override;
  /// u32 A, i32 action levels[A], u32 n, i32 bins[n], f64 low[n], f64 high[n], then
  /// QTable::save's record (cells in first-visit order, float values).
  void save_payload(ByteWriter& out) const override;
  static std::unique_ptr<Policy> load_payload(const PolicyContract& contract, ByteReader& payload);

 private:
  StateGrid grid_;
  QTable table_;
  DiscreteActions actions_;
};

}  // namespace auvplan::rl
