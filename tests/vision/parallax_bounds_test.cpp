#include "auvplan/vision/parallax_bounds.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/vision/parallax.hpp"
#include "support/tolerance.hpp"
#include "vision/bounds_brute_force.hpp"

namespace auvplan::vision {
namespace {

StereoRigParams rig_params(double cx, double cy, VisibleDistance mode,
                           ParallaxWindow window = ParallaxWindow::exact) {
  StereoRigParams p;
  p.intrinsics.cx = cx;
  p.intrinsics.cy = cy;
  p.visible_distance = mode;
  p.window = window;
  return p;
}

double baseline(const StereoRigParams& p, StereoPair pair) {
  return pair == StereoPair::horizontal ? p.baseline_h : p.baseline_v;
}

// Corollary 2, corrected: the closed-form infimum and supremum of P are the
// extremes of a dense brute-force search over the common field of view, for
// both readings of Upsilon, both pairs, centred and off-centre principal points.
TEST(ParallaxBounds, ExactBoundsAreTheBruteForceExtremes) {
  const double centres[3][2] = {{320.0, 240.0}, {250.0, 200.0}, {410.0, 300.0}};
  for (const auto& c : centres) {
    for (const VisibleDistance mode : {VisibleDistance::range, VisibleDistance::depth}) {
      const StereoRigParams p = rig_params(c[0], c[1], mode);
      const StereoRig rig(p);
      for (const StereoPair pair : {StereoPair::horizontal, StereoPair::vertical}) {
        SCOPED_TRACE(testing::Message() << "cx " << c[0] << " cy " << c[1] << " " << to_string(mode)
                                        << " " << (pair == StereoPair::horizontal ? "H" : "V"));
        const PairBounds exact = exact_bounds(p.intrinsics, pair, baseline(p, pair), 5.0, mode);
        const test::PairExtremes brute = test::brute_force_extremes(rig, pair, 41, 31, 10);
        ASSERT_GT(brute.visible, 1000);
        EXPECT_GE(brute.p_min, exact.p_min - 1e-12);
        constexpr double kGridTol = 1e-7;  // the brute-force grid cannot hit the extremum exactly
        EXPECT_LT(brute.p_min - exact.p_min, kGridTol);
        EXPECT_LE(brute.p_max, exact.p_max + 1e-12);
        EXPECT_LT(exact.p_max - brute.p_max, kGridTol);
      }
    }
  }
}

// The paper's closed form is exact under its assumptions: Upsilon measured as
// depth, points on the pair's own plane only, principal point centred.
TEST(ParallaxBounds, PaperBoundsHoldOnThePairPlaneWithUpsilonAsDepth) {
  const StereoRigParams p = rig_params(320.0, 240.0, VisibleDistance::depth);
  const StereoRig rig(p);
  for (const StereoPair pair : {StereoPair::horizontal, StereoPair::vertical}) {
    const PairBounds paper = paper_bounds(p.intrinsics, pair, baseline(p, pair), 5.0);
    const test::PairExtremes plane =
        test::brute_force_extremes(rig, pair, 81, 81, 12, /*plane_only=*/true);
    constexpr double kGridTol = 1e-7;  // the brute-force grid cannot hit the extremum exactly
    EXPECT_NEAR(plane.p_min, paper.p_min, kGridTol);
    EXPECT_NEAR(plane.p_max, paper.p_max, kGridTol);
  }
}

// What we found, as golden numbers (computed independently in Python from the
// same formulas and confirmed by brute force) for the default rig
// (f = 505, 640 x 480, B_H = 0.3, Upsilon = 5).
TEST(ParallaxBounds, PaperVersusExactNumbers) {
  const CameraIntrinsics k;
  const PairBounds paper = paper_bounds(k, StereoPair::horizontal, 0.3, 5.0);
  const PairBounds range =
      exact_bounds(k, StereoPair::horizontal, 0.3, 5.0, VisibleDistance::range);
  const PairBounds depth =
      exact_bounds(k, StereoPair::horizontal, 0.3, 5.0, VisibleDistance::depth);
  EXPECT_NEAR(paper.p_min, 2.011982834703188, test::tol::kDouble);
  EXPECT_NEAR(range.p_min, 2.011982834703188, test::tol::kDouble);  // centred principal point: same
  EXPECT_NEAR(paper.p_max, 3.0976169280893133, test::tol::kDouble);
  EXPECT_NEAR(range.p_max, 3.090112678032519, test::tol::kDouble);  // paper too loose by 7.5e-3 rad
  EXPECT_NEAR(depth.p_max, 3.0998198051468564,
              test::tol::kDouble);  // paper too tight by 2.2e-3 rad (corners)
  // Off-centre principal point (cx = 250): the paper's P_min is 0.198 rad too
  // high, so it zeroes the largest parallaxes (those above 52.7 deg); its P_max
  // (range reading) is 9.8e-4 rad too low.
  CameraIntrinsics off;
  off.cx = 250.0;
  const PairBounds paper_off = paper_bounds(off, StereoPair::horizontal, 0.3, 5.0);
  const PairBounds range_off =
      exact_bounds(off, StereoPair::horizontal, 0.3, 5.0, VisibleDistance::range);
  EXPECT_NEAR(paper_off.p_min, 2.2222339018662476, test::tol::kDouble);
  EXPECT_NEAR(range_off.p_min, 2.024306521467321, test::tol::kDouble);
  EXPECT_NEAR(paper_off.p_max, 3.0922650607794986, test::tol::kDouble);
  EXPECT_NEAR(range_off.p_max, 3.0932420020375417, test::tol::kDouble);
}

TEST(ParallaxBounds, PaperWindowZeroesVisiblePointsWhenThePrincipalPointIsOffCentre) {
  const StereoRig paper(rig_params(250.0, 240.0, VisibleDistance::range, ParallaxWindow::paper));
  const StereoRig exact(rig_params(250.0, 240.0, VisibleDistance::range, ParallaxWindow::exact));
  const Vec4 eta = Vec4::Zero();
  // Near the apex: in A's image at u = 630 (s = f B / u ahead) and 10% farther.
  const double s = 1.1 * 505.0 * 0.3 / 630.0;
  const Vec3 near = Vec3(0.23, 0.15, 0.0) + s * Vec3(1.0, -(630.0 - 250.0) / 505.0, 0.0);
  const PointParallax pe = point_parallax(exact, eta, near), pp = point_parallax(paper, eta, near);
  ASSERT_TRUE(pe.visible_h && pp.visible_h);
  EXPECT_GT(pe.theta_h, 0.9);
  EXPECT_EQ(pp.theta_h, 0.0);
  // At the far range edge on the wide side of the image (range 4.999 m).
  const Vec3 dir = Vec3(1.0, -(639.0 - 250.0) / 505.0, 0.0);
  double lo = 1.0, hi = 6.0;  // depth of the range-4.999 point on A's ray through u = 639
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((Vec3(0, 0.15, 0) + mid * dir).norm() < 4.999 ? lo : hi) = mid;
  }
  const Vec3 far = Vec3(0.23, 0.15, 0.0) + lo * dir;
  ASSERT_TRUE(point_parallax(exact, eta, far).visible_h);
  EXPECT_GT(point_parallax(exact, eta, far).theta_h, 0.0);
  EXPECT_EQ(point_parallax(paper, eta, far).theta_h, 0.0);
}

TEST(ParallaxBounds, ExactWindowNeverZeroesAVisiblePoint) {
  for (const VisibleDistance mode : {VisibleDistance::range, VisibleDistance::depth}) {
    const StereoRig rig(rig_params(280.0, 260.0, mode));
    Rng rng(4);
    long visible = 0;
    for (int i = 0; i < 100000; ++i) {
      const Vec3 p(rng.uniform(0.2, 5.5), rng.uniform(-3.5, 3.5), rng.uniform(-3, 3));
      const PointParallax pp = point_parallax(rig, Vec4::Zero(), p);
      if (pp.visible_h) {
        ++visible;
        EXPECT_EQ(pp.theta_h, kPi - pp.p_h);
      }
      if (pp.visible_v) {
        EXPECT_EQ(pp.theta_v, kPi - pp.p_v);
      }
    }
    EXPECT_GT(visible, 10000);
  }
}

TEST(ParallaxBounds, NearLimitIsTheApexOfTheCommonView) {
  // Just beyond the apex a point is seen by both cameras, just before it is not.
  const CameraIntrinsics k;
  const double z = common_fov_near_limit(k, StereoPair::horizontal, 0.3, VisibleDistance::depth);
  EXPECT_NEAR(z, 505.0 * 0.3 / 640.0, test::tol::kRoundoff);
  const StereoRig rig;
  const Vec3 m(0.23, 0.0, 0.0);
  EXPECT_TRUE(point_parallax(rig, Vec4::Zero(), m + Vec3(1.001 * z, 0, 0)).visible_h);
  EXPECT_FALSE(point_parallax(rig, Vec4::Zero(), m + Vec3(0.999 * z, 0, 0)).visible_h);
  // Off-centre: the apex moves sideways and the range reading exceeds the depth.
  CameraIntrinsics off;
  off.cx = 200.0;
  EXPECT_GT(common_fov_near_limit(off, StereoPair::horizontal, 0.3, VisibleDistance::range),
            common_fov_near_limit(off, StereoPair::horizontal, 0.3, VisibleDistance::depth));
}

}  // namespace
}  // namespace auvplan::vision
