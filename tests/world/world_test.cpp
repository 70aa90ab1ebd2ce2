#include "auvplan/world/world.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/world/scenario.hpp"
#include "support/tolerance.hpp"

namespace auvplan::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const HullParams kHull{};  // 0.46 x 0.34 x 0.25
const double kHx = 0.23, kHy = 0.17, kHz = 0.125;

Mat3 yaw_matrix(double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix(); }

// Analytic box-sphere distance: clamp the sphere centre into the box, in the
// box frame; negative values are not the penetration depth (unused here).
double box_sphere_distance(const Vec3& p, double yaw, const Vec3& size, const Vec3& c, double r) {
  const Vec3 q = yaw_matrix(yaw).transpose() * (c - p);
  const Vec3 h = 0.5 * size;
  const Vec3 clamped = q.cwiseMax(-h).cwiseMin(h);
  return (q - clamped).norm() - r;
}

// Reference box-column distance by alternating projections (von Neumann /
// Cheney-Goldstein): for two disjoint convex sets the iterates converge to a
// pair of nearest points. Both projections are exact and closed-form.
double box_column_distance(const Vec3& p, double yaw, const Vec3& size, const ObstacleShape& col) {
  const Mat3 R = yaw_matrix(yaw);
  const Vec3 h = 0.5 * size;
  const auto project_box = [&](const Vec3& x) -> Vec3 {
    const Vec3 q = R.transpose() * (x - p);
    const Vec3 clamped = q.cwiseMax(-h).cwiseMin(h);
    return p + R * clamped;
  };
  const auto project_column = [&](const Vec3& x) -> Vec3 {
    Vec3 y = x;
    const Vec2 radial(x.x() - col.center.x(), x.y() - col.center.y());
    const double n = radial.norm();
    if (n > col.radius) {
      y.x() = col.center.x() + radial.x() * col.radius / n;
      y.y() = col.center.y() + radial.y() * col.radius / n;
    }
    y.z() = std::clamp(x.z(), col.center.z(), col.center.z() + col.height);
    return y;
  };
  Vec3 a = p, b = project_column(a);
  for (int it = 0; it < 200000; ++it) {
    const Vec3 a_next = project_box(b);
    const Vec3 b_next = project_column(a_next);
    const double change = (a_next - a).norm() + (b_next - b).norm();
    a = a_next;
    b = b_next;
    if (change < 1e-15) break;
  }
  return (a - b).norm();
}

World single(const ObstacleShape& shape, double range = 50.0) {
  return World({Obstacle{"X", shape}}, kHull, range);
}

double clearance_of(const World& w, const Vec3& p, double yaw) {
  ClearanceResult r = w.make_result();
  w.query(p, yaw, r);
  return r.clearance[0];
}

// ---- analytic cases ---------------------------------------------------------

TEST(WorldQuery, SphereBoxMatchesClampFormulaAtRandomPoses) {
  Rng rng(11);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 c(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-3, -1));
    const double r = rng.uniform(0.2, 1.5);
    const World w = single(ObstacleShape::sphere(c, r));
    const Vec3 p(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 0));
    const double yaw = rng.uniform(-kPi, kPi);
    const double expected = box_sphere_distance(p, yaw, kHull.size, c, r);
    if (expected < 1e-6) continue;  // contact cases are tested below
    EXPECT_NEAR(clearance_of(w, p, yaw), expected, test::tol::kAccumulated)
        << "pose " << p.transpose() << " yaw " << yaw;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(WorldQuery, ColumnBoxGoldenCases) {
  // Column on the floor z = -4, radius 1, height 2: spans z in [-4, -2].
  const World w = single(ObstacleShape::column(Vec3(0, 0, -4), 1.0, 2.0));
  // Beside the side, box axis-aligned: gap to the long face's centre.
  EXPECT_NEAR(clearance_of(w, Vec3(1.0 + kHx + 0.5, 0, -3), 0.0), 0.5, test::tol::kAccumulated);
  // Turned 90 degrees: now the short half-extent faces the column.
  EXPECT_NEAR(clearance_of(w, Vec3(1.0 + kHy + 0.5, 0, -3), kPi / 2), 0.5, test::tol::kAccumulated);
  // Above the top disc: vertical gap, whatever the yaw.
  for (double yaw : {0.0, 0.3, 1.2, -2.0})
    EXPECT_NEAR(clearance_of(w, Vec3(0.3, 0.2, -2.0 + kHz + 0.4), yaw), 0.4,
                test::tol::kAccumulated);
  // Beyond the top rim diagonally: bottom edge of the box to the rim, hypot(0.3, 0.4).
  EXPECT_NEAR(clearance_of(w, Vec3(1.0 + kHx + 0.3, 0, -2.0 + kHz + 0.4), 0.0), 0.5,
              test::tol::kAccumulated);
  // A vertical edge of the box pointing at the axis: corner at xy distance hypot(hx, hy).
  const double corner = std::hypot(kHx, kHy);
  const double yaw = -std::atan2(kHy, kHx);
  EXPECT_NEAR(clearance_of(w, Vec3(-(1.0 + corner + 0.5), 0, -3), yaw), 0.5,
              test::tol::kAccumulated);
}

