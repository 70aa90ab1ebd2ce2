#pragma once
// Forward-looking sonar: the distance-based sensing of the paper's comparison
// (Sec. IV-A.2, Fig. 10(e)-(f)), "installed on the middle-front region of AUV".
//
// Model: a transducer on the hull's centre line at body (mount_x, 0, 0) looking
// along body x (horizontal, since the vehicle only yaws). It reports the range to
// the nearest point of any obstacle solid inside the cone of half-angle beta
// about body x, up to the maximum range R. The reading does not depend on the
// vehicle's width: this is the property Fig. 10(e)-(f) contrasts with parallax.
// Ranges are exact for spheres and columns (closed form for spheres, a 1-D
// convex root search for columns; see cone_range).

#include <span>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/shapes.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::vision {

/// Parameters of the sonar. The paper gives none; the defaults (a 30 deg cone,
/// 10 m, at the vehicle centre) are our choice for a small vehicle, with R twice
/// the cameras' visible distance so the sonar is the long-range sensor.
struct SonarParams {
  double half_angle = deg_to_rad(15.0);  // rad, beta, cone half-angle about body x, in (0, pi/2)
  double max_range = 10.0;               // m, R, > 0
  double mount_x = 0.0;                  // m, body x of the transducer (0 = vehicle centre), finite
};

/// All problems of `p`, paths "half_angle", "max_range", "mount_x".
Issues validate(const SonarParams& p);

/// One sonar reading. With no echo, hit is false and range = max_range (what a
/// real sonar reports, and a finite observation for the learner).
struct SonarReading {
  double range = 0.0;  // m, in [0, max_range]
  bool hit = false;    // an obstacle lies inside the cone within max_range
  int obstacle = -1;   // index of the nearest obstacle in the input, -1 when !hit
};

/// Distance from `apex` to the nearest point of `shape` (solid) inside the
/// circular cone with apex `apex`, horizontal axis at yaw `psi` (rad, inertial)
/// and half-angle `half_angle` in (0, pi/2); 0 when the apex is inside the solid,
/// +inf when the solid does not meet the cone.
/// Sphere: closed form. If the direction to the centre is within the cone the
/// answer is |c - apex| - rho; else the nearest point lies on the cone ray at
/// half_angle towards the centre, at its first intersection with the sphere.
/// Column: if the nearest point of the solid (its projection) is in the cone, its
/// distance; else the nearest point lies on the cone surface, where distance =
/// a / cos(beta) with a the coordinate along the axis, and the smallest feasible a
/// is the first root of a convex function of a (golden-section search, then
/// bisection, to ~1e-12 m; derivation in sonar.cpp).
double cone_range(const ObstacleShape& shape, const Vec3& apex, double psi,
                  double half_angle) noexcept;

/// Immutable sonar model.
class Sonar {
 public:
  /// Validates `params`; throws ConfigError listing every issue.
  explicit Sonar(const SonarParams& params = {});

  /// The validated parameters.
  const SonarParams& params() const noexcept { return params_; }

  /// Reading at pose eta = (x, y, z, psi) among `obstacles` (inertial frame).
  /// Allocation-free.
  SonarReading measure(const Vec4& eta, std::span<const ObstacleShape> obstacles) const noexcept;

 private:
  SonarParams params_;
};

}  // namespace auvplan::vision
