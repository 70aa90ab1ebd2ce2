#include "auvplan/rl/discrete_policy.hpp"

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

namespace {

// Action levels are odd counts in [1, 9] per dimension (DiscreteActions).
constexpr int kMaxActionLevels = 9;

void write_levels(ByteWriter& out, const std::vector<int>& levels) {
  out.pod<std::uint32_t>(static_cast<std::uint32_t>(levels.size()));
  for (int n : levels) out.pod<std::int32_t>(n);
}

DiscreteActions read_actions(ByteReader& in, const PolicyContract& contract) {
  const int dims = contract.actions.size();
  const auto n = in.pod<std::uint32_t>("action level count");
  if (static_cast<int>(n) != dims)
    in.fail(std::to_string(n) + " action level counts for " + std::to_string(dims) +
            " action dimensions; corrupt file");
  std::vector<int> levels(n);
  for (int& k : levels) {
    k = in.pod<std::int32_t>("action levels");
    if (k < 1 || k > kMaxActionLevels || k % 2 == 0)
      in.fail("action levels " + std::to_string(k) + " is not odd in [1, 9]; corrupt file");
  }
  return DiscreteActions(contract.actions, std::move(levels));
}

void write_grid(ByteWriter& out, const StateGrid& g) {
  out.pod<std::uint32_t>(static_cast<std::uint32_t>(g.dimensions()));
  for (int b : g.bins()) out.pod<std::int32_t>(b);
  for (double v : g.low()) out.pod<double>(v);
  for (double v : g.high()) out.pod<double>(v);
}

StateGrid read_grid(ByteReader& in, int obs_size) {
  const auto n = in.pod<std::uint32_t>("grid size");
  if (static_cast<int>(n) != obs_size)
    in.fail("the grid has " + std::to_string(n) + " entries, the observation " +
            std::to_string(obs_size) + "; corrupt file");
  std::vector<int> bins(n);
  std::vector<double> low(n), high(n);
  for (int& b : bins) b = in.pod<std::int32_t>("grid bins");
  for (double& v : low) v = in.pod<double>("grid low");
  for (double& v : high) v = in.pod<double>("grid high");
  for (std::uint32_t i = 0; i < n; ++i)
    if (bins[i] < 1 || !(low[i] < high[i]))
      in.fail("grid entry " + std::to_string(i) + " is invalid; corrupt file");
  return StateGrid(std::move(bins), std::move(low), std::move(high));
}

}  // namespace

DqnPolicy::DqnPolicy(nn::Mlp q, DiscreteActions actions)
    : q_(std::move(q)), actions_(std::move(actions)), values_(actions_.size()) {
  AUVPLAN_CHECK(q_.output_size() == actions_.size(),
                "DqnPolicy: the network's outputs are not the action count");
}

int DqnPolicy::choose(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept {
  q_.infer(obs, values_, ws_);
  return argmax(values_);
}

void DqnPolicy::act(const Eigen::Ref<const Eigen::VectorXf>& obs,
                    Eigen::Ref<Eigen::VectorXf> action) noexcept {
  actions_.to_env(choose(obs), action);
}

QTablePolicy::QTablePolicy(StateGrid grid, QTable table, DiscreteActions actions)
    : grid_(std::move(grid)), table_(std::move(table)), actions_(std::move(actions)) {
  AUVPLAN_CHECK(table_.actions() == actions_.size(),
                "QTablePolicy: the table's actions are not the action count");
}

int QTablePolicy::choose(const Eigen::Ref<const Eigen::VectorXf>& obs) const noexcept {
  const std::int64_t r = table_.find(grid_.cell(obs));
  return r < 0 ? actions_.zero_index() : argmax(table_.row(r));
}

void QTablePolicy::act(const Eigen::Ref<const Eigen::VectorXf>& obs,
                       Eigen::Ref<Eigen::VectorXf> action) noexcept {
  actions_.to_env(choose(obs), action);
}

PolicyContract DqnPolicy::contract() const {
  return {Method::dqn, observation_size(), actions_.map(), q_.spec(), {}};
}

void DqnPolicy::save_payload(ByteWriter& out) const {
  write_levels(out, actions_.levels());
  q_.save(out);
}

std::unique_ptr<Policy> DqnPolicy::load_payload(const PolicyContract& contract,
                                                ByteReader& payload) {
  DiscreteActions actions = read_actions(payload, contract);
  nn::Mlp q = nn::Mlp::load(payload);
  payload.expect_end();
  if (!(q.spec() == contract.network) || q.output_size() != actions.size())
    payload.fail("the Q-network in the payload does not match the header's spec and action levels");
  return std::make_unique<DqnPolicy>(std::move(q), std::move(actions));
}

PolicyContract QTablePolicy::contract() const {
  return {Method::qlearning, observation_size(), actions_.map(), std::nullopt, {}};
}

void QTablePolicy::save_payload(ByteWriter& out) const {
  write_levels(out, actions_.levels());
  write_grid(out, grid_);
  table_.save(out);
}

std::unique_ptr<Policy> QTablePolicy::load_payload(const PolicyContract& contract,
                                                   ByteReader& payload) {
  DiscreteActions actions = read_actions(payload, contract);
  StateGrid grid = read_grid(payload, contract.observation_size);
  QTable table(actions.size(), 0.0f, 1);
  table.load(payload);
  payload.expect_end();
  return std::make_unique<QTablePolicy>(std::move(grid), std::move(table), std::move(actions));
}

}  // namespace auvplan::rl