TEST(WorldQuery, ColumnBoxMatchesAlternatingProjectionsAtRandomPoses) {
  Rng rng(12);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const ObstacleShape col =
        ObstacleShape::column(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), -4),
                              rng.uniform(0.3, 1.5), rng.uniform(0.5, 3.0));
    const World w = single(col);
    const Vec3 p(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4.5, 0));
    const double yaw = rng.uniform(-kPi, kPi);
    const double expected = box_column_distance(p, yaw, kHull.size, col);
    if (expected < 1e-4) continue;
    // FCL's box-cylinder distance is iterative (GJK), not closed form
    constexpr double kFclColumnTol = 1e-7;
    EXPECT_NEAR(clearance_of(w, p, yaw), expected, kFclColumnTol)
        << "pose " << p.transpose() << " yaw " << yaw;
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

// ---- contact ----------------------------------------------------------------

TEST(WorldQuery, ContactAtSphereFaceBoundary) {
  const World w = single(ObstacleShape::sphere(Vec3(0, 0, -2), 1.0));
  ClearanceResult r = w.make_result();
  // Box's +x... its -x face (at centre - hx) touches the sphere at (1, 0, -2).
  const Vec3 touching(1.0 + kHx, 0, -2);
  w.query(touching, 0.0, r);
  // FCL's GJK/EPA resolve touching contact to about a micrometre
  constexpr double kFclContactTol = 1e-6;
  EXPECT_NEAR(r.clearance[0], 0.0, kFclContactTol);
  EXPECT_EQ(r.collision, r.clearance[0] <= 0.0);
  // A micrometre apart: positive, no collision.
  w.query(touching + Vec3(1e-6, 0, 0), 0.0, r);
  EXPECT_FALSE(r.collision);
  EXPECT_NEAR(r.clearance[0], 1e-6, test::tol::kDouble);
  // A micrometre in: collision, clearance minus the depth.
  w.query(touching - Vec3(1e-6, 0, 0), 0.0, r);
  EXPECT_TRUE(r.collision);
  EXPECT_LE(r.clearance[0], 0.0);
  constexpr double kFclDepthTol = 1e-7;  // EPA's penetration depth for a micrometre overlap
  EXPECT_NEAR(r.clearance[0], -1e-6, kFclDepthTol);
}

TEST(WorldQuery, ContactAtColumnSideAndTop) {
  const World w = single(ObstacleShape::column(Vec3(0, 0, -4), 1.0, 2.0));
  ClearanceResult r = w.make_result();
  struct Case {
    Vec3 touching;
    Vec3 outward;
  };
  const Case cases[] = {{Vec3(1.0 + kHx, 0, -3), Vec3::UnitX()},        // side
                        {Vec3(0.2, -0.1, -2.0 + kHz), Vec3::UnitZ()}};  // box resting on top
  for (const Case& c : cases) {
    w.query(c.touching, 0.0, r);
    // FCL's GJK/EPA resolve touching contact to about a micrometre
    constexpr double kFclContactTol = 1e-6;
    EXPECT_NEAR(r.clearance[0], 0.0, kFclContactTol);
    EXPECT_EQ(r.collision, r.clearance[0] <= 0.0);
    w.query(c.touching + 1e-5 * c.outward, 0.0, r);
    EXPECT_FALSE(r.collision);
    constexpr double kFclSeparationTol = 1e-8;  // GJK's distance for a 10 um gap against a cylinder
    EXPECT_NEAR(r.clearance[0], 1e-5, kFclSeparationTol);
    w.query(c.touching - 1e-5 * c.outward, 0.0, r);
    EXPECT_TRUE(r.collision);
    EXPECT_NEAR(r.clearance[0], -1e-5, kFclContactTol);
  }
}

