#include <gtest/gtest.h>

#include <set>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/core/validate.hpp"
#include "support/tolerance.hpp"

namespace auvplan {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, test::tol::kDouble);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.25), 0.25, test::tol::kDouble);
  EXPECT_NEAR(wrap_angle(-2 * kPi - 0.25), -0.25, test::tol::kDouble);
  Rng rng(1);
  for (int i = 0; i < 10000; ++i) {
    const double a = rng.uniform(-100, 100);
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(a - w, 2 * kPi), 0.0, test::tol::kAccumulated);
  }
}

TEST(Rng, SameSeedSameStreamAndSnapshotRestores) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  a.normal();
  const auto snap = a.snapshot();
  const double x1 = a.normal(), x2 = a.normal();
  a.restore(snap);
  EXPECT_EQ(a.normal(), x1);
  EXPECT_EQ(a.normal(), x2);
  EXPECT_NE(Rng(1).next_u64(), Rng(2).next_u64());
}

TEST(Rng, MomentsOfUniformAndNormal) {
  Rng rng(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    su += rng.uniform();
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
  }
  // About 4.6 standard errors (sqrt(1 / 12 / 200000) = 6.5e-4).
  constexpr double kUniformMeanTol = 3e-3;
  EXPECT_NEAR(su / n, 0.5, kUniformMeanTol);
  // About 4.5 standard errors of the mean (2.2e-3) and 3 of the second moment (3.2e-3).
  constexpr double kNormalMomentTol = 1e-2;
  EXPECT_NEAR(sn / n, 0.0, kNormalMomentTol);
  EXPECT_NEAR(sn2 / n, 1.0, kNormalMomentTol);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const auto k = rng.below(5);
    EXPECT_LT(k, 5u);
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 5u);
}

TEST(IssueSink, PrefixesPathsAndChecksRanges) {
  Issues issues;
  IssueSink sink(issues, "vehicle");
  sink.positive("mass", -1);
  sink.sub("thrusters").in_range("[2]", 5, 0, 1);
  sink.finite("x", std::nan(""));
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].path, "vehicle.mass");
  EXPECT_EQ(issues[0].message, "must be > 0, got -1");
  EXPECT_EQ(issues[1].path, "vehicle.thrusters[2]");
  EXPECT_EQ(issues[2].path, "vehicle.x");
}

}  // namespace auvplan

#include "auvplan/core/shapes.hpp"

namespace auvplan {

TEST(ObstacleShape, DistanceToSphereAndColumn) {
  const auto s = ObstacleShape::sphere(Vec3(1, 2, -3), 1.5);
  EXPECT_DOUBLE_EQ(s.distance_to(Vec3(1, 2, 0)), 1.5);
  EXPECT_DOUBLE_EQ(s.distance_to(Vec3(1, 2, -3)), 0.0);
  const auto c = ObstacleShape::column(Vec3(0, 0, -5), 1.0, 2.0);  // z in [-5, -3]
  EXPECT_DOUBLE_EQ(c.distance_to(Vec3(3, 0, -4)), 2.0);              // beside the side
  EXPECT_DOUBLE_EQ(c.distance_to(Vec3(0.5, 0, -1)), 2.0);            // above the top cap
  EXPECT_DOUBLE_EQ(c.distance_to(Vec3(4, 0, -1)), std::hypot(3.0, 2.0));  // off the rim
  EXPECT_TRUE(c.contains(Vec3(0.2, 0.2, -4)));
  EXPECT_FALSE(c.contains(Vec3(0.2, 0.2, -2.9)));
  ShapeKind k;
  EXPECT_TRUE(parse_shape_kind("column", k));
  EXPECT_EQ(k, ShapeKind::column);
  EXPECT_FALSE(parse_shape_kind("cube", k));
}

}  // namespace auvplan
