// step() must not touch the heap, counted with tests/support/alloc_counter.hpp.

#include <gtest/gtest.h>

#include <cstdlib>

#include "auvplan/dynamics/vehicle_model.hpp"
#include "support/alloc_counter.hpp"

namespace auvplan::dynamics {
namespace {

TEST(NoAllocation, VehicleStepDoesNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  ASSERT_EQ(test::allocations_seen_by_probe(), 1u);

  for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
    VehicleParams p;
    p.integrator = integrator;
    const VehicleModel model(p);
    VehicleState s;
    s.nu << 0.5, 0.1, -0.2, 0.3;
    const Vec4 tau(10, -5, 3, 2);
    test::AllocationCounter counter;
    for (int k = 0; k < 100; ++k) step(model, s, tau);
    const StateDerivative d = model.derivative(s, tau);
    EXPECT_EQ(counter.count(), 0u) << to_string(integrator);
    EXPECT_TRUE(d.nu_dot.allFinite());
  }
}

}  // namespace
}  // namespace auvplan::dynamics
