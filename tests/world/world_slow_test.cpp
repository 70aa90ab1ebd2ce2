// Stress test of World::query: many poses close to the surfaces of generated
// obstacle fields, checked against closed forms. Guards against FCL/libccd
// assertions, hangs and NaNs in corner cases (label slow).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/world/scenario_generator.hpp"
#include "auvplan/world/surface_grid.hpp"
#include "auvplan/world/world.hpp"
#include "support/tolerance.hpp"

namespace auvplan::world {
namespace {

// Closed-form hull-obstacle distance (>= 0) for a level box: clamp for a
// sphere; for a vertical column the pair is a product of a 2-D rectangle-disc
// problem and a 1-D interval problem, so the distances add in quadrature.
double reference_distance(const Vec3& p, double yaw, const Vec3& size, const ObstacleShape& s) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 h = 0.5 * size;
  const Vec3 q = R.transpose() * (s.center - p);
  if (s.kind == ShapeKind::sphere)
    return std::max(0.0, (q - q.cwiseMax(-h).cwiseMin(h)).norm() - s.radius);
  const Vec2 qxy = q.head<2>();
  const double d_xy =
      std::max(0.0, (qxy - qxy.cwiseMax(-h.head<2>()).cwiseMin(h.head<2>())).norm() - s.radius);
  const double d_z =
      std::max({0.0, s.center.z() - (p.z() + h.z()), (p.z() - h.z()) - (s.center.z() + s.height)});
  return std::hypot(d_xy, d_z);
}

TEST(WorldStress, NearSurfacePosesMatchClosedFormsWithoutFailures) {
  GeneratorParams gp;
  SurfaceGridParams grid;
  grid.sphere_n_lat = 7;
  grid.sphere_n_lon = 8;
  grid.column_n_theta = 8;
  grid.column_n_z = 4;
  grid.column_cap_rings = 1;
  Rng rng(99);
  long checked = 0, contacts = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const ScenarioParams sc = generate_scenario(gp, seed);
    const World w(sc.obstacles, sc.hull, sc.sensing_range);
    ClearanceResult r = w.make_result();
    for (const Obstacle& o : sc.obstacles) {
      const Eigen::Matrix3Xd pts = surface_points(o.shape, grid);
      for (Eigen::Index j = 0; j < pts.cols(); ++j) {
        for (int rep = 0; rep < 40; ++rep) {
          // Within a few hull sizes of the surface, at every scale of offset.
          const double scale = std::pow(10.0, rng.uniform(-7.0, 0.0));
          const Vec3 p = pts.col(j) + scale * Vec3(rng.normal(), rng.normal(), rng.normal());
          const double yaw = rng.uniform(-kPi, kPi);
          w.query(p, yaw, r);
          ASSERT_FALSE(std::isnan(r.min_clearance));
          ASSERT_EQ(r.collision, r.min_clearance <= 0.0);
          contacts += r.collision ? 1 : 0;
          for (std::size_t k = 0; k < w.size(); ++k) {
            const double c = r.clearance[k];
            if (std::isinf(c)) continue;
            const double ref = reference_distance(p, yaw, sc.hull.size, sc.obstacles[k].shape);
            // No false contacts: FCL's verdict agrees with the closed form.
            if (c <= 0.0) {
              ASSERT_LE(ref, 1e-9) << "seed " << seed << " obstacle " << k << " pose "
                                   << p.transpose() << " yaw " << yaw;
              continue;
            }
            ASSERT_NEAR(c, ref, test::tol::kAccumulated)
                << "seed " << seed << " obstacle " << k << " pose " << p.transpose() << " yaw "
                << yaw;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 100000);
  EXPECT_GT(contacts, 10000);
}

}  // namespace
}  // namespace auvplan::world
