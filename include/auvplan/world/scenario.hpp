#pragma once
// A scenario: the content of a scenario file (the io module loads it). Frame:
// the paper's inertial frame, z up, water surface at surface_z (0), sea floor
// at floor_z.

#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/world/hull.hpp"
#include "auvplan/world/obstacle.hpp"

namespace auvplan::world {

/// Initial vehicle state, laid out like dynamics::VehicleState (Eq. (1)).
struct ScenarioStart {
  Vec4 eta = Vec4(0.0, 0.0, -3.0, 0.0);  // [m, m, m, rad] pose [x, y, z, psi], inertial; finite
  Vec4 nu = Vec4::Zero();  // [m/s, m/s, m/s, rad/s] body velocity [u, v, w, r]; finite
};

/// Destination X_target of Section III-A (position only; its velocity is zero).
struct ScenarioTarget {
  Vec3 position = Vec3(10.0, 9.5, -1.0);  // m, inertial; inside bounds, below the surface
  double tolerance = 0.5;                 // m, > 0; reached when within this distance
};

/// Axis-aligned region the vehicle must stay in.
struct ScenarioBounds {
  Vec3 min = Vec3(-1.0, -1.0, -4.0);  // m, inertial; min < max componentwise, z >= floor_z
  Vec3 max = Vec3(11.0, 11.0, 0.0);   // m, inertial; z <= surface_z
};

/// Everything a scenario file holds. Defaults are the paper's start, target,
/// bounds and water column with no obstacles and no buoys; paper_scenario()
/// fills those in.
struct ScenarioParams {
  std::string name;                 // short identifier, may be empty
  std::string description;          // free text
  ScenarioStart start;              // initial state
  ScenarioTarget target;            // destination
  std::vector<Vec3> buoys;          // m, inertial; buoys P_B,j of Eq. (2), z >= surface_z, >= 1
  std::vector<Obstacle> obstacles;  // columns stand on the floor: center.z == floor_z
  double floor_z = -4.0;            // m, sea floor height, < surface_z
  double surface_z = 0.0;           // m, water surface height
  ScenarioBounds bounds;            // vehicle region
  double sensing_range = 5.0;       // m, > 0; sonar range of Definition 1
  HullParams hull;                  // vehicle collision box
};

/// Collects every problem, with paths like "obstacles[3].radius",
/// "target.position", "bounds.min". Rules:
/// - all numbers finite; floor_z < surface_z; bounds.min < bounds.max per axis and
///   the bounds' z range inside [floor_z, surface_z]; sensing_range > 0;
///   target.tolerance > 0; hull valid;
/// - obstacles: radius > 0; columns height > 0 and base on the floor
///   (|center.z - floor_z| <= 1e-9; the loader takes the base z from floor_z);
///   sphere centres in [floor_z, surface_z]. A sphere or a column may pierce the
///   surface (S2 of the paper does; a column taller than the water is a pier or
///   a sea wall). Non-empty names are unique;
/// - start and target: inside the bounds, strictly between floor and surface, and
///   farther than the hull half-diagonal from every obstacle, e.g.
///   "obstacles[3]: (C2) contains the start position (0, 0, -3); move it or the start";
/// - at least one buoy, every buoy at or above the surface and not inside an obstacle.
Issues validate(const ScenarioParams& scenario);

/// The simulation scenario of Section IV: start [0, 0, -3], target [10, 9.5, -1],
/// buoys [5, 2, 0], [4, 7.5, 0], [10, 9.5, 0], spheres S1, S2 and columns C1..C5
/// (given as [x, y, rho, h], standing on floor_z = -4), sensing range 5 m, default
/// hull, bounds [-3, 13] x [-3, 13] x [-4, 0]. The bounds and floor are our
/// choice; the paper does not state them.
ScenarioParams paper_scenario();

}  // namespace auvplan::world
