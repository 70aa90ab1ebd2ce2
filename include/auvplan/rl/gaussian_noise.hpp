#pragma once
// Independent Gaussian exploration noise, as cleanrl's DDPG and TD3 use.

#include <Eigen/Core>
#include <cstdint>

#include "auvplan/rl/exploration_noise.hpp"

namespace auvplan::rl {

/// out_i = scale_i * (mu + sigma_k n_i), n_i ~ N(0, 1) fresh every step and
/// dimension. cleanrl's default is sigma = 0.1 with scale = action half-range.
class GaussianNoise final : public ExplorationNoise {
 public:
  /// `scale` (>= 1 entries, each > 0) sets size(). Throws auvplan::ConfigError
  /// on invalid params or scale.
  GaussianNoise(const NoiseParams& params, const Eigen::VectorXd& scale, std::uint64_t seed);

  NoiseKind kind() const noexcept override { return NoiseKind::gaussian; }
  void sample(Eigen::Ref<Eigen::VectorXf> out) noexcept override;

 private:
  void restart() noexcept override {}
};

}  // namespace auvplan::rl
