#include "auvplan/channel/shadowing_field.hpp"

#include <cmath>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"

namespace auvplan::channel {

ShadowingField::ShadowingField(const ShadowingParams& params, std::uint64_t seed) {
  const Issues issues = validate(params, "shadowing");
  if (!issues.empty()) throw ConfigError("ShadowingField: " + format_issues(issues));
  sigma_db_ = params.sigma_db;
  correlation_length_ = params.correlation_length;
  const int m = params.num_features;
  features_.resize(4, m);
  amplitude_ = sigma_db_ * std::sqrt(2.0 / m);

  // omega = z / (L |g|) is multivariate Cauchy with scale 1/L, the spectral density of exp(-r/L).
  Rng rng(seed);
  for (int i = 0; i < m; ++i) {
    const double zx = rng.normal(), zy = rng.normal(), zz = rng.normal();
    double g = 0.0;
    while (g == 0.0) g = std::abs(rng.normal());
    const double s = 1.0 / (correlation_length_ * g);
    features_(0, i) = zx * s;
    features_(1, i) = zy * s;
    features_(2, i) = zz * s;
    features_(3, i) = rng.uniform(0.0, 2.0 * kPi);
  }
}

double ShadowingField::value(const Vec3& pos) const noexcept {
  if (amplitude_ == 0.0) return 0.0;
  double sum = 0.0;
  const Eigen::Index m = features_.cols();
  for (Eigen::Index i = 0; i < m; ++i) {
    const double phase = features_(0, i) * pos.x() + features_(1, i) * pos.y() +
                         features_(2, i) * pos.z() + features_(3, i);
    sum += std::cos(phase);
  }
  return amplitude_ * sum;
}

}  // namespace auvplan::channel
