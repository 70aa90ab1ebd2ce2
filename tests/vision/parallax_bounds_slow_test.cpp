// Corollary 2 at full resolution: every pixel of the gridded camera, and a
// million uniformly random points that never exceed the bounds.
#include <gtest/gtest.h>

#include "auvplan/core/rng.hpp"
#include "auvplan/vision/parallax.hpp"
#include "vision/bounds_brute_force.hpp"

namespace auvplan::vision {
namespace {

TEST(ParallaxBoundsSlow, EveryPixelGridMatchesExactBounds) {
  for (const VisibleDistance mode : {VisibleDistance::range, VisibleDistance::depth}) {
    StereoRigParams p;
    p.intrinsics.cx = 301.5;
    p.intrinsics.cy = 255.0;
    p.visible_distance = mode;
    const StereoRig rig(p);
    for (const StereoPair pair : {StereoPair::horizontal, StereoPair::vertical}) {
      const double b = pair == StereoPair::horizontal ? p.baseline_h : p.baseline_v;
      const PairBounds exact = exact_bounds(p.intrinsics, pair, b, p.max_visible_distance, mode);
      const test::PairExtremes brute = test::brute_force_extremes(rig, pair, 641, 481, 12);
      EXPECT_GE(brute.p_min, exact.p_min - 1e-12);
      constexpr double kGridTol = 1e-7;  // the brute-force grid cannot hit the extremum exactly
      EXPECT_LT(brute.p_min - exact.p_min, kGridTol);
      EXPECT_LE(brute.p_max, exact.p_max + 1e-12);
      EXPECT_LT(exact.p_max - brute.p_max, kGridTol);
    }
  }
}

TEST(ParallaxBoundsSlow, RandomPointsStayInsideExactBounds) {
  for (const VisibleDistance mode : {VisibleDistance::range, VisibleDistance::depth}) {
    StereoRigParams p;
    p.visible_distance = mode;
    p.window = ParallaxWindow::none;
    const StereoRig rig(p);
    const PairBounds bh =
        exact_bounds(p.intrinsics, StereoPair::horizontal, p.baseline_h, 5.0, mode);
    const PairBounds bv = exact_bounds(p.intrinsics, StereoPair::vertical, p.baseline_v, 5.0, mode);
    Rng rng(12345);
    long seen = 0;
    for (int i = 0; i < 1000000; ++i) {
      const Vec3 q(rng.uniform(0.2, 5.5), rng.uniform(-4, 4), rng.uniform(-3, 3));
      const PointParallax pp = point_parallax(rig, Vec4::Zero(), q);
      if (pp.visible_h) {
        ++seen;
        ASSERT_GE(pp.p_h, bh.p_min);
        ASSERT_LE(pp.p_h, bh.p_max);
      }
      if (pp.visible_v) {
        ASSERT_GE(pp.p_v, bv.p_min);
        ASSERT_LE(pp.p_v, bv.p_max);
      }
    }
    EXPECT_GT(seen, 100000);
  }
}

}  // namespace
}  // namespace auvplan::vision
