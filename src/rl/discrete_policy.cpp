#include "auvplan/rl/discrete_policy.hpp"

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

DqnPolicy::DqnPolicy(nn::Mlp q, DiscreteActions actions)
    : q_(std::move(q)), actions_(std::move(actions)), values_(actions_.size()) {
  AUVPLAN_CHECK(q_.output_size() == actions_.size(), "DqnPolicy: the network's outputs are not the action count");
}

int DqnPolicy::choose(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept {
  q_.infer(obs, values_, ws_);
  return argmax(values_);
}

void DqnPolicy::act(const Eigen::Ref<const Eigen::VectorXf>& obs, Eigen::Ref<Eigen::VectorXf> action) noexcept {
  actions_.to_env(choose(obs), action);
}

QTablePolicy::QTablePolicy(StateGrid grid, QTable table, DiscreteActions actions)
    : grid_(std::move(grid)), table_(std::move(table)), actions_(std::move(actions)) {
  AUVPLAN_CHECK(table_.actions() == actions_.size(), "QTablePolicy: the table's actions are not the action count");
}

int QTablePolicy::choose(const Eigen::Ref<const Eigen::VectorXf>& obs) const noexcept {
  const std::int64_t r = table_.find(grid_.cell(obs));
  return r < 0 ? actions_.zero_index() : argmax(table_.row(r));
}

void QTablePolicy::act(const Eigen::Ref<const Eigen::VectorXf>& obs, Eigen::Ref<Eigen::VectorXf> action) noexcept {
  actions_.to_env(choose(obs), action);
}

}  // namespace auvplan::rl
