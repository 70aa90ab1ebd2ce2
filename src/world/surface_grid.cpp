#include "auvplan/world/surface_grid.hpp"

#include <cmath>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/validate.hpp"

namespace auvplan::world {
namespace {

void at_least(const IssueSink& sink, const std::string& key, int v, int lo) {
  if (v < lo) sink.add(key, "must be >= " + std::to_string(lo) + ", got " + std::to_string(v));
}

}  // namespace

Issues validate(const SurfaceGridParams& params) {
  Issues issues;
  IssueSink sink(issues);
  at_least(sink, "sphere_n_lat", params.sphere_n_lat, 3);
  at_least(sink, "sphere_n_lon", params.sphere_n_lon, 3);
  at_least(sink, "column_n_theta", params.column_n_theta, 3);
  at_least(sink, "column_n_z", params.column_n_z, 2);
  at_least(sink, "column_cap_rings", params.column_cap_rings, 0);
  // Bounded so that an obstacle's points (3 doubles each) stay below ~2.4 MB.
  for (const auto& [key, v] : {std::pair<const char*, int>{"sphere_n_lat", params.sphere_n_lat},
                               {"sphere_n_lon", params.sphere_n_lon},
                               {"column_n_theta", params.column_n_theta},
                               {"column_n_z", params.column_n_z},
                               {"column_cap_rings", params.column_cap_rings}})
    if (v > kMaxSurfaceGridSide)
      sink.add(key,
               "must be <= " + std::to_string(kMaxSurfaceGridSide) + ", got " + std::to_string(v));
  if (issues.empty() && (surface_point_count(ShapeKind::sphere, params) > kMaxSurfacePoints ||
                         surface_point_count(ShapeKind::column, params) > kMaxSurfacePoints))
    sink.add("", "more than " + std::to_string(kMaxSurfacePoints) +
                     " points per obstacle; use a coarser grid");
  return issues;
}

Eigen::Index surface_point_count(ShapeKind kind, const SurfaceGridParams& p) noexcept {
  if (kind == ShapeKind::sphere)
    return static_cast<Eigen::Index>(p.sphere_n_lat - 2) * p.sphere_n_lon + 2;
  return static_cast<Eigen::Index>(p.column_n_theta) * (p.column_n_z + p.column_cap_rings) + 1;
}

Eigen::Matrix3Xd surface_points(const ObstacleShape& shape, const SurfaceGridParams& params) {
  Issues issues = validate(params);
  IssueSink sink(issues, "shape");
  sink.finite_all("center", shape.center);
  sink.positive("radius", shape.radius);
  if (shape.kind == ShapeKind::column) sink.positive("height", shape.height);
  if (!issues.empty()) throw ConfigError("surface_points: " + format_issues(issues));

  Eigen::Matrix3Xd pts(3, surface_point_count(shape.kind, params));
  const Vec3& c = shape.center;
  const double rho = shape.radius;
  Eigen::Index k = 0;

  if (shape.kind == ShapeKind::sphere) {
    // Poles once each, rings of equal polar-angle spacing between them.
    const int n_lat = params.sphere_n_lat, n_lon = params.sphere_n_lon;
    pts.col(k++) = c + Vec3(0.0, 0.0, rho);
    for (int i = 1; i < n_lat - 1; ++i) {
      const double theta = kPi * i / (n_lat - 1);
      const double ring = rho * std::sin(theta), z = rho * std::cos(theta);
      for (int j = 0; j < n_lon; ++j) {
        const double phi = 2.0 * kPi * j / n_lon;
        pts.col(k++) = c + Vec3(ring * std::cos(phi), ring * std::sin(phi), z);
      }
    }
    pts.col(k++) = c - Vec3(0.0, 0.0, rho);
    return pts;
  }

  // Column side: rows from the base edge up to the top rim.
  const int n_theta = params.column_n_theta, n_z = params.column_n_z;
  for (int i = 0; i < n_z; ++i) {
    const double z = c.z() + shape.height * i / (n_z - 1);
    for (int j = 0; j < n_theta; ++j) {
      const double phi = 2.0 * kPi * j / n_theta;
      pts.col(k++) = Vec3(c.x() + rho * std::cos(phi), c.y() + rho * std::sin(phi), z);
    }
  }
  // Top cap: rings inside the rim at equal radial steps, then the centre.
  const double top = c.z() + shape.height;
  const int rings = params.column_cap_rings;
  for (int r = 1; r <= rings; ++r) {
    const double radius = rho * (1.0 - static_cast<double>(r) / (rings + 1));
    for (int j = 0; j < n_theta; ++j) {
      const double phi = 2.0 * kPi * j / n_theta;
      pts.col(k++) = Vec3(c.x() + radius * std::cos(phi), c.y() + radius * std::sin(phi), top);
    }
  }
  pts.col(k++) = Vec3(c.x(), c.y(), top);
  return pts;
}

std::vector<Eigen::Matrix3Xd> surface_points(std::span<const Obstacle> obstacles,
                                             const SurfaceGridParams& params) {
  std::vector<Eigen::Matrix3Xd> out;
  out.reserve(obstacles.size());
  for (const Obstacle& o : obstacles) out.push_back(surface_points(o.shape, params));
  return out;
}

}  // namespace auvplan::world
