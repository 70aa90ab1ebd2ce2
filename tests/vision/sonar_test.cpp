#include "auvplan/vision/sonar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/core/rng.hpp"
#include "support/issues.hpp"
#include "support/tolerance.hpp"

namespace auvplan::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using test::has_issue;

// First hit of the ray apex + t d (|d| = 1) with a solid; +inf when it misses.
double ray_hit(const ObstacleShape& s, const Vec3& o, const Vec3& d) {
  if (s.contains(o)) return 0.0;
  if (s.kind == ShapeKind::sphere) {
    const Vec3 w = s.center - o;
    const double along = w.dot(d), disc = along * along - (w.squaredNorm() - s.radius * s.radius);
    if (disc < 0.0 || along < 0.0) return kInf;
    return along - std::sqrt(disc);
  }
  double best = kInf;
  const double z0 = s.center.z(), z1 = z0 + s.height;
  // Lateral surface.
  const double ox = o.x() - s.center.x(), oy = o.y() - s.center.y();
  const double a = d.x() * d.x() + d.y() * d.y(), b = ox * d.x() + oy * d.y(),
               c = ox * ox + oy * oy - s.radius * s.radius;
  if (a > 0.0 && b * b - a * c >= 0.0) {
    const double t = (-b - std::sqrt(b * b - a * c)) / a;
    const double z = o.z() + t * d.z();
    if (t >= 0.0 && z >= z0 && z <= z1) best = std::min(best, t);
  }
  // Caps.
  for (const double zc : {z0, z1}) {
    if (d.z() == 0.0) continue;
    const double t = (zc - o.z()) / d.z();
    const Vec3 q = o + t * d;
    if (t >= 0.0 && std::hypot(q.x() - s.center.x(), q.y() - s.center.y()) <= s.radius)
      best = std::min(best, t);
  }
  return best;
}

// Brute force: the smallest first hit over directions in the cone, from a grid
// (interior rings and a fine ring on the boundary), refined by a random search,
// the polar angle clamped to the cone.
double brute_cone_range(const ObstacleShape& s, const Vec3& apex, double psi, double beta) {
  const Vec3 u(std::cos(psi), std::sin(psi), 0.0), v(-std::sin(psi), std::cos(psi), 0.0),
      w(0, 0, 1);
  const auto hit = [&](double polar, double az) {
    const Vec3 d = std::cos(polar) * u + std::sin(polar) * (std::cos(az) * v + std::sin(az) * w);
    return ray_hit(s, apex, d);
  };
  double best = hit(0.0, 0.0), best_polar = 0.0, best_az = 0.0;
  const auto consider = [&](double polar, double az) {
    const double t = hit(polar, az);
    if (t < best) {
      best = t;
      best_polar = polar;
      best_az = az;
    }
  };
  for (int ring = 1; ring <= 40; ++ring) {
    const int n_az = ring == 40 ? 7200 : 360;
    for (int k = 0; k < n_az; ++k) consider(beta * ring / 40.0, 2.0 * kPi * k / n_az);
  }
  if (std::isinf(best)) return best;
  // Random search in a shrinking box around the best direction. The first hit is
  // quasi-convex in the direction (its sublevel sets are the cones over the
  // convex sets solid-within-t) but has kinks at the rims, where a pattern
  // search would stall; random trial directions keep finding the descent cone.
  Rng rng(77);
  double half_polar = beta / 40.0, half_az = 2.0 * kPi / 360.0;
  for (int round = 0; round < 40; ++round) {
    const double p0 = best_polar, a0 = best_az;
    for (int k = 0; k < 200; ++k)
      consider(std::clamp(p0 + rng.uniform(-half_polar, half_polar), 0.0, beta),
               a0 + rng.uniform(-half_az, half_az));
    half_polar *= 0.7;
    half_az *= 0.7;
  }
  return best;
}

