#pragma once
// Internal: the allocation box QP solved by NLopt's bound-constrained L-BFGS. Kept out of the
// public headers so NLopt types never leak into the API.

#include "auvplan/core/types.hpp"

struct nlopt_opt_s;

namespace auvplan::thrusters::detail {

/// Outcome of one NLopt run.
struct NloptRun {
  int evaluations = 0;     // objective + gradient evaluations
  bool ok = false;         // NLopt reported success or hit a tolerance (not an error)
  bool hit_limit = false;  // stopped at the evaluation cap
};

/// Owns one nlopt_opt configured for  min 1/2 x^T G x - c^T x,  lo <= x <= hi.
/// G and c are read through pointers at every evaluation, so the caller updates c
/// in place between runs. Not copyable; NLopt allocates inside every run().
class NloptBoxQp {
 public:
  NloptBoxQp(const Mat6* g, const Vec6* c, const Vec6& lo, const Vec6& hi);
  ~NloptBoxQp();
  NloptBoxQp(const NloptBoxQp&) = delete;
  NloptBoxQp& operator=(const NloptBoxQp&) = delete;

  /// Minimises from the feasible start `x` and writes the result into `x`
  /// (projected into the box, as NLopt's may lie a rounding error outside).
  NloptRun run(Vec6& x) noexcept;

 private:
  static double objective(unsigned n, const double* x, double* grad, void* data) noexcept;
  nlopt_opt_s* opt_ = nullptr;
  const Mat6* g_;
  const Vec6* c_;
  Vec6 lo_, hi_;
};

}  // namespace auvplan::thrusters::detail
