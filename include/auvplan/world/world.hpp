#pragma once
// Collision and clearance queries between the vehicle hull and the obstacles.
// The implementation sits on FCL (src/world/), hidden behind a pimpl.

#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "auvplan/core/types.hpp"
#include "auvplan/world/hull.hpp"
#include "auvplan/world/obstacle.hpp"

namespace auvplan::world {

/// Outcome of one World query, filled in place so the per-step query does not
/// allocate. Make it with World::make_result(); it is only valid for the World
/// that made it (or one with the same number of obstacles).
///
/// Convention for `clearance[i]` (m), the same in every query:
/// - the separation distance when it is <= sensing_range;
/// - +infinity when the obstacle is farther than sensing_range, whether the
///   broad phase culled it or the narrow phase measured it (the broad phase is
///   only a speed-up and never changes a value);
/// - <= 0 on contact or penetration: minus the penetration depth (0 when the
///   surfaces just touch).
/// Never NaN for a finite pose; a non-finite pose gives NaN everywhere (and
/// collision = false), so the caller's end-of-step NaN check catches it.
struct ClearanceResult {
  std::vector<double> clearance;  // m, one per obstacle in World order, see above
  double min_clearance = std::numeric_limits<double>::infinity();  // m, min of `clearance`
  int nearest = -1;            // index of the obstacle with min_clearance, -1 when none in range
  bool collision = false;      // true when any clearance <= 0 (contact counts as collision)
  int narrow_phase_calls = 0;  // FCL pair evaluations (past the broad phase); 0 in query_point
};

/// The static obstacle field with the vehicle hull, ready for per-step queries.
/// Immutable after construction; const queries may run from several threads,
/// each with its own ClearanceResult.
///
/// Broad phase: obstacle i has a bounding sphere (centre c_i, radius r_i): the
/// sphere itself, or for a column the sphere about the midpoint of its axis with
/// r_i = hypot(rho, h / 2). The narrow phase is skipped when
/// |p - c_i| > sensing_range + r_i + half_diagonal(hull); the hull-to-obstacle
/// distance is then at least |p - c_i| - r_i - half_diagonal > sensing_range, so
/// no obstacle within range is ever culled.
class World {
 public:
  /// Builds the FCL geometry. `sensing_range` in m, > 0. Throws ConfigError
  /// naming every invalid field ("obstacles[2].radius: must be > 0, got -1").
  World(std::vector<Obstacle> obstacles, const HullParams& hull, double sensing_range);
  ~World();
  World(const World& other);
  World& operator=(const World& other);
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  std::size_t size() const noexcept;
  const std::vector<Obstacle>& obstacles() const noexcept;
  const HullParams& hull() const noexcept;
  double sensing_range() const noexcept;       // m
  double hull_half_diagonal() const noexcept;  // m, half_diagonal(hull())

  /// A result sized for this world (the only allocation of the query cycle).
  ClearanceResult make_result() const;

  /// Hull-to-obstacle clearances with the hull box centred at `position` (m,
  /// inertial) and yawed by `yaw` (rad) about z. Writes every field of `out`.
  /// Separated pairs use fcl::distance with FCL's own GJK solver (GST_INDEP,
  /// tolerance 1e-10 m; sphere-box is FCL's exact closed form). A pair FCL finds
  /// in contact gets minus its penetration depth, in closed form: the hull stays
  /// level, so box-column splits into a rectangle-disc and a z-interval problem.
  /// FCL 0.7's signed distance (libccd EPA) can abort or hang and is not used.
  /// Should FCL report contact where the closed form sees a gap, the pair gets
  /// clearance 0 and collision = true (the conservative reading).
  /// Does not allocate. Precondition (checked, aborts): out.clearance.size() == size().
  void query(const Vec3& position, double yaw, ClearanceResult& out) const noexcept;

  /// The same result for a point instead of the hull (hull ignored), from
  /// ObstacleShape::distance_to: the centre-line sonar's view. Clearance is 0,
  /// never negative, inside an obstacle; `collision` means the point is inside
  /// or on an obstacle. Same +inf convention. Does not allocate.
  void query_point(const Vec3& position, ClearanceResult& out) const noexcept;

  /// Definition 1's Omega_k: indices of the obstacles whose surface is within
  /// sensing_range of `position` (point distance, hull ignored), in increasing
  /// order, written to the front of `out`; returns how many. Does not allocate.
  /// Precondition (checked, aborts): out.size() >= size().
  std::size_t in_range(const Vec3& position, std::span<std::size_t> out) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvplan::world
