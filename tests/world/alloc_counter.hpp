#pragma once
// Counts global operator new calls made while a AllocationCounter is alive on
// the calling thread. The replacement operators live in alloc_counter_test.cpp
// (one definition per test executable).

#include <cstddef>

namespace auvplan::test {

/// Number of operator new calls on this thread while counting is on.
std::size_t allocation_count() noexcept;

/// RAII scope: counts allocations on this thread from construction.
class AllocationCounter {
 public:
  AllocationCounter() noexcept;
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Allocations since construction.
  std::size_t count() const noexcept { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace auvplan::test
