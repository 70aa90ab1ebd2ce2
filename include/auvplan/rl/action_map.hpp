#pragma once
// The affine map between a policy's normalised action units and the env's action box.

#include <Eigen/Core>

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

}  // namespace auvplan::rl
