// The hot paths allocate nothing, counted with tests/support/alloc_counter.hpp: operator new
// and, since Eigen allocates through malloc rather than operator new, the C allocators.
#include <gtest/gtest.h>

#include <vector>

#include "auvplan/vision/parallax.hpp"
#include "auvplan/vision/sonar.hpp"
#include "support/alloc_counter.hpp"
#include "vision/surface_points.hpp"

namespace auvplan::vision {
namespace {

TEST(NoAllocation, CounterSeesNewAndMalloc) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  // The counter must be able to fail the test below.
  test::AllocationCounter counter;
  auto* v = new std::vector<int>(100);
  delete v;
  const std::size_t news = counter.news(), all_after_new = counter.count();
  EXPECT_GE(news, 2u);
  {
    Eigen::MatrixXd m(50, 50);
    m.setZero();
    EXPECT_EQ(m.sum(), 0.0);
  }
  EXPECT_GE(counter.count() - all_after_new, 1u);  // Eigen's heap storage
  EXPECT_GE(all_after_new, 2u);                    // count() includes operator new
}

TEST(NoAllocation, ParallaxProjectionAndSonarDoNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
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

  test::AllocationCounter counter;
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
  const std::size_t new_calls = counter.news(), malloc_calls = counter.mallocs();
  EXPECT_EQ(new_calls, 0u);
  EXPECT_EQ(malloc_calls, 0u);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace auvplan::vision
