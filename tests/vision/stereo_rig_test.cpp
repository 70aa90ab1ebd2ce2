#include "auvplan/vision/stereo_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "support/issues.hpp"
#include "support/tolerance.hpp"
#include "vision/opencv_projection.hpp"
#include "vision/rig_geometry.hpp"

namespace auvplan::vision {
namespace {

using test::from_rig;
using test::has_issue;
using test::pixel;
TEST(StereoRigParams, DefaultsAreValid) { EXPECT_TRUE(validate(StereoRigParams{}).empty()); }

TEST(StereoRigParams, ValidateCollectsEveryProblemWithItsPath) {
  StereoRigParams p;
  p.intrinsics.f_px = -1.0;
  p.intrinsics.cy = 480.0;
  p.baseline_h = 0.0;
  p.baseline_v = -0.2;
  p.max_visible_distance = 0.0;
  p.mount_x = std::nan("");
  const Issues issues = validate(p);
  EXPECT_EQ(issues.size(), 6u) << format_issues(issues);
  for (const char* path : {"intrinsics.f_px", "intrinsics.cy", "baseline_h", "baseline_v",
                           "max_visible_distance", "mount_x"})
    EXPECT_TRUE(has_issue(issues, path)) << path;
}

TEST(StereoRigParams, UpsilonMustReachTheCommonFieldOfView) {
  // The apex of the horizontal pair's common view: depth f B / W = 505 * 2 / 640.
  StereoRigParams p;
  p.baseline_h = 2.0;
  p.visible_distance = VisibleDistance::depth;
  p.max_visible_distance = 1.5;
  EXPECT_NEAR(
      common_fov_near_limit(p.intrinsics, StereoPair::horizontal, 2.0, VisibleDistance::depth),
      505.0 * 2.0 / 640.0, test::tol::kDouble);
  EXPECT_TRUE(has_issue(validate(p), "max_visible_distance"));
  p.max_visible_distance = 1.6;
  EXPECT_TRUE(validate(p).empty());
  // Measured as range, the apex (on the centre line for a centred principal
  // point) is at the same distance.
  p.visible_distance = VisibleDistance::range;
  EXPECT_TRUE(validate(p).empty());
}

TEST(StereoRig, ConstructorThrowsConfigErrorNamingTheKeys) {
  StereoRigParams p;
  p.max_visible_distance = -5.0;
  p.intrinsics.cx = 700.0;
  try {
    StereoRig rig(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("max_visible_distance: must be > 0, got -5"), std::string::npos) << what;
    EXPECT_NE(what.find("intrinsics.cx"), std::string::npos) << what;
  }
}

TEST(StereoRig, CameraLayoutAndFrames) {
  const StereoRig rig;
  EXPECT_TRUE(rig.camera_position_body(Camera::a).isApprox(Vec3(0.23, 0.15, 0.0)));
  EXPECT_TRUE(rig.camera_position_body(Camera::b).isApprox(Vec3(0.23, -0.15, 0.0)));
  EXPECT_TRUE(rig.camera_position_body(Camera::c).isApprox(Vec3(0.23, 0.0, 0.1)));
  EXPECT_TRUE(rig.camera_position_body(Camera::d).isApprox(Vec3(0.23, 0.0, -0.1)));
  // A point on the rig's centre line 3 m ahead: right of centre in the left
  // camera A, left of it in B; below centre in the upper camera C, above in D.
  const Vec4 eta(1.0, -2.0, -3.0, 0.4);
  const Vec3 p = from_rig(rig, eta, Vec3(3.0, 0.0, 0.0));
  const double f = 505.0;
  EXPECT_NEAR(pixel(rig, eta, Camera::a, p).x(), 320.0 + f * 0.15 / 3.0, test::tol::kAccumulated);
  EXPECT_NEAR(pixel(rig, eta, Camera::b, p).x(), 320.0 - f * 0.15 / 3.0, test::tol::kAccumulated);
  EXPECT_NEAR(pixel(rig, eta, Camera::a, p).y(), 240.0, test::tol::kAccumulated);
  EXPECT_NEAR(pixel(rig, eta, Camera::c, p).y(), 240.0 + f * 0.1 / 3.0, test::tol::kAccumulated);
  EXPECT_NEAR(pixel(rig, eta, Camera::d, p).y(), 240.0 - f * 0.1 / 3.0, test::tol::kAccumulated);
  EXPECT_NEAR(pixel(rig, eta, Camera::c, p).x(), 320.0, test::tol::kAccumulated);
  // A point to port (body +y) and above appears left and up in every camera.
  const Vec3 q = from_rig(rig, eta, Vec3(3.0, 1.0, 0.5));
  for (const Camera cam : {Camera::a, Camera::b, Camera::c, Camera::d}) {
    EXPECT_LT(pixel(rig, eta, cam, q).x(), 320.0) << to_string(cam);
    EXPECT_LT(pixel(rig, eta, cam, q).y(), 240.0) << to_string(cam);
  }
  EXPECT_TRUE(rig.world_to_rig(eta, q).isApprox(Vec3(3.0, 1.0, 0.5), test::tol::kDouble));
}

TEST(StereoRig, KnownDepthGivesTheRightDisparity) {
  // Rectified pairs: disparity u_A - u_B = f B_H / Z and v_C - v_D = f B_V / Z
  // for every point, so depth is recovered as Z = f B / d.
  const StereoRig rig;
  Rng rng(3);
  const Vec4 eta(0.5, 0.5, -1.0, -1.2);
  for (int i = 0; i < 200; ++i) {
    const double depth = rng.uniform(0.5, 20.0);
    const Vec3 p = from_rig(rig, eta, Vec3(depth, rng.uniform(-3, 3), rng.uniform(-3, 3)));
    const double dh = pixel(rig, eta, Camera::a, p).x() - pixel(rig, eta, Camera::b, p).x();
    const double dv = pixel(rig, eta, Camera::c, p).y() - pixel(rig, eta, Camera::d, p).y();
    EXPECT_NEAR(dh, 505.0 * 0.3 / depth, test::tol::kAccumulated);
    EXPECT_NEAR(dv, 505.0 * 0.2 / depth, test::tol::kAccumulated);
    EXPECT_NEAR(505.0 * 0.3 / dh, depth, 1e-9 * depth * depth);
    // Rows agree in A and B, columns in C and D.
    EXPECT_NEAR(pixel(rig, eta, Camera::a, p).y(), pixel(rig, eta, Camera::b, p).y(),
                test::tol::kAccumulated);
    EXPECT_NEAR(pixel(rig, eta, Camera::c, p).x(), pixel(rig, eta, Camera::d, p).x(),
                test::tol::kAccumulated);
  }
}

TEST(StereoRig, ProjectionIsInvariantToRotatingTheWholeScene) {
  const StereoRig rig;
  const Vec3 r(4.0, -0.7, 0.3);
  const Vec2 ref = pixel(rig, Vec4(0, 0, 0, 0), Camera::b, from_rig(rig, Vec4(0, 0, 0, 0), r));
  for (const double psi : {-3.0, -1.0, 0.5, 2.9}) {
    const Vec4 eta(2.0, -1.0, -0.5, psi);
    EXPECT_LT((pixel(rig, eta, Camera::b, from_rig(rig, eta, r)) - ref).norm(),
              test::tol::kAccumulated);
  }
}

TEST(StereoRig, PointsBehindACameraProjectToNan) {
  const StereoRig rig;
  const Vec4 eta(0, 0, 0, 0);
  const Vec2 px = pixel(rig, eta, Camera::a, Vec3(0.1, 0.0, 0.0));  // behind the bow
  EXPECT_TRUE(std::isnan(px.x()) && std::isnan(px.y()));
}

// Own projection against cv::projectPoints for all cameras, several poses,
// with and without distortion.
void expect_agrees_with_opencv(const StereoRigParams& params, double tol_px) {
  const StereoRig rig(params);
  Rng rng(17);
  for (int trial = 0; trial < 6; ++trial) {
    const Vec4 eta(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-4, 0),
                   rng.uniform(-kPi, kPi));
    Eigen::Matrix3Xd pts(3, 300);
    for (Eigen::Index j = 0; j < pts.cols(); ++j)
      pts.col(j) =
          from_rig(rig, eta, Vec3(rng.uniform(0.5, 8.0), rng.uniform(-4, 4), rng.uniform(-3, 3)));
    for (const Camera cam : {Camera::a, Camera::b, Camera::c, Camera::d}) {
      Eigen::Matrix3Xd own(3, pts.cols());
      rig.project(eta, cam, pts, own);
      const Eigen::Matrix2Xd cv = detail::project_points_opencv(rig, eta, cam, pts);
      int compared = 0;
      for (Eigen::Index j = 0; j < pts.cols(); ++j) {
        if (std::isnan(own(0, j))) continue;  // beyond the fold radius of the lens model
        EXPECT_NEAR(own(0, j), cv(0, j), tol_px);
        EXPECT_NEAR(own(1, j), cv(1, j), tol_px);
        ++compared;
      }
      EXPECT_GT(compared, 250);
    }
  }
}

TEST(StereoRig, ProjectionAgreesWithOpenCvPinhole) {
  expect_agrees_with_opencv(StereoRigParams{}, 1e-6);
}

TEST(StereoRig, ProjectionAgreesWithOpenCvWithDistortion) {
  StereoRigParams p;
  p.intrinsics.k1 = -0.12;
  p.intrinsics.k2 = 0.03;
  p.intrinsics.p1 = 2e-3;
  p.intrinsics.p2 = -1e-3;
  p.intrinsics.cx = 310.5;
  p.intrinsics.cy = 251.25;
  expect_agrees_with_opencv(p, 1e-6);
}

TEST(StereoRig, EnumStringsRoundTrip) {
  for (const ParallaxWindow w :
       {ParallaxWindow::exact, ParallaxWindow::paper, ParallaxWindow::none}) {
    ParallaxWindow back = ParallaxWindow::none;
    ASSERT_TRUE(parse_parallax_window(to_string(w), back));
    EXPECT_EQ(back, w);
  }
  for (const VisibleDistance v : {VisibleDistance::range, VisibleDistance::depth}) {
    VisibleDistance back = VisibleDistance::range;
    ASSERT_TRUE(parse_visible_distance(to_string(v), back));
    EXPECT_EQ(back, v);
  }
  ParallaxWindow w;
  EXPECT_FALSE(parse_parallax_window("Paper", w));
  VisibleDistance v;
  EXPECT_FALSE(parse_visible_distance("", v));
}

TEST(StereoRig, WindowSelection) {
  StereoRigParams p;
  p.window = ParallaxWindow::paper;
  const PairBounds paper = StereoRig(p).window(StereoPair::horizontal);
  const PairBounds expect = paper_bounds(p.intrinsics, StereoPair::horizontal, 0.3, 5.0);
  EXPECT_EQ(paper.p_min, expect.p_min);
  EXPECT_EQ(paper.p_max, expect.p_max);
  p.window = ParallaxWindow::none;
  EXPECT_TRUE(std::isinf(StereoRig(p).window(StereoPair::vertical).p_max));
  // With distortion the closed-form window does not hold: exact acts as none.
  p.window = ParallaxWindow::exact;
  p.intrinsics.k1 = -0.1;
  EXPECT_TRUE(std::isinf(StereoRig(p).window(StereoPair::horizontal).p_min));
}

}  // namespace
}  // namespace auvplan::vision
