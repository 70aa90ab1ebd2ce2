#pragma once
// The 4-DOF AUV model (1) of the paper and its discretisation (6):
//   eta' = J(psi) v
//   M v' + C(v) v + D(v) v + g(eta) = tau
// with eta = [x, y, z, psi] (inertial, z up, surface z = 0) and v = [u, v, w, r]
// (body surge, sway, heave, yaw rate). Roll and pitch are not modelled, so body
// heave is parallel to inertial z and points up.

#include "auvplan/core/types.hpp"
#include "auvplan/dynamics/vehicle_params.hpp"
#include "auvplan/dynamics/vehicle_state.hpp"

namespace auvplan::dynamics {

/// Time derivative of VehicleState, dX/dt of model (1).
struct StateDerivative {
  Vec4 eta_dot = Vec4::Zero();  // [x', y', z', psi']: m/s, m/s, m/s, rad/s; inertial
  Vec4 nu_dot = Vec4::Zero();   // [u', v', w', r']: m/s^2, m/s^2, m/s^2, rad/s^2; body
};

/// Immutable model built from validated VehicleParams. Cheap to copy; no heap.
/// All members are pure functions of (params, arguments) and thread-safe.
class VehicleModel {
 public:
  /// Builds the model. Throws auvplan::ConfigError listing every issue of
  /// validate(params) when the parameters are invalid.
  explicit VehicleModel(const VehicleParams& params);

  const VehicleParams& params() const noexcept { return params_; }

  /// M = diag(m_u, m_v, m_w, I_r), 4 x 4, model (1).
  const Mat4& mass_matrix() const noexcept { return mass_; }

  /// Diagonal of M^-1 (1/kg, 1/kg, 1/kg, 1/(kg m^2)).
  const Vec4& inverse_mass_diagonal() const noexcept { return inv_mass_; }

  /// Coriolis-centripetal matrix of model (1), 4 x 4, from body velocity nu:
  ///   C(v) = [0, 0, 0, -m_v v; 0, 0, 0, m_u u; 0, 0, 0, 0; m_v v, -m_u u, 0, 0].
  /// It is skew-symmetric, so v^T C(v) v = 0: it moves energy between DOFs, never adds any.
  Mat4 coriolis(const Vec4& nu) const noexcept;

  /// Damping matrix of model (1), 4 x 4 diagonal:
  ///   D(v) = diag(k_u + k_uu |u|, k_v + k_vv |v|, k_w + k_ww |w|, k_r + k_rr |r|).
  Mat4 damping(const Vec4& nu) const noexcept;

  /// Hydrostatic vector g(eta) of model (1): [0, 0, -net_buoyancy, 0]^T (N).
  /// With z up, positive net buoyancy makes M v' = tau - ... - g push the vehicle up.
  /// Independent of eta: no surfacing or pressure-hull compression is modelled.
  Vec4 restoring(const Vec4& eta) const noexcept;

  /// Body-to-inertial map J(psi) of model (1), 4 x 4 and orthonormal:
  ///   J = [c, -s, 0, 0; s, c, 0, 0; 0, 0, 1, 0; 0, 0, 0, 1], c = cos psi, s = sin psi.
  static Mat4 rotation(double psi) noexcept;

  /// dX/dt of model (1) at `state` under body wrench `tau` = [tau_u, tau_v, tau_w, tau_r]
  /// (N, N, N, N m): eta' = J(psi) v, v' = M^-1 (tau - C(v) v - D(v) v - g(eta)).
  StateDerivative derivative(const VehicleState& state, const Vec4& tau) const noexcept;

  /// Kinetic energy 1/2 v^T M v (J) of body velocity nu.
  double kinetic_energy(const Vec4& nu) const noexcept;

 private:
  VehicleParams params_;
  Mat4 mass_;
  Vec4 inv_mass_;
};

/// Advances `state` by one sampling interval dt = model.params().dt with `tau` (N, N, N, N m,
/// body frame) held constant over the interval. With Integrator::euler this is exactly eq. (6):
///   eta(k+1) = eta + dt J(psi) v,  v(k+1) = v + dt M^-1 (tau - C(v) v - D(v) v - g(eta));
/// with Integrator::rk4 the classic Runge-Kutta method. psi is wrapped to (-pi, pi] afterwards.
/// No heap allocation.
void step(const VehicleModel& model, VehicleState& state, const Vec4& tau) noexcept;

}  // namespace auvplan::dynamics
