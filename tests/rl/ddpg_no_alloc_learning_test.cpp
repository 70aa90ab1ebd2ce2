// DdpgAgent::update, DdpgAgent::act, DdpgPolicy::act and the trainer's step loop must not
// touch the heap once their buffers exist, counted with tests/support/alloc_counter.hpp. It
// lives in the `learning` executable for its run time.

#include <gtest/gtest.h>

#include <optional>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/ddpg_agent.hpp"
#include "auvplan/rl/ddpg_trainer.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "support/alloc_counter.hpp"

namespace auvplan::rl {
namespace {

template <class F>
std::size_t count_allocations(F&& f) {
  test::AllocationCounter counter;
  f();
  return counter.count();
}

DdpgParams params() {
  DdpgParams p;
  p.actor_hidden = {256, 256};
  p.critic_hidden = {256, 256};
  p.batch_size = 128;
  p.replay_capacity = 10'000;
  p.warmup_episodes = 0;
  p.update_every = 1;
  p.gradient_steps = 1;
  p.max_grad_norm = 10.0;
  return p;
}

TEST(NoAllocation, CounterSeesNewAndEigenMalloc) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  int* volatile n = nullptr;
  Eigen::VectorXf* volatile v = nullptr;
  const std::size_t count = count_allocations([&] {
    n = new int(3);
    v = new Eigen::VectorXf(100);
  });
  delete n;
  delete v;
  EXPECT_GE(count, 3u) << "two news and Eigen's malloc";
}

TEST(NoAllocation, DdpgUpdateAndActAfterTheFirstCallDoNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  Eigen::VectorXd low = Eigen::VectorXd::Constant(4, -1.0),
                  high = Eigen::VectorXd::Constant(4, 2.0);
  DdpgAgent agent(params(), 11, low, high);
  ReplayBuffer rb(11, 4, 1000);
  Rng rng(1);
  Eigen::VectorXf s(11), s2(11), a(4);
  for (int k = 0; k < 1000; ++k) {
    for (int i = 0; i < 11; ++i)
      s[i] = static_cast<float>(rng.normal()), s2[i] = static_cast<float>(rng.normal());
    for (int i = 0; i < 4; ++i) a[i] = static_cast<float>(rng.uniform(-1.0, 2.0));
    rb.add(s, a, rng.normal(), s2, k % 50 == 0);
    agent.observe(s);
  }
  Batch batch;
  rb.sample(128, rng, batch);
  agent.update(batch);
  agent.act(s, true, a);
  DdpgPolicy policy = agent.policy();
  policy.act(s, a);
  double sum = 0;
  const std::size_t count = count_allocations([&] {
    for (int k = 0; k < 20; ++k) {
      rb.sample(128, rng, batch);
      const DdpgUpdateResult r = agent.update(batch);
      sum += r.critic_loss;
      agent.act(s, true, a);
      agent.act(s, false, a);
      agent.observe(s);
      policy.act(s, a);
    }
  });
  EXPECT_EQ(count, 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(NoAllocation, DdpgTrainerStepLoopDoesNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  Pendulum env;
  DdpgParams p = params();
  p.actor_hidden = {32, 32};
  p.critic_hidden = {32, 32};
  p.batch_size = 32;
  p.noise.kind = NoiseKind::ornstein_uhlenbeck;
  TrainerParams t;
  t.max_episodes = 100;
  t.checkpoint_every_steps = 50;
  DdpgTrainer trainer(p, t, env);
  // Count between the 2nd and the 14th checkpoint (env steps 100 to 700): the loop itself,
  // with its updates, episode ends and callbacks, but not advance()'s result message.
  long episodes = 0, checkpoints = 0, count = -1;
  std::optional<test::AllocationCounter> counter;
  trainer.set_episode_callback([&](const EpisodeStats&) { ++episodes; });
  trainer.set_checkpoint_callback([&](const Trainer&) {
    ++checkpoints;
    if (checkpoints == 2) {
      counter.emplace();
    } else if (checkpoints == 14) {
      count = static_cast<long>(counter->count());
      counter.reset();
    }
  });
  trainer.advance(850);
  EXPECT_EQ(count, 0);
  EXPECT_EQ(trainer.env_steps(), 850);
  EXPECT_EQ(episodes, 4);
  EXPECT_EQ(checkpoints, 17);
}

}  // namespace
}  // namespace auvplan::rl
