#pragma once
// A trained deterministic policy tau*(k) = pi(s(k) | theta^pi*), eq. (34): the actor
// network with its frozen observation normaliser and action map, nothing else.

#include <Eigen/Core>

#include "auvplan/nn/mlp.hpp"
#include "auvplan/rl/obs_normalizer.hpp"

namespace auvplan::rl {

/// Action map shared by the agent and the policy. The actor's last layer is tanh, so
/// its output u is in [-1, 1]^A; the environment receives the affine image
///   a_i = c_i + h_i u_i,   c = (high + low) / 2,   h = (high - low) / 2
/// (per dimension, env units), and a stored action maps back by u_i = (a_i - c_i) / h_i.
/// The critic is fed [normalised s; u], in the actor's units, so that its input scale
/// does not depend on the units of the action box.
struct ActionMap {
  Eigen::VectorXd low;             // env units (A), each < high
  Eigen::VectorXd high;            // env units (A)
  Eigen::VectorXf center;          // c (A)
  Eigen::VectorXf half_range;      // h (A), > 0
  Eigen::VectorXf inv_half_range;  // 1 / h (A)

  ActionMap() = default;
  /// Aborts unless low and high have the same size >= 1 and low_i < high_i, finite.
  ActionMap(const Eigen::VectorXd& low, const Eigen::VectorXd& high);
  int size() const noexcept { return static_cast<int>(center.size()); }

  /// a = c + h .* clip(u, -1, 1): actor units u (size()) -> env units a (size()). The one
  /// implementation the agent and the policy share, so their actions agree bit for bit.
  void to_env(const Eigen::Ref<const Eigen::VectorXf>& u,
              Eigen::Ref<Eigen::VectorXf> a) const noexcept;
};

/// The deterministic policy of a trained DDPG agent (float, single state).
/// act() normalises the observation with the frozen statistics, runs the actor by
/// matrix-vector products (MlpT::infer) and maps tanh's output to the action box.
class DdpgPolicy {
 public:
  DdpgPolicy() = default;
  /// `actor` maps observation_size -> action_size with a tanh output layer (aborts
  /// otherwise); `normalizer` has observation_size entries (or is disabled) and is
  /// frozen here; `actions` has action_size entries.
  DdpgPolicy(nn::Mlp actor, ObsNormalizer normalizer, ActionMap actions);

  int observation_size() const noexcept { return actor_.input_size(); }
  int action_size() const noexcept { return actor_.output_size(); }
  const nn::Mlp& actor() const noexcept { return actor_; }
  const ObsNormalizer& normalizer() const noexcept { return normalizer_; }
  const ActionMap& actions() const noexcept { return actions_; }

  /// tau = c + h .* pi(n(s)): obs (observation_size()) -> action (action_size(), env
  /// units, inside the box). No heap allocation after the first call.
  void act(const Eigen::Ref<const Eigen::VectorXf>& obs,
           Eigen::Ref<Eigen::VectorXf> action) noexcept;

 private:
  nn::Mlp actor_;
  ObsNormalizer normalizer_;
  ActionMap actions_;
  nn::MlpWorkspace ws_;
  Eigen::VectorXf obs_n_, u_;
};

}  // namespace auvplan::rl
