#include "auvplan/world/scenario.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "auvplan/core/validate.hpp"
#include "world/key_path.hpp"

namespace auvplan::world {
namespace {

constexpr double kFloorTolerance = 1e-9;  // m, column base vs floor_z

std::string fmt(const Vec3& v) {
  std::ostringstream os;
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

std::string label(const Obstacle& o) {
  return o.name.empty() ? std::string() : "(" + o.name + ") ";
}

bool inside_box(const Vec3& p, const ScenarioBounds& b) {
  return (p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all();
}

// Checks a start or target position against bounds, water column and obstacles.
// `what` is "start" or "target", `key` its path ("start.eta", "target.position").
void check_position(const ScenarioParams& s, const std::vector<bool>& obstacle_ok, bool bounds_ok,
                    const Vec3& p, const std::string& what, const std::string& key,
                    const IssueSink& sink) {
  if (!p.allFinite()) return;  // already reported as non-finite
  if (bounds_ok && !inside_box(p, s.bounds))
    sink.add(key, what + " position " + fmt(p) + " is outside the bounds " + fmt(s.bounds.min) +
                      " .. " + fmt(s.bounds.max));
  if (!(p.z() < s.surface_z && p.z() > s.floor_z))
    sink.add(key + "[2]", "must be below the surface z = " + IssueSink::num(s.surface_z) +
                              " and above the floor z = " + IssueSink::num(s.floor_z) + ", got " +
                              IssueSink::num(p.z()));
  const bool hull_ok = validate(s.hull).empty();
  const double clearance = hull_ok ? half_diagonal(s.hull) : 0.0;
  IssueSink obstacles = sink.sub("obstacles");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    if (!obstacle_ok[i]) continue;
    const Obstacle& o = s.obstacles[i];
    const std::string idx = detail::bracket(i);
    const double d = o.shape.distance_to(p);
    if (d <= 0.0) {
      obstacles.add(idx, label(o) + "contains the " + what + " position " + fmt(p) +
                             "; move it or the " + what);
    } else if (d <= clearance) {
      obstacles.add(idx, label(o) + "is " + IssueSink::num(d) + " m from the " + what +
                             " position " + fmt(p) + ", within the hull half-diagonal " +
                             IssueSink::num(clearance) + " m; move it or the " + what);
    }
  }
}

}  // namespace

Issues validate(const ScenarioParams& s) {
  Issues issues;
  IssueSink sink(issues);

  // Scalars and the water column.
  sink.finite("floor_z", s.floor_z);
  sink.finite("surface_z", s.surface_z);
  const bool water_ok = std::isfinite(s.floor_z) && std::isfinite(s.surface_z);
  if (water_ok && !(s.floor_z < s.surface_z))
    sink.add("floor_z", "must be < surface_z = " + IssueSink::num(s.surface_z) + ", got " +
                            IssueSink::num(s.floor_z));
  sink.positive("sensing_range", s.sensing_range);
  sink.positive("target.tolerance", s.target.tolerance);
  sink.include("hull", validate(s.hull));

  // Bounds: a non-empty box inside the water column.
  IssueSink bounds = sink.sub("bounds");
  bounds.finite_all("min", s.bounds.min);
  bounds.finite_all("max", s.bounds.max);
  bool bounds_ok = s.bounds.min.allFinite() && s.bounds.max.allFinite();
  for (int k = 0; k < 3 && bounds_ok; ++k) {
    if (!(s.bounds.min[k] < s.bounds.max[k])) {
      bounds.add(detail::indexed("min", static_cast<std::size_t>(k)),
                 "must be < " + detail::indexed("bounds.max", static_cast<std::size_t>(k)) + " = " +
                     IssueSink::num(s.bounds.max[k]) + ", got " + IssueSink::num(s.bounds.min[k]));
      bounds_ok = false;
    }
  }
  if (bounds_ok && water_ok) {
    if (s.bounds.min.z() < s.floor_z)
      bounds.add("min[2]", "must be >= floor_z = " + IssueSink::num(s.floor_z) + ", got " +
                               IssueSink::num(s.bounds.min.z()));
    if (s.bounds.max.z() > s.surface_z)
      bounds.add("max[2]", "must be <= surface_z = " + IssueSink::num(s.surface_z) + ", got " +
                               IssueSink::num(s.bounds.max.z()));
  }

  // Obstacles: shape, placement in the water column, unique names.
  IssueSink obstacles = sink.sub("obstacles");
  std::vector<bool> obstacle_ok(s.obstacles.size(), false);
  std::map<std::string, std::size_t> first_with_name;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const std::string idx = detail::bracket(i);
    const Issues shape_issues = validate(o);
    obstacles.include(idx, shape_issues);
    obstacle_ok[i] = shape_issues.empty();
    if (obstacle_ok[i] && water_ok) {
      const double z = o.shape.center.z();
      if (o.shape.kind == ShapeKind::column && std::abs(z - s.floor_z) > kFloorTolerance) {
        obstacles.add(idx + ".center[2]",
                      "column base must stand on the floor z = " + IssueSink::num(s.floor_z) +
                          ", got " + IssueSink::num(z));
      } else if (o.shape.kind == ShapeKind::sphere && !(z >= s.floor_z && z <= s.surface_z)) {
        obstacles.add(idx + ".center[2]",
                      "sphere centre must lie in the water, z in [" + IssueSink::num(s.floor_z) +
                          ", " + IssueSink::num(s.surface_z) + "], got " + IssueSink::num(z));
      }
    }
    if (!o.name.empty()) {
      const auto [it, inserted] = first_with_name.emplace(o.name, i);
      if (!inserted)
        obstacles.add(idx + ".name", "duplicates obstacles[" + std::to_string(it->second) +
                                         "].name '" + o.name + "'; names must be unique");
    }
  }

