// allocate() with the active-set solver must not touch the heap; with NLopt it
// does, and this test records that fact. This file replaces malloc and friends for
// the whole thrusters test executable with counting wrappers around glibc's own
// allocator; counting is off except inside a measured region.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>

#include "auvplan/thrusters/thruster_allocator.hpp"

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define AUVPLAN_COUNT_MALLOC 1
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void note() noexcept {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  note();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
}
#endif

namespace auvplan::thrusters {
namespace {

#ifdef AUVPLAN_COUNT_MALLOC
long allocations_during(ThrusterAllocator& alloc, const Vec4& tau, int calls,
                        AllocationStatus& status) {
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < calls; ++k) status = alloc.allocate(tau).status;
  g_counting = false;
  return g_allocations.load();
}
#endif

TEST(ThrusterAllocator, ActiveSetDoesNotAllocateNloptDoes) {
#ifndef AUVPLAN_COUNT_MALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
  // The counter itself must see allocations, or a zero below would prove nothing.
  g_allocations = 0;
  g_counting = true;
  void* volatile probe = std::malloc(64);
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.load(), 1);

  ThrusterLayout layout;
  ThrusterAllocator active(layout);
  AllocationStatus status{};
  EXPECT_EQ(allocations_during(active, Vec4(10, -5, 3, 2), 100, status), 0);
  EXPECT_EQ(status, AllocationStatus::unconstrained);
  EXPECT_EQ(allocations_during(active, Vec4(150, 80, 1000, -200), 100, status), 0);
  EXPECT_EQ(status, AllocationStatus::constrained);

  // NLopt mallocs its work arrays inside nlopt_optimize on every call.
  layout.solver = AllocationSolver::nlopt;
  ThrusterAllocator nlopt(layout);
  EXPECT_EQ(allocations_during(nlopt, Vec4(10, -5, 3, 2), 10, status), 0);  // closed form only
  EXPECT_GT(allocations_during(nlopt, Vec4(150, 80, 1000, -200), 10, status), 0);
  EXPECT_EQ(status, AllocationStatus::constrained);
#endif
}

}  // namespace
}  // namespace auvplan::thrusters
