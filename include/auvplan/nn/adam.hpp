#pragma once
// Adam optimiser (Kingma & Ba 2015) over a flat parameter buffer.

#include <Eigen/Core>
#include <cstdint>
#include <type_traits>

#include "auvplan/core/error.hpp"

namespace auvplan::nn {

/// Adam hyperparameters. Defaults are the paper's (and PyTorch's) except the learning rate.
struct AdamParams {
  double lr = 1e-3;            // step size, (0, 1]
  double beta1 = 0.9;          // first-moment decay, [0, 1)
  double beta2 = 0.999;        // second-moment decay, [0, 1)
  double eps = 1e-8;           // denominator guard, (0, 1)
  double max_grad_norm = 0.0;  // clip the gradient's global L2 norm to this, >= 0; 0 = no clipping
};

/// Collects every problem of `params` ("lr: must be in (0, 1], got 0").
Issues validate(const AdamParams& params);

/// What one Adam step did.
struct AdamStepResult {
  double grad_norm = -1.0;  // L2 norm of the raw gradient; computed only when clipping, else -1
  double clip_scale = 1.0;  // factor applied to the gradient (1 when not clipped)
};

/// Adam with bias correction, PyTorch's formulation (torch.optim.Adam, amsgrad = false):
///   g <- g * min(1, max_grad_norm / (||g|| + 1e-6))    (only if max_grad_norm > 0)
///   m <- beta1 m + (1 - beta1) g
///   v <- beta2 v + (1 - beta2) g^2
///   p <- p - (lr / (1 - beta1^t)) m / (sqrt(v) / sqrt(1 - beta2^t) + eps)
/// which equals p -= lr mhat / (sqrt(vhat) + eps) with mhat = m / (1 - beta1^t),
/// vhat = v / (1 - beta2^t). The moments are flat vectors in the parameter layout.
/// T = float or double.
template <class T>
class AdamT {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                "AdamT<float> or AdamT<double>");

 public:
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

  AdamT() = default;

  /// An optimiser for `num_parameters` parameters with zero moments and t = 0.
  /// Throws ConfigError listing every problem if validate(params) is not empty.
  AdamT(const AdamParams& params, Eigen::Index num_parameters);

  /// One update of `params` (num_parameters()) from `grad` (same size, not modified).
  /// Increments the step counter. No allocation.
  AdamStepResult step(Eigen::Ref<Vec> params, const Eigen::Ref<const Vec>& grad) noexcept;

  /// step(params, grad) followed by the Polyak update target <- rho * params + (1 - rho) *
  /// target of eqs. (32)-(33) on the new parameters, fused block by block so the
  /// parameters are read from memory once. Bit-identical to step() then soft_update().
  /// In DDPG this is exact for both networks: the target critic is not read by the actor
  /// update that follows the critic's step. rho in [0, 1]; target has num_parameters().
  AdamStepResult step_and_soft_update(Eigen::Ref<Vec> params, const Eigen::Ref<const Vec>& grad,
                                      Eigen::Ref<Vec> target, double rho) noexcept;

  /// Zeroes the moments and the step counter.
  void reset() noexcept;

  /// Changes the learning rate for later steps (schedules); aborts unless lr > 0.
  void set_learning_rate(double lr);

  const AdamParams& params() const noexcept { return params_; }
  Eigen::Index num_parameters() const noexcept { return m_.size(); }
  std::int64_t step_count() const noexcept { return t_; }
  const Vec& first_moment() const noexcept { return m_; }
  const Vec& second_moment() const noexcept { return v_; }

  /// Restores the state saved from first_moment(), second_moment(), step_count()
  /// (checkpoints). Aborts on a size mismatch or a negative step count.
  void set_state(const Eigen::Ref<const Vec>& m, const Eigen::Ref<const Vec>& v, std::int64_t t);

 private:
  AdamStepResult step_impl(Eigen::Ref<Vec> params, const Eigen::Ref<const Vec>& grad, T* target,
                           double rho) noexcept;

  AdamParams params_;
  Vec m_;
  Vec v_;
  std::int64_t t_ = 0;
};

using Adam = AdamT<float>;
using AdamD = AdamT<double>;

extern template class AdamT<float>;
extern template class AdamT<double>;

}  // namespace auvplan::nn
