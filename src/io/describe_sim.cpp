// YAML descriptions of the simulator's parameter structs: vehicle, hull,
// scenario, scenario generator, surface grid and reward.

#include <cmath>

#include "auvplan/core/angles.hpp"
#include "io/describe.hpp"

namespace auvplan::io::detail {

void describe(Visitor& v, dynamics::VehicleParams& p) {
  v.num("m_u", p.m_u);
  v.num("m_v", p.m_v);
  v.num("m_w", p.m_w);
  v.num("i_r", p.i_r);
  v.num("k_u", p.k_u);
  v.num("k_v", p.k_v);
  v.num("k_w", p.k_w);
  v.num("k_r", p.k_r);
  v.num("k_uu", p.k_uu);
  v.num("k_vv", p.k_vv);
  v.num("k_ww", p.k_ww);
  v.num("k_rr", p.k_rr);
  v.num("net_buoyancy", p.net_buoyancy);
  v.num("dt", p.dt);
  v.enumeration("integrator", p.integrator,
                {dynamics::Integrator::euler, dynamics::Integrator::rk4}, dynamics::to_string);
}

void describe(Visitor& v, world::HullParams& p) { v.vec("size", p.size); }

void describe(Visitor& v, world::SurfaceGridParams& p) {
  v.integer("sphere_n_lat", p.sphere_n_lat);
  v.integer("sphere_n_lon", p.sphere_n_lon);
  v.integer("column_n_theta", p.column_n_theta);
  v.integer("column_n_z", p.column_n_z);
  v.integer("column_cap_rings", p.column_cap_rings);
}

namespace {

void describe_obstacle(Visitor& v, world::Obstacle& o, double floor_z) {
  v.text("name", o.name);
  std::string type = to_string(o.shape.kind);
  v.choice("type", type, {"sphere", "column"}, Need::required);
  parse_shape_kind(type, o.shape.kind);
  if (o.shape.kind == ShapeKind::sphere) {
    v.vec("center", o.shape.center, Need::required);
  } else {
    // The paper's column [x, y, rho, h] has no height of its own: it stands on the floor.
    Vec2 xy = o.shape.center.head<2>();
    v.vec("position", xy, Need::required);
    o.shape.center = Vec3(xy.x(), xy.y(), floor_z);
    v.num("height", o.shape.height, Need::required);
  }
  v.num("radius", o.shape.radius, Need::required);
}

void describe_buoy(Visitor& v, Vec3& position, std::string& name) {
  v.text("name", name);
  v.vec("position", position, Need::required);
}

}  // namespace

void describe(Visitor& v, world::ScenarioParams& s, std::vector<std::string>& buoy_names) {
  v.text("name", s.name);
  v.text("description", s.description);
  v.section(
      "start",
      [&](Visitor& sv) {
        Vec3 pos = s.start.eta.head<3>();
        double yaw = s.start.eta(3);
        sv.vec("position", pos, Need::required);
        sv.num("yaw", yaw);
        sv.vec("velocity", s.start.nu);
        s.start.eta << pos, yaw;
      },
      Need::required);
  v.section(
      "target",
      [&](Visitor& tv) {
        tv.vec("position", s.target.position, Need::required);
        tv.num("tolerance", s.target.tolerance);
      },
      Need::required);
  v.num("floor_z", s.floor_z, Need::required);
  v.num("surface_z", s.surface_z);
  v.section(
      "bounds",
      [&](Visitor& bv) {
        bv.vec("min", s.bounds.min, Need::required);
        bv.vec("max", s.bounds.max, Need::required);
      },
      Need::required);
  v.num("sensing_range", s.sensing_range);
  std::size_t nb = s.buoys.size();
  buoy_names.resize(nb);
  v.items(
      "buoys", nb,
      [&](Visitor& bv, std::size_t i) {
        if (bv.reading()) {
          s.buoys.resize(i + 1, Vec3::Zero());
          buoy_names.resize(i + 1);
        }
        describe_buoy(bv, s.buoys[i], buoy_names[i]);
      },
      Need::required);
  std::size_t no = s.obstacles.size();
  v.items("obstacles", no, [&](Visitor& ov, std::size_t i) {
    if (ov.reading()) s.obstacles.resize(i + 1);
    describe_obstacle(ov, s.obstacles[i], s.floor_z);
  });
}

void describe(Visitor& v, world::GeneratorParams& g) {
  v.vec("region_min", g.region_min);
  v.vec("region_max", g.region_max);
  v.num("floor_z", g.floor_z);
  v.num("surface_z", g.surface_z);
  v.enumeration("count_mode", g.count_mode,
                {world::ObstacleCountMode::count, world::ObstacleCountMode::density},
                world::to_string);
  v.integer("min_obstacles", g.min_obstacles);
  v.integer("max_obstacles", g.max_obstacles);
  v.num("min_density", g.min_density);
  v.num("max_density", g.max_density);
  v.num("sphere_fraction", g.sphere_fraction);
  v.num("sphere_radius_min", g.sphere_radius_min);
  v.num("sphere_radius_max", g.sphere_radius_max);
  v.num("sphere_center_z_min", g.sphere_center_z_min);
  v.num("sphere_center_z_max", g.sphere_center_z_max);
  v.num("column_radius_min", g.column_radius_min);
  v.num("column_radius_max", g.column_radius_max);
  v.num("column_height_min", g.column_height_min);
  v.num("column_height_max", g.column_height_max);
  v.vec("start_min", g.start_min);
  v.vec("start_max", g.start_max);
  v.vec("target_min", g.target_min);
  v.vec("target_max", g.target_max);
  v.num("min_start_target_distance", g.min_start_target_distance);
  v.num("target_tolerance", g.target_tolerance);
  v.integer("buoy_count", g.buoy_count);
  v.num("buoy_min_separation", g.buoy_min_separation);
  v.num("clearance_margin", g.clearance_margin);
  v.num("sensing_range", g.sensing_range);
  v.integer("max_attempts", g.max_attempts);
}

void describe(Visitor& v, reward::RewardParams& p) {
  using namespace reward;
  v.num("k1", p.k1);
  v.num("k2", p.k2);
  v.num("k3", p.k3);
  v.num("snr_threshold_db", p.snr_threshold_db);
  v.enumeration("tracking", p.tracking, {TrackingMode::state, TrackingMode::position},
                reward::to_string);
  v.enumeration("avoidance", p.avoidance,
                {AvoidanceMode::parallax_hv, AvoidanceMode::parallax_h, AvoidanceMode::sonar,
                 AvoidanceMode::off},
                reward::to_string);
  v.enumeration("comm", p.comm, {CommMode::predictor, CommMode::disk, CommMode::off},
                reward::to_string);
  v.enumeration("angle_unit", p.angle_unit, {AngleUnit::radians, AngleUnit::degrees},
                reward::to_string);
  v.enumeration("snr_reference", p.snr_reference, {SnrReference::absolute, SnrReference::threshold},
                reward::to_string);
  v.num("disk_range", p.disk_range);
  v.num("sonar_scale", p.sonar_scale);
  v.num("collision_penalty", p.collision_penalty);
  v.num("bounds_penalty", p.bounds_penalty);
  v.num("goal_bonus", p.goal_bonus);
}

}  // namespace auvplan::io::detail