TEST(WorldQuery, PenetrationDepthGoldenCases) {
  // Sphere r 1 at (0, 0, -2); the box's -x face pushed 0.1 into it.
  const World big = single(ObstacleShape::sphere(Vec3(0, 0, -2), 1.0));
  EXPECT_NEAR(clearance_of(big, Vec3(1.0 + kHx - 0.1, 0, -2), 0.0), -0.1, test::tol::kDouble);
  // Small sphere r 0.1 whose centre sits inside the box, 0.2 m along the box's
  // x axis at yaw 0.5: nearest face 0.03 m away, depth 0.1 + 0.03.
  const World small = single(ObstacleShape::sphere(Vec3(0, 0, -2), 0.1));
  const double yaw = 0.5;
  const Vec3 centre = Vec3(0, 0, -2) - yaw_matrix(yaw) * Vec3(0.2, 0, 0);
  EXPECT_NEAR(clearance_of(small, centre, yaw), -0.13, test::tol::kDouble);
  // Column r 1, z in [-4, -2].
  const World col = single(ObstacleShape::column(Vec3(0, 0, -4), 1.0, 2.0));
  // Resting 0.05 into the top disc, any yaw.
  EXPECT_NEAR(clearance_of(col, Vec3(0.1, 0.0, -2.0 + kHz - 0.05), 0.4), -0.05, test::tol::kDouble);
  // Pushed 0.03 into the side at mid height.
  EXPECT_NEAR(clearance_of(col, Vec3(1.0 + kHx - 0.03, 0.0, -3.0), 0.0), -0.03, test::tol::kDouble);
  // Over the rim: 0.02 radially and 0.05 vertically; the shallower one wins.
  EXPECT_NEAR(clearance_of(col, Vec3(1.0 + kHx - 0.02, 0.0, -2.0 + kHz - 0.05), 0.0), -0.02,
              test::tol::kDouble);
}

TEST(WorldQuery, ClearanceIsOneLipschitzAcrossContact) {
  // Distance and penetration depth are both 1-Lipschitz in the box position,
  // so the signed clearance must be too, including where FCL hands over to the
  // closed-form depth. Walk straight lines through each paper obstacle.
  const ScenarioParams paper = paper_scenario();
  Rng rng(19);
  const double step = 2e-3;
  for (std::size_t k = 0; k < paper.obstacles.size(); ++k) {
    const World w({paper.obstacles[k]}, kHull, 50.0);
    ClearanceResult r = w.make_result();
    const ObstacleShape& s = paper.obstacles[k].shape;
    const Vec3 centre =
        s.kind == ShapeKind::sphere ? s.center : s.center + Vec3(0, 0, 0.5 * s.height);
    for (int line = 0; line < 4; ++line) {
      const Vec3 dir = Vec3(rng.normal(), rng.normal(), 0.5 * rng.normal()).normalized();
      const double yaw = rng.uniform(-kPi, kPi);
      const Vec3 from = centre - 3.0 * dir;
      double previous = std::nan("");
      int contact_steps = 0;
      for (int i = 0; i <= 1500; ++i) {
        w.query(from + (i * step) * dir, yaw, r);
        const double c = r.clearance[0];
        contact_steps += r.collision ? 1 : 0;
        if (i > 0) {
          EXPECT_LE(std::abs(c - previous), step * (1.0 + 1e-6) + 1e-9)
              << "obstacle " << k << " step " << i;
        }
        previous = c;
      }
      EXPECT_GT(contact_steps, 0);
    }
  }
}

// ---- broad phase and range convention -----------------------------------------

