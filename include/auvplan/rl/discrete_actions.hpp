#pragma once
// The discrete action set of the value-based baselines: every combination of
// levels[d] evenly spaced values in [-1, 1] on action dimension d (levels odd, so 0 -
// no thrust on that axis - is one of them; 1 level holds the axis at 0), mapped to the
// env's box by ActionMap. With the AUV's 4-D wrench and 3 levels each: 3^4 = 81 actions.
#include <vector>

#include <Eigen/Core>

#include "auvplan/rl/ddpg_policy.hpp"

namespace auvplan::rl {

class DiscreteActions {
 public:
  DiscreteActions() = default;
  /// Aborts unless there is one odd level count >= 1 per dimension of `map`.
  DiscreteActions(const ActionMap& map, std::vector<int> levels);

  /// Number of actions M = prod_d levels[d].
  int size() const noexcept { return static_cast<int>(units_.cols()); }
  const std::vector<int>& levels() const noexcept { return levels_; }
  const ActionMap& map() const noexcept { return map_; }
  /// Action i in the actor's units u in [-1, 1]^A (column i of an A x M table). Action
  /// i's level on dimension d is digit d of i in the mixed radix of `levels`, dimension 0
  /// least significant.
  Eigen::Ref<const Eigen::VectorXf> units(int i) const noexcept { return units_.col(i); }
  /// Action i in env units (A); no allocation.
  void to_env(int i, Eigen::Ref<Eigen::VectorXf> action) const noexcept {
    map_.to_env(units_.col(i), action);
  }
  /// The action with every dimension at 0 (no thrust).
  int zero_index() const noexcept { return zero_; }

 private:
  ActionMap map_;
  std::vector<int> levels_;
  int zero_ = 0;
  Eigen::MatrixXf units_;
};

}  // namespace auvplan::rl
