#include "auvplan/nn/soft_update.hpp"

#include <cmath>

namespace auvplan::nn {

namespace {

template <class V>
void soft_update_impl(Eigen::Ref<V> target, const Eigen::Ref<const V>& source, double rho) {
  using T = typename V::Scalar;
  AUVPLAN_CHECK(target.size() == source.size(), "soft_update: target has " << target.size()
                                                                           << " entries, source "
                                                                           << source.size());
  AUVPLAN_CHECK(rho >= 0.0 && rho <= 1.0, "soft_update: rho must be in [0, 1], got " << rho);
  // rho s + (1 - rho) t rather than t + rho (s - t): the endpoints rho = 0 and rho = 1
  // are then exact, which the target-network tests rely on.
  const T a = static_cast<T>(rho), c = static_cast<T>(1.0 - rho);
  target.array() = a * source.array() + c * target.array();
}

}  // namespace

void soft_update(Eigen::Ref<Eigen::VectorXf> target,
                 const Eigen::Ref<const Eigen::VectorXf>& source, double rho) {
  soft_update_impl<Eigen::VectorXf>(target, source, rho);
}

void soft_update(Eigen::Ref<Eigen::VectorXd> target,
                 const Eigen::Ref<const Eigen::VectorXd>& source, double rho) {
  soft_update_impl<Eigen::VectorXd>(target, source, rho);
}

}  // namespace auvplan::nn