TEST(WorldQuery, CullingNeverDropsAnObstacleWithinRange) {
  // Reference: every pair measured, no culling (huge range), then the range
  // rule applied by hand. Poses cover the field and well beyond it.
  const ScenarioParams paper = paper_scenario();
  const double range = 2.5;
  const World culled(paper.obstacles, kHull, range);
  const World all(paper.obstacles, kHull, 1e6);
  ClearanceResult rc = culled.make_result(), ra = all.make_result();
  Rng rng(14);
  int in_range = 0, out_of_range = 0, skipped_calls = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p(rng.uniform(-6, 16), rng.uniform(-6, 16), rng.uniform(-6, 2));
    const double yaw = rng.uniform(-kPi, kPi);
    culled.query(p, yaw, rc);
    all.query(p, yaw, ra);
    ASSERT_EQ(ra.narrow_phase_calls, 7);
    skipped_calls += 7 - rc.narrow_phase_calls;
    for (std::size_t k = 0; k < 7; ++k) {
      const double d = ra.clearance[k];
      if (std::abs(d - range) < 1e-9) continue;
      if (d <= range) {
        ++in_range;
        EXPECT_EQ(rc.clearance[k], d);
      } else {
        ++out_of_range;
        EXPECT_EQ(rc.clearance[k], kInf);
      }
    }
  }
  EXPECT_GT(in_range, 1000);
  EXPECT_GT(out_of_range, 1000);
  EXPECT_GT(skipped_calls, 3000 * 7 / 2);  // the broad phase does real work
}

TEST(WorldQuery, FarPoseCullsEverythingAndReportsNoneInRange) {
  const World w(paper_scenario().obstacles, kHull, 5.0);
  ClearanceResult r = w.make_result();
  w.query(Vec3(40, 40, -2), 0.3, r);
  EXPECT_EQ(r.narrow_phase_calls, 0);
  EXPECT_THAT(r.clearance, ::testing::Each(kInf));
  EXPECT_EQ(r.min_clearance, kInf);
  EXPECT_EQ(r.nearest, -1);
  EXPECT_FALSE(r.collision);
}

TEST(WorldQuery, MinimumAndNearestSummariseThePerObstacleValues) {
  const World w(paper_scenario().obstacles, kHull, 5.0);
  ClearanceResult r = w.make_result();
  Rng rng(15);
  for (int i = 0; i < 500; ++i) {
    const Vec3 p(rng.uniform(-1, 11), rng.uniform(-1, 11), rng.uniform(-4, 0));
    w.query(p, rng.uniform(-kPi, kPi), r);
    const auto it = std::min_element(r.clearance.begin(), r.clearance.end());
    EXPECT_EQ(r.min_clearance, *it);
    if (*it == kInf) {
      EXPECT_EQ(r.nearest, -1);
    } else {
      EXPECT_EQ(r.nearest, it - r.clearance.begin());
    }
    EXPECT_EQ(r.collision, r.min_clearance <= 0.0);
    for (double c : r.clearance) EXPECT_FALSE(std::isnan(c));
  }
}

TEST(WorldQuery, PaperScenarioGoldenClearances) {
  // At (4.5, 4.5, -2), yaw 0.7: hand-derived for two obstacles. The box centre
  // is 0.707 m from the axis of C3 = [5, 5, 1, 1.7], inside its disc, and C3's
  // top at -4 + 1.7 = -2.3 lies below the box bottom at -2.125: gap 0.175.
  const World w(paper_scenario().obstacles, kHull, 5.0);
  ClearanceResult r = w.make_result();
  const Vec3 p(4.5, 4.5, -2);
  w.query(p, 0.7, r);
  EXPECT_NEAR(r.clearance[4], 0.175, test::tol::kAccumulated);
  // S1 = (3, 7, -1.3), r 1: clamp formula.
  EXPECT_NEAR(r.clearance[0], box_sphere_distance(p, 0.7, kHull.size, Vec3(3, 7, -1.3), 1.0),
              test::tol::kAccumulated);
  EXPECT_EQ(r.nearest, 4);
  EXPECT_FALSE(r.collision);
}

// ---- point queries and Omega_k --------------------------------------------------

