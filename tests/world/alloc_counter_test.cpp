// Replacement global allocation functions that count calls per thread, for
// the no-allocation tests of World queries; plus a check of the counter.

#include "world/alloc_counter.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <new>

namespace {
thread_local std::size_t t_count = 0;
thread_local int t_depth = 0;

void* counted_alloc(std::size_t n, std::size_t align) {
  if (t_depth > 0) ++t_count;
  if (n == 0) n = 1;
  void* p = nullptr;
  if (align <= alignof(std::max_align_t)) {
    p = std::malloc(n);
  } else {
    const std::size_t rounded = (n + align - 1) / align * align;
    p = std::aligned_alloc(align, rounded);
  }
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n, 0); }
void* operator new[](std::size_t n) { return counted_alloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return counted_alloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_alloc(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace auvplan::test {

std::size_t allocation_count() noexcept { return t_count; }
AllocationCounter::AllocationCounter() noexcept : start_(t_count) { ++t_depth; }
AllocationCounter::~AllocationCounter() { --t_depth; }

TEST(AllocationCounter, SeesNewAndIgnoresStackWork) {
  AllocationCounter counter;
  EXPECT_EQ(counter.count(), 0u);
  volatile double x = 0.0;
  for (int i = 0; i < 10; ++i) x = x + i;
  EXPECT_EQ(counter.count(), 0u);
  auto p = std::make_unique<int>(3);
  auto q = std::make_unique<double[]>(5);
  EXPECT_EQ(counter.count(), 2u);
}

}  // namespace auvplan::test
