// World queries allocate nothing, apart or in contact, counted with
// tests/support/alloc_counter.hpp; plus a check of the counter itself.

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/world/scenario.hpp"
#include "auvplan/world/world.hpp"
#include "support/alloc_counter.hpp"

namespace auvplan::world {
namespace {

TEST(NoAllocation, CounterSeesNewAndIgnoresStackWork) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  test::AllocationCounter counter;
  EXPECT_EQ(counter.count(), 0u);
  volatile double x = 0.0;
  for (int i = 0; i < 10; ++i) x = x + i;
  EXPECT_EQ(counter.count(), 0u);
  auto p = std::make_unique<int>(3);
  auto q = std::make_unique<double[]>(5);
  EXPECT_EQ(counter.count(), 2u);
}

TEST(NoAllocation, WorldQueriesApartOrInContactDoNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  const World w(paper_scenario().obstacles, HullParams{}, 5.0);
  ClearanceResult r = w.make_result();
  std::vector<std::size_t> idx(w.size());
  Rng rng(18);
  std::size_t allocations = 0;
  int narrow = 0, contacts = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(rng.uniform(-1, 11), rng.uniform(-1, 11), rng.uniform(-4, 0));
    const double yaw = rng.uniform(-kPi, kPi);
    test::AllocationCounter counter;
    w.query(p, yaw, r);
    narrow += r.narrow_phase_calls;
    contacts += r.collision ? 1 : 0;
    w.query_point(p, r);
    w.in_range(p, idx);
    allocations += counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(narrow, 2000);
  EXPECT_GT(contacts, 50);  // the contact path was exercised too
}

}  // namespace
}  // namespace auvplan::world