TEST(SonarParams, Validate) {
  EXPECT_TRUE(validate(SonarParams{}).empty());
  SonarParams p;
  p.half_angle = 0.0;
  p.max_range = -1.0;
  p.mount_x = kInf;
  const Issues issues = validate(p);
  EXPECT_EQ(issues.size(), 3u);
  EXPECT_TRUE(has_issue(issues, "half_angle"));
  EXPECT_TRUE(has_issue(issues, "max_range"));
  EXPECT_TRUE(has_issue(issues, "mount_x"));
  p = SonarParams{};
  p.half_angle = 0.5 * kPi;
  EXPECT_TRUE(has_issue(validate(p), "half_angle"));
  EXPECT_THROW(Sonar{p}, ConfigError);
}

TEST(Sonar, SphereStraightAheadAtDMinusRho) {
  const Sonar sonar;
  for (const double psi : {0.0, 0.7, -2.5}) {
    const Vec4 eta(1.0, -2.0, -3.0, psi);
    const std::vector<ObstacleShape> world{ObstacleShape::sphere(
        Vec3(1.0 + 6.0 * std::cos(psi), -2.0 + 6.0 * std::sin(psi), -3.0), 1.5)};
    const SonarReading r = sonar.measure(eta, world);
    ASSERT_TRUE(r.hit);
    EXPECT_EQ(r.obstacle, 0);
    EXPECT_NEAR(r.range, 4.5, test::tol::kDouble);
  }
}

TEST(Sonar, NothingOutsideTheConeBehindOrBeyondRange) {
  const Sonar sonar;  // beta = 15 deg, R = 10 m
  const Vec4 eta(0, 0, -2, 0);
  // 40 deg off the axis, clear of the cone (its edge passes 2.1 m from the centre).
  const double off = deg_to_rad(40.0);
  const std::vector<ObstacleShape> side{
      ObstacleShape::sphere(Vec3(5 * std::cos(off), 5 * std::sin(off), -2), 1.0)};
  const SonarReading r = sonar.measure(eta, side);
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.range, 10.0);
  EXPECT_EQ(r.obstacle, -1);
  const std::vector<ObstacleShape> behind{ObstacleShape::sphere(Vec3(-4, 0, -2), 1.0)};
  EXPECT_FALSE(sonar.measure(eta, behind).hit);
  const std::vector<ObstacleShape> far{ObstacleShape::sphere(Vec3(11.5, 0, -2), 1.0)};
  EXPECT_FALSE(sonar.measure(eta, far).hit);
  const std::vector<ObstacleShape> edge{ObstacleShape::sphere(Vec3(10.9, 0, -2), 1.0)};
  EXPECT_NEAR(sonar.measure(eta, edge).range, 9.9, test::tol::kDouble);
}

TEST(Sonar, SphereClippedByTheConeIsSeenOnTheConeEdge) {
  // Centre 20 deg off the axis at 5 m, radius 1: the nearest point in the cone
  // is on the 15 deg ray, at 5 cos(5 deg) - sqrt(1 - 25 sin^2(5 deg)).
  const double d = 5.0, off = deg_to_rad(20.0), delta = deg_to_rad(5.0);
  const ObstacleShape s =
      ObstacleShape::sphere(Vec3(d * std::cos(off), d * std::sin(off), 0.0), 1.0);
  const double expect =
      d * std::cos(delta) - std::sqrt(1.0 - d * d * std::sin(delta) * std::sin(delta));
  EXPECT_NEAR(cone_range(s, Vec3::Zero(), 0.0, deg_to_rad(15.0)), expect, test::tol::kDouble);
  EXPECT_GT(expect, d - 1.0);
}

TEST(Sonar, ColumnCases) {
  const double beta = deg_to_rad(15.0);
  // Straight ahead, spanning the sonar's depth: d - rho.
  EXPECT_NEAR(
      cone_range(ObstacleShape::column(Vec3(6, 0, -3), 1.0, 2.0), Vec3(0, 0, -2), 0.0, beta), 5.0,
      test::tol::kDouble);
  // Apex inside: 0.
  EXPECT_EQ(
      cone_range(ObstacleShape::column(Vec3(0.2, 0, -3), 1.0, 2.0), Vec3(0, 0, -2), 0.0, beta),
      0.0);
  // Below the cone axis, its top 1 m under the sonar, straight ahead: the cone
  // ray at -15 deg meets the top disc at depth 1: forward 1 / tan(15 deg) = 3.73,
  // which is inside the disc spanning [3, 5], at range 1 / sin(15 deg).
  EXPECT_NEAR(
      cone_range(ObstacleShape::column(Vec3(4, 0, -5), 1.0, 2.0), Vec3(0, 0, -2), 0.0, beta),
      1.0 / std::sin(beta), test::tol::kDoubleLoose);
  // Entirely beside the cone.
  EXPECT_EQ(cone_range(ObstacleShape::column(Vec3(2, 4, -3), 0.5, 2.0), Vec3(0, 0, -2), 0.0, beta),
            kInf);
  // Behind.
  EXPECT_EQ(cone_range(ObstacleShape::column(Vec3(-3, 0, -3), 1.0, 2.0), Vec3(0, 0, -2), 0.0, beta),
            kInf);
}

