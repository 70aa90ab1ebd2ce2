#include "auvplan/rl/ddpg_policy.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

ActionMap::ActionMap(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) : low(lo), high(hi) {
  AUVPLAN_CHECK(lo.size() >= 1 && lo.size() == hi.size(),
                "ActionMap: action bounds must have the same size >= 1, got "
                    << lo.size() << " and " << hi.size());
  AUVPLAN_CHECK(lo.allFinite() && hi.allFinite() && (lo.array() < hi.array()).all(),
                "ActionMap: action bounds must be finite with low < high");
  const Eigen::Index n = lo.size();
  center.resize(n);
  half_range.resize(n);
  inv_half_range.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    center[i] = static_cast<float>(0.5 * (hi[i] + lo[i]));
    half_range[i] = static_cast<float>(0.5 * (hi[i] - lo[i]));
    inv_half_range[i] = static_cast<float>(1.0 / (0.5 * (hi[i] - lo[i])));
  }
}

void ActionMap::to_env(const Eigen::Ref<const Eigen::VectorXf>& u,
                       Eigen::Ref<Eigen::VectorXf> a) const noexcept {
  AUVPLAN_CHECK(u.size() == center.size() && a.size() == center.size(),
                "ActionMap::to_env: expected " << center.size() << " entries, got " << u.size()
                                               << " and " << a.size());
  for (Eigen::Index i = 0; i < center.size(); ++i)
    a[i] = center[i] + half_range[i] * std::clamp(u[i], -1.0f, 1.0f);
}

DdpgPolicy::DdpgPolicy(nn::Mlp actor, ObsNormalizer normalizer, ActionMap actions)
    : actor_(std::move(actor)), normalizer_(std::move(normalizer)), actions_(std::move(actions)) {
  AUVPLAN_CHECK(actor_.num_layers() >= 1 && actor_.spec().output_act == nn::Activation::tanh,
                "DdpgPolicy: the actor must be a non-empty network with a tanh output layer");
  AUVPLAN_CHECK(normalizer_.size() == actor_.input_size(),
                "DdpgPolicy: normaliser has " << normalizer_.size() << " entries, the actor takes "
                                              << actor_.input_size());
  AUVPLAN_CHECK(actions_.size() == actor_.output_size(),
                "DdpgPolicy: action map has " << actions_.size() << " entries, the actor gives "
                                              << actor_.output_size());
  normalizer_.set_frozen(true);
  ws_.prepare(actor_, 1);
  obs_n_.resize(actor_.input_size());
  u_.resize(actor_.output_size());
}

void DdpgPolicy::act(const Eigen::Ref<const Eigen::VectorXf>& obs,
                     Eigen::Ref<Eigen::VectorXf> action) noexcept {
  AUVPLAN_CHECK(obs.size() == observation_size() && action.size() == action_size(),
                "DdpgPolicy::act: expected obs of " << observation_size() << " and action of "
                                                    << action_size() << ", got " << obs.size()
                                                    << " and " << action.size());
  // n(s), u = pi(n(s)) in [-1, 1], a = c + h u (the same arithmetic as DdpgAgent::act).
  normalizer_.normalize(Eigen::Map<const Eigen::MatrixXf>(obs.data(), obs.size(), 1),
                        Eigen::Map<Eigen::MatrixXf>(obs_n_.data(), obs_n_.size(), 1));
  actor_.infer(obs_n_, u_, ws_);
  actions_.to_env(u_, action);
}

PolicyContract DdpgPolicy::contract() const {
  return {Method::ddpg, observation_size(), actions_, actor_.spec(), normalizer_};
}

void DdpgPolicy::save_payload(ByteWriter& out) const { actor_.save(out); }

std::unique_ptr<Policy> DdpgPolicy::load_payload(const PolicyContract& contract,
                                                 ByteReader& payload) {
  nn::Mlp actor = nn::Mlp::load(payload);
  payload.expect_end();
  if (!(actor.spec() == contract.network) || actor.spec().output_act != nn::Activation::tanh)
    payload.fail(
        "the actor in the payload does not match the header's spec (or lacks a tanh output)");
  return std::make_unique<DdpgPolicy>(std::move(actor), contract.normalizer, contract.actions);
}

}  // namespace auvplan::rl
