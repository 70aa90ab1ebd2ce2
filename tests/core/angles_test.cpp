#include "auvplan/core/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/core/rng.hpp"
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

}  // namespace auvplan
