// The rl hot paths (replay add/sample, noise sample, env step) must not touch
// the heap. This file replaces malloc and friends, and the global operator
// new, for the whole rl test executable with counting wrappers around glibc's
// own allocator; counting is off except inside a measured region.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/gaussian_noise.hpp"
#include "auvplan/rl/ornstein_uhlenbeck_noise.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "auvplan/rl/replay_buffer.hpp"

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define AUVPLAN_COUNT_ALLOC 1
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_mallocs{0};
std::atomic<long> g_news{0};
void note_malloc() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
}
void note_new() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_news.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  note_malloc();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  note_malloc();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  note_malloc();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note_malloc();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note_malloc();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
}
// Global operator new: counted on its own, then served by glibc directly so a
// std::vector or std::function growing on the hot path is seen even if it
// never reached malloc through us.
void* operator new(std::size_t n) {
  note_new();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  note_new();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace auvplan::rl {
namespace {

#ifdef AUVPLAN_COUNT_ALLOC
// Runs f with counting on and returns {mallocs, operator news}.
template <class F>
std::pair<long, long> count_allocations(F&& f) {
  g_mallocs = 0;
  g_news = 0;
  g_counting = true;
  f();
  g_counting = false;
  return {g_mallocs.load(), g_news.load()};
}
#endif

TEST(NoAllocation, TheCountersSeeAllocations) {
#ifndef AUVPLAN_COUNT_ALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
  // Zeros below prove nothing unless the counters see these.
  void* volatile m = nullptr;
  int* volatile n = nullptr;
  const auto [mallocs, news] = count_allocations([&] {
    m = std::malloc(64);
    n = new int(3);
  });
  std::free(m);
  delete n;
  EXPECT_EQ(mallocs, 1);
  EXPECT_EQ(news, 1);
  Eigen::VectorXf* volatile v = nullptr;
  const auto [eigen_mallocs, eigen_news] = count_allocations([&] { v = new Eigen::VectorXf(100); });
  delete v;
  EXPECT_GE(eigen_mallocs, 1) << "Eigen's heap storage goes through malloc";
  EXPECT_EQ(eigen_news, 1);
#endif
}

TEST(NoAllocation, ReplayAddAndSample) {
#ifndef AUVPLAN_COUNT_ALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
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
  EXPECT_EQ(mallocs, 0);
  EXPECT_EQ(news, 0);
  EXPECT_TRUE(rb.full());
#endif
}

TEST(NoAllocation, NoiseSampleAndReset) {
#ifndef AUVPLAN_COUNT_ALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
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
  EXPECT_EQ(mallocs, 0);
  EXPECT_EQ(news, 0);
#endif
}

TEST(NoAllocation, PendulumStep) {
#ifndef AUVPLAN_COUNT_ALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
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
  EXPECT_EQ(mallocs, 0);
  EXPECT_EQ(news, 0);
#endif
}

}  // namespace
}  // namespace auvplan::rl
