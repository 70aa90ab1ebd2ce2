#pragma once
// State X = [eta, v] of the 4-DOF AUV model (1).

#include "auvplan/core/types.hpp"

namespace auvplan::dynamics {

/// The vehicle's pose and velocity, X = [eta; v] of eq. (6).
struct VehicleState {
  Vec4 eta = Vec4::Zero();  // [x, y, z, psi]: m, m, m, rad; inertial, z up, surface z = 0;
                            // psi in (-pi, pi] after every step
  Vec4 nu = Vec4::Zero();   // [u, v, w, r]: m/s, m/s, m/s, rad/s; body (surge, sway, heave up,
                            // yaw rate)
};

}  // namespace auvplan::dynamics
