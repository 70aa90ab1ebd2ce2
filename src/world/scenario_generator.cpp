#include "auvplan/world/scenario_generator.hpp"

#include <cmath>

#include "auvplan/core/rng.hpp"
#include "auvplan/core/validate.hpp"
#include "world/key_path.hpp"

namespace auvplan::world {
namespace {

// Rng::derived stream tags; fixed forever so that seeds stay reproducible.
constexpr std::uint64_t kStreamPoses = 0;
constexpr std::uint64_t kStreamObstacles = 1;
constexpr std::uint64_t kStreamBuoys = 2;

void ordered(const IssueSink& sink, const std::string& lo_key, double lo, const std::string& hi_key,
             double hi) {
  if (std::isfinite(lo) && std::isfinite(hi) && !(lo <= hi))
    sink.add(hi_key,
             "must be >= " + lo_key + " = " + IssueSink::num(lo) + ", got " + IssueSink::num(hi));
}

// A start or target box: ordered corners, inside the region and the water.
void check_box(const GeneratorParams& p, const IssueSink& sink, const std::string& name,
               const Vec3& lo, const Vec3& hi) {
  sink.finite_all(name + "_min", lo);
  sink.finite_all(name + "_max", hi);
  if (!lo.allFinite() || !hi.allFinite()) return;
  for (int k = 0; k < 3; ++k) {
    const std::string ks = detail::bracket(static_cast<std::size_t>(k));
    ordered(sink, name + "_min" + ks, lo[k], name + "_max" + ks, hi[k]);
  }
  for (int k = 0; k < 2; ++k) {
    const std::string ks = detail::bracket(static_cast<std::size_t>(k));
    if (lo[k] < p.region_min[k])
      sink.add(name + "_min" + ks, "must be >= region_min" + ks + " = " +
                                       IssueSink::num(p.region_min[k]) + ", got " +
                                       IssueSink::num(lo[k]));
    if (hi[k] > p.region_max[k])
      sink.add(name + "_max" + ks, "must be <= region_max" + ks + " = " +
                                       IssueSink::num(p.region_max[k]) + ", got " +
                                       IssueSink::num(hi[k]));
  }
  if (!(lo.z() > p.floor_z))
    sink.add(name + "_min[2]", "must be above floor_z = " + IssueSink::num(p.floor_z) + ", got " +
                                   IssueSink::num(lo.z()));
  if (!(hi.z() < p.surface_z))
    sink.add(name + "_max[2]", "must be below surface_z = " + IssueSink::num(p.surface_z) +
                                   ", got " + IssueSink::num(hi.z()));
}

int count_at_least(const IssueSink& sink, const std::string& key, int v, int lo) {
  if (v < lo) sink.add(key, "must be >= " + std::to_string(lo) + ", got " + std::to_string(v));
  return v;
}

// Farthest apart two points of the start and target boxes can be.
double max_box_distance(const GeneratorParams& p) {
  Vec3 d;
  for (int k = 0; k < 3; ++k)
    d[k] = std::max(std::abs(p.target_max[k] - p.start_min[k]),
                    std::abs(p.start_max[k] - p.target_min[k]));
  return d.norm();
}

Vec3 uniform_in(Rng& rng, const Vec3& lo, const Vec3& hi) {
  const double x = rng.uniform(lo.x(), hi.x());
  const double y = rng.uniform(lo.y(), hi.y());
  const double z = rng.uniform(lo.z(), hi.z());
  return Vec3(x, y, z);
}

std::string ms(double v) { return IssueSink::num(v); }

}  // namespace

std::string to_string(ObstacleCountMode mode) {
  return mode == ObstacleCountMode::count ? "count" : "density";
}

bool parse_obstacle_count_mode(const std::string& text, ObstacleCountMode& out) {
  if (text == "count")
    out = ObstacleCountMode::count;
  else if (text == "density")
    out = ObstacleCountMode::density;
  else
    return false;
  return true;
}

Issues validate(const GeneratorParams& p) {
  Issues issues;
  IssueSink sink(issues);

  // Region and water column.
  sink.finite_all("region_min", p.region_min);
  sink.finite_all("region_max", p.region_max);
  for (int k = 0; k < 2; ++k) {
    const std::string ks = detail::bracket(static_cast<std::size_t>(k));
    if (std::isfinite(p.region_min[k]) && std::isfinite(p.region_max[k]) &&
        !(p.region_min[k] < p.region_max[k]))
      sink.add("region_max" + ks, "must be > region_min" + ks + " = " + ms(p.region_min[k]) +
                                      ", got " + ms(p.region_max[k]));
  }
  sink.finite("floor_z", p.floor_z);
  sink.finite("surface_z", p.surface_z);
  if (std::isfinite(p.floor_z) && std::isfinite(p.surface_z) && !(p.floor_z < p.surface_z))
    sink.add("floor_z", "must be < surface_z = " + ms(p.surface_z) + ", got " + ms(p.floor_z));

  // Obstacle count and shapes.
  if (p.count_mode == ObstacleCountMode::count) {
    count_at_least(sink, "min_obstacles", p.min_obstacles, 0);
    if (p.max_obstacles < p.min_obstacles)
      sink.add("max_obstacles", "must be >= min_obstacles = " + std::to_string(p.min_obstacles) +
                                    ", got " + std::to_string(p.max_obstacles));
  } else {
    sink.non_negative("min_density", p.min_density);
    sink.non_negative("max_density", p.max_density);
    ordered(sink, "min_density", p.min_density, "max_density", p.max_density);
  }
  sink.in_range("sphere_fraction", p.sphere_fraction, 0.0, 1.0);
  sink.positive("sphere_radius_min", p.sphere_radius_min);
  sink.positive("sphere_radius_max", p.sphere_radius_max);
  ordered(sink, "sphere_radius_min", p.sphere_radius_min, "sphere_radius_max", p.sphere_radius_max);
  sink.in_range("sphere_center_z_min", p.sphere_center_z_min, p.floor_z, p.surface_z);
  sink.in_range("sphere_center_z_max", p.sphere_center_z_max, p.floor_z, p.surface_z);
  ordered(sink, "sphere_center_z_min", p.sphere_center_z_min, "sphere_center_z_max",
          p.sphere_center_z_max);
  sink.positive("column_radius_min", p.column_radius_min);
  sink.positive("column_radius_max", p.column_radius_max);
  ordered(sink, "column_radius_min", p.column_radius_min, "column_radius_max", p.column_radius_max);
  sink.positive("column_height_min", p.column_height_min);
  sink.positive("column_height_max", p.column_height_max);
  ordered(sink, "column_height_min", p.column_height_min, "column_height_max", p.column_height_max);

  // Start and target boxes and their separation.
  const std::size_t before_boxes = issues.size();
  check_box(p, sink, "start", p.start_min, p.start_max);
  check_box(p, sink, "target", p.target_min, p.target_max);
  sink.non_negative("min_start_target_distance", p.min_start_target_distance);
  if (issues.size() == before_boxes && std::isfinite(p.min_start_target_distance) &&
      p.min_start_target_distance > max_box_distance(p))
    sink.add("min_start_target_distance",
             "no start and target in their boxes are that far apart: the farthest pair is " +
                 ms(max_box_distance(p)) + " m, got " + ms(p.min_start_target_distance));
  sink.positive("target_tolerance", p.target_tolerance);

  // Buoys, margins, sensing, hull, retries.
  count_at_least(sink, "buoy_count", p.buoy_count, 1);
  sink.non_negative("buoy_min_separation", p.buoy_min_separation);
  sink.non_negative("clearance_margin", p.clearance_margin);
  sink.positive("sensing_range", p.sensing_range);
  sink.include("hull", validate(p.hull));
  count_at_least(sink, "max_attempts", p.max_attempts, 1);
  return issues;
}

ScenarioParams generate_scenario(const GeneratorParams& p, std::uint64_t seed) {
  if (const Issues issues = validate(p); !issues.empty())
    throw ConfigError("generator: " + format_issues(issues));
  const std::string where = "generator (seed " + std::to_string(seed) + "): ";

  ScenarioParams s;
  s.name = "generated-" + std::to_string(seed);
  s.description = "generate_scenario(seed " + std::to_string(seed) + ")";
  s.floor_z = p.floor_z;
  s.surface_z = p.surface_z;
  s.bounds.min = Vec3(p.region_min.x(), p.region_min.y(), p.floor_z);
  s.bounds.max = Vec3(p.region_max.x(), p.region_max.y(), p.surface_z);
  s.sensing_range = p.sensing_range;
  s.hull = p.hull;
  s.target.tolerance = p.target_tolerance;

  // 1. Start and target, far enough apart; the vehicle starts facing the target.
  Rng pose_rng = Rng::derived(seed, kStreamPoses);
  Vec3 start, target;
  bool placed = false;
  for (int attempt = 0; attempt < p.max_attempts && !placed; ++attempt) {
    start = uniform_in(pose_rng, p.start_min, p.start_max);
    target = uniform_in(pose_rng, p.target_min, p.target_max);
    placed = (target - start).norm() >= p.min_start_target_distance;
  }
  if (!placed)
    throw ConfigError(where + "no start and target " + ms(p.min_start_target_distance) +
                      " m apart in " + std::to_string(p.max_attempts) +
                      " draws; lower min_start_target_distance or move the boxes apart");
  const double yaw = std::atan2(target.y() - start.y(), target.x() - start.x());
  s.start.eta = Vec4(start.x(), start.y(), start.z(), yaw);
  s.start.nu = Vec4::Zero();
  s.target.position = target;

  // 2. Obstacles, each redrawn whole until it keeps clear of start and target.
  Rng obstacle_rng = Rng::derived(seed, kStreamObstacles);
  int lo = p.min_obstacles, hi = p.max_obstacles;
  if (p.count_mode == ObstacleCountMode::density) {
    const double area = (p.region_max - p.region_min).prod();
    lo = static_cast<int>(std::lround(p.min_density * area / 100.0));
    hi = static_cast<int>(std::lround(p.max_density * area / 100.0));
  }
  const int n_obstacles =
      lo + static_cast<int>(obstacle_rng.below(static_cast<std::uint64_t>(hi - lo) + 1));
  const double keep_clear = half_diagonal(p.hull) + p.clearance_margin;
  int n_spheres = 0, n_columns = 0;
  s.obstacles.reserve(static_cast<std::size_t>(n_obstacles));
  for (int i = 0; i < n_obstacles; ++i) {
    ObstacleShape shape;
    placed = false;
    for (int attempt = 0; attempt < p.max_attempts && !placed; ++attempt) {
      const bool sphere = obstacle_rng.uniform() < p.sphere_fraction;
      const double x = obstacle_rng.uniform(p.region_min.x(), p.region_max.x());
      const double y = obstacle_rng.uniform(p.region_min.y(), p.region_max.y());
      if (sphere) {
        const double r = obstacle_rng.uniform(p.sphere_radius_min, p.sphere_radius_max);
        const double z = obstacle_rng.uniform(p.sphere_center_z_min, p.sphere_center_z_max);
        shape = ObstacleShape::sphere(Vec3(x, y, z), r);
      } else {
        const double r = obstacle_rng.uniform(p.column_radius_min, p.column_radius_max);
        const double h = obstacle_rng.uniform(p.column_height_min, p.column_height_max);
        shape = ObstacleShape::column(Vec3(x, y, p.floor_z), r, h);
      }
      placed = shape.distance_to(start) > keep_clear && shape.distance_to(target) > keep_clear;
    }
    if (!placed)
      throw ConfigError(where + "could not place obstacle " + std::to_string(i + 1) + " of " +
                        std::to_string(n_obstacles) + " at least " + ms(keep_clear) +
                        " m from the start and the target in " + std::to_string(p.max_attempts) +
                        " draws; lower the radii or clearance_margin, or enlarge the region");
    const bool sphere = shape.kind == ShapeKind::sphere;
    const std::string name = sphere ? std::string("S").append(std::to_string(++n_spheres))
                                    : std::string("C").append(std::to_string(++n_columns));
    s.obstacles.push_back(Obstacle{name, shape});
  }

  // 3. Buoys on the surface, outside obstacles and apart from each other.
  Rng buoy_rng = Rng::derived(seed, kStreamBuoys);
  s.buoys.reserve(static_cast<std::size_t>(p.buoy_count));
  for (int j = 0; j < p.buoy_count; ++j) {
    Vec3 b;
    placed = false;
    for (int attempt = 0; attempt < p.max_attempts && !placed; ++attempt) {
      const double x = buoy_rng.uniform(p.region_min.x(), p.region_max.x());
      const double y = buoy_rng.uniform(p.region_min.y(), p.region_max.y());
      b = Vec3(x, y, p.surface_z);
      placed = true;
      for (const Obstacle& o : s.obstacles) placed = placed && !o.shape.contains(b);
      for (const Vec3& other : s.buoys)
        placed = placed && (b - other).norm() >= p.buoy_min_separation;
    }
    if (!placed)
      throw ConfigError(where + "could not place buoy " + std::to_string(j + 1) + " of " +
                        std::to_string(p.buoy_count) + " outside the obstacles and " +
                        ms(p.buoy_min_separation) + " m from the others in " +
                        std::to_string(p.max_attempts) +
                        " draws; lower buoy_count or buoy_min_separation");
    s.buoys.push_back(b);
  }

  // The rules above imply validity; a failure here is a bug in this function.
  const Issues issues = validate(s);
  AUVPLAN_CHECK(issues.empty(), "generated scenario fails validation: " << format_issues(issues));
  return s;
}

}  // namespace auvplan::world
