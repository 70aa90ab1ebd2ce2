#pragma once
// What `evaluate` runs: a trained policy, whatever learned it. An observation goes
// in, an action in the env's box comes out, with no exploration.

#include <Eigen/Core>

#include "auvplan/rl/action_map.hpp"

namespace auvplan::rl {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual int observation_size() const noexcept = 0;
  virtual int action_size() const noexcept = 0;
  /// The env's action box and the map from the policy's [-1, 1] units to it.
  virtual const ActionMap& actions() const noexcept = 0;
  /// obs (observation_size()) -> action (action_size(), env units, inside the box).
  /// No heap allocation after the first call.
  virtual void act(const Eigen::Ref<const Eigen::VectorXf>& obs, Eigen::Ref<Eigen::VectorXf> action) noexcept = 0;
};

}  // namespace auvplan::rl
