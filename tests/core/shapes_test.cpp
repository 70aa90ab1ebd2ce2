#include "auvplan/core/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace auvplan
