#include "auvplan/core/rng.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

namespace auvplan {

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

}  // namespace auvplan
