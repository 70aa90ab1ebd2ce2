#pragma once
// Gym's Pendulum-v1 (gymnasium/envs/classic_control/pendulum.py, with the
// TimeLimit of 200 steps it is registered with): the classic-control check task
// on which a continuous-action learner must pass a return threshold before it
// is trusted on the AUV.

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/rl/env.hpp"

namespace auvplan::rl {

/// Pendulum-v1 constants. Defaults are Gym's; changing any gives a variant
/// that is no longer comparable with published Pendulum-v1 returns.
struct PendulumParams {
  double g = 10.0;          // m/s^2, > 0: gravity (Gym's `g` argument)
  double m = 1.0;           // kg, > 0: rod mass
  double l = 1.0;           // m, > 0: rod length
  double dt = 0.05;         // s, > 0: step
  double max_speed = 8.0;   // rad/s, > 0: |theta_dot| clip
  double max_torque = 2.0;  // N m, > 0: |u| clip, the action box
  // Reset draws theta ~ U[-init_theta, init_theta), theta_dot ~ U[-init_theta_dot, init_theta_dot)
  // (Gym's reset options x_init, y_init).
  double init_theta = std::numbers::pi;  // rad, in [0, pi]
  double init_theta_dot = 1.0;           // rad/s, >= 0
  int max_episode_steps = 200;           // >= 1: truncation (Gym's TimeLimit)
};

/// Checks every field; paths are "pendulum.<field>". Returns all problems.
Issues validate(const PendulumParams& params);

/// Gym's angle_normalize, ((x + pi) mod 2 pi) - pi with Python's floor modulo:
/// in [-pi, pi), rad.
double angle_normalize(double x) noexcept;

/// The swing-up pendulum. theta = 0 is upright, positive counter-clockwise; the
/// state keeps theta unwrapped, as Gym does. One step with u = clip(a, +-max_torque):
///   reward      = -(angle_normalize(theta)^2 + 0.1 theta_dot^2 + 0.001 u^2)   (pre-step state)
///   theta_dot' = clip(theta_dot + (3 g / (2 l) sin theta + 3 / (m l^2) u) dt, +-max_speed)
///   theta'     = theta + theta_dot' dt          (semi-implicit Euler: the new velocity)
/// obs = [cos theta, sin theta, theta_dot] as float. Episodes never terminate;
/// they are truncated after max_episode_steps steps. Reward is in
/// [-(pi^2 + 0.1 max_speed^2 + 0.001 max_torque^2), 0] = [-16.2736044, 0] at the
/// defaults (reset's theta_dot is within +-init_theta_dot, which is <= max_speed).
///
/// Differences from Gym, none of which changes the MDP: reset draws from our
/// seeded Rng, not numpy's PCG64, so a seed gives a different (equally
/// distributed) start; the torque is clipped and squared in double, where Gym
/// clips in float32. Stepping past the limit keeps returning truncated = true,
/// as Gym's TimeLimit does.
class Pendulum final : public Env {
 public:
  /// Throws auvplan::ConfigError listing validate()'s issues.
  explicit Pendulum(const PendulumParams& params = {});

  const PendulumParams& params() const noexcept { return params_; }

  int observation_size() const noexcept override { return 3; }
  int action_size() const noexcept override { return 1; }
  /// [-max_torque].
  Eigen::VectorXd action_low() const override;
  /// [max_torque].
  Eigen::VectorXd action_high() const override;
  /// {"cos_theta", "sin_theta", "theta_dot"}.
  std::vector<std::string> observation_names() const override;

  /// theta ~ U[-init_theta, init_theta), theta_dot ~ U[-init_theta_dot,
  /// init_theta_dot) from Rng(seed); step counter to 0.
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) override;
  /// One step as in the class comment. action: 1, next_obs: 3. A non-finite
  /// action or state ends the episode with non_finite and terminated set.
  StepOutcome step(const Eigen::Ref<const Eigen::VectorXf>& action,
                   Eigen::Ref<Eigen::VectorXf> next_obs) noexcept override;

  bool supports_state_io() const noexcept override { return true; }
  /// Writes theta, theta_dot, the step counter and the reset flag (binary).
  void save_state(ByteWriter& out) const override;
  void load_state(ByteReader& in) override;

  /// Unwrapped angle, rad (0 upright).
  double theta() const noexcept { return theta_; }
  /// Angular velocity, rad/s.
  double theta_dot() const noexcept { return theta_dot_; }
  /// Steps since the last reset().
  int steps() const noexcept { return steps_; }
  /// Puts the pendulum in a given state (keeps the step counter); counts as a
  /// reset for step()'s precondition. Writes the matching observation.
  void set_state(double theta, double theta_dot, Eigen::Ref<Eigen::VectorXf> obs) noexcept;

 private:
  void observe(Eigen::Ref<Eigen::VectorXf> obs) const noexcept;

  PendulumParams params_;
  double theta_ = 0.0;
  double theta_dot_ = 0.0;
  int steps_ = 0;
  bool started_ = false;
};

}  // namespace auvplan::rl
