#include "auvplan/dynamics/vehicle_model.hpp"

#include <cmath>

#include "auvplan/core/angles.hpp"

namespace auvplan::dynamics {

namespace {

const VehicleParams& checked(const VehicleParams& params) {
  const Issues issues = validate(params);
  if (!issues.empty()) throw ConfigError("invalid vehicle parameters: " + format_issues(issues));
  return params;
}

}  // namespace

VehicleModel::VehicleModel(const VehicleParams& params) : params_(checked(params)) {
  const Vec4 diag(params_.m_u, params_.m_v, params_.m_w, params_.i_r);
  mass_ = diag.asDiagonal();
  inv_mass_ = diag.cwiseInverse();
}

Mat4 VehicleModel::coriolis(const Vec4& nu) const noexcept {
  const double u = nu(0), v = nu(1);
  Mat4 c = Mat4::Zero();
  c(0, 3) = -params_.m_v * v;
  c(1, 3) = params_.m_u * u;
  c(3, 0) = params_.m_v * v;
  c(3, 1) = -params_.m_u * u;
  return c;
}

Mat4 VehicleModel::damping(const Vec4& nu) const noexcept {
  const Vec4 d(
      params_.k_u + params_.k_uu * std::abs(nu(0)), params_.k_v + params_.k_vv * std::abs(nu(1)),
      params_.k_w + params_.k_ww * std::abs(nu(2)), params_.k_r + params_.k_rr * std::abs(nu(3)));
  return d.asDiagonal();
}

Vec4 VehicleModel::restoring(const Vec4& /*eta*/) const noexcept {
  return Vec4(0.0, 0.0, -params_.net_buoyancy, 0.0);
}

Mat4 VehicleModel::rotation(double psi) noexcept {
  const double c = std::cos(psi), s = std::sin(psi);
  Mat4 j = Mat4::Identity();
  j(0, 0) = c;
  j(0, 1) = -s;
  j(1, 0) = s;
  j(1, 1) = c;
  return j;
}

StateDerivative VehicleModel::derivative(const VehicleState& state,
                                         const Vec4& tau) const noexcept {
  const double u = state.nu(0), v = state.nu(1), w = state.nu(2), r = state.nu(3);
  const double c = std::cos(state.eta(3)), s = std::sin(state.eta(3));
  const VehicleParams& p = params_;
  StateDerivative d;

  // Kinematics eta' = J(psi) v, with J's sparsity written out.
  d.eta_dot << c * u - s * v, s * u + c * v, w, r;

  // C(v) v expanded: the yaw entry (m_v - m_u) u v is the Munk moment.
  const Vec4 coriolis_force(-p.m_v * v * r, p.m_u * u * r, 0.0, (p.m_v - p.m_u) * u * v);
  // D(v) v, each DOF k + k_q |x| times x.
  const Vec4 damping_force((p.k_u + p.k_uu * std::abs(u)) * u, (p.k_v + p.k_vv * std::abs(v)) * v,
                           (p.k_w + p.k_ww * std::abs(w)) * w, (p.k_r + p.k_rr * std::abs(r)) * r);
  // g(eta) = [0, 0, -B, 0]: subtracting it adds +B to heave.
  Vec4 force = tau - coriolis_force - damping_force;
  force(2) += p.net_buoyancy;

  // M is diagonal, so M^-1 is a component-wise scale.
  d.nu_dot = inv_mass_.cwiseProduct(force);
  return d;
}

double VehicleModel::kinetic_energy(const Vec4& nu) const noexcept {
  return 0.5 * nu.dot(mass_.diagonal().cwiseProduct(nu));
}

void step(const VehicleModel& model, VehicleState& state, const Vec4& tau) noexcept {
  const double dt = model.params().dt;
  switch (model.params().integrator) {
    case Integrator::euler: {
      // Eq. (6): both halves use X(k), so position moves with the old velocity.
      const StateDerivative k1 = model.derivative(state, tau);
      state.eta += dt * k1.eta_dot;
      state.nu += dt * k1.nu_dot;
      break;
    }
    case Integrator::rk4: {
      // Classic RK4 with tau held over the step. psi is left unwrapped inside the
      // stages: only cos/sin of it are used, so wrapping would change nothing.
      const VehicleState x0 = state;
      const StateDerivative k1 = model.derivative(x0, tau);
      VehicleState xs;
      xs.eta = x0.eta + (0.5 * dt) * k1.eta_dot;
      xs.nu = x0.nu + (0.5 * dt) * k1.nu_dot;
      const StateDerivative k2 = model.derivative(xs, tau);
      xs.eta = x0.eta + (0.5 * dt) * k2.eta_dot;
      xs.nu = x0.nu + (0.5 * dt) * k2.nu_dot;
      const StateDerivative k3 = model.derivative(xs, tau);
      xs.eta = x0.eta + dt * k3.eta_dot;
      xs.nu = x0.nu + dt * k3.nu_dot;
      const StateDerivative k4 = model.derivative(xs, tau);
      state.eta =
          x0.eta + (dt / 6.0) * (k1.eta_dot + 2.0 * k2.eta_dot + 2.0 * k3.eta_dot + k4.eta_dot);
      state.nu = x0.nu + (dt / 6.0) * (k1.nu_dot + 2.0 * k2.nu_dot + 2.0 * k3.nu_dot + k4.nu_dot);
      break;
    }
  }
  // Keep psi in (-pi, pi] so long runs do not lose precision and observers see one branch.
  state.eta(3) = wrap_angle(state.eta(3));
}

}  // namespace auvplan::dynamics
