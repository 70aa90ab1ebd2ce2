#include "auvplan/thrusters/thruster_layout.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "auvplan/core/validate.hpp"

namespace auvplan::thrusters {

std::string to_string(AllocationSolver solver) {
  switch (solver) {
    case AllocationSolver::active_set:
      return "active_set";
    case AllocationSolver::nlopt:
      return "nlopt";
  }
  return "unknown";
}

bool parse_allocation_solver(const std::string& text, AllocationSolver& out) {
  if (text == "active_set") {
    out = AllocationSolver::active_set;
    return true;
  }
  if (text == "nlopt") {
    out = AllocationSolver::nlopt;
    return true;
  }
  return false;
}

Mat46 allocation_matrix(const ThrusterLayout& layout) noexcept {
  const Vec4& a = layout.alpha;
  const double c1 = std::cos(a(0)), c2 = std::cos(a(1)), c3 = std::cos(a(2)), c4 = std::cos(a(3));
  const double s1 = std::sin(a(0)), s2 = std::sin(a(1)), s3 = std::sin(a(2)), s4 = std::sin(a(3));
  Mat46 h;
  h << -c1, -c2, -c3, -c4, 0.0, 0.0,  //
      s1, -s2, s3, -s4, 0.0, 0.0,     //
      0.0, 0.0, 0.0, 0.0, 1.0, 1.0,   //
      -s1 - c1, -s2 - c2, s3 + c3, s4 + c4, 0.0, 0.0;
  return h;
}

Issues validate(const ThrusterLayout& layout) {
  Issues issues;
  const IssueSink sink(issues, "thrusters");
  const auto idx = [](const char* key, int i) {
    return std::string(key) + "[" + std::to_string(i) + "]";
  };

  sink.finite_all("alpha", layout.alpha);

  // Limits: zero thrust must be feasible, so F = 0 (tau = 0) is always an allocation.
  for (int i = 0; i < 6; ++i) {
    const double lo = layout.f_min(i), hi = layout.f_max(i);
    if (!(std::isfinite(lo) && lo <= 0.0))
      sink.add(idx("f_min", i),
               "must be finite and <= 0 (zero thrust must be feasible), got " + IssueSink::num(lo));
    if (!(std::isfinite(hi) && hi >= 0.0))
      sink.add(idx("f_max", i),
               "must be finite and >= 0 (zero thrust must be feasible), got " + IssueSink::num(hi));
    if (std::isfinite(lo) && std::isfinite(hi) && !(lo < hi))
      sink.add(idx("f_min", i), "must be < f_max[" + std::to_string(i) +
                                    "] = " + IssueSink::num(hi) + ", got " + IssueSink::num(lo));
  }

  // Weights and damping must be positive: the closed form inverts H H^T + lambda W^-1.
  for (int i = 0; i < 4; ++i) sink.positive(idx("weights", i), layout.weights(i));
  sink.positive("effort_penalty", layout.effort_penalty);

  if (layout.solver != AllocationSolver::active_set && layout.solver != AllocationSolver::nlopt)
    sink.add("solver", "must be active_set or nlopt, got enum value " +
                           std::to_string(static_cast<int>(layout.solver)));

  // Geometry: H needs full row rank 4 or some wrenches cannot be produced at all.
  if (layout.alpha.allFinite()) {
    const Mat46 h = allocation_matrix(layout);
    const Eigen::JacobiSVD<Mat46> svd(h);
    const Vec4 sigma = svd.singularValues();
    const double tol = 1e-9 * sigma(0);
    int rank = 0;
    for (int i = 0; i < 4; ++i) rank += sigma(i) > tol ? 1 : 0;
    if (rank < 4) {
      std::string sv;
      for (int i = 0; i < 4; ++i) sv += (i ? ", " : "") + IssueSink::num(sigma(i));
      sink.add("alpha",
               "allocation matrix H has rank " + std::to_string(rank) +
                   ", expected 4 (singular values " + sv +
                   "); this layout cannot produce every surge/sway/yaw wrench, e.g. all alpha "
                   "equal to 0 gives no sway force");
    }
  }
  return issues;
}

}  // namespace auvplan::thrusters
