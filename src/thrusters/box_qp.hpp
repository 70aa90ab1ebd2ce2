#pragma once
// Internal: exact primal active-set solver for the 6-variable box QP
//   min 1/2 x^T G x - c^T x   s.t.  lo <= x <= hi,   G symmetric positive definite.
// Fixed-size Eigen only, so it never touches the heap.

#include <array>
#include <cstdint>

#include "auvplan/core/types.hpp"

namespace auvplan::thrusters::detail {

/// Where a variable sits in the working set.
enum class BoundState : std::int8_t { free, lower, upper };

struct BoxQpResult {
  int iterations = 0;                 // equality-constrained subproblems solved
  bool converged = false;             // KKT conditions hold to tolerance at x
  std::array<BoundState, 6> bound{};  // final working set
};

/// Minimises over the box starting from `x` (clipped into the box first) and
/// writes the minimiser back into `x`. Each iteration solves the equality-
/// constrained QP with the working set's variables fixed at their bounds, then
/// either steps to it, stopping at the first bound it would cross (which joins
/// the working set), or, once at that point, releases the fixed variable with
/// the most negative multiplier. The objective never increases and no working
/// set repeats, so it terminates in finitely many iterations (Nocedal & Wright,
/// Numerical Optimization, 2nd ed., sec. 16.5); `max_iterations` caps it anyway.
/// On return x is always feasible, and fixed variables equal their bound exactly.
BoxQpResult solve_box_qp(const Mat6& g, const Vec6& c, const Vec6& lo, const Vec6& hi, Vec6& x,
                         int max_iterations) noexcept;

}  // namespace auvplan::thrusters::detail
