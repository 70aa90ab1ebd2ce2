#pragma once
// Helpers shared by the nn tests: seeded random matrices and a norm-wise relative error.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "auvplan/core/rng.hpp"

// This namespace shadows auvplan::test inside auvplan::nn; the using-directive keeps the
// shared support (test::tol, test::AllocationCounter, ...) reachable as test:: from there,
// also when the module's test files are compiled as one unity translation unit.
namespace auvplan::test {}
namespace auvplan::nn::test {
using namespace auvplan::test;

/// rows x cols with entries ~ U(lo, hi) from `rng`, in column-major order.
template <class T = double>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> random_matrix(Rng& rng, Eigen::Index rows,
                                                               Eigen::Index cols, double lo = -1.0,
                                                               double hi = 1.0) {
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = static_cast<T>(rng.uniform(lo, hi));
  return m;
}

/// ||a - b|| / max(||a||, ||b||, tiny): scale-free, so small gradients are checked as
/// strictly as large ones.
template <class A, class B>
double normwise_rel_error(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  const double num = (a.template cast<double>() - b.template cast<double>()).norm();
  const double den =
      std::max({a.template cast<double>().norm(), b.template cast<double>().norm(), 1e-300});
  return num / den;
}

}  // namespace auvplan::nn::test
