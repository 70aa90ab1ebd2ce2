#pragma once
// Seeded random scenarios for training and evaluation.

#include <cstdint>
#include <string>

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/world/hull.hpp"
#include "auvplan/world/scenario.hpp"

namespace auvplan::world {

/// How generate_scenario() picks the number of obstacles.
enum class ObstacleCountMode {
  count,    // uniform integer in [min_obstacles, max_obstacles]
  density,  // uniform integer in [round(min_density * A / 100), round(max_density * A / 100)], A in
            // m^2
};

std::string to_string(ObstacleCountMode mode);
/// Parses "count" or "density"; returns false on anything else.
bool parse_obstacle_count_mode(const std::string& text, ObstacleCountMode& out);

/// Distribution of generated scenarios. Defaults resemble the paper's field: a
/// 10 m x 10 m region, 4 m of water, 5 to 9 obstacles, start and target in
/// opposite corners, three buoys.
struct GeneratorParams {
  Vec2 region_min = Vec2(0.0, 0.0);    // m, horizontal region (x, y); min < max; becomes the bounds
  Vec2 region_max = Vec2(10.0, 10.0);  // m
  double floor_z = -4.0;               // m, < surface_z
  double surface_z = 0.0;              // m

  ObstacleCountMode count_mode = ObstacleCountMode::count;
  int min_obstacles = 5;         // count mode, >= 0
  int max_obstacles = 9;         // count mode, >= min_obstacles
  double min_density = 5.0;      // 1 / (100 m^2), density mode, >= 0
  double max_density = 9.0;      // 1 / (100 m^2), density mode, >= min_density
  double sphere_fraction = 0.3;  // probability that an obstacle is a sphere, [0, 1]

  double sphere_radius_min = 0.6;     // m, > 0
  double sphere_radius_max = 1.2;     // m, >= sphere_radius_min
  double sphere_center_z_min = -3.0;  // m, sphere centre height, in [floor_z, surface_z]
  double sphere_center_z_max = -0.5;  // m, >= sphere_center_z_min, <= surface_z
  double column_radius_min = 0.5;     // m, > 0
  double column_radius_max = 1.2;     // m, >= column_radius_min
  double column_height_min = 1.0;     // m, > 0
  double column_height_max = 3.0;     // m, >= column_height_min (may exceed the water depth)

  Vec3 start_min = Vec3(0.0, 0.0, -3.5);     // m, start box; inside region, floor_z < z < surface_z
  Vec3 start_max = Vec3(1.5, 1.5, -2.5);     // m, >= start_min
  Vec3 target_min = Vec3(8.5, 8.5, -2.0);    // m, target box; same rules
  Vec3 target_max = Vec3(10.0, 10.0, -0.5);  // m, >= target_min
  double min_start_target_distance = 8.0;    // m, >= 0, reachable with the two boxes
  double target_tolerance = 0.5;             // m, > 0

  int buoy_count = 3;                // >= 1; buoys on the surface, uniform over the region
  double buoy_min_separation = 2.0;  // m, >= 0, between any two buoys

  double clearance_margin = 0.5;  // m, >= 0; obstacle gap to start/target beyond the half-diagonal
  double sensing_range = 5.0;     // m, > 0
  HullParams hull;                // vehicle collision box
  int max_attempts = 1000;        // >= 1, draws per item before giving up
};

/// Collects every problem; paths are the field names ("start_min[2]").
Issues validate(const GeneratorParams& params);

/// Draws a scenario; the same (params, seed) always gives the same scenario, on
/// every platform (auvplan::Rng, no std:: distributions). Three independent
/// streams, Rng::derived(seed, 0 | 1 | 2), draw start/target, obstacles and
/// buoys, so changing the buoy settings leaves the obstacles as they were.
///
/// Rules, in order:
/// 1. start and target uniform in their boxes, redrawn until they are at least
///    min_start_target_distance apart; the start yaw faces the target, nu = 0;
/// 2. obstacle count by count_mode; each obstacle is a sphere with probability
///    sphere_fraction, its centre (x, y) uniform over the region, radius (and
///    height or centre z) uniform in their ranges; columns stand on floor_z. An
///    obstacle closer than half_diagonal(hull) + clearance_margin to the start
///    or the target is redrawn whole. Obstacles may overlap each other;
/// 3. buoys uniform over the region at z = surface_z, redrawn when inside an
///    obstacle or closer than buoy_min_separation to an earlier buoy.
/// Names are S1, S2, ... and C1, C2, ... in draw order; bounds are the region
/// with z in [floor_z, surface_z]. The result passes validate(ScenarioParams).
/// Throws ConfigError if the params are invalid or an item still fails after
/// max_attempts draws (the message says which and what to relax).
ScenarioParams generate_scenario(const GeneratorParams& params, std::uint64_t seed);

}  // namespace auvplan::world
