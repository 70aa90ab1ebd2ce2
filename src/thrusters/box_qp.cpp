#include "box_qp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace auvplan::thrusters::detail {

BoxQpResult solve_box_qp(const Mat6& g, const Vec6& c, const Vec6& lo, const Vec6& hi, Vec6& x,
                         int max_iterations) noexcept {
  BoxQpResult result;
  std::array<BoundState, 6>& bound = result.bound;

  // Start from the clipped point; every clipped variable starts in the working set.
  for (int i = 0; i < 6; ++i) {
    if (x(i) <= lo(i)) {
      x(i) = lo(i);
      bound[i] = BoundState::lower;
    } else if (x(i) >= hi(i)) {
      x(i) = hi(i);
      bound[i] = BoundState::upper;
    } else {
      bound[i] = BoundState::free;
    }
  }

  // Multipliers above -tol count as non-negative; the scale makes it relative to the gradient.
  const double scale =
      1.0 + c.cwiseAbs().maxCoeff() +
      g.cwiseAbs().maxCoeff() * std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  const double tol = 1e-12 * scale;

  while (result.iterations < max_iterations) {
    ++result.iterations;

    // Equality-constrained subproblem: free rows of G x = c with fixed x_j moved to the
    // right-hand side; fixed rows and columns become identity so one 6 x 6 Cholesky
    // solves it (the free block of an SPD matrix is SPD).
    Mat6 k = g;
    Vec6 rhs = c;
    for (int j = 0; j < 6; ++j)
      if (bound[j] != BoundState::free) rhs.noalias() -= g.col(j) * x(j);
    for (int j = 0; j < 6; ++j) {
      if (bound[j] == BoundState::free) continue;
      k.row(j).setZero();
      k.col(j).setZero();
      k(j, j) = 1.0;
      rhs(j) = x(j);
    }
    const Eigen::LLT<Mat6> llt(k);
    const Vec6 target = llt.solve(rhs);

    // Longest feasible step along target - x; the first bound hit blocks.
    double step = 1.0;
    int blocking = -1;
    BoundState blocking_side = BoundState::free;
    for (int i = 0; i < 6; ++i) {
      if (bound[i] != BoundState::free) continue;
      const double p = target(i) - x(i);
      if (target(i) < lo(i) && p < 0.0) {
        const double a = (lo(i) - x(i)) / p;
        if (a < step) {
          step = a;
          blocking = i;
          blocking_side = BoundState::lower;
        }
      } else if (target(i) > hi(i) && p > 0.0) {
        const double a = (hi(i) - x(i)) / p;
        if (a < step) {
          step = a;
          blocking = i;
          blocking_side = BoundState::upper;
        }
      }
    }

    if (blocking >= 0) {
      // Partial step; the blocking variable joins the working set exactly on its bound.
      step = std::max(step, 0.0);
      for (int i = 0; i < 6; ++i)
        if (bound[i] == BoundState::free)
          x(i) = std::clamp(x(i) + step * (target(i) - x(i)), lo(i), hi(i));
      x(blocking) = blocking_side == BoundState::lower ? lo(blocking) : hi(blocking);
      bound[blocking] = blocking_side;
      continue;
    }

    // Full step: x minimises over the current working set (clamp only trims roundoff).
    for (int i = 0; i < 6; ++i)
      if (bound[i] == BoundState::free) x(i) = std::clamp(target(i), lo(i), hi(i));

    // KKT: a variable on its lower bound needs gradient >= 0, on its upper bound <= 0.
    Vec6 grad = -c;
    grad.noalias() += g * x;
    int release = -1;
    double worst = -tol;
    for (int j = 0; j < 6; ++j) {
      if (bound[j] == BoundState::free) continue;
      const double multiplier = bound[j] == BoundState::lower ? grad(j) : -grad(j);
      if (multiplier < worst) {
        worst = multiplier;
        release = j;
      }
    }
    if (release < 0) {
      result.converged = true;
      return result;
    }
    bound[release] = BoundState::free;
  }
  return result;
}

}  // namespace auvplan::thrusters::detail
