#include "auvplan/core/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/core/rng.hpp"

namespace auvplan {

TEST(ObstacleShape, DistanceToSphereAndColumn) {
  const auto s = ObstacleShape::sphere(Vec3(1, 2, -3), 1.5);
  EXPECT_DOUBLE_EQ(s.distance_to(Vec3(1, 2, 0)), 1.5);
  EXPECT_DOUBLE_EQ(s.distance_to(Vec3(1, 2, -3)), 0.0);
  const auto c = ObstacleShape::column(Vec3(0, 0, -5), 1.0, 2.0);         // z in [-5, -3]
  EXPECT_DOUBLE_EQ(c.distance_to(Vec3(3, 0, -4)), 2.0);                   // beside the side
  EXPECT_DOUBLE_EQ(c.distance_to(Vec3(0.5, 0, -1)), 2.0);                 // above the top cap
  EXPECT_DOUBLE_EQ(c.distance_to(Vec3(4, 0, -1)), std::hypot(3.0, 2.0));  // off the rim
  EXPECT_TRUE(c.contains(Vec3(0.2, 0.2, -4)));
  EXPECT_FALSE(c.contains(Vec3(0.2, 0.2, -2.9)));
  ShapeKind k;
  EXPECT_TRUE(parse_shape_kind("column", k));
  EXPECT_EQ(k, ShapeKind::column);
  EXPECT_FALSE(parse_shape_kind("cube", k));
}

// Touching is not overlapping: each pair is built to touch, then grown by a millimetre.
TEST(ObstacleShape, OverlapsFromTouchingOn) {
  const auto sphere = [](double x, double y, double z, double r) {
    return ObstacleShape::sphere(Vec3(x, y, z), r);
  };
  const auto column = ObstacleShape::column(Vec3(0, 0, -4), 1.0, 2.0);  // z in [-4, -2]
  for (const double grow : {0.0, 1e-3}) {
    const bool apart = grow == 0.0;
    EXPECT_EQ(overlaps(sphere(0, 0, 0, 1), sphere(2, 0, 0, 1 + grow)), !apart);
    EXPECT_EQ(overlaps(sphere(0, 0, -1, 1 + grow), column), !apart);               // on the lid
    EXPECT_EQ(overlaps(column, sphere(3, 0, -3, 2 + grow)), !apart);               // at the wall
    EXPECT_EQ(overlaps(sphere(2, 0, -1, std::sqrt(2.0) + grow), column), !apart);  // the rim
    EXPECT_EQ(overlaps(column, ObstacleShape::column(Vec3(2.5, 0, -4), 1.5 + grow, 1)), !apart);
    // Stacked: the second stands on the first's lid.
    EXPECT_EQ(overlaps(column, ObstacleShape::column(Vec3(0.5, 0, -2 - grow), 1, 1)), !apart);
  }
}

// Against sampling: a sampled point inside both solids proves that they overlap.
TEST(ObstacleShape, OverlapsAgreesWithSampledPoints) {
  Rng rng(7);
  const auto random_shape = [&] {
    const Vec3 c(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 0.0));
    return rng.uniform(0.0, 1.0) < 0.5
               ? ObstacleShape::sphere(c, rng.uniform(0.3, 1.2))
               : ObstacleShape::column(c, rng.uniform(0.3, 1.2), rng.uniform(0.3, 2.0));
  };
  int overlapping = 0, apart = 0;
  for (int pair = 0; pair < 300; ++pair) {
    const ObstacleShape a = random_shape(), b = random_shape();
    bool common = false;
    for (int k = 0; k < 4000 && !common; ++k) {
      const Vec3 p(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 2.5));
      common = a.contains(p) && b.contains(p);
    }
    ASSERT_EQ(overlaps(a, b), overlaps(b, a));
    if (common) {
      EXPECT_TRUE(overlaps(a, b)) << pair;
    }
    (overlaps(a, b) ? overlapping : apart) += 1;
  }
  // Both outcomes occur, so neither branch is untested.
  EXPECT_GT(overlapping, 50);
  EXPECT_GT(apart, 50);
}

}  // namespace auvplan
