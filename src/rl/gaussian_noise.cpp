#include "auvplan/rl/gaussian_noise.hpp"

namespace auvplan::rl {

GaussianNoise::GaussianNoise(const NoiseParams& params, const Eigen::VectorXd& scale,
                             std::uint64_t seed)
    : ExplorationNoise(params, scale, seed) {}

void GaussianNoise::sample(Eigen::Ref<Eigen::VectorXf> out) noexcept {
  AUVPLAN_CHECK(out.size() == scale_.size(),
                "Gaussian noise: output size must be " << scale_.size() << ", got " << out.size());
  for (Eigen::Index i = 0; i < scale_.size(); ++i)
    out(i) = static_cast<float>(scale_(i) * (params_.mu + sigma_ * rng_.normal()));
}

}  // namespace auvplan::rl
