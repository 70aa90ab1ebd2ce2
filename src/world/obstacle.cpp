#include "auvplan/world/obstacle.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/core/validate.hpp"

namespace auvplan::world {

Issues validate(const Obstacle& obstacle) {
  Issues issues;
  IssueSink sink(issues);
  const ObstacleShape& s = obstacle.shape;
  sink.finite_all("center", s.center);
  sink.positive("radius", s.radius);
  if (s.kind == ShapeKind::column) sink.positive("height", s.height);
  return issues;
}

ShapeKind classify_obstacle(double length, double width, double delta_sharp) {
  Issues issues;
  IssueSink sink(issues, "classify_obstacle");
  sink.positive("length", length);
  sink.positive("width", width);
  if (!(std::isfinite(delta_sharp) && delta_sharp >= 0.0 && delta_sharp < 1.0))
    sink.add("delta_sharp", "must be in [0, 1), got " + IssueSink::num(delta_sharp));
  if (!issues.empty()) throw ConfigError(format_issues(issues));

  // Closed interval: a ratio exactly on 1 +- delta_sharp still counts as round.
  const double kappa = length / width;
  return (kappa >= 1.0 - delta_sharp && kappa <= 1.0 + delta_sharp) ? ShapeKind::sphere
                                                                    : ShapeKind::column;
}

ObstacleShape obstacle_from_measurement(const BoxMeasurement& box, double delta_sharp,
                                        double floor_z) {
  Issues issues;
  IssueSink sink(issues, "measurement");
  sink.finite_all("center", box.center);
  sink.positive("extent_a", box.extent_a);
  sink.positive("extent_b", box.extent_b);
  sink.positive("extent_z", box.extent_z);
  if (!std::isfinite(floor_z))
    sink.add("floor_z", "must be a finite number, got " + IssueSink::num(floor_z));
  const double top = box.center.z() + 0.5 * box.extent_z;
  if (issues.empty() && !(top > floor_z))
    sink.add("center[2]", "box top " + IssueSink::num(top) +
                              " must be above the floor z = " + IssueSink::num(floor_z));
  if (!issues.empty()) throw ConfigError(format_issues(issues));

  // Long axis and width are the longest and shortest edges of the box.
  const double longest = std::max({box.extent_a, box.extent_b, box.extent_z});
  const double shortest = std::min({box.extent_a, box.extent_b, box.extent_z});
  if (classify_obstacle(longest, shortest, delta_sharp) == ShapeKind::sphere) {
    // Smallest sphere about the box centre holding all eight corners.
    const double r = 0.5 * std::sqrt(box.extent_a * box.extent_a + box.extent_b * box.extent_b +
                                     box.extent_z * box.extent_z);
    return ObstacleShape::sphere(box.center, r);
  }
  // Column from the floor to the box top; the horizontal half-diagonal covers
  // the footprint whatever its heading.
  const double rho = 0.5 * std::hypot(box.extent_a, box.extent_b);
  const Vec3 base(box.center.x(), box.center.y(), floor_z);
  return ObstacleShape::column(base, rho, top - floor_z);
}

}  // namespace auvplan::world
