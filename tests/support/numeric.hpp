#pragma once
// Test helpers: central differences and a relative-error tolerance.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>

namespace auvplan::test {

/// Relative error |a-b| / max(1, |a|, |b|), elementwise maximum for matrices.
template <class A, class B>
double rel_error(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a.derived().reshaped()(i), y = b.derived().reshaped()(i);
    worst = std::max(worst, std::abs(x - y) / std::max({1.0, std::abs(x), std::abs(y)}));
  }
  return worst;
}

/// Central-difference gradient of a scalar function of a vector.
inline Eigen::VectorXd central_gradient(const std::function<double(const Eigen::VectorXd&)>& f,
                                        Eigen::VectorXd x, double h = 1e-6) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = x(i);
    x(i) = xi + h;
    const double fp = f(x);
    x(i) = xi - h;
    const double fm = f(x);
    x(i) = xi;
    g(i) = (fp - fm) / (2 * h);
  }
  return g;
}

}  // namespace auvplan::test
