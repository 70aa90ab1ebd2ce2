// The one replacement of the allocation functions in each test executable; see
// alloc_counter.hpp for what is counted and why.

#include "support/alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
// Constant-initialised thread_locals of the executable itself: reading them needs no
// allocation, so malloc may touch them.
thread_local std::size_t t_news = 0;
thread_local std::size_t t_mallocs = 0;
thread_local int t_depth = 0;
}  // namespace

namespace auvplan::test {

AllocationCounter::AllocationCounter() noexcept : news_start_(t_news), mallocs_start_(t_mallocs) {
  ++t_depth;
}
AllocationCounter::~AllocationCounter() { --t_depth; }
std::size_t AllocationCounter::news() const noexcept { return t_news - news_start_; }
std::size_t AllocationCounter::mallocs() const noexcept { return t_mallocs - mallocs_start_; }

std::size_t allocations_seen_by_probe() {
  AllocationCounter counter;
  // volatile on the pointer, not the pointee, so the pair is not optimised away.
  void* volatile probe = std::malloc(64);
  const std::size_t seen = counter.count();
  std::free(probe);
  return seen;
}

}  // namespace auvplan::test

#if AUVPLAN_TEST_COUNTS_ALLOCATIONS
namespace {
void note_malloc() noexcept {
  if (t_depth > 0) ++t_mallocs;
}
void note_new() noexcept {
  if (t_depth > 0) ++t_news;
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) noexcept {
  note_malloc();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) noexcept {
  note_malloc();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) noexcept {
  note_malloc();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) noexcept {
  note_malloc();
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) noexcept {
  note_malloc();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) noexcept {
  note_malloc();
  void* p = __libc_memalign(a, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}  // extern "C"

namespace {
void* counted_new(std::size_t n) {
  note_new();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_new(std::size_t n, std::align_val_t a) {
  note_new();
  if (void* p = __libc_memalign(static_cast<std::size_t>(a), n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// Out of line so that GCC's -Wmismatched-new-delete does not see free() paired with
// operator new once everything is inlined.
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

// libstdc++'s nothrow forms call these, so they are counted too.
void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, std::align_val_t a) { return counted_new(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new(n, a); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
#endif
