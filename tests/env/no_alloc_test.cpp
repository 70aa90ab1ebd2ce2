// One environment step allocates nothing: malloc-family calls are counted by
// forwarding to glibc's own (__libc_*); operator new reaches malloc too. Skipped
// under AddressSanitizer, which owns malloc itself.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "auvplan/env/auv_env.hpp"
#include "auvplan/world/scenario.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define AUVPLAN_COUNT_MALLOC 0
#else
#define AUVPLAN_COUNT_MALLOC 1
#endif

namespace {
std::atomic<long> g_malloc_calls{0};
}

#if AUVPLAN_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  ++g_malloc_calls;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  ++g_malloc_calls;
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  ++g_malloc_calls;
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  ++g_malloc_calls;
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) {
  ++g_malloc_calls;
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  ++g_malloc_calls;
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;
}
}
#endif

namespace auvplan::env {
namespace {

TEST(AuvEnvAllocation, StepsDoNotAllocate) {
#if !AUVPLAN_COUNT_MALLOC
  GTEST_SKIP() << "malloc is owned by the sanitizer";
#endif
  {
    // The counter must see allocations, or a zero below proves nothing.
    const long before = g_malloc_calls.load();
    volatile void* p = std::malloc(64);
    std::free(const_cast<void*>(p));
    ASSERT_GT(g_malloc_calls.load(), before);
  }
  EnvParams params;
  params.max_steps = 400;
  AuvEnv env(VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{}, params);
  Eigen::VectorXf obs(env.observation_size()), action(4);
  env.reset(3, obs);
  action << 30.0f, 5.0f, 20.0f, 2.0f;
  env.step(action, obs);  // warm-up
  const long before = g_malloc_calls.load();
  for (int k = 0; k < 300; ++k) {
    action(3) = (k % 40 < 20) ? 3.0f : -3.0f;  // weave so obstacles come in and out of range
    const rl::StepOutcome o = env.step(action, obs);
    if (o.terminated || o.truncated) break;
  }
  EXPECT_EQ(g_malloc_calls.load() - before, 0);
}

}  // namespace
}  // namespace auvplan::env
