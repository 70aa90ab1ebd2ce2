#pragma once
// The shadowing term sigma_SH(P_A, j) of eq. (2) as a stationary zero-mean Gaussian random
// field over the vehicle position with exponential covariance
//   C(x, x') = sigma^2 exp(-||x - x'|| / L),
// realised with random Fourier features (Rahimi & Recht 2007). By Bochner's theorem C is the
// characteristic function of its spectral density, which for the exponential kernel in 3-D is
// proportional to (1 + L^2 ||omega||^2)^-2: a multivariate Student-t with nu = 1 (Cauchy) and
// scale 1/L. Such an omega is omega = z / (L sqrt(u)) with z ~ N(0, I3), u ~ chi^2_1 = g^2,
// g ~ N(0, 1); indeed E[cos(omega . r)] = E_g[exp(-||r||^2 / (2 L^2 g^2))] = exp(-||r|| / L).
// The field is
//   f(x) = sigma sqrt(2 / M) sum_i cos(omega_i . x + b_i),  b_i ~ U[0, 2 pi),
// so E[f(x) f(x')] = C(x, x') exactly over seeds, and f is a fixed function of x for a seed:
// querying a point twice gives the same value, with O(M) time, O(1) extra memory, no allocation.

#include <cstdint>

#include <Eigen/Core>

#include "auvplan/channel/channel_params.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::channel {

/// One realisation of the shadowing field (dB) over positions in the inertial frame (m).
/// Immutable after construction; safe to query from several threads.
class ShadowingField {
 public:
  /// The identically zero field.
  ShadowingField() = default;

  /// Draws M = params.num_features features from `seed`. Throws ConfigError if `params` is
  /// invalid. sigma_db = 0 gives the zero field.
  ShadowingField(const ShadowingParams& params, std::uint64_t seed);

  /// f(pos) in dB; pos in m, inertial frame. O(M), no allocation.
  double value(const Vec3& pos) const noexcept;

  double sigma_db() const noexcept { return sigma_db_; }
  double correlation_length() const noexcept { return correlation_length_; }
  int num_features() const noexcept { return static_cast<int>(features_.cols()); }

 private:
  // Column i holds omega_i (rad/m, rows 0-2) and the phase b_i (rad, row 3).
  Eigen::Matrix<double, 4, Eigen::Dynamic> features_;
  double amplitude_ = 0.0;  // sigma sqrt(2 / M), dB
  double sigma_db_ = 0.0;
  double correlation_length_ = 1.0;
};

}  // namespace auvplan::channel
