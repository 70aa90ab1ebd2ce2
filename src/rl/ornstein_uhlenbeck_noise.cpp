#include "auvplan/rl/ornstein_uhlenbeck_noise.hpp"

#include <cmath>

namespace auvplan::rl {

OrnsteinUhlenbeckNoise::OrnsteinUhlenbeckNoise(const NoiseParams& params,
                                               const Eigen::VectorXd& scale, std::uint64_t seed)
    : ExplorationNoise(params, scale, seed) {
  x_.setConstant(scale_.size(), params_.mu);
}

void OrnsteinUhlenbeckNoise::sample(Eigen::Ref<Eigen::VectorXf> out) noexcept {
  AUVPLAN_CHECK(out.size() == x_.size(),
                "OU noise: output size must be " << x_.size() << ", got " << out.size());
  // Euler-Maruyama: drift towards mu over dt, plus a Wiener increment of variance dt.
  const double drift = params_.theta * params_.dt;
  const double diffusion = sigma_ * std::sqrt(params_.dt);
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    x_(i) += drift * (params_.mu - x_(i)) + diffusion * rng_.normal();
    out(i) = static_cast<float>(scale_(i) * x_(i));
  }
}

void OrnsteinUhlenbeckNoise::set_state(const Eigen::Ref<const Eigen::VectorXd>& x) noexcept {
  AUVPLAN_CHECK(x.size() == x_.size(),
                "OU noise: state size must be " << x_.size() << ", got " << x.size());
  x_ = x;
}

double OrnsteinUhlenbeckNoise::stationary_variance() const noexcept {
  // AR(1) with a = 1 - theta dt, b = sigma sqrt(dt): b^2 / (1 - a^2).
  const double td = params_.theta * params_.dt;
  return sigma_ * sigma_ / (params_.theta * (2.0 - td));
}

}  // namespace auvplan::rl
