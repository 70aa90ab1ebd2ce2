#include "auvplan/world/scenario_generator.hpp"
#include "support/tolerance.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace auvplan::world {
namespace {

using ::testing::HasSubstr;

bool same_scenario(const ScenarioParams& a, const ScenarioParams& b) {
  if (a.obstacles.size() != b.obstacles.size() || a.buoys.size() != b.buoys.size()) return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleShape &x = a.obstacles[i].shape, &y = b.obstacles[i].shape;
    if (a.obstacles[i].name != b.obstacles[i].name || x.kind != y.kind || x.center != y.center ||
        x.radius != y.radius || x.height != y.height)
      return false;
  }
  for (std::size_t j = 0; j < a.buoys.size(); ++j)
    if (a.buoys[j] != b.buoys[j]) return false;
  return a.start.eta == b.start.eta && a.start.nu == b.start.nu &&
         a.target.position == b.target.position && a.bounds.min == b.bounds.min &&
         a.bounds.max == b.bounds.max;
}

TEST(GenerateScenario, SameSeedSameScenarioDifferentSeedDifferent) {
  const GeneratorParams p;
  EXPECT_TRUE(same_scenario(generate_scenario(p, 42), generate_scenario(p, 42)));
  EXPECT_FALSE(same_scenario(generate_scenario(p, 42), generate_scenario(p, 43)));
  int distinct = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed)
    distinct +=
        same_scenario(generate_scenario(p, seed), generate_scenario(p, seed + 1000)) ? 0 : 1;
  EXPECT_EQ(distinct, 20);
}

TEST(GenerateScenario, GoldenSeedOne) {
  // Pins the stream layout and the draw order: auvplan::Rng is bit-exact on
  // every platform, so these are exact except the atan2 yaw (libm, 1e-15).
  // Regenerate by printing generate_scenario(GeneratorParams{}, 1) with %.17g
  // when the generator rules change on purpose, and say why in the PR.
  const ScenarioParams s = generate_scenario(GeneratorParams{}, 1);
  EXPECT_EQ(s.name, "generated-1");
  EXPECT_EQ(s.start.eta.head<3>(),
            Vec3(0.27748196016513982, 0.58688572435099751, -3.2845147354990276));
  EXPECT_NEAR(s.start.eta[3], 0.73073991899343571, test::tol::kRoundoff);
  EXPECT_EQ(s.target.position, Vec3(9.2599516100911234, 8.6374323741926098, -0.6046034138635874));
  ASSERT_EQ(s.obstacles.size(), 7u);
  EXPECT_EQ(s.obstacles[0].name, "S1");
  EXPECT_EQ(s.obstacles[0].shape.center,
            Vec3(3.2913951365704319, 6.1246239419455408, -2.7509023970658348));
  EXPECT_EQ(s.obstacles[0].shape.radius, 1.1661929417206385);
  EXPECT_EQ(s.obstacles[2].name, "C1");
  EXPECT_EQ(s.obstacles[2].shape.center, Vec3(6.8584070317185972, 2.0416338495128317, -4));
  EXPECT_EQ(s.obstacles[2].shape.height, 2.461409109355758);
  EXPECT_EQ(s.obstacles[6].name, "C2");
  ASSERT_EQ(s.buoys.size(), 3u);
  EXPECT_EQ(s.buoys[2], Vec3(0.94425953153269515, 9.4582143102039691, 0));
}

TEST(GenerateScenario, TwoHundredSeedsAreValidAndKeepTheirPromises) {
  const GeneratorParams p;
  const double keep_clear = half_diagonal(p.hull) + p.clearance_margin;
  int spheres = 0, total = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const ScenarioParams s = generate_scenario(p, seed);
    ASSERT_TRUE(validate(s).empty()) << "seed " << seed << ": " << format_issues(validate(s));
    const Vec3 start = s.start.eta.head<3>();
    EXPECT_GE((s.target.position - start).norm(), p.min_start_target_distance);
    // Start faces the target and is at rest.
    EXPECT_NEAR(s.start.eta[3],
                std::atan2(s.target.position.y() - start.y(), s.target.position.x() - start.x()),
                test::tol::kRoundoff);
    EXPECT_EQ(s.start.nu, Vec4::Zero());
    ASSERT_GE(s.obstacles.size(), static_cast<std::size_t>(p.min_obstacles));
    ASSERT_LE(s.obstacles.size(), static_cast<std::size_t>(p.max_obstacles));
    for (const Obstacle& o : s.obstacles) {
      EXPECT_GT(o.shape.distance_to(start), keep_clear) << "seed " << seed << " " << o.name;
      EXPECT_GT(o.shape.distance_to(s.target.position), keep_clear)
          << "seed " << seed << " " << o.name;
      if (o.shape.kind == ShapeKind::sphere) {
        EXPECT_GE(o.shape.radius, p.sphere_radius_min);
        EXPECT_LE(o.shape.radius, p.sphere_radius_max);
      } else {
        EXPECT_EQ(o.shape.center.z(), p.floor_z);
        EXPECT_GE(o.shape.height, p.column_height_min);
        EXPECT_LE(o.shape.height, p.column_height_max);
      }
      spheres += o.shape.kind == ShapeKind::sphere ? 1 : 0;
      ++total;
    }
    ASSERT_EQ(s.buoys.size(), 3u);
    for (std::size_t j = 0; j < s.buoys.size(); ++j) {
      EXPECT_EQ(s.buoys[j].z(), p.surface_z);
      for (std::size_t k = 0; k < j; ++k)
        EXPECT_GE((s.buoys[j] - s.buoys[k]).norm(), p.buoy_min_separation);
    }
  }
  // Sphere share near sphere_fraction (0.3): binomial sd over ~1400 draws is
  // ~0.012, and rejection barely depends on the kind; allow 5 sd.
  constexpr double kShareTol = 0.06;  // 5 binomial sd, as the comment above derives
  EXPECT_NEAR(static_cast<double>(spheres) / total, p.sphere_fraction, kShareTol);
}

