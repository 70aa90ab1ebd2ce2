#include "auvplan/world/hull.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace auvplan::world {
namespace {

TEST(Hull, HalfDiagonalOfTheDefaultBox) {
  // 0.5 * sqrt(0.46^2 + 0.34^2 + 0.25^2) = 0.5 * sqrt(0.3897)
  EXPECT_NEAR(half_diagonal(HullParams{}), 0.5 * std::sqrt(0.3897), test::tol::kRoundoff);
  EXPECT_NEAR(half_diagonal(HullParams{Vec3(2, 3, 6)}), 3.5, test::tol::kRoundoff);
}

TEST(Hull, ValidateNamesEveryBadEdge) {
  EXPECT_TRUE(validate(HullParams{}).empty());
  const Issues issues = validate(HullParams{Vec3(0.0, 0.3, -1.0)});
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].path, "size[0]");
  EXPECT_EQ(issues[0].message, "must be > 0, got 0");
  EXPECT_EQ(issues[1].path, "size[2]");
}

}  // namespace
}  // namespace auvplan::world
