#include "auvplan/world/scenario.hpp"
#include "support/tolerance.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace auvplan::world {
namespace {

using ::testing::HasSubstr;

// Path of the only issue, or a description of what was found instead.
std::string only_path(const Issues& issues) {
  if (issues.size() != 1)
    return std::to_string(issues.size()) + " issues: " + format_issues(issues);
  return issues[0].path;
}

TEST(PaperScenario, HasTheSectionIVDataAndValidates) {
  const ScenarioParams s = paper_scenario();
  EXPECT_TRUE(validate(s).empty()) << format_issues(validate(s));
  ASSERT_EQ(s.obstacles.size(), 7u);
  EXPECT_EQ(s.buoys.size(), 3u);
  // Column tops on floor -4: -2.0, -1.3, -2.3, -2.5, -1.5.
  const double tops[] = {-2.0, -1.3, -2.3, -2.5, -1.5};
  for (int n = 0; n < 5; ++n) {
    const ObstacleShape& c = s.obstacles[2 + static_cast<std::size_t>(n)].shape;
    EXPECT_EQ(c.kind, ShapeKind::column);
    EXPECT_EQ(c.center.z(), -4.0);
    EXPECT_NEAR(c.center.z() + c.height, tops[n], test::tol::kDouble);
  }
  EXPECT_EQ(s.obstacles[1].name, "S2");
  EXPECT_EQ(s.obstacles[1].shape.center, Vec3(8, 3, -0.3));
  EXPECT_EQ(s.start.eta, Vec4(0, 0, -3, 0));
  EXPECT_EQ(s.target.position, Vec3(10, 9.5, -1));
}

TEST(ValidateScenario, StartInsideAnObstacleGivesTheDocumentedMessage) {
  ScenarioParams s = paper_scenario();
  s.obstacles[3].shape.center = Vec3(0, 0, -4);  // C2 now stands on the start
  const Issues issues = validate(s);
  ASSERT_EQ(issues.size(), 1u) << format_issues(issues);
  EXPECT_EQ(format_issues(issues),
            "obstacles[3]: (C2) contains the start position (0, 0, -3); move it or the start");
}

TEST(ValidateScenario, TargetWithinTheHullHalfDiagonalOfAnObstacle) {
  ScenarioParams s = paper_scenario();
  // S1 radius 1 at (3, 7, -1.3); a target 0.2 m from its surface (< 0.312).
  s.target.position = Vec3(3 + 1.2, 7, -1.3);
  const Issues issues = validate(s);
  ASSERT_EQ(only_path(issues), "obstacles[0]");
  EXPECT_THAT(issues[0].message, HasSubstr("(S1) is 0.2 m from the target position"));
  EXPECT_THAT(issues[0].message, HasSubstr("within the hull half-diagonal"));
  // Just beyond the half-diagonal it is fine.
  s.target.position = Vec3(3 + 1.0 + half_diagonal(s.hull) + 1e-6, 7, -1.3);
  EXPECT_TRUE(validate(s).empty()) << format_issues(validate(s));
}

TEST(ValidateScenario, EachClassOfErrorHasItsPath) {
  struct Case {
    const char* what;
    void (*edit)(ScenarioParams&);
    const char* path;
  };
  const Case cases[] = {
      {"negative radius", [](ScenarioParams& s) { s.obstacles[3].shape.radius = -0.5; },
       "obstacles[3].radius"},
      {"zero column height", [](ScenarioParams& s) { s.obstacles[4].shape.height = 0.0; },
       "obstacles[4].height"},
      {"non-finite centre",
       [](ScenarioParams& s) { s.obstacles[0].shape.center.x() = std::nan(""); },
       "obstacles[0].center[0]"},
      {"column off the floor", [](ScenarioParams& s) { s.obstacles[2].shape.center.z() = -3.5; },
       "obstacles[2].center[2]"},
      {"sphere above the water", [](ScenarioParams& s) { s.obstacles[0].shape.center.z() = 0.5; },
       "obstacles[0].center[2]"},
      {"duplicate name", [](ScenarioParams& s) { s.obstacles[5].name = "C2"; },
       "obstacles[5].name"},
      {"empty bounds", [](ScenarioParams& s) { s.bounds.min.x() = 20.0; }, "bounds.min[0]"},
      {"bounds below floor", [](ScenarioParams& s) { s.bounds.min.z() = -5.0; }, "bounds.min[2]"},
      {"bounds above surface", [](ScenarioParams& s) { s.bounds.max.z() = 1.0; }, "bounds.max[2]"},
      {"start out of bounds", [](ScenarioParams& s) { s.start.eta.x() = -5.0; }, "start.eta"},
      {"target out of bounds", [](ScenarioParams& s) { s.target.position.y() = 14.0; },
       "target.position"},
      {"start non-finite", [](ScenarioParams& s) { s.start.nu[2] = std::nan(""); }, "start.nu[2]"},
      {"target tolerance", [](ScenarioParams& s) { s.target.tolerance = 0.0; }, "target.tolerance"},
      {"sensing range", [](ScenarioParams& s) { s.sensing_range = -1.0; }, "sensing_range"},
      {"hull", [](ScenarioParams& s) { s.hull.size.z() = 0.0; }, "hull.size[2]"},
      {"buoy under water", [](ScenarioParams& s) { s.buoys[1].z() = -0.5; }, "buoys[1]"},
      {"buoy non-finite", [](ScenarioParams& s) { s.buoys[2].y() = std::nan(""); }, "buoys[2][1]"},
      {"buoy inside S2", [](ScenarioParams& s) { s.buoys[0] = Vec3(8, 3, 0); }, "buoys[0]"},
      {"no buoys", [](ScenarioParams& s) { s.buoys.clear(); }, "buoys"},
      {"floor above surface", [](ScenarioParams& s) { s.surface_z = -5.0; }, "floor_z"},
  };
  for (const Case& c : cases) {
    ScenarioParams s = paper_scenario();
    c.edit(s);
    const Issues issues = validate(s);
    ASSERT_FALSE(issues.empty()) << c.what;
    EXPECT_EQ(issues[0].path, c.path) << c.what << ": " << format_issues(issues);
  }
}

TEST(ValidateScenario, StartAtTheSurfaceOrFloorIsRejected) {
  ScenarioParams s = paper_scenario();
  s.start.eta.z() = 0.0;
  Issues issues = validate(s);
  ASSERT_EQ(only_path(issues), "start.eta[2]");
  EXPECT_EQ(issues[0].message, "must be below the surface z = 0 and above the floor z = -4, got 0");
  s.start.eta.z() = -4.0;
  issues = validate(s);
  EXPECT_EQ(only_path(issues), "start.eta[2]");
}

TEST(ValidateScenario, CollectsAllProblemsAtOnce) {
  ScenarioParams s = paper_scenario();
  s.obstacles[0].shape.radius = 0.0;
  s.sensing_range = 0.0;
  s.buoys[0].z() = -1.0;
  EXPECT_EQ(validate(s).size(), 3u) << format_issues(validate(s));
}

TEST(ValidateScenario, ColumnsMayPierceTheSurface) {
  ScenarioParams s = paper_scenario();
  s.obstacles[6].shape.height = 10.0;  // C5 rises 6 m above the surface: a pier
  EXPECT_TRUE(validate(s).empty()) << format_issues(validate(s));
}

}  // namespace
}  // namespace auvplan::world
