#pragma once
// The vehicle hull as seen by collision checking: one box, yawed with the vehicle.

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::world {

/// Collision hull of the vehicle: a box centred on the vehicle origin (the point
/// eta = [x, y, z, psi] of Eq. (1) locates), with its edges along the body axes.
/// The vehicle is 4-DOF (no roll, no pitch), so at yaw psi the box is rotated by
/// psi about the inertial z axis and stays level.
struct HullParams {
  Vec3 size = Vec3(0.46, 0.34,
                   0.25);  // m, box length (surge) x width (sway) x height, each > 0; BlueROV2-like
};

/// Checks every field; paths are relative ("size[1]"), callers prefix them.
Issues validate(const HullParams& hull);

/// Half of the box's space diagonal, 0.5 * |size| (m): the radius of the smallest
/// sphere about the vehicle origin that contains the hull at every yaw.
double half_diagonal(const HullParams& hull) noexcept;

}  // namespace auvplan::world
