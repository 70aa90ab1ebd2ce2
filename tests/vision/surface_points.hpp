#pragma once
// Test and benchmark generator of obstacle surface points (paper Step 1, Fig. 5)
// with the layout the world module uses: a sphere as n_lat latitude rings
// (polar angles (i + 1/2) pi / n_lat, no poles) of n_lon points; a column as
// n_high rings of n_around points from its base to its top rim, plus n_cap
// concentric rings on the top disc at radii rho (n_cap + 1 - k)/(n_cap + 1) and
// its centre point.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "auvplan/core/shapes.hpp"

namespace auvplan::test {

inline Eigen::Matrix3Xd sphere_surface_points(const Vec3& centre, double rho, int n_lat = 12,
                                              int n_lon = 24) {
  Eigen::Matrix3Xd p(3, n_lat * n_lon);
  int j = 0;
  for (int i = 0; i < n_lat; ++i) {
    const double polar = (i + 0.5) * std::numbers::pi / n_lat;
    for (int k = 0; k < n_lon; ++k, ++j) {
      const double az = 2.0 * std::numbers::pi * k / n_lon;
      p.col(j) = centre + rho * Vec3(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az),
                                     std::cos(polar));
    }
  }
  return p;
}

inline Eigen::Matrix3Xd column_surface_points(const Vec3& base, double rho, double h,
                                              int n_around = 24, int n_high = 8, int n_cap = 2) {
  Eigen::Matrix3Xd p(3, n_around * (n_high + n_cap) + 1);
  int j = 0;
  for (int i = 0; i < n_high; ++i) {
    const double z = base.z() + h * i / (n_high - 1);
    for (int k = 0; k < n_around; ++k, ++j) {
      const double az = 2.0 * std::numbers::pi * k / n_around;
      p.col(j) = Vec3(base.x() + rho * std::cos(az), base.y() + rho * std::sin(az), z);
    }
  }
  for (int c = 1; c <= n_cap; ++c) {
    const double r = rho * (n_cap + 1 - c) / (n_cap + 1);
    for (int k = 0; k < n_around; ++k, ++j) {
      const double az = 2.0 * std::numbers::pi * k / n_around;
      p.col(j) = Vec3(base.x() + r * std::cos(az), base.y() + r * std::sin(az), base.z() + h);
    }
  }
  p.col(j) = Vec3(base.x(), base.y(), base.z() + h);
  return p;
}

inline Eigen::Matrix3Xd surface_points(const ObstacleShape& s) {
  return s.kind == ShapeKind::sphere ? sphere_surface_points(s.center, s.radius)
                                     : column_surface_points(s.center, s.radius, s.height);
}

}  // namespace auvplan::test
