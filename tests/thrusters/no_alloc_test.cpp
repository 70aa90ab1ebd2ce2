// allocate() with the active-set solver must not touch the heap; with NLopt it does, and
// this test records that fact. Counted with tests/support/alloc_counter.hpp.

#include <gtest/gtest.h>

#include <cstdlib>

#include "auvplan/thrusters/thruster_allocator.hpp"
#include "support/alloc_counter.hpp"

namespace auvplan::thrusters {
namespace {

std::size_t allocations_during(ThrusterAllocator& alloc, const Vec4& tau, int calls,
                               AllocationStatus& status) {
  test::AllocationCounter counter;
  for (int k = 0; k < calls; ++k) status = alloc.allocate(tau).status;
  return counter.count();
}

TEST(NoAllocation, ActiveSetAllocationDoesNotAllocateNloptDoes) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  ASSERT_EQ(test::allocations_seen_by_probe(), 1u);

  ThrusterLayout layout;
  ThrusterAllocator active(layout);
  AllocationStatus status{};
  EXPECT_EQ(allocations_during(active, Vec4(10, -5, 3, 2), 100, status), 0u);
  EXPECT_EQ(status, AllocationStatus::unconstrained);
  EXPECT_EQ(allocations_during(active, Vec4(150, 80, 1000, -200), 100, status), 0u);
  EXPECT_EQ(status, AllocationStatus::constrained);

  // NLopt mallocs its work arrays inside nlopt_optimize on every call.
  layout.solver = AllocationSolver::nlopt;
  ThrusterAllocator nlopt(layout);
  EXPECT_EQ(allocations_during(nlopt, Vec4(10, -5, 3, 2), 10, status), 0u);  // closed form only
  EXPECT_GT(allocations_during(nlopt, Vec4(150, 80, 1000, -200), 10, status), 0u);
  EXPECT_EQ(status, AllocationStatus::constrained);
}

}  // namespace
}  // namespace auvplan::thrusters