TEST(GenerateScenario, DensityModeScalesWithTheRegion) {
  GeneratorParams p;
  p.count_mode = ObstacleCountMode::density;
  p.region_max = Vec2(20.0, 10.0);  // 200 m^2
  p.min_density = 2.0;              // -> 4 obstacles
  p.max_density = 2.0;
  for (std::uint64_t seed = 0; seed < 10; ++seed)
    EXPECT_EQ(generate_scenario(p, seed).obstacles.size(), 4u);
}

TEST(GenerateScenario, StreamsAreIndependent) {
  GeneratorParams p;
  const ScenarioParams a = generate_scenario(p, 7);
  p.buoy_count = 1;
  p.buoy_min_separation = 0.0;
  const ScenarioParams b = generate_scenario(p, 7);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    EXPECT_EQ(a.obstacles[i].shape.center, b.obstacles[i].shape.center);
  EXPECT_EQ(a.start.eta, b.start.eta);
  EXPECT_EQ(a.buoys[0], b.buoys[0]);
}

TEST(GenerateScenario, ImpossibleRequestsFailClearly) {
  GeneratorParams p;
  // Spheres so large that, wherever their centre falls in the 10 m x 10 m
  // region, they come within 9 + 0.81 m of the start or the target.
  p.sphere_fraction = 1.0;
  p.sphere_radius_min = p.sphere_radius_max = 9.0;
  p.max_attempts = 50;
  try {
    generate_scenario(p, 3);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("generator (seed 3): could not place obstacle 1 of"));
    EXPECT_THAT(e.what(), HasSubstr("in 50 draws"));
  }
  // Too many buoys for their separation in a 10 m x 10 m region.
  GeneratorParams q;
  q.buoy_count = 200;
  q.max_attempts = 100;
  EXPECT_THROW(generate_scenario(q, 3), ConfigError);
  // Invalid params are reported by path before any drawing.
  GeneratorParams r;
  r.sphere_fraction = 1.5;
  try {
    generate_scenario(r, 0);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sphere_fraction: must be in [0, 1], got 1.5"));
  }
}

TEST(ValidateGeneratorParams, EachClassOfErrorHasItsPath) {
  EXPECT_TRUE(validate(GeneratorParams{}).empty()) << format_issues(validate(GeneratorParams{}));
  struct Case {
    const char* what;
    void (*edit)(GeneratorParams&);
    const char* path;
  };
  const Case cases[] = {
      {"empty region", [](GeneratorParams& p) { p.region_max.x() = -1.0; }, "region_max[0]"},
      {"floor over surface", [](GeneratorParams& p) { p.floor_z = 1.0; }, "floor_z"},
      {"count order", [](GeneratorParams& p) { p.max_obstacles = 2; }, "max_obstacles"},
      {"negative count", [](GeneratorParams& p) { p.min_obstacles = -1; }, "min_obstacles"},
      {"density order",
       [](GeneratorParams& p) {
         p.count_mode = ObstacleCountMode::density;
         p.max_density = 1.0;
       },
       "max_density"},
      {"sphere radius", [](GeneratorParams& p) { p.sphere_radius_min = 0.0; }, "sphere_radius_min"},
      {"sphere radius order", [](GeneratorParams& p) { p.sphere_radius_max = 0.1; },
       "sphere_radius_max"},
      {"sphere z", [](GeneratorParams& p) { p.sphere_center_z_max = 0.5; }, "sphere_center_z_max"},
      {"column height", [](GeneratorParams& p) { p.column_height_min = -1.0; },
       "column_height_min"},
      {"start box order", [](GeneratorParams& p) { p.start_max.y() = -1.0; }, "start_max[1]"},
      {"start box outside region", [](GeneratorParams& p) { p.start_min.x() = -2.0; },
       "start_min[0]"},
      {"target box at the surface", [](GeneratorParams& p) { p.target_max.z() = 0.0; },
       "target_max[2]"},
      {"unreachable distance", [](GeneratorParams& p) { p.min_start_target_distance = 50.0; },
       "min_start_target_distance"},
      {"buoys", [](GeneratorParams& p) { p.buoy_count = 0; }, "buoy_count"},
      {"margin", [](GeneratorParams& p) { p.clearance_margin = -0.1; }, "clearance_margin"},
      {"hull", [](GeneratorParams& p) { p.hull.size.x() = 0.0; }, "hull.size[0]"},
      {"attempts", [](GeneratorParams& p) { p.max_attempts = 0; }, "max_attempts"},
  };
  for (const Case& c : cases) {
    GeneratorParams p;
    c.edit(p);
    const Issues issues = validate(p);
    ASSERT_FALSE(issues.empty()) << c.what;
    EXPECT_EQ(issues[0].path, c.path) << c.what << ": " << format_issues(issues);
  }
}

TEST(ObstacleCountMode, StringsRoundTrip) {
  for (ObstacleCountMode m : {ObstacleCountMode::count, ObstacleCountMode::density}) {
    ObstacleCountMode parsed{};
    ASSERT_TRUE(parse_obstacle_count_mode(to_string(m), parsed));
    EXPECT_EQ(parsed, m);
  }
  ObstacleCountMode out = ObstacleCountMode::count;
  EXPECT_FALSE(parse_obstacle_count_mode("Density", out));
  EXPECT_EQ(out, ObstacleCountMode::count);
}

}  // namespace
}  // namespace auvplan::world
