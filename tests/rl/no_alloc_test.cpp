// The rl hot paths (replay add/sample, noise sample, env step) must not touch the heap,
// counted with tests/support/alloc_counter.hpp: operator new and the C allocators apart.

#include <gtest/gtest.h>

#include <cstdlib>
#include <utility>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/gaussian_noise.hpp"
#include "auvplan/rl/ornstein_uhlenbeck_noise.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "auvplan/rl/replay_buffer.hpp"
#include "support/alloc_counter.hpp"

namespace auvplan::rl {
namespace {

// Runs f with counting on and returns {mallocs, operator news}.
template <class F>
std::pair<std::size_t, std::size_t> count_allocations(F&& f) {
  test::AllocationCounter counter;
  f();
  return {counter.mallocs(), counter.news()};
}

TEST(NoAllocation, CounterSeesMallocNewAndEigen) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  // Zeros below prove nothing unless the counters see these.
  void* volatile m = nullptr;
  int* volatile n = nullptr;
  const auto [mallocs, news] = count_allocations([&] {
    m = std::malloc(64);
    n = new int(3);
  });
  std::free(m);
  delete n;
  EXPECT_EQ(mallocs, 1u);
  EXPECT_EQ(news, 1u);
  Eigen::VectorXf* volatile v = nullptr;
  const auto [eigen_mallocs, eigen_news] = count_allocations([&] { v = new Eigen::VectorXf(100); });
  delete v;
  EXPECT_GE(eigen_mallocs, 1u) << "Eigen's heap storage goes through malloc";
  EXPECT_EQ(eigen_news, 1u);
}

TEST(NoAllocation, ReplayAddAndSampleDoNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  ReplayBuffer rb(10, 4, 500);
  Eigen::VectorXf obs = Eigen::VectorXf::Random(10), next = Eigen::VectorXf::Random(10);
  Eigen::VectorXf act = Eigen::VectorXf::Random(4);
  Eigen::MatrixXf columns = Eigen::MatrixXf::Random(10, 8);
  Rng rng(1);
  Batch batch;
  rb.add(obs, act, 1.0, next, false);
  rb.sample(128, rng, batch);  // sizes the batch: the only allocation
  const auto [mallocs, news] = count_allocations([&] {
    for (int i = 0; i < 1200; ++i) {  // wraps the ring twice
      rb.add(obs, act, i, next, i % 7 == 0);
      rb.add(columns.col(i % 8), act, i, columns.col((i + 1) % 8),
             false);  // columns bind without copies
    }
    for (int k = 0; k < 100; ++k) rb.sample(128, rng, batch);
  });
  EXPECT_EQ(mallocs, 0u);
  EXPECT_EQ(news, 0u);
  EXPECT_TRUE(rb.full());
}

TEST(NoAllocation, NoiseSampleAndResetDoNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  NoiseParams p;
  p.schedule = NoiseSchedule::exponential;
  OrnsteinUhlenbeckNoise ou(p, Eigen::VectorXd::Ones(4), 3);
  p.kind = NoiseKind::gaussian;
  GaussianNoise g(p, Eigen::VectorXd::Ones(4), 3);
  Eigen::VectorXf out(4);
  const auto [mallocs, news] = count_allocations([&] {
    for (int k = 0; k < 1000; ++k) {
      if (k % 100 == 0) ou.reset(k / 100), g.reset(k / 100);
      ou.sample(out);
      g.sample(out);
    }
  });
  EXPECT_EQ(mallocs, 0u);
  EXPECT_EQ(news, 0u);
}

TEST(NoAllocation, PendulumStepDoesNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  Pendulum env;
  Eigen::VectorXf obs(3), next(3), act(1);
  env.reset(5, obs);
  const auto [mallocs, news] = count_allocations([&] {
    for (int k = 0; k < 500; ++k) {
      act(0) = -obs(2);
      const StepOutcome o = env.step(act, next);
      obs.swap(next);
      if (o.done())
        env.reset(static_cast<std::uint64_t>(k), obs);  // Pendulum's reset does not allocate either
    }
  });
  EXPECT_EQ(mallocs, 0u);
  EXPECT_EQ(news, 0u);
}

}  // namespace
}  // namespace auvplan::rl
