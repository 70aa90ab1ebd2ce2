#include "auvplan/world/surface_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"

namespace auvplan::world {
namespace {

double min_pairwise_distance(const Eigen::Matrix3Xd& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < pts.cols(); ++i)
    for (Eigen::Index j = i + 1; j < pts.cols(); ++j)
      best = std::min(best, (pts.col(i) - pts.col(j)).norm());
  return best;
}

TEST(SurfacePoints, DefaultCountsMatchTheFormula) {
  const SurfaceGridParams p;
  EXPECT_EQ(surface_point_count(ShapeKind::sphere, p), 10 * 24 + 2);
  EXPECT_EQ(surface_point_count(ShapeKind::column, p), 24 * (8 + 3) + 1);
  EXPECT_EQ(surface_points(ObstacleShape::sphere(Vec3(3, 7, -1.3), 1.0), p).cols(), 242);
  EXPECT_EQ(surface_points(ObstacleShape::column(Vec3(1, 3, -4), 1.0, 2.0), p).cols(), 265);
}

TEST(SurfacePoints, SpherePointsLieOnTheSphereWithPolesOnce) {
  Rng rng(4);
  for (int t = 0; t < 20; ++t) {
    const Vec3 c(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-4, 0));
    const double r = rng.uniform(0.1, 3.0);
    SurfaceGridParams p;
    p.sphere_n_lat = 3 + static_cast<int>(rng.below(10));
    p.sphere_n_lon = 3 + static_cast<int>(rng.below(20));
    const Eigen::Matrix3Xd pts = surface_points(ObstacleShape::sphere(c, r), p);
    for (Eigen::Index i = 0; i < pts.cols(); ++i)
      EXPECT_NEAR((pts.col(i) - c).norm(), r, 1e-12 * (1 + r));
    // North pole first, south pole last, no duplicated point anywhere.
    EXPECT_NEAR((pts.col(0) - (c + Vec3(0, 0, r))).norm(), 0.0, test::tol::kDouble);
    EXPECT_NEAR((pts.col(pts.cols() - 1) - (c - Vec3(0, 0, r))).norm(), 0.0, test::tol::kDouble);
    EXPECT_GT(min_pairwise_distance(pts), 1e-6 * r);
    // The grid is balanced: its centroid is the centre.
    EXPECT_NEAR((pts.rowwise().mean() - c).norm(), 0.0, 1e-12 * (1 + r));
  }
}

TEST(SurfacePoints, ColumnPointsLieOnSideOrTopCap) {
  Rng rng(5);
  for (int t = 0; t < 20; ++t) {
    const Vec3 base(rng.uniform(-5, 5), rng.uniform(-5, 5), -4.0);
    const double rho = rng.uniform(0.1, 2.0), h = rng.uniform(0.5, 3.0);
    SurfaceGridParams p;
    p.column_n_theta = 3 + static_cast<int>(rng.below(20));
    p.column_n_z = 2 + static_cast<int>(rng.below(8));
    p.column_cap_rings = static_cast<int>(rng.below(4));
    const ObstacleShape col = ObstacleShape::column(base, rho, h);
    const Eigen::Matrix3Xd pts = surface_points(col, p);
    int side = 0, cap = 0;
    for (Eigen::Index i = 0; i < pts.cols(); ++i) {
      const Vec3 q = pts.col(i);
      const double radial = std::hypot(q.x() - base.x(), q.y() - base.y());
      const bool on_side = std::abs(radial - rho) < 1e-12 && q.z() >= base.z() - 1e-12 &&
                           q.z() <= base.z() + h + 1e-12;
      const bool on_cap = std::abs(q.z() - (base.z() + h)) < 1e-12 && radial <= rho + 1e-12;
      EXPECT_TRUE(on_side || on_cap) << "point " << i << " = " << q.transpose();
      EXPECT_NEAR(col.distance_to(q), 0.0, test::tol::kDouble);
      side += on_side ? 1 : 0;
      cap += (on_cap && !on_side) ? 1 : 0;
    }
    EXPECT_EQ(side, p.column_n_theta * p.column_n_z);
    EXPECT_EQ(cap, p.column_n_theta * p.column_cap_rings + 1);
    // Rows run from the base edge to the top rim; the cap centre is last.
    EXPECT_NEAR(pts.row(2).minCoeff(), base.z(), test::tol::kDouble);
    EXPECT_NEAR(pts.row(2).maxCoeff(), base.z() + h, test::tol::kDouble);
    EXPECT_NEAR((pts.col(pts.cols() - 1) - (base + Vec3(0, 0, h))).norm(), 0.0, test::tol::kDouble);
    EXPECT_GT(min_pairwise_distance(pts), 1e-6 * rho);
  }
}

TEST(SurfacePoints, RowMajorOrderMatchesPij) {
  SurfaceGridParams p;
  p.column_n_theta = 4;
  p.column_n_z = 3;
  p.column_cap_rings = 1;
  const Eigen::Matrix3Xd pts = surface_points(ObstacleShape::column(Vec3(0, 0, -4), 2.0, 2.0), p);
  // P_ij = column (row i, around j): row i = 1 is at z = -3, j = 1 at 90 degrees.
  EXPECT_NEAR((pts.col(1 * 4 + 1) - Vec3(0, 2, -3)).norm(), 0.0, test::tol::kDouble);
  // The single cap ring is at half the radius.
  EXPECT_NEAR((pts.col(3 * 4 + 0) - Vec3(1, 0, -2)).norm(), 0.0, test::tol::kDouble);
}

TEST(SurfaceGridParams, ValidateNamesEachField) {
  EXPECT_TRUE(validate(SurfaceGridParams{}).empty());
  const Issues issues = validate(SurfaceGridParams{2, 2, 2, 1, -1});
  ASSERT_EQ(issues.size(), 5u);
  EXPECT_EQ(issues[0].path, "sphere_n_lat");
  EXPECT_EQ(issues[0].message, "must be >= 3, got 2");
  EXPECT_EQ(issues[1].path, "sphere_n_lon");
  EXPECT_EQ(issues[2].path, "column_n_theta");
  EXPECT_EQ(issues[3].path, "column_n_z");
  EXPECT_EQ(issues[4].path, "column_cap_rings");
  EXPECT_THROW(
      surface_points(ObstacleShape::sphere(Vec3::Zero(), 1.0), SurfaceGridParams{2, 2, 2, 1, -1}),
      ConfigError);
  try {
    surface_points(ObstacleShape::column(Vec3::Zero(), -1.0, 1.0), SurfaceGridParams{});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("shape.radius: must be > 0, got -1"));
  }
}

}  // namespace
}  // namespace auvplan::world
