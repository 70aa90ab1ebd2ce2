// Counts heap allocations by interposing malloc/calloc/realloc/aligned allocators for this
// test executable (glibc exports the real ones as __libc_*). Eigen's aligned_malloc and
// libstdc++'s operator new both end up here, so a zero count means no heap allocation at all.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "auvplan/channel/snr_predictor.hpp"

// AddressSanitizer owns malloc itself; the interposer is compiled out and the tests skip.
#if defined(__SANITIZE_ADDRESS__)
#define AUVPLAN_COUNT_ALLOCATIONS 0
#else
#define AUVPLAN_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
std::vector<double>* g_escape = nullptr;  // an allocation the optimiser cannot elide
}  // namespace

#if AUVPLAN_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

extern "C" {
void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(alignment, n);
  return *out != nullptr ? 0 : 12;  // ENOMEM
}
}
#endif

namespace auvplan::channel {
namespace {

long allocations() { return g_allocations.load(std::memory_order_relaxed); }

TEST(NoAlloc, CounterSeesOrdinaryAllocations) {
  if (!AUVPLAN_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
  const long before = allocations();
  g_escape = new std::vector<double>(16);  // operator new: the object and its buffer
  const long after_new = allocations();
  const Eigen::VectorXd v = Eigen::VectorXd::Ones(100);  // Eigen's aligned_malloc
  EXPECT_GE(after_new - before, 2);
  EXPECT_GE(allocations() - after_new, 1);
  EXPECT_EQ(v.size() + static_cast<Eigen::Index>(g_escape->size()), 116);
  delete g_escape;
  g_escape = nullptr;
}

TEST(NoAlloc, HotPathsWithinCapacityDoNotAllocate) {
  if (!AUVPLAN_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
  const std::vector<Vec3> buoys = {Vec3(5, 2, 0), Vec3(4, 7.5, 0), Vec3(10, 9.5, 0)};
  const Channel ch(ChannelParams{}, buoys, 1);
  Rng rng(2);
  std::vector<SnrMeasurement> survey;
  for (int i = 0; i < 40; ++i) {
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
    for (int j = 0; j < 3; ++j) survey.push_back({j, x, ch.true_snr_db(x, j, &rng)});
  }
  MultiBuoyPredictor multi(PredictorParams{}, buoys, 128);
  multi.fit(survey);
  SnrPredictor single(PredictorParams{}, buoys[0], 128);
  std::vector<Vec3> pos;
  std::vector<double> snr;
  for (const SnrMeasurement& m : survey)
    if (m.buoy == 0) {
      pos.push_back(m.pos);
      snr.push_back(m.snr_db);
    }
  single.fit(pos, snr);
  SnrPredictorWorkspace ws = single.make_workspace();
  double out[3];
  double sink = 0.0;

  const long before = allocations();
  for (int k = 0; k < 50; ++k) {
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
    for (int j = 0; j < 3; ++j) {
      const double y = ch.true_snr_db(x, j, &rng);
      multi.add_measurement(j, x, y);
    }
    single.add_measurement(x, ch.true_snr_db(x, 0, &rng));
    sink += single.predict_mean(x) + single.predict(x).variance_db2 + single.predict(x, ws).mean_db;
    sink += multi.predict_max(x).snr_db;
    multi.predict_all(x, out);
    sink += out[2];
  }
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(multi.predictor(0).size(), 90);
  EXPECT_EQ(single.diagnostics().reallocations, 0);
}

}  // namespace
}  // namespace auvplan::channel
