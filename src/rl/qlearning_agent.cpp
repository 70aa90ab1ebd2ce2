#include "auvplan/rl/qlearning_agent.hpp"

#include <cmath>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/rl/discrete_policy.hpp"

namespace auvplan::rl {

namespace {

const QLearningParams& checked(const QLearningParams& p, int observation_size, int action_size) {
  Issues issues = validate(p);
  for (const Issues& fit : {validate_for_observation(p, observation_size),
                            validate_for_actions(p.action_levels, action_size, "qlearning")})
    issues.insert(issues.end(), fit.begin(), fit.end());
  if (!issues.empty())
    throw ConfigError("invalid Q-learning configuration:\n" + format_issues(issues));
  return p;
}

}  // namespace

QLearningAgent::QLearningAgent(const QLearningParams& params, int observation_size,
                               const ActionMap& map)
    : params_(checked(params, observation_size, map.size())),
      actions_(map, params.action_levels),
      grid_(params.bins, params.low, params.high),
      table_(actions_.size(), static_cast<float>(params.initial_q), params.max_states) {}

int QLearningAgent::greedy(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept {
  const std::int64_t r = table_.find(grid_.cell(obs));
  return r < 0 ? actions_.zero_index() : argmax(table_.row(r));
}

bool QLearningAgent::learn(const Eigen::Ref<const Eigen::VectorXf>& obs, int action, double reward,
                           const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool terminated,
                           std::int64_t, LearnStats& stats) {
  const std::int64_t r = table_.find_or_add(grid_.cell(obs));
  if (r < 0) return true;  // the table is full: this cell stays at initial_q
  const double next =
      terminated ? 0.0 : static_cast<double>(table_.max_value(grid_.cell(next_obs)));
  const double target = params_.reward_scale * reward + params_.gamma * next;
  float& q = table_.row(r)(action);
  const double delta = target - static_cast<double>(q);
  q = static_cast<float>(q + params_.alpha * delta);
  ++stats.updates;
  stats.loss_sum += delta * delta;
  stats.q_sum += q;
  return std::isfinite(q);
}

void QLearningAgent::save(ByteWriter& out) const {
  out.tag("QLAGENT");
  table_.save(out);
}

void QLearningAgent::load(ByteReader& in) {
  in.expect_tag("QLAGENT");
  table_.load(in);
}

std::unique_ptr<Policy> QLearningAgent::make_policy() const {
  return std::make_unique<QTablePolicy>(grid_, table_, actions_);
}

std::unique_ptr<DiscreteAgent> make_qlearning_agent(const QLearningParams& params,
                                                    int observation_size, const ActionMap& map) {
  return std::make_unique<QLearningAgent>(params, observation_size, map);
}

}  // namespace auvplan::rl
