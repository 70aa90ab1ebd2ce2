#pragma once
// A trained deterministic policy tau*(k) = pi(s(k) | theta^pi*), eq. (34): the actor
// network with its frozen observation normaliser and action map, nothing else.

#include <Eigen/Core>

#include "auvplan/nn/mlp.hpp"
#include "auvplan/rl/obs_normalizer.hpp"
#include "auvplan/rl/policy.hpp"

namespace auvplan::rl {

/// The deterministic policy of a trained DDPG agent (float, single state).
/// act() normalises the observation with the frozen statistics, runs the actor by
/// matrix-vector products (MlpT::infer) and maps tanh's output to the action box.
class DdpgPolicy final : public Policy {
 public:
  DdpgPolicy() = default;
  /// `actor` maps observation_size -> action_size with a tanh output layer (aborts
  /// otherwise); `normalizer` has observation_size entries (or is disabled) and is
  /// frozen here; `actions` has action_size entries.
  DdpgPolicy(nn::Mlp actor, ObsNormalizer normalizer, ActionMap actions);

  int observation_size() const noexcept override { return actor_.input_size(); }
  int action_size() const noexcept override { return actor_.output_size(); }
  const nn::Mlp& actor() const noexcept { return actor_; }
  const ObsNormalizer& normalizer() const noexcept { return normalizer_; }
  const ActionMap& actions() const noexcept override { return actions_; }

  /// tau = c + h .* pi(n(s)): obs (observation_size()) -> action (action_size(), env
  /// units, inside the box). No heap allocation after the first call.
  void act(const Eigen::Ref<const Eigen::VectorXf>& obs,
           Eigen::Ref<Eigen::VectorXf> action) noexcept override;

  Method method() const noexcept override { return Method::ddpg; }
  /// The actor's spec and the frozen normaliser.
  PolicyContract contract() const override;
  /// The actor in nn::MlpT::save's format (float parameters, bit-exact).
  void save_payload(ByteWriter& out) const override;
  /// The policy save_payload wrote; the contract gives the normaliser and action box.
  static std::unique_ptr<Policy> load_payload(const PolicyContract& contract, ByteReader& payload);

 private:
  nn::Mlp actor_;
  ObsNormalizer normalizer_;
  ActionMap actions_;
  nn::MlpWorkspace ws_;
  Eigen::VectorXf obs_n_, u_;
};

}  // namespace auvplan::rl
