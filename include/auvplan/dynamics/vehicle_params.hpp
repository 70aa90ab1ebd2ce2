#pragma once
// Parameters of the 4-DOF AUV model (1) of the paper (Table II) and the
// integrator that discretises it (eq. (6)).

#include <string>

#include "auvplan/core/error.hpp"

namespace auvplan::dynamics {

/// Time integrator for one control period.
/// `euler` is exactly eq. (6): X(k+1) = f(X(k)) + h(X(k)) tau(k) with delta = dt.
/// `rk4` is the classic fourth-order Runge-Kutta method with tau held over the step.
enum class Integrator { euler, rk4 };

/// "euler" or "rk4".
std::string to_string(Integrator integrator);
/// Parses "euler" or "rk4"; returns false (and leaves `out` alone) on anything else.
bool parse_integrator(const std::string& text, Integrator& out);

/// Rigid-body, damping and hydrostatic parameters of model (1), plus the step.
/// Defaults are Table II of the paper (BlueROV2-class vehicle). Frames: inertial
/// x, y horizontal and z up with the surface at z = 0; body surge, sway, heave, yaw.
struct VehicleParams {
  // Inertia M = diag(m_u, m_v, m_w, I_r), rigid body plus added mass.
  double m_u = 11.5;  // kg, surge mass, > 0
  double m_v = 19.6;  // kg, sway mass, > 0
  double m_w = 19.6;  // kg, heave mass, > 0
  double i_r = 35.3;  // kg m^2, yaw moment of inertia I_r, > 0

  // Linear damping, the constant part of D(v).
  double k_u = 16.0;  // N s/m, surge, >= 0
  double k_v = 17.8;  // N s/m, sway, >= 0
  double k_w = 25.6;  // N s/m, heave, >= 0
  double k_r = 25.4;  // N m s/rad, yaw, >= 0

  // Quadratic damping k_{u|u|} etc.: D contributes k_uu |u| u to the force.
  double k_uu = 29.4;  // N s^2/m^2, surge, >= 0
  double k_vv = 28.3;  // N s^2/m^2, sway, >= 0
  double k_ww = 26.8;  // N s^2/m^2, heave, >= 0
  double k_rr = 21.6;  // N m s^2/rad^2, yaw, >= 0

  // Hydrostatics: buoyancy minus weight. Positive pushes the vehicle up (+z);
  // g(eta) = [0, 0, -net_buoyancy, 0]^T in (1), so w' = net_buoyancy / m_w at rest.
  double net_buoyancy = 0.0;  // N, finite; 0 = neutrally buoyant

  // Discretisation. The paper does not print its sampling interval delta.
  double dt = 0.1;                            // s, sampling interval delta, in (0, 1]
  Integrator integrator = Integrator::euler;  // euler (eq. (6)) or rk4
};

/// Checks every field; paths are "vehicle.<field>", e.g. "vehicle.m_u: must be > 0, got -1".
/// Returns all problems found (empty when valid).
Issues validate(const VehicleParams& params);

}  // namespace auvplan::dynamics
