#pragma once
// Ornstein-Uhlenbeck exploration noise, the paper's N# in eq. (23)
// (Uhlenbeck & Ornstein 1930; used for DDPG by Lillicrap et al. 2016).

#include <Eigen/Core>
#include <cstdint>

#include "auvplan/rl/exploration_noise.hpp"

namespace auvplan::rl {

/// The OU process dx = theta (mu - x) dt + sigma dW, one independent process
/// per action dimension, discretised by Euler-Maruyama as OpenAI baselines do:
///   x_{k+1} = x_k + theta (mu - x_k) dt + sigma sqrt(dt) n_k,   n_k ~ N(0, 1).
/// This is the AR(1) recursion x_{k+1} - mu = a (x_k - mu) + b n_k with
/// a = 1 - theta dt and b = sigma sqrt(dt). Its stationary law is
/// N(mu, b^2 / (1 - a^2)) = N(mu, sigma^2 / (theta (2 - theta dt))), which tends
/// to the continuous sigma^2 / (2 theta) as dt -> 0 (at the defaults: 0.13342
/// against 0.13333; with dt = 1, Lillicrap's own setting, 0.14414). Its lag-1
/// autocorrelation is a. After reset (x = mu) the variance after k steps is
/// stationary * (1 - a^(2k)), so with dt = 1e-2 a 200-step episode reaches
/// only 45% of it: choose dt with the episode length in mind.
class OrnsteinUhlenbeckNoise final : public ExplorationNoise {
 public:
  /// `scale` (>= 1 entries, each > 0) sets size(). Throws auvplan::ConfigError
  /// on invalid params or scale. The process starts at x = mu, episode 0.
  OrnsteinUhlenbeckNoise(const NoiseParams& params, const Eigen::VectorXd& scale,
                         std::uint64_t seed);

  NoiseKind kind() const noexcept override { return NoiseKind::ornstein_uhlenbeck; }
  /// One Euler-Maruyama step of every dimension, then out_i = scale_i * x_i.
  void sample(Eigen::Ref<Eigen::VectorXf> out) noexcept override;

  /// The unscaled process state x (size()).
  const Eigen::VectorXd& state() const noexcept { return x_; }
  /// Overrides x (size()), e.g. to start away from mu.
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& x) noexcept;

  /// Stationary variance of the unscaled discrete recursion at the current
  /// sigma(): sigma^2 / (theta (2 - theta dt)).
  double stationary_variance() const noexcept;

 private:
  void restart() noexcept override { x_.setConstant(params_.mu); }
};

}  // namespace auvplan::rl