  // Start and target.
  sink.sub("start").finite_all("eta", s.start.eta);
  sink.sub("start").finite_all("nu", s.start.nu);
  sink.sub("target").finite_all("position", s.target.position);
  if (water_ok) {
    check_position(s, obstacle_ok, bounds_ok, s.start.eta.head<3>(), "start", "start.eta", sink);
    check_position(s, obstacle_ok, bounds_ok, s.target.position, "target", "target.position", sink);
  }

  // Buoys: on or above the surface, not inside an obstacle.
  if (s.buoys.empty()) sink.add("buoys", "must list at least one buoy, got none");
  IssueSink buoys = sink.sub("buoys");
  for (std::size_t j = 0; j < s.buoys.size(); ++j) {
    const std::string idx = detail::bracket(j);
    const Vec3& b = s.buoys[j];
    buoys.finite_all(idx, b);
    if (!b.allFinite()) continue;
    if (water_ok && b.z() < s.surface_z)
      buoys.add(idx, "must be at or above the surface z = " + IssueSink::num(s.surface_z) +
                         ", got z = " + IssueSink::num(b.z()));
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      if (obstacle_ok[i] && s.obstacles[i].shape.contains(b))
        buoys.add(idx, "position " + fmt(b) + " is inside obstacles[" + std::to_string(i) + "] " +
                           label(s.obstacles[i]) + "; move the buoy or the obstacle");
  }
  return issues;
}

ScenarioParams paper_scenario() {
  ScenarioParams s;
  s.name = "paper";
  s.description =
      "Simulation scenario of Section IV: three buoys, spheres S1-S2 and columns C1-C5 "
      "standing on the floor; bounds and floor depth are auvplan's choice.";
  s.start.eta = Vec4(0.0, 0.0, -3.0, 0.0);
  s.start.nu = Vec4::Zero();
  s.target.position = Vec3(10.0, 9.5, -1.0);
  s.target.tolerance = 0.5;
  s.buoys = {Vec3(5.0, 2.0, 0.0), Vec3(4.0, 7.5, 0.0), Vec3(10.0, 9.5, 0.0)};
  s.floor_z = -4.0;
  s.surface_z = 0.0;
  s.bounds.min = Vec3(-3.0, -3.0, -4.0);
  s.bounds.max = Vec3(13.0, 13.0, 0.0);
  s.sensing_range = 5.0;
  // Columns are [x, y, rho, h] in the paper, read as standing on the floor.
  const auto column = [&](const char* name, double x, double y, double rho, double h) {
    return Obstacle{name, ObstacleShape::column(Vec3(x, y, s.floor_z), rho, h)};
  };
  s.obstacles = {
      Obstacle{"S1", ObstacleShape::sphere(Vec3(3.0, 7.0, -1.3), 1.0)},
      Obstacle{"S2", ObstacleShape::sphere(Vec3(8.0, 3.0, -0.3), 1.2)},
      column("C1", 1.0, 3.0, 1.0, 2.0),
      column("C2", 3.0, 0.5, 0.7, 2.7),
      column("C3", 5.0, 5.0, 1.0, 1.7),
      column("C4", 8.0, 3.0, 1.2, 1.5),
      column("C5", 8.5, 6.0, 1.0, 2.5),
  };
  return s;
}

}  // namespace auvplan::world
