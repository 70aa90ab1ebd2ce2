#include "auvplan/world/obstacle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"

namespace auvplan::world {
namespace {

TEST(ClassifyObstacle, KappaIntervalIsClosed) {
  // delta = 0.25 and these lengths are exact in binary, so the bounds are exact.
  EXPECT_EQ(classify_obstacle(1.0, 1.0, 0.25), ShapeKind::sphere);
  EXPECT_EQ(classify_obstacle(1.25, 1.0, 0.25), ShapeKind::sphere);  // kappa = 1 + delta
  EXPECT_EQ(classify_obstacle(0.75, 1.0, 0.25), ShapeKind::sphere);  // kappa = 1 - delta
  EXPECT_EQ(classify_obstacle(std::nextafter(1.25, 2.0), 1.0, 0.25), ShapeKind::column);
  EXPECT_EQ(classify_obstacle(std::nextafter(0.75, 0.0), 1.0, 0.25), ShapeKind::column);
  // Only the ratio matters.
  EXPECT_EQ(classify_obstacle(5.0, 4.0, 0.25), ShapeKind::sphere);
  EXPECT_EQ(classify_obstacle(5.0, 3.9, 0.25), ShapeKind::column);
  // delta = 0: only a perfect ratio of 1 is round.
  EXPECT_EQ(classify_obstacle(2.0, 2.0, 0.0), ShapeKind::sphere);
  EXPECT_EQ(classify_obstacle(2.0, std::nextafter(2.0, 3.0), 0.0), ShapeKind::column);
}

TEST(ClassifyObstacle, RejectsBadArgumentsNamingThem) {
  EXPECT_THROW(classify_obstacle(0.0, 1.0, 0.1), ConfigError);
  EXPECT_THROW(classify_obstacle(1.0, -1.0, 0.1), ConfigError);
  EXPECT_THROW(classify_obstacle(1.0, 1.0, 1.0), ConfigError);
  EXPECT_THROW(classify_obstacle(1.0, 1.0, -0.1), ConfigError);
  try {
    classify_obstacle(std::nan(""), 1.0, 1.5);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("classify_obstacle.length: must be > 0, got nan"));
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("classify_obstacle.delta_sharp: must be in [0, 1), got 1.5"));
  }
}

TEST(ObstacleFromMeasurement, GoldenSphereAndColumn) {
  // A near-cube 1 x 1.1 x 0.95 (kappa = 1.1 / 0.95 = 1.158 <= 1.2): covering
  // sphere of radius half the space diagonal.
  const ObstacleShape s = obstacle_from_measurement({Vec3(2, 3, -2), 1.0, 1.1, 0.95}, 0.2, -4.0);
  EXPECT_EQ(s.kind, ShapeKind::sphere);
  EXPECT_EQ(s.center, Vec3(2, 3, -2));
  EXPECT_NEAR(s.radius, 0.5 * std::sqrt(1.0 + 1.21 + 0.9025), test::tol::kRoundoff);
  // A pillar 0.6 x 0.8 footprint, 2 m tall, centre at z = -2.5: radius 0.5,
  // from the floor -4 up to its top at -1.5.
  const ObstacleShape c = obstacle_from_measurement({Vec3(1, 1, -2.5), 0.6, 0.8, 2.0}, 0.2, -4.0);
  EXPECT_EQ(c.kind, ShapeKind::column);
  EXPECT_EQ(c.center, Vec3(1, 1, -4));
  EXPECT_NEAR(c.radius, 0.5, test::tol::kRoundoff);
  EXPECT_NEAR(c.height, 2.5, test::tol::kRoundoff);
}

TEST(ObstacleFromMeasurement, CoveringShapeContainsTheBoxAtAnyHeading) {
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    const BoxMeasurement box{Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3.5, -0.5)),
                             rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(0.2, 3)};
    const double floor_z = -4.0;
    const ObstacleShape s = obstacle_from_measurement(box, 0.3, floor_z);
    // Corners of the box at a random heading, clipped to the water above the floor.
    const double yaw = rng.uniform(-3.2, 3.2);
    const double c = std::cos(yaw), sn = std::sin(yaw);
    bool touches_surface = false;
    for (int corner = 0; corner < 8; ++corner) {
      const double a = (corner & 1 ? 0.5 : -0.5) * box.extent_a;
      const double b = (corner & 2 ? 0.5 : -0.5) * box.extent_b;
      const double z = (corner & 4 ? 0.5 : -0.5) * box.extent_z;
      Vec3 p = box.center + Vec3(c * a - sn * b, sn * a + c * b, z);
      p.z() = std::max(p.z(), floor_z);
      // Covering: every corner inside or on the solid (rounding allowed).
      EXPECT_LE(s.distance_to(p), test::tol::kDouble) << "box " << i << " corner " << corner;
      touches_surface =
          touches_surface || s.distance_to(p + 1e-9 * (p - s.center).normalized()) > 0;
    }
    // Tight: the top corners lie on the covering surface, not deep inside it.
    EXPECT_TRUE(touches_surface) << "box " << i;
  }
}

TEST(ObstacleFromMeasurement, RejectsBadMeasurements) {
  EXPECT_THROW(obstacle_from_measurement({Vec3(0, 0, -2), 0.0, 1.0, 1.0}, 0.2, -4.0), ConfigError);
  EXPECT_THROW(obstacle_from_measurement({Vec3(0, 0, -2), 1.0, 1.0, 1.0}, 1.2, -4.0), ConfigError);
  // A box entirely below the floor cannot be covered by a column on the floor.
  try {
    obstacle_from_measurement({Vec3(0, 0, -5), 0.3, 0.3, 1.0}, 0.2, -4.0);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(
        e.what(),
        ::testing::HasSubstr("measurement.center[2]: box top -4.5 must be above the floor z = -4"));
  }
}

TEST(ValidateObstacle, ReportsEachFieldRelative) {
  EXPECT_TRUE(validate(Obstacle{"S", ObstacleShape::sphere(Vec3(0, 0, -1), 1.0)}).empty());
  // A sphere's height is unused, so zero is fine.
  const Issues bad_sphere =
      validate(Obstacle{"S", ObstacleShape::sphere(Vec3(0, std::nan(""), -1), 0.0)});
  ASSERT_EQ(bad_sphere.size(), 2u);
  EXPECT_EQ(bad_sphere[0].path, "center[1]");
  EXPECT_EQ(bad_sphere[1].path, "radius");
  const Issues bad_column =
      validate(Obstacle{"C", ObstacleShape::column(Vec3(0, 0, -4), 1.0, -2.0)});
  ASSERT_EQ(bad_column.size(), 1u);
  EXPECT_EQ(bad_column[0].path, "height");
  EXPECT_EQ(bad_column[0].message, "must be > 0, got -2");
}

}  // namespace
}  // namespace auvplan::world
