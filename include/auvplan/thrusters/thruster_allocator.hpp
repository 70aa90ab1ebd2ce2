#pragma once
// Thrust allocation: the inverse of tau = H F (Remark 1) under thruster limits.

#include <array>
#include <memory>
#include <string>

#include "auvplan/core/types.hpp"
#include "auvplan/thrusters/thruster_layout.hpp"

namespace auvplan::thrusters {

/// How an allocation was obtained.
enum class AllocationStatus {
  unconstrained,    // closed form within all limits; no solver ran
  constrained,      // box QP solved to optimality with at least one limit active
  iteration_limit,  // solver stopped at its iteration cap; thrust is feasible, maybe not optimal
  solver_failed,    // NLopt reported an error; thrust is the clipped closed form (feasible)
  invalid_input     // tau_cmd was not finite; thrust is zero
};

/// "unconstrained", "constrained", "iteration_limit", "solver_failed", "invalid_input".
std::string to_string(AllocationStatus status);

/// Outcome of one allocation. Every field is written by ThrusterAllocator::allocate.
struct AllocationResult {
  Vec6 thrust = Vec6::Zero();        // N, F_1..F_6, always within [f_min, f_max]
  Vec4 tau_achieved = Vec4::Zero();  // H F: N, N, N, N m (body frame)
  std::array<bool, 6> saturated{};   // F_i sits on f_min[i] or f_max[i]
  bool exact = false;         // tau_achieved equals tau_cmd up to the damping bias (see allocate)
  double wrench_error = 0.0;  // max_j |tau_achieved_j - tau_cmd_j|: N or N m
  double objective = 0.0;     // (H F - tau)^T W (H F - tau) + lambda ||F||^2 at the result
  int iterations = 0;         // active-set iterations or NLopt evaluations; 0 for the closed form
  AllocationStatus status = AllocationStatus::invalid_input;
};

/// Solves  min_F (H F - tau)^T W (H F - tau) + lambda ||F||^2  s.t.  f_min <= F <= f_max
/// for F (6 thrusts, N), with H = allocation_matrix(layout), W = diag(weights),
/// lambda = effort_penalty. The problem is a strictly convex box QP, so the
/// minimiser is unique. First it tries the closed form
///   F* = (H^T W H + lambda I)^-1 H^T W tau = H^T (H H^T + lambda W^-1)^-1 tau
/// (the 6 x 4 matrix is precomputed); only when F* breaks a limit does the
/// configured solver run, warm-started from the clipped F*.
///
/// Construction validates the layout and may allocate. allocate() never throws;
/// with solver active_set it does not touch the heap, with nlopt it does (NLopt
/// allocates its work arrays on every call). Not thread-safe: it reuses scratch
/// space, so give each thread its own allocator. Movable, not copyable.
class ThrusterAllocator {
 public:
  /// Throws auvplan::ConfigError listing every issue of validate(layout).
  explicit ThrusterAllocator(const ThrusterLayout& layout);
  ~ThrusterAllocator();
  ThrusterAllocator(ThrusterAllocator&&) noexcept;
  ThrusterAllocator& operator=(ThrusterAllocator&&) noexcept;
  ThrusterAllocator(const ThrusterAllocator&) = delete;
  ThrusterAllocator& operator=(const ThrusterAllocator&) = delete;

  /// Thrusts for the commanded body wrench tau_cmd (N, N, N, N m).
  /// `exact` is true when ||W^1/2 (H F - tau)|| <= beta ||W^1/2 tau|| + 1e-9 max(1, ||W^1/2 tau||),
  /// beta = damping_bias_bound(): the unconstrained damped solution misses tau by at
  /// most that relative amount, so with lambda -> 0 this is "equal within 1e-9 relative".
  AllocationResult allocate(const Vec4& tau_cmd) noexcept;

  const ThrusterLayout& layout() const noexcept;
  /// H, 4 x 6 (see allocation_matrix).
  const Mat46& allocation_matrix() const noexcept;
  /// (H^T W H + lambda I)^-1 H^T W, 6 x 4: the unconstrained allocation F* = A tau.
  const Mat64& damped_pseudo_inverse() const noexcept;
  /// beta = lambda / (lambda + sigma_min^2), sigma_min the smallest singular value of
  /// W^1/2 H: the largest relative (W-norm) wrench error of the unconstrained solution.
  double damping_bias_bound() const noexcept;

  /// Forward map tau = H F for thrusts F (N) -> body wrench (N, N, N, N m).
  Vec4 wrench(const Vec6& thrust) const noexcept;
  /// The allocation objective at thrusts F for demand tau (dimensionless, W-scaled N^2).
  double objective(const Vec6& thrust, const Vec4& tau_cmd) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvplan::thrusters
