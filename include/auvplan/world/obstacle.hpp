#pragma once
// Named obstacles and the kappa / delta# rule of Section II-A that decides
// whether a measured obstacle is covered by a sphere or by a column.

#include <string>

#include "auvplan/core/error.hpp"
#include "auvplan/core/shapes.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::world {

/// One obstacle of Definition 1: S_m(O, rho) or C_n(O, rho, h), with a label
/// ("S1", "C3") used in messages and logs. Frame: inertial, z up, surface z = 0.
struct Obstacle {
  std::string name;     // label for messages, may be empty
  ObstacleShape shape;  // sphere, or column standing on its base centre
};

/// Checks one obstacle: finite centre, radius > 0, and for columns height > 0.
/// Paths are relative ("radius", "center[2]"); callers prefix "obstacles[i]".
Issues validate(const Obstacle& obstacle);

/// The kappa rule of Section II-A: kappa = length / width; kappa in the closed
/// interval [1 - delta_sharp, 1 + delta_sharp] gives a sphere, anything else a
/// column. `length` and `width` in m (> 0), `delta_sharp` dimensionless in [0, 1).
/// Throws ConfigError on a non-finite or out-of-range argument.
ShapeKind classify_obstacle(double length, double width, double delta_sharp);

/// A measured bounding box of an obstacle, e.g. from the cameras. The box is
/// level; its horizontal edges may point in any direction (the covering shapes
/// below do not depend on it).
struct BoxMeasurement {
  Vec3 center = Vec3(0.0, 0.0, -2.0);  // m, inertial frame, centre of the box, finite
  double extent_a = 1.0;               // m, first horizontal edge length, > 0
  double extent_b = 1.0;               // m, second horizontal edge length, > 0
  double extent_z = 1.0;               // m, vertical edge length, > 0
};

/// Builds the shape that covers a measured box (Section II-A, "obstacles can be
/// covered by convex columns or spheres").
///
/// The long axis is the box's longest edge and the width its shortest, so
/// kappa = max(a, b, z) / min(a, b, z) goes to classify_obstacle(). Covering rule:
/// - sphere: centred on the box centre with radius 0.5 * |(a, b, z)|, the
///   smallest sphere about that centre containing the box;
/// - column: standing on the sea floor below the box centre, radius
///   0.5 * hypot(a, b) (the horizontal half-diagonal, which covers the footprint
///   at any heading) and height from `floor_z` to the top of the box, because
///   the scenario model has every column rise from the floor (docs/MODEL.md).
/// Both contain the box: a point inside the box is inside the returned solid.
/// Throws ConfigError if the measurement is invalid, if delta_sharp is outside
/// [0, 1), or if the top of the box is not above `floor_z` (m).
ObstacleShape obstacle_from_measurement(const BoxMeasurement& box, double delta_sharp,
                                        double floor_z);

}  // namespace auvplan::world
