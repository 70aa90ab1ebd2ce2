#pragma once
// Obstacle geometry of Definition 1, shared by the world (collision) and the
// sensors (cameras, sonar). Frame: the paper's inertial frame, z up, surface at z = 0.

#include <string>

#include "auvplan/core/types.hpp"

namespace auvplan {

enum class ShapeKind { sphere, column };

std::string to_string(ShapeKind kind);
/// Parses "sphere" or "column"; returns false on anything else.
bool parse_shape_kind(const std::string& text, ShapeKind& out);

/// A sphere S(O, rho) or a vertical column C(O, rho, h).
/// For a column, `center` is the centre of its bottom disc: the paper gives a
/// column as [x, y, rho, h] and we read it as a cylinder standing on the sea
/// floor, so center = (x, y, floor_z) and it spans z in [floor_z, floor_z + h]
/// (docs/MODEL.md, "Columns").
struct ObstacleShape {
  ShapeKind kind = ShapeKind::sphere;
  Vec3 center = Vec3::Zero();  // m, inertial frame
  double radius = 1.0;         // m, > 0
  double height = 0.0;         // m, > 0 for columns, unused for spheres

  static ObstacleShape sphere(const Vec3& c, double rho) {
    return {ShapeKind::sphere, c, rho, 0.0};
  }
  static ObstacleShape column(const Vec3& base, double rho, double h) {
    return {ShapeKind::column, base, rho, h};
  }

  /// Euclidean distance from a point to the solid (0 inside).
  double distance_to(const Vec3& p) const noexcept;
  /// True when the point lies inside or on the solid.
  bool contains(const Vec3& p) const noexcept { return distance_to(p) <= 0.0; }
};

/// True when the two solids share volume; shapes that only touch do not.
bool overlaps(const ObstacleShape& a, const ObstacleShape& b) noexcept;

}  // namespace auvplan
