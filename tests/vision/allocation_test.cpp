// The hot paths allocate nothing: a counting global operator new and, since
// Eigen allocates through malloc rather than operator new, counting malloc
// family functions that forward to glibc's own (__libc_*). The interposition is
// skipped under AddressSanitizer, which owns malloc itself.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "auvplan/vision/parallax.hpp"
#include "auvplan/vision/sonar.hpp"
#include "vision/surface_points.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define AUVPLAN_COUNT_MALLOC 0
#else
#define AUVPLAN_COUNT_MALLOC 1
#endif

namespace {
std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};
// Out of line so that GCC's -Wmismatched-new-delete does not see free() paired
// with operator new once everything is inlined.
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t n) {
  ++g_new_calls;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  ++g_new_calls;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_new_calls;
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }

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
  return *out ? 0 : 12;  // ENOMEM
}
}
#endif

namespace auvplan::vision {
namespace {

TEST(Allocation, CountersSeeAllocations) {
  // The counters must be able to fail the test below.
  const long n0 = g_new_calls.load(), m0 = g_malloc_calls.load();
  auto* v = new std::vector<int>(100);
  delete v;
  EXPECT_GE(g_new_calls.load() - n0, 2);
  const long m1 = g_malloc_calls.load();
  {
    Eigen::MatrixXd m(50, 50);
    m.setZero();
    EXPECT_EQ(m.sum(), 0.0);
  }
  if (AUVPLAN_COUNT_MALLOC) {
    EXPECT_GE(g_malloc_calls.load() - m1, 1);  // Eigen's heap storage
    EXPECT_GE(m1 - m0, 2);                     // operator new forwards to malloc
  }
}

TEST(Allocation, ParallaxProjectionAndSonarDoNotAllocate) {
  const StereoRig rig;
  StereoRigParams dp;
  dp.intrinsics.k1 = -0.1;
  const StereoRig distorted(dp);
  const Sonar sonar;
  std::vector<ObstacleShape> world{ObstacleShape::sphere(Vec3(3, 7, -1.3), 1.0),
                                   ObstacleShape::sphere(Vec3(8, 3, -0.3), 1.2),
                                   ObstacleShape::column(Vec3(5, 5, -4), 1.0, 1.7),
                                   ObstacleShape::column(Vec3(8, 3, -4), 1.2, 1.5)};
  std::vector<Eigen::Matrix3Xd> points;
  for (const ObstacleShape& s : world) points.push_back(test::surface_points(s));
  Eigen::Matrix3Xd big = Eigen::Matrix3Xd::Random(3, 1500) * 4.0;  // several blocks
  ParallaxWorkspace ws;
  std::vector<ObstacleParallax> out(points.size() + 1);
  Eigen::Matrix3Xd pixels(3, big.cols());
  const Vec4 eta(4.0, 4.0, -2.0, 0.7);
  compute_parallax(rig, eta, points[0], ws, out[0]);  // warm-up

  const long n0 = g_new_calls.load(), m0 = g_malloc_calls.load();
  double sink = 0.0;
  for (int rep = 0; rep < 50; ++rep) {
    for (std::size_t i = 0; i < points.size(); ++i)
      compute_parallax(rig, eta, points[i], ws, out[i]);
    compute_parallax(distorted, eta, big, ws, out.back());
    compute_parallax(rig, eta, big.middleCols(100, 700), ws, out.back());
    sink += parallax_sum(out);
    sink += sonar.measure(eta, world).range;
    sink += point_parallax(rig, eta, big.col(rep)).theta_h;
    rig.project(eta, Camera::c, big, pixels);
    distorted.project(eta, Camera::b, big, pixels);
  }
  const long new_calls = g_new_calls.load() - n0, malloc_calls = g_malloc_calls.load() - m0;
  EXPECT_EQ(new_calls, 0);
  EXPECT_EQ(malloc_calls, 0);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace auvplan::vision