TEST(Sonar, ExactRangeMatchesBruteForceRayCasting) {
  // Random spheres and columns around cones of random width, many clipped by
  // the cone boundary.
  Rng rng(31);
  int hits = 0, active_spheres = 0, active_columns = 0, grazes = 0;
  for (int i = 0; i < 120; ++i) {
    const double psi = rng.uniform(-kPi, kPi), beta = deg_to_rad(rng.uniform(5.0, 40.0));
    const Vec3 apex(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-3, -1));
    const double along = rng.uniform(1.0, 8.0), side = rng.uniform(-3.0, 3.0);
    const Vec3 c = apex + along * Vec3(std::cos(psi), std::sin(psi), 0) +
                   side * Vec3(-std::sin(psi), std::cos(psi), 0);
    const bool sphere = i % 2 == 0;
    const ObstacleShape s =
        sphere ? ObstacleShape::sphere(c + Vec3(0, 0, rng.uniform(-2, 2)), rng.uniform(0.3, 1.5))
               : ObstacleShape::column(Vec3(c.x(), c.y(), apex.z() - rng.uniform(-1.0, 3.0)),
                                       rng.uniform(0.3, 1.5), rng.uniform(0.5, 3.0));
    const double exact = cone_range(s, apex, psi, beta);
    const double brute = brute_cone_range(s, apex, psi, beta);
    if (std::isinf(brute)) {
      // Every ray missed; the exact answer may still be a graze between rays.
      grazes += std::isinf(exact) ? 0 : 1;
      continue;
    }
    ++hits;
    ASSERT_FALSE(std::isinf(exact)) << i;
    const double unconstrained = s.distance_to(apex);
    EXPECT_GE(exact, unconstrained - 1e-12) << i;  // no point of the solid is nearer
    EXPECT_LE(exact, brute + 1e-9) << i;           // never above a feasible sample
    if (exact > unconstrained + 1e-9) {
      // The cone is active: the minimum is on its boundary ring, which the
      // search samples finely, so the two agree closely.
      (sphere ? active_spheres : active_columns) += 1;
      EXPECT_LT(brute - exact, 1e-8 * (1.0 + exact)) << i;
    } else {
      // The nearest point of the solid is in the cone; ray sampling converges
      // slowly when it lies on a column's rim.
      EXPECT_LT(brute - exact, 1e-3 * (1.0 + exact)) << i;
    }
  }
  EXPECT_GT(hits, 60);
  EXPECT_GE(active_spheres, 8);
  EXPECT_GE(active_columns, 8);
  EXPECT_LE(grazes, 2);
}

TEST(Sonar, NearestOfSeveralAndMountOffset) {
  SonarParams p;
  p.mount_x = 0.2;
  const Sonar sonar(p);
  const Vec4 eta(0, 0, -2, 0);
  const std::vector<ObstacleShape> world{ObstacleShape::sphere(Vec3(8, 0, -2), 1.0),
                                         ObstacleShape::column(Vec3(5, 0.5, -4), 0.5, 3.0),
                                         ObstacleShape::sphere(Vec3(6, 0, -2), 0.5)};
  const SonarReading r = sonar.measure(eta, world);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.obstacle, 1);
  EXPECT_NEAR(r.range, std::hypot(4.8, 0.5) - 0.5, test::tol::kDouble);
}

}  // namespace
}  // namespace auvplan::vision
