#include "auvplan/core/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace auvplan {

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
