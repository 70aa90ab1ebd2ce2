#pragma once
// Tabular Q-learning (Watkins & Dayan 1992) on a regular grid over the observation:
// one-step updates Q(s, a) += alpha (r + gamma (1 - d) max_a' Q(s', a') - Q(s, a)).

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/rl/discrete_agent.hpp"
#include "auvplan/rl/q_table.hpp"

namespace auvplan::rl {

class QLearningAgent final : public DiscreteAgent {
 public:
  /// Throws ConfigError listing every problem of `params`, including bins / low / high
  /// lists that do not have observation_size entries.
  QLearningAgent(const QLearningParams& params, int observation_size, const ActionMap& map);

  Method method() const noexcept override { return Method::qlearning; }
  const DiscreteActions& actions() const noexcept override { return actions_; }
  int greedy(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept override;
  bool warming_up(std::int64_t) const noexcept override { return false; }
  bool learn(const Eigen::Ref<const Eigen::VectorXf>& obs, int action, double reward,
             const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool terminated,
             std::int64_t env_steps, LearnStats& stats) override;
  void save(ByteWriter& out) const override;
  void load(ByteReader& in) override;
  std::unique_ptr<Policy> make_policy() const override;
  std::optional<nn::MlpSpec> network_spec() const override { return std::nullopt; }

  const StateGrid& grid() const noexcept { return grid_; }
  const QTable& table() const noexcept { return table_; }

 private:
  QLearningParams params_;
  DiscreteActions actions_;
  StateGrid grid_;
  QTable table_;
};

}  // namespace auvplan::rl
