#include "auvplan/thrusters/thruster_allocator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "box_qp.hpp"
#include "nlopt_box_qp.hpp"

namespace auvplan::thrusters {

namespace {

// Working-set changes are bounded by 3^6 sets in theory; in practice the
// 6-variable problem needs at most a dozen, so the cap only guards bugs.
constexpr int kActiveSetMaxIterations = 100;
// A thrust this close to a limit (relative to the thruster's range) counts as saturated.
constexpr double kSaturationTol = 1e-9;
// Slack of the `exact` test on top of the damping bias, relative to the demand.
constexpr double kExactTol = 1e-9;

const ThrusterLayout& checked(const ThrusterLayout& layout) {
  const Issues issues = validate(layout);
  if (!issues.empty()) throw ConfigError("invalid thruster layout:\n" + format_issues(issues));
  return layout;
}

}  // namespace

std::string to_string(AllocationStatus status) {
  switch (status) {
    case AllocationStatus::unconstrained:
      return "unconstrained";
    case AllocationStatus::constrained:
      return "constrained";
    case AllocationStatus::iteration_limit:
      return "iteration_limit";
    case AllocationStatus::solver_failed:
      return "solver_failed";
    case AllocationStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

struct ThrusterAllocator::Impl {
  explicit Impl(const ThrusterLayout& l) : layout(checked(l)) {
    h = thrusters::allocation_matrix(layout);
    const Vec4& w = layout.weights;
    const double lambda = layout.effort_penalty;

    // Closed form by the push-through identity
    //   (H^T W H + lambda I)^-1 H^T W = H^T (H H^T + lambda W^-1)^-1,
    // a 4 x 4 SPD solve whose conditioning does not degrade as lambda -> 0.
    Mat4 s;
    s.noalias() = h * h.transpose();
    s.diagonal() += lambda * w.cwiseInverse();
    const Eigen::LLT<Mat4> llt(s);
    a = llt.solve(h).transpose();

    // Box-QP data: J(F) = 2 q(F) + tau^T W tau with q = 1/2 F^T G F - c^T F,
    // G = H^T W H + lambda I, c = H^T W tau.
    g.noalias() = h.transpose() * w.asDiagonal() * h;
    g.diagonal().array() += lambda;
    h_t_w.noalias() = h.transpose() * w.asDiagonal();

    // Bias bound beta = lambda / (lambda + sigma_min^2(W^1/2 H)).
    const Mat46 wh = w.cwiseSqrt().asDiagonal() * h;
    const Eigen::JacobiSVD<Mat46> svd(wh);
    const double smin = svd.singularValues()(3);
    beta = lambda / (lambda + smin * smin);

    if (layout.solver == AllocationSolver::nlopt)
      nlopt = std::make_unique<detail::NloptBoxQp>(&g, &c, layout.f_min, layout.f_max);
  }

  ThrusterLayout layout;
  Mat46 h;
  Mat64 a;
  Mat6 g;
  Mat64 h_t_w;
  double beta = 0.0;
  Vec6 c = Vec6::Zero();  // scratch: linear term of the current demand, read by NLopt
  std::unique_ptr<detail::NloptBoxQp> nlopt;
};

ThrusterAllocator::ThrusterAllocator(const ThrusterLayout& layout)
    : impl_(std::make_unique<Impl>(layout)) {}
ThrusterAllocator::~ThrusterAllocator() = default;
ThrusterAllocator::ThrusterAllocator(ThrusterAllocator&&) noexcept = default;
ThrusterAllocator& ThrusterAllocator::operator=(ThrusterAllocator&&) noexcept = default;

const ThrusterLayout& ThrusterAllocator::layout() const noexcept { return impl_->layout; }
const Mat46& ThrusterAllocator::allocation_matrix() const noexcept { return impl_->h; }
const Mat64& ThrusterAllocator::damped_pseudo_inverse() const noexcept { return impl_->a; }
double ThrusterAllocator::damping_bias_bound() const noexcept { return impl_->beta; }

Vec4 ThrusterAllocator::wrench(const Vec6& thrust) const noexcept {
  Vec4 tau;
  tau.noalias() = impl_->h * thrust;
  return tau;
}

double ThrusterAllocator::objective(const Vec6& thrust, const Vec4& tau_cmd) const noexcept {
  Vec4 r = -tau_cmd;
  r.noalias() += impl_->h * thrust;
  return r.dot(impl_->layout.weights.cwiseProduct(r)) +
         impl_->layout.effort_penalty * thrust.squaredNorm();
}

AllocationResult ThrusterAllocator::allocate(const Vec4& tau_cmd) noexcept {
  Impl& m = *impl_;
  const Vec6& lo = m.layout.f_min;
  const Vec6& hi = m.layout.f_max;
  AllocationResult out;

  // A NaN or Inf demand has no meaningful allocation: report it, command nothing.
  if (!tau_cmd.allFinite()) {
    out.status = AllocationStatus::invalid_input;
    out.wrench_error = std::numeric_limits<double>::infinity();
    return out;
  }

  // Closed form; when it respects every limit it is the box-QP optimum too.
  Vec6 f;
  f.noalias() = m.a * tau_cmd;
  if ((f.array() >= lo.array()).all() && (f.array() <= hi.array()).all()) {
    out.status = AllocationStatus::unconstrained;
  } else {
    // Some limit binds: solve the box QP from the clipped closed form.
    m.c.noalias() = m.h_t_w * tau_cmd;
    Vec6 x = f.cwiseMax(lo).cwiseMin(hi);
    if (m.layout.solver == AllocationSolver::active_set) {
      const detail::BoxQpResult r =
          detail::solve_box_qp(m.g, m.c, lo, hi, x, kActiveSetMaxIterations);
      out.iterations = r.iterations;
      out.status = r.converged ? AllocationStatus::constrained : AllocationStatus::iteration_limit;
    } else {
      const Vec6 start = x;
      const detail::NloptRun r = m.nlopt->run(x);
      out.iterations = r.evaluations;
      if (r.ok) {
        out.status = AllocationStatus::constrained;
      } else if (r.hit_limit) {
        out.status = AllocationStatus::iteration_limit;
      } else {
        out.status = AllocationStatus::solver_failed;
        x = start;
      }
    }
    f = x;
  }

  // Outputs derived from the thrusts.
  out.thrust = f;
  out.tau_achieved.noalias() = m.h * f;
  const Vec4 residual = out.tau_achieved - tau_cmd;
  out.wrench_error = residual.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    const double band = kSaturationTol * (hi(i) - lo(i));
    out.saturated[static_cast<std::size_t>(i)] = f(i) - lo(i) <= band || hi(i) - f(i) <= band;
  }
  const Vec4 sqrt_w = m.layout.weights.cwiseSqrt();
  const double demand = sqrt_w.cwiseProduct(tau_cmd).norm();
  out.exact =
      sqrt_w.cwiseProduct(residual).norm() <= m.beta * demand + kExactTol * std::max(1.0, demand);
  out.objective = residual.dot(m.layout.weights.cwiseProduct(residual)) +
                  m.layout.effort_penalty * f.squaredNorm();
  return out;
}

}  // namespace auvplan::thrusters
