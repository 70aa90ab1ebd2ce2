// DdpgAgent::update, DdpgAgent::act, DdpgPolicy::act and the trainer's step loop must not
// touch the heap once their buffers exist. Like tests/rl/no_alloc_test.cpp this replaces
// malloc and the global operator new with counting wrappers around glibc's allocator;
// it lives in the `learning` executable because the quick rl executable already holds
// that file's replacements and a program can have only one. The definitions are weak, so
// a second copy elsewhere cannot break the link; TheCountersSeeAllocations then fails if
// another copy won and these counters see nothing.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/ddpg_agent.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "auvplan/rl/ddpg_trainer.hpp"

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define AUVPLAN_COUNT_ALLOC 1
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocs{0};
void note() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
__attribute__((weak)) void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
__attribute__((weak)) void* calloc(std::size_t n, std::size_t m) {
  note();
  return __libc_calloc(n, m);
}
__attribute__((weak)) void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
__attribute__((weak)) void* aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
__attribute__((weak)) int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
}
__attribute__((weak)) void* operator new(std::size_t n) {
  note();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
__attribute__((weak)) void* operator new[](std::size_t n) {
  note();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
__attribute__((weak)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((weak)) void operator delete[](void* p) noexcept { std::free(p); }
__attribute__((weak)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
__attribute__((weak)) void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace auvplan::rl {
namespace {

#ifdef AUVPLAN_COUNT_ALLOC
template <class F>
long count_allocations(F&& f) {
  g_allocs = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocs.load();
}
#endif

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

TEST(DdpgNoAllocation, TheCountersSeeAllocations) {
#ifndef AUVPLAN_COUNT_ALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
  int* volatile n = nullptr;
  Eigen::VectorXf* volatile v = nullptr;
  const long count = count_allocations([&] {
    n = new int(3);
    v = new Eigen::VectorXf(100);
  });
  delete n;
  delete v;
  EXPECT_GE(count, 3) << "two news and Eigen's malloc";
#endif
}

TEST(DdpgNoAllocation, UpdateAndActAfterTheFirstCall) {
#ifndef AUVPLAN_COUNT_ALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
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
  const long count = count_allocations([&] {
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
  EXPECT_EQ(count, 0);
  EXPECT_TRUE(std::isfinite(sum));
#endif
}

TEST(DdpgNoAllocation, TrainerStepLoop) {
#ifndef AUVPLAN_COUNT_ALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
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
  trainer.set_episode_callback([&](const EpisodeStats&) { ++episodes; });
  trainer.set_checkpoint_callback([&](const Trainer&) {
    ++checkpoints;
    if (checkpoints == 2) {
      g_allocs = 0;
      g_counting = true;
    } else if (checkpoints == 14) {
      g_counting = false;
      count = g_allocs.load();
    }
  });
  trainer.advance(850);
  EXPECT_EQ(count, 0);
  EXPECT_EQ(trainer.env_steps(), 850);
  EXPECT_EQ(episodes, 4);
  EXPECT_EQ(checkpoints, 17);
#endif
}

}  // namespace
}  // namespace auvplan::rl
