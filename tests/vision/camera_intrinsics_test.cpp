#include "auvplan/vision/camera_intrinsics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvplan/core/rng.hpp"
#include "support/issues.hpp"
#include "support/tolerance.hpp"
#include "vision/opencv_projection.hpp"

namespace auvplan::vision {
namespace {

using test::has_issue;
CameraIntrinsics distorted() {
  CameraIntrinsics k;
  k.k1 = -0.21;
  k.k2 = 0.05;
  k.p1 = 1.5e-3;
  k.p2 = -8e-4;
  return k;
}

TEST(CameraIntrinsics, DefaultsAreValid) { EXPECT_TRUE(validate(CameraIntrinsics{}).empty()); }

TEST(CameraIntrinsics, ValidateCollectsEveryProblemWithItsPath) {
  CameraIntrinsics k;
  k.f_px = 0.0;
  k.cx = 640.0;  // on the right edge: not strictly inside
  k.cy = -1.0;
  k.k2 = std::numeric_limits<double>::quiet_NaN();
  const Issues issues = validate(k);
  EXPECT_EQ(issues.size(), 4u);
  EXPECT_TRUE(has_issue(issues, "f_px"));
  EXPECT_TRUE(has_issue(issues, "cx"));
  EXPECT_TRUE(has_issue(issues, "cy"));
  EXPECT_TRUE(has_issue(issues, "k2"));
  EXPECT_NE(format_issues(issues).find("f_px: must be > 0, got 0"), std::string::npos);
}

TEST(CameraIntrinsics, ValidateRejectsBadSizesAndPrincipalPointOnTheBorder) {
  CameraIntrinsics k;
  k.width = 0;
  k.height = -4;
  EXPECT_TRUE(has_issue(validate(k), "width"));
  EXPECT_TRUE(has_issue(validate(k), "height"));
  CameraIntrinsics c;
  c.cx = 0.0;
  EXPECT_TRUE(has_issue(validate(c), "cx"));
  c.cx = 1e-9;
  EXPECT_FALSE(has_issue(validate(c), "cx"));
  c.f_px = -500.0;
  EXPECT_TRUE(has_issue(validate(c), "f_px"));
}

TEST(CameraIntrinsics, PinholePixelsWithoutDistortion) {
  const CameraIntrinsics k;
  const Vec2 px = normalized_to_pixel(k, Vec2(0.1, -0.2));
  EXPECT_DOUBLE_EQ(px.x(), 320.0 + 50.5);
  EXPECT_DOUBLE_EQ(px.y(), 240.0 - 101.0);
  EXPECT_TRUE((pixel_to_normalized(k, px) - Vec2(0.1, -0.2)).norm() < 1e-15);
}

TEST(CameraIntrinsics, UndistortInvertsDistortRandomly) {
  const CameraIntrinsics k = distorted();
  const double r2_max = monotone_radius_sq(k);
  Rng rng(11);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 xn(rng.uniform(-0.8, 0.8), rng.uniform(-0.6, 0.6));
    if (xn.squaredNorm() > 0.9 * r2_max) continue;
    worst = std::max(worst, (pixel_to_normalized(k, normalized_to_pixel(k, xn)) - xn).norm());
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(CameraIntrinsics, UndistortMatchesOpenCv) {
  const CameraIntrinsics k = distorted();
  Rng rng(5);
  Eigen::Matrix2Xd px(2, 500);
  for (Eigen::Index j = 0; j < px.cols(); ++j)
    px.col(j) = Vec2(rng.uniform(0, 640), rng.uniform(0, 480));
  const Eigen::Matrix2Xd cv_norm = detail::undistort_pixels_opencv(k, px);
  double worst = 0.0;
  for (Eigen::Index j = 0; j < px.cols(); ++j)
    worst = std::max(worst, (pixel_to_normalized(k, px.col(j)) - cv_norm.col(j)).norm());
  // OpenCV iterates a fixed point to its own tolerance; agreement to 1e-9 in
  // normalized units is 5e-7 px.
  EXPECT_LT(worst, 1e-9);
}

TEST(CameraIntrinsics, MonotoneRadiusIsTheFirstTurningPointOfTheRadialMap) {
  CameraIntrinsics k;
  EXPECT_TRUE(std::isinf(monotone_radius_sq(k)));
  k.k1 = -0.2;
  EXPECT_NEAR(monotone_radius_sq(k), 1.0 / 0.6, test::tol::kRoundoff);
  k.k2 = -0.05;  // 1 - 0.6 s - 0.25 s^2 = 0
  const double s = monotone_radius_sq(k);
  EXPECT_NEAR(1.0 + 3.0 * k.k1 * s + 5.0 * k.k2 * s * s, 0.0, test::tol::kShortChain);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0 / 0.6);
  k.k1 = 0.1;
  k.k2 = 0.02;  // increasing everywhere
  EXPECT_TRUE(std::isinf(monotone_radius_sq(k)));
  k.k1 = -0.5;
  k.k2 = 0.1;  // 1 - 1.5 s + 0.5 s^2 = 0 at s = 1 and s = 2: the first one
  EXPECT_NEAR(monotone_radius_sq(k), 1.0, test::tol::kShortChain);
}

}  // namespace
}  // namespace auvplan::vision
