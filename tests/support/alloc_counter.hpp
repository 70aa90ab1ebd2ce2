#pragma once
// Counts heap allocations made on the calling thread while an AllocationCounter is alive.
//
// alloc_counter.cpp replaces, once per test executable (tests/CMakeLists.txt links every
// support/*.cpp into each one), the global operator new family and the C allocation
// functions (malloc, calloc, realloc, aligned_alloc, memalign, posix_memalign), forwarding
// to glibc's own __libc_* entry points. Counting operator new alone would miss Eigen,
// whose aligned_malloc calls std::malloc directly, and NLopt, which is C. Operator new
// goes straight to __libc_malloc, so one `new` is one count, never two.
//
// Sanitizer runtimes own malloc themselves, and replacing operator new would hide their
// new/delete mismatch reports in every test, so under ASan/TSan/MSan (and off glibc)
// nothing is replaced, kCountsAllocations is false and the allocation tests skip.

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define AUVPLAN_TEST_COUNTS_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define AUVPLAN_TEST_COUNTS_ALLOCATIONS 0
#endif
#endif
#if !defined(AUVPLAN_TEST_COUNTS_ALLOCATIONS) && defined(__GLIBC__)
#define AUVPLAN_TEST_COUNTS_ALLOCATIONS 1
#endif
#ifndef AUVPLAN_TEST_COUNTS_ALLOCATIONS
#define AUVPLAN_TEST_COUNTS_ALLOCATIONS 0
#endif

namespace auvplan::test {

/// True when this build replaces the allocation functions; allocation tests skip otherwise.
inline constexpr bool kCountsAllocations = AUVPLAN_TEST_COUNTS_ALLOCATIONS != 0;
/// The GTEST_SKIP message of an allocation test when kCountsAllocations is false.
inline constexpr const char* kNoAllocationCounting =
    "allocation counting needs glibc and no sanitizer";

/// RAII scope: counts the heap allocations of the calling thread from construction until
/// destruction. Scopes may nest; each reports only what happened since it began.
class AllocationCounter {
 public:
  AllocationCounter() noexcept;
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Every heap allocation since construction: news() + mallocs().
  std::size_t count() const noexcept { return news() + mallocs(); }
  /// Calls of a global operator new (any form) since construction.
  std::size_t news() const noexcept;
  /// Direct calls of the C allocation functions (Eigen, NLopt, C code), not via operator new.
  std::size_t mallocs() const noexcept;

 private:
  std::size_t news_start_;
  std::size_t mallocs_start_;
};

/// Allocations a counter sees around one malloc/free pair: 1 when counting works. An
/// allocation test asserts it first, or a zero count would prove nothing.
std::size_t allocations_seen_by_probe();

}  // namespace auvplan::test
