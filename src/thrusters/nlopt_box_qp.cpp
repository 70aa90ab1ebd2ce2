#include "nlopt_box_qp.hpp"

#include <nlopt.h>

#include <algorithm>
#include <new>

namespace auvplan::thrusters::detail {

// Algorithm choice, measured on 3000 random saturating demands for the default and an
// asymmetric layout (warm start = clipped closed form, errors against the exact
// active-set optimum): LD_LBFGS (bound-constrained Luksan L-BFGS) worst 1.9e-8 N with
// ~4 evaluations; LD_TNEWTON_PRECOND_RESTART similar; LD_SLSQP stops early in the
// flat lambda-scaled null-space directions (worst 4.6e-4 N); LD_MMA and LD_CCSAQ reach
// only ~1e-5 N with 25-65 evaluations.
NloptBoxQp::NloptBoxQp(const Mat6* g, const Vec6* c, const Vec6& lo, const Vec6& hi)
    : opt_(nlopt_create(NLOPT_LD_LBFGS, 6)), g_(g), c_(c), lo_(lo), hi_(hi) {
  if (opt_ == nullptr) throw std::bad_alloc();
  nlopt_set_lower_bounds(opt_, lo_.data());
  nlopt_set_upper_bounds(opt_, hi_.data());
  nlopt_set_min_objective(opt_, &NloptBoxQp::objective, this);
  // Tight tolerances: the result must agree with the exact active-set solution to 1e-6 N.
  nlopt_set_ftol_rel(opt_, 1e-15);
  nlopt_set_xtol_rel(opt_, 1e-13);
  nlopt_set_xtol_abs1(opt_, 1e-12);
  nlopt_set_maxeval(opt_, 1000);
}

NloptBoxQp::~NloptBoxQp() { nlopt_destroy(opt_); }

double NloptBoxQp::objective(unsigned /*n*/, const double* x, double* grad, void* data) noexcept {
  const auto* self = static_cast<const NloptBoxQp*>(data);
  const Eigen::Map<const Vec6> xv(x);
  // q(x) = 1/2 x^T G x - c^T x, grad q = G x - c.
  Vec6 gx;
  gx.noalias() = (*self->g_) * xv;
  if (grad != nullptr) {
    Eigen::Map<Vec6> gv(grad);
    gv = gx - *self->c_;
  }
  return 0.5 * xv.dot(gx) - self->c_->dot(xv);
}

NloptRun NloptBoxQp::run(Vec6& x) noexcept {
  NloptRun out;
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(opt_, x.data(), &f);
  out.evaluations = nlopt_get_numevals(opt_);
  out.ok = r > 0 || r == NLOPT_ROUNDOFF_LIMITED;
  out.hit_limit = r == NLOPT_MAXEVAL_REACHED || r == NLOPT_MAXTIME_REACHED;
  x = x.cwiseMax(lo_).cwiseMin(hi_);
  return out;
}

}  // namespace auvplan::thrusters::detail
