#pragma once
// Six-thruster layout of Remark 1 of the paper and its allocation matrix H
// (tau = H F). Four horizontal vectored thrusters F_1..F_4 at angles alpha_i to
// the body x axis, two vertical thrusters F_5, F_6. Arrays are 0-based: F_1 is [0].

#include <string>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::thrusters {

/// How ThrusterAllocator solves the bound-constrained least squares once the
/// closed form violates a limit.
/// `active_set`: exact primal active-set method for the 6-variable box QP; no heap.
/// `nlopt`: NLopt's bound-constrained L-BFGS (LD_LBFGS) with the analytic gradient;
/// agrees with active_set to ~1e-8 N, but NLopt allocates on every call.
enum class AllocationSolver { active_set, nlopt };

/// "active_set" or "nlopt".
std::string to_string(AllocationSolver solver);
/// Parses "active_set" or "nlopt"; returns false (and leaves `out` alone) otherwise.
bool parse_allocation_solver(const std::string& text, AllocationSolver& out);

/// Thruster geometry, limits and allocation weights.
/// The paper prints neither the angles nor the limits: the defaults are a
/// BlueROV2-style vectored frame (all alpha = pi/4) and Blue Robotics T200
/// thrusters at 16 V (about -40 N reverse, +50 N forward).
struct ThrusterLayout {
  // Geometry of H (Remark 1).
  Vec4 alpha = Vec4::Constant(kPi / 4);  // rad, angle of F_1..F_4 to body x, finite

  // Per-thruster force limits, F_1..F_6. Zero thrust must be feasible.
  Vec6 f_min = Vec6::Constant(-40.0);  // N, <= 0 and < f_max
  Vec6 f_max = Vec6::Constant(50.0);   // N, >= 0 and > f_min

  // Allocation objective (H F - tau)^T W (H F - tau) + effort_penalty ||F||^2.
  Vec4 weights = Vec4::Ones();   // W = diag(weights), dimensionless, on the (surge, sway, heave,
                                 // yaw) residuals in N, N, N, N m; each > 0
  double effort_penalty = 1e-4;  // lambda, dimensionless (same scale as W), > 0; keeps the QP
                                 // strictly convex, biases feasible wrenches by ~lambda/2

  AllocationSolver solver = AllocationSolver::active_set;  // active_set or nlopt
};

/// Checks every field; paths are "thrusters.<field>[i]". Besides per-field
/// ranges it reports a degenerate geometry as "thrusters.alpha" with the rank
/// of H when H does not have full row rank 4 (singular values below 1e-9 of the
/// largest count as zero). Returns all problems found (empty when valid).
Issues validate(const ThrusterLayout& layout);

/// H of Remark 1, 4 x 6, mapping thrusts F (N) to the body wrench
/// tau = [tau_u, tau_v, tau_w, tau_r] (N, N, N, N m):
///   [-cos a1, -cos a2, -cos a3, -cos a4, 0, 0]
///   [ sin a1, -sin a2,  sin a3, -sin a4, 0, 0]
///   [  0,       0,       0,       0,     1, 1]
///   [ H41,     H42,     H43,     H44,    0, 0]
/// with H41 = -sin a1 - cos a1, H42 = -sin a2 - cos a2, H43 = sin a3 + cos a3,
/// H44 = sin a4 + cos a4. The yaw row equals thrusters at body (x, y) =
/// (-1, -1), (1, -1), (1, 1), (-1, 1) m, i.e. unit lever arms as printed.
/// Any layout is accepted; validate() says whether it is usable.
Mat46 allocation_matrix(const ThrusterLayout& layout) noexcept;

}  // namespace auvplan::thrusters
