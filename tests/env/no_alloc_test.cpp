// One environment step allocates nothing, counted with tests/support/alloc_counter.hpp.
#include <gtest/gtest.h>

#include <cstdlib>

#include "auvplan/env/auv_env.hpp"
#include "auvplan/world/scenario.hpp"
#include "support/alloc_counter.hpp"

namespace auvplan::env {
namespace {

TEST(NoAllocation, AuvEnvStepsDoNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  ASSERT_GT(test::allocations_seen_by_probe(), 0u);
  EnvParams params;
  params.max_steps = 400;
  AuvEnv env(VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{}, params);
  Eigen::VectorXf obs(env.observation_size()), action(4);
  env.reset(3, obs);
  action << 30.0f, 5.0f, 20.0f, 2.0f;
  env.step(action, obs);  // warm-up
  test::AllocationCounter counter;
  for (int k = 0; k < 300; ++k) {
    action(3) = (k % 40 < 20) ? 3.0f : -3.0f;  // weave so obstacles come in and out of range
    const rl::StepOutcome o = env.step(action, obs);
    if (o.terminated || o.truncated) break;
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace auvplan::env
