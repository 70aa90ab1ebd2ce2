#include "auvplan/core/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace auvplan {

std::string to_string(ShapeKind kind) { return kind == ShapeKind::sphere ? "sphere" : "column"; }

bool parse_shape_kind(const std::string& text, ShapeKind& out) {
  if (text == "sphere")
    out = ShapeKind::sphere;
  else if (text == "column")
    out = ShapeKind::column;
  else
    return false;
  return true;
}

double ObstacleShape::distance_to(const Vec3& p) const noexcept {
  if (kind == ShapeKind::sphere) return std::max(0.0, (p - center).norm() - radius);
  // Column: distance in the radial direction and along the axis, combined.
  const double radial = std::hypot(p.x() - center.x(), p.y() - center.y()) - radius;
  const double axial = std::max(center.z() - p.z(), p.z() - (center.z() + height));
  const double dr = std::max(radial, 0.0), dz = std::max(axial, 0.0);
  return std::hypot(dr, dz);
}

bool overlaps(const ObstacleShape& a, const ObstacleShape& b) noexcept {
  const bool a_sphere = a.kind == ShapeKind::sphere, b_sphere = b.kind == ShapeKind::sphere;
  if (a_sphere && b_sphere) return (a.center - b.center).norm() < a.radius + b.radius;
  // A sphere and a convex solid share volume when the solid comes nearer its centre than its
  // radius.
  if (a_sphere) return b.distance_to(a.center) < a.radius;
  if (b_sphere) return a.distance_to(b.center) < b.radius;
  // Two vertical columns: their discs overlap and so do their heights.
  const double apart = std::hypot(a.center.x() - b.center.x(), a.center.y() - b.center.y());
  return apart < a.radius + b.radius && a.center.z() < b.center.z() + b.height &&
         b.center.z() < a.center.z() + a.height;
}

}  // namespace auvplan
