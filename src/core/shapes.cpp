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

}  // namespace auvplan
