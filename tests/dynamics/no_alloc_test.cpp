// step() must not touch the heap. This file replaces malloc and friends for the
// whole dynamics test executable with counting wrappers around glibc's own
// allocator; counting is off except inside a measured region.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "auvplan/dynamics/vehicle_model.hpp"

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

namespace auvplan::dynamics {
namespace {

TEST(VehicleStep, DoesNotAllocate) {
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

  for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
    VehicleParams p;
    p.integrator = integrator;
    const VehicleModel model(p);
    VehicleState s;
    s.nu << 0.5, 0.1, -0.2, 0.3;
    const Vec4 tau(10, -5, 3, 2);
    g_allocations = 0;
    g_counting = true;
    for (int k = 0; k < 100; ++k) step(model, s, tau);
    const StateDerivative d = model.derivative(s, tau);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << to_string(integrator);
    EXPECT_TRUE(d.nu_dot.allFinite());
  }
#endif
}

}  // namespace
}  // namespace auvplan::dynamics
