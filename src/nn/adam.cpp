#include "auvplan/nn/adam.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvplan/core/validate.hpp"

namespace auvplan::nn {

namespace {

// Elements per block: the four streams of a block (p, g, m, v) stay in L1 while the
// three passes over it run, so the update costs one trip through memory, not three.
constexpr Eigen::Index kBlock = 1024;

}  // namespace

Issues validate(const AdamParams& params) {
  Issues issues;
  const IssueSink sink(issues);
  if (!(std::isfinite(params.lr) && params.lr > 0.0 && params.lr <= 1.0))
    sink.add("lr", "must be in (0, 1], got " + IssueSink::num(params.lr));
  if (!(params.beta1 >= 0.0 && params.beta1 < 1.0))
    sink.add("beta1", "must be in [0, 1), got " + IssueSink::num(params.beta1));
  if (!(params.beta2 >= 0.0 && params.beta2 < 1.0))
    sink.add("beta2", "must be in [0, 1), got " + IssueSink::num(params.beta2));
  if (!(params.eps > 0.0 && params.eps < 1.0))
    sink.add("eps", "must be in (0, 1), got " + IssueSink::num(params.eps));
  sink.non_negative("max_grad_norm", params.max_grad_norm);
  return issues;
}

template <class T>
AdamT<T>::AdamT(const AdamParams& params, Eigen::Index num_parameters) : params_(params) {
  const Issues issues = validate(params);
  if (!issues.empty()) {
    std::string msg = "invalid AdamParams:";
    for (const Issue& issue : issues) msg += " " + issue.path + ": " + issue.message + ";";
    msg.pop_back();
    throw ConfigError(msg);
  }
  AUVPLAN_CHECK(num_parameters >= 0, "AdamT: negative parameter count " << num_parameters);
  m_ = Vec::Zero(num_parameters);
  v_ = Vec::Zero(num_parameters);
}

template <class T>
AdamStepResult AdamT<T>::step(Eigen::Ref<Vec> params, const Eigen::Ref<const Vec>& grad) noexcept {
  return step_impl(params, grad, nullptr, 0.0);
}

template <class T>
AdamStepResult AdamT<T>::step_and_soft_update(Eigen::Ref<Vec> params,
                                              const Eigen::Ref<const Vec>& grad,
                                              Eigen::Ref<Vec> target, double rho) noexcept {
  AUVPLAN_CHECK(target.size() == m_.size(), "AdamT::step_and_soft_update: target has "
                                                << target.size() << " entries, expected "
                                                << m_.size());
  AUVPLAN_CHECK(rho >= 0.0 && rho <= 1.0,
                "AdamT::step_and_soft_update: rho must be in [0, 1], got " << rho);
  return step_impl(params, grad, target.data(), rho);
}

template <class T>
AdamStepResult AdamT<T>::step_impl(Eigen::Ref<Vec> params, const Eigen::Ref<const Vec>& grad,
                                   T* target, double rho) noexcept {
  const Eigen::Index n = m_.size();
  AUVPLAN_CHECK(params.size() == n && grad.size() == n,
                "AdamT::step: expected " << n << " parameters and gradients, got " << params.size()
                                         << " and " << grad.size());
  AdamStepResult result;

  // Global-norm clipping as torch.nn.utils.clip_grad_norm_: scale by max / (||g|| + 1e-6)
  // when that is below 1. The norm is summed in double, block by block.
  T scale = T(1);
  if (params_.max_grad_norm > 0.0) {
    double sq = 0.0;
    for (Eigen::Index i = 0; i < n; i += kBlock)
      sq += static_cast<double>(grad.segment(i, std::min(kBlock, n - i)).squaredNorm());
    result.grad_norm = std::sqrt(sq);
    const double coef = params_.max_grad_norm / (result.grad_norm + 1e-6);
    if (coef < 1.0) {
      scale = static_cast<T>(coef);
      result.clip_scale = coef;
    }
  }

  // Bias corrections 1 - beta^t, in double so that t in the millions stays accurate.
  ++t_;
  const double bc1 = 1.0 - std::pow(params_.beta1, static_cast<double>(t_));
  const double bc2 = 1.0 - std::pow(params_.beta2, static_cast<double>(t_));
  const T step_size = static_cast<T>(params_.lr / bc1);
  const T inv_sqrt_bc2 = static_cast<T>(1.0 / std::sqrt(bc2));
  const T b1 = static_cast<T>(params_.beta1), c1 = static_cast<T>(1.0 - params_.beta1);
  const T b2 = static_cast<T>(params_.beta2), c2 = static_cast<T>(1.0 - params_.beta2);
  const T eps = static_cast<T>(params_.eps);
  // Same coefficients and expression as soft_update(), so the fused result is identical.
  const T rho_t = static_cast<T>(rho), keep_t = static_cast<T>(1.0 - rho);

  for (Eigen::Index i = 0; i < n; i += kBlock) {
    const Eigen::Index len = std::min(kBlock, n - i);
    auto m = m_.segment(i, len).array();
    auto v = v_.segment(i, len).array();
    auto p = params.segment(i, len).array();
    const auto g = grad.segment(i, len).array() * scale;
    // m = beta1 m + (1 - beta1) g;  v = beta2 v + (1 - beta2) g^2
    m = b1 * m + c1 * g;
    v = b2 * v + c2 * g.square();
    // p -= (lr / bc1) m / (sqrt(v) / sqrt(bc2) + eps)
    p -= step_size * m / (v.sqrt() * inv_sqrt_bc2 + eps);
    // target = rho p + (1 - rho) target while p is still in L1
    if (target != nullptr) {
      Eigen::Map<Vec> t(target + i, len);
      t.array() = rho_t * p + keep_t * t.array();
    }
  }
  return result;
}

template <class T>
void AdamT<T>::reset() noexcept {
  m_.setZero();
  v_.setZero();
  t_ = 0;
}

template <class T>
void AdamT<T>::set_learning_rate(double lr) {
  AUVPLAN_CHECK(std::isfinite(lr) && lr > 0.0,
                "AdamT::set_learning_rate: lr must be > 0, got " << lr);
  params_.lr = lr;
}

template <class T>
void AdamT<T>::set_state(const Eigen::Ref<const Vec>& m, const Eigen::Ref<const Vec>& v,
                         std::int64_t t) {
  AUVPLAN_CHECK(m.size() == m_.size() && v.size() == v_.size(),
                "AdamT::set_state: expected moments of " << m_.size() << " entries, got "
                                                         << m.size() << " and " << v.size());
  AUVPLAN_CHECK(t >= 0, "AdamT::set_state: negative step count " << t);
  m_ = m;
  v_ = v;
  t_ = t;
}

template class AdamT<float>;
template class AdamT<double>;

}  // namespace auvplan::nn