TEST(WorldPointQuery, MatchesDistanceToWithRangeConvention) {
  const ScenarioParams paper = paper_scenario();
  const World w(paper.obstacles, kHull, 3.0);
  ClearanceResult r = w.make_result();
  std::vector<std::size_t> idx(w.size());
  Rng rng(16);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p(rng.uniform(-2, 12), rng.uniform(-2, 12), rng.uniform(-5, 1));
    w.query_point(p, r);
    const std::size_t n = w.in_range(p, idx);
    std::vector<std::size_t> expected_idx;
    bool inside = false;
    for (std::size_t k = 0; k < w.size(); ++k) {
      const double d = paper.obstacles[k].shape.distance_to(p);
      inside = inside || d <= 0.0;
      if (d <= 3.0) {
        EXPECT_EQ(r.clearance[k], d);
        expected_idx.push_back(k);
      } else {
        EXPECT_EQ(r.clearance[k], kInf);
      }
    }
    EXPECT_EQ(r.collision, inside);
    EXPECT_THAT(std::vector<std::size_t>(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(n)),
                ::testing::ElementsAreArray(expected_idx));
  }
}

TEST(WorldPointQuery, HullClearanceNeverExceedsPointClearance) {
  // The box contains its centre, so it is at least as close as the point.
  const World w(paper_scenario().obstacles, kHull, 5.0);
  ClearanceResult hull = w.make_result(), point = w.make_result();
  Rng rng(17);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p(rng.uniform(-1, 11), rng.uniform(-1, 11), rng.uniform(-4, 0));
    w.query(p, rng.uniform(-kPi, kPi), hull);
    w.query_point(p, point);
    for (std::size_t k = 0; k < w.size(); ++k) {
      EXPECT_LE(hull.clearance[k], point.clearance[k] + 1e-9);
      // ... and no closer than the point distance minus the half-diagonal.
      if (hull.clearance[k] > 0 && point.clearance[k] < kInf) {
        EXPECT_GE(hull.clearance[k], point.clearance[k] - w.hull_half_diagonal() - 1e-9);
      }
    }
  }
}

// ---- robustness, construction ------------------------------------------

TEST(WorldQuery, NonFinitePoseGivesNaN) {
  const World w(paper_scenario().obstacles, kHull, 5.0);
  ClearanceResult r = w.make_result();
  w.query(Vec3(std::nan(""), 0, -2), 0.0, r);
  EXPECT_TRUE(std::isnan(r.min_clearance));
  EXPECT_THAT(r.clearance, ::testing::Each(::testing::IsNan()));
  EXPECT_FALSE(r.collision);
  w.query(Vec3(4, 4, -2), kInf, r);
  EXPECT_TRUE(std::isnan(r.clearance[0]));
}

TEST(WorldQuery, CopiesAnswerLikeTheOriginal) {
  const World w(paper_scenario().obstacles, kHull, 5.0);
  World copy = w;
  World moved = World(w);
  ClearanceResult a = w.make_result(), b = copy.make_result(), c = moved.make_result();
  w.query(Vec3(4, 4, -2), 0.7, a);
  copy.query(Vec3(4, 4, -2), 0.7, b);
  moved.query(Vec3(4, 4, -2), 0.7, c);
  EXPECT_EQ(a.clearance, b.clearance);
  EXPECT_EQ(a.clearance, c.clearance);
  EXPECT_EQ(copy.size(), 7u);
  EXPECT_DOUBLE_EQ(copy.hull_half_diagonal(), half_diagonal(kHull));
}

TEST(WorldConstruction, RejectsBadInputNamingEveryPath) {
  std::vector<Obstacle> obstacles = {
      Obstacle{"A", ObstacleShape::sphere(Vec3(0, 0, -2), -1.0)},
      Obstacle{"B", ObstacleShape::column(Vec3(1, 1, -4), 1.0, 0.0)}};
  HullParams hull;
  hull.size.y() = 0.0;
  try {
    World w(obstacles, hull, -5.0);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, ::testing::HasSubstr("obstacles[0].radius: must be > 0, got -1"));
    EXPECT_THAT(what, ::testing::HasSubstr("obstacles[1].height: must be > 0, got 0"));
    EXPECT_THAT(what, ::testing::HasSubstr("hull.size[1]: must be > 0, got 0"));
    EXPECT_THAT(what, ::testing::HasSubstr("sensing_range: must be > 0, got -5"));
  }
}

TEST(WorldQueryDeathTest, WrongSizedResultAborts) {
  const World w(paper_scenario().obstacles, kHull, 5.0);
  ClearanceResult r;
  EXPECT_DEATH(w.query(Vec3(4, 4, -2), 0.0, r), "make_result");
}

}  // namespace
}  // namespace auvplan::world
