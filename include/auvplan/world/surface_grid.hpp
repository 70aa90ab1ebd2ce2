#pragma once
// Surface discretisation of an obstacle (Step 1 of Section III-A): the points
// P_ij that the cameras project to compute parallax angles.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "auvplan/core/error.hpp"
#include "auvplan/core/shapes.hpp"
#include "auvplan/world/obstacle.hpp"

namespace auvplan::world {

/// Upper bounds of the grid: each count at most kMaxSurfaceGridSide, and at most
/// kMaxSurfacePoints points per obstacle (the default grid has 242 for a sphere).
inline constexpr int kMaxSurfaceGridSide = 1000;
inline constexpr Eigen::Index kMaxSurfacePoints = 100'000;

/// Grid resolution for surface_points().
struct SurfaceGridParams {
  int sphere_n_lat = 12;     // latitude levels pole to pole, poles included, >= 3
  int sphere_n_lon = 24;     // points per latitude ring, >= 3
  int column_n_theta = 24;   // points around the column (side rows and cap rings), >= 3
  int column_n_z = 8;        // rows on the side, bottom edge to top edge included, >= 2
  int column_cap_rings = 3;  // concentric rings inside the top cap's rim, >= 0
};

/// Checks every field; paths are relative ("sphere_n_lat").
Issues validate(const SurfaceGridParams& params);

/// Number of points surface_points() returns for a shape of this kind:
/// sphere (n_lat - 2) * n_lon + 2; column n_theta * (n_z + cap_rings) + 1.
Eigen::Index surface_point_count(ShapeKind kind, const SurfaceGridParams& params) noexcept;

/// Points on the surface of `shape`, inertial frame, m; 3 x surface_point_count().
///
/// Sphere: polar angle theta_i = pi * i / (n_lat - 1), i = 0 .. n_lat - 1, and
/// azimuth phi_j = 2 pi j / n_lon; the two poles appear once each (north first,
/// south last), every other ring has n_lon points.
/// Column: n_z side rows at z = base + h * i / (n_z - 1) (bottom edge and top
/// rim included), n_theta points each at phi_j = 2 pi j / n_theta; then the top
/// cap from the rim inwards: rings at radius rho * (1 - k / (cap_rings + 1)),
/// k = 1 .. cap_rings, with n_theta points each, and finally the cap centre. The
/// bottom disc lies on the sea floor and is never seen, so it is not sampled.
/// Column order is row-major: all of row 0, then row 1, ..., matching the paper's
/// P_ij (row i, column j). Throws ConfigError if the params are invalid.
Eigen::Matrix3Xd surface_points(const ObstacleShape& shape, const SurfaceGridParams& params);

/// surface_points() of each obstacle, in their order.
std::vector<Eigen::Matrix3Xd> surface_points(std::span<const Obstacle> obstacles,
                                             const SurfaceGridParams& params);

}  // namespace auvplan::world