namespace auvplan::io::detail {

void describe(Visitor& v, thrusters::ThrusterLayout& p) {
  v.vec("alpha", p.alpha);
  v.vec("f_min", p.f_min);
  v.vec("f_max", p.f_max);
  v.vec("weights", p.weights);
  v.num("effort_penalty", p.effort_penalty);
  v.enumeration("solver", p.solver,
                {thrusters::AllocationSolver::active_set, thrusters::AllocationSolver::nlopt},
                thrusters::to_string);
}

void describe(Visitor& v, channel::ChannelParams& p) {
  using namespace channel;
  v.section("acoustic", [&](Visitor& a) {
    a.num("source_level_db", p.acoustic.source_level_db);
    a.num("spreading_exponent", p.acoustic.spreading_exponent);
    a.num("frequency_khz", p.acoustic.frequency_khz);
    a.enumeration("noise_mode", p.acoustic.noise_mode, {NoiseMode::constant, NoiseMode::ambient},
                  channel::to_string);
    a.num("noise_db", p.acoustic.noise_db);
    a.num("shipping_activity", p.acoustic.shipping_activity);
    a.num("wind_speed", p.acoustic.wind_speed);
    a.num("noise_bandwidth_hz", p.acoustic.noise_bandwidth_hz);
    a.num("min_range", p.acoustic.min_range);
  });
  v.section("shadowing", [&](Visitor& s) {
    s.num("sigma_db", p.shadowing.sigma_db);
    s.num("correlation_length", p.shadowing.correlation_length);
    s.integer("num_features", p.shadowing.num_features);
  });
  v.num("multipath_sigma_db", p.multipath_sigma_db);
}

}  // namespace auvplan::io::detail
