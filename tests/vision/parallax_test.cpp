#include "auvplan/vision/parallax.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/vision/sonar.hpp"
#include "support/tolerance.hpp"
#include "vision/rig_geometry.hpp"
#include "vision/surface_points.hpp"

namespace auvplan::vision {
namespace {

using test::from_rig;
using test::pixel;
Vec3 camera_world(const StereoRig& rig, const Vec4& eta, Camera cam) {
  const Vec3 b = rig.camera_position_body(cam);
  const double c = std::cos(eta(3)), s = std::sin(eta(3));
  return Vec3(eta(0) + c * b.x() - s * b.y(), eta(1) + s * b.x() + c * b.y(), eta(2) + b.z());
}

// The angle a baseline subtends at p, straight from 3-D geometry.
double vergence(const Vec3& p, const Vec3& cam1, const Vec3& cam2) {
  const Vec3 a = cam1 - p, b = cam2 - p;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

ObstacleParallax parallax_of(const StereoRig& rig, const Vec4& eta, const Eigen::Matrix3Xd& pts) {
  ParallaxWorkspace ws;
  ObstacleParallax out;
  compute_parallax(rig, eta, pts, ws, out);
  return out;
}

// ---- angles (13)-(17) -------------------------------------------------------

TEST(ParallaxAngles, PaperExperimentGolden) {
  // Sec. IV-B: the obstacle centre at (278, 158) in the left camera and
  // (183, 205) in the right; the paper reports theta_A = 94.7 deg, theta_B =
  // 74.9 deg, theta_H = 10.4 deg. With f = 505 px and (X_o, Y_o) = (320, 240) the
  // signed angles give 94.69, 74.86, 10.45 deg. The absolute offsets of (10)
  // would give theta_A = 85.31 deg < 90, so the paper used the signed form.
  const CameraIntrinsics k;
  const PairAngles a = horizontal_angles(k, Vec2(278, 158), Vec2(183, 205));
  // The paper prints one decimal; our 94.69, 74.86, 10.45 are within 0.06.
  constexpr double kPaperRounding = 0.06;
  EXPECT_NEAR(rad_to_deg(a.first), 94.7, kPaperRounding);
  EXPECT_NEAR(rad_to_deg(a.second), 74.9, kPaperRounding);
  EXPECT_NEAR(rad_to_deg(kPi - a.first - a.second), 10.4, kPaperRounding);
  constexpr double kQuoted2Decimals = 0.01;  // 85.31 is quoted to two decimals
  EXPECT_NEAR(rad_to_deg(std::atan(std::hypot(505.0, 82.0) / 42.0)), 85.31, kQuoted2Decimals);
}

TEST(ParallaxAngles, SignedAnglesAgreeWithEq13BetweenTheAxesOnly) {
  const CameraIntrinsics k;
  const double f = k.f_px;
  // Between the optical axes (dx_A > 0, dx_B < 0): both below pi/2 and equal to
  // arctan(f_ij / |d|) of (11)-(14).
  const PairAngles in = horizontal_angles(k, Vec2(350, 200), Vec2(300, 200));
  EXPECT_NEAR(in.first, std::atan(std::hypot(f, 40.0) / 30.0), test::tol::kShortChain);
  EXPECT_NEAR(in.second, std::atan(std::hypot(f, 40.0) / 20.0), test::tol::kShortChain);
  // Left of both axes: theta_A exceeds pi/2 (eq. (13) would fold it back).
  const PairAngles out = horizontal_angles(k, Vec2(300, 200), Vec2(250, 200));
  EXPECT_NEAR(out.first, kPi - std::atan(std::hypot(f, 40.0) / 20.0), test::tol::kShortChain);
  // On the principal column, eq. (13)'s "else pi/2".
  EXPECT_NEAR(horizontal_angles(k, Vec2(320, 100), Vec2(300, 100)).first, 0.5 * kPi,
              test::tol::kRoundoff);
  // Vertical pair: C above D, baseline C -> D is +v (down).
  const PairAngles v = vertical_angles(k, Vec2(330, 260), Vec2(330, 230));
  EXPECT_NEAR(v.first, std::atan(std::hypot(f, 10.0) / 20.0), test::tol::kShortChain);
  EXPECT_NEAR(v.second, std::atan(std::hypot(f, 10.0) / 10.0), test::tol::kShortChain);
}

TEST(ParallaxAngles, WindowOfEq17) {
  const PairBounds w{2.0, 3.0};
  EXPECT_DOUBLE_EQ(windowed_parallax({1.0, 1.5}, w), kPi - 2.5);
  EXPECT_DOUBLE_EQ(windowed_parallax({1.0, 1.0}, w), kPi - 2.0);
  EXPECT_EQ(windowed_parallax({1.0, 0.99}, w), 0.0);
  EXPECT_EQ(windowed_parallax({1.5, 1.6}, w), 0.0);
}

// ---- point parallax: geometry ----------------------------------------------

TEST(PointParallax, EqualsTheVergenceAngleFromGeometry) {
  // Property: for random poses and random points visible to a pair, the
  // parallax from projected pixels is the angle between P - camera1 and
  // P - camera2.
  StereoRigParams params;
  params.window = ParallaxWindow::none;
  for (const bool distort : {false, true}) {
    if (distort) {
      params.intrinsics.k1 = -0.1;
      params.intrinsics.k2 = 0.02;
      params.intrinsics.p1 = 1e-3;
      params.intrinsics.p2 = 5e-4;
    }
    const StereoRig rig(params);
    Rng rng(distort ? 2 : 1);
    int n_h = 0, n_v = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec4 eta(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-5, 0),
                     rng.uniform(-kPi, kPi));
      const Vec3 p = from_rig(
          rig, eta, Vec3(rng.uniform(0.2, 5.0), rng.uniform(-3, 3), rng.uniform(-2.5, 2.5)));
      const PointParallax pp = point_parallax(rig, eta, p);
      if (pp.visible_h) {
        ++n_h;
        EXPECT_NEAR(
            pp.theta_h,
            vergence(p, camera_world(rig, eta, Camera::a), camera_world(rig, eta, Camera::b)),
            test::tol::kAccumulated);
      }
      if (pp.visible_v) {
        ++n_v;
        EXPECT_NEAR(
            pp.theta_v,
            vergence(p, camera_world(rig, eta, Camera::c), camera_world(rig, eta, Camera::d)),
            test::tol::kAccumulated);
      }
    }
    EXPECT_GT(n_h, 1000);
    EXPECT_GT(n_v, 1000);
  }
}

TEST(Triangulate, RecoversTheRigFramePointFromItsTwoPixels) {
  // Property: a random point's pixels in A and B (C and D), distorted, triangulate back to
  // the point in the rig frame; pixels swapped across the baseline meet behind the rig.
  StereoRigParams params;
  params.intrinsics.k1 = -0.1;
  params.intrinsics.k2 = 0.02;
  params.intrinsics.p1 = 1e-3;
  const StereoRig rig(params);
  Rng rng(7);
  const Vec4 eta(1.0, -2.0, -3.0, 0.4);
  for (int i = 0; i < 500; ++i) {
    const Vec3 r(rng.uniform(0.5, 6.0), rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0));
    const Vec3 p = from_rig(rig, eta, r);
    const Vec2 a = pixel(rig, eta, Camera::a, p), b = pixel(rig, eta, Camera::b, p);
    const Vec2 c = pixel(rig, eta, Camera::c, p), d = pixel(rig, eta, Camera::d, p);
    const Vec3 from_h = triangulate(rig, StereoPair::horizontal, a, b);
    const Vec3 from_v = triangulate(rig, StereoPair::vertical, c, d);
    // The undistortion iterates, so a few micrometres per metre of range.
    EXPECT_LT((from_h - r).norm(), 1e-5 * r.squaredNorm()) << r.transpose();
    EXPECT_LT((from_v - r).norm(), 1e-5 * r.squaredNorm()) << r.transpose();
    EXPECT_TRUE(triangulate(rig, StereoPair::horizontal, b, a).hasNaN());
    EXPECT_TRUE(triangulate(rig, StereoPair::vertical, d, c).hasNaN());
  }
  // The same pixel in both cameras: zero disparity, a point at infinity.
  EXPECT_TRUE(triangulate(rig, StereoPair::horizontal, Vec2(160, 120), Vec2(160, 120)).hasNaN());
}

TEST(PointParallax, FallsWithDistanceAndTendsToBaselineOverRange) {
  const StereoRig rig([] {
    StereoRigParams p;
    p.max_visible_distance = 100.0;
    return p;
  }());
  const Vec4 eta(1.0, 2.0, -3.0, 0.3);
  const double b = 0.3;
  double last = kPi;
  for (double z = 0.3; z <= 30.0; z *= 1.1) {
    const PointParallax pp = point_parallax(rig, eta, from_rig(rig, eta, Vec3(z, 0.0, 0.0)));
    ASSERT_TRUE(pp.visible_h);
    EXPECT_LT(pp.theta_h, last);
    EXPECT_NEAR(pp.theta_h, 2.0 * std::atan(0.5 * b / z), test::tol::kDouble);
    last = pp.theta_h;
  }
  const double z = 100.0 * b;
  const double theta = point_parallax(rig, eta, from_rig(rig, eta, Vec3(z, 0.0, 0.0))).theta_h;
  // At z = 100 b the small-angle error of 2 atan(b / 2z) is (b / z)^2 / 12 ~ 1e-5.
  constexpr double kSmallAngleTol = 1e-3;
  EXPECT_LT(std::abs(theta - b / z) / (b / z), kSmallAngleTol);
  // The same along an off-axis ray: monotone decrease with range.
  last = kPi;
  for (double r = 1.0; r <= 40.0; r *= 1.2) {
    const PointParallax pp =
        point_parallax(rig, eta, from_rig(rig, eta, r * Vec3(0.9, 0.3, -0.2).normalized()));
    ASSERT_TRUE(pp.visible_h) << r;
    EXPECT_LT(pp.theta_h, last);
    last = pp.theta_h;
  }
}

TEST(PointParallax, IsBoundedByTheWindow) {
  // 0 <= theta <= pi - P_min for every point, visible or not.
  const StereoRig rig;
  const double cap_h =
      kPi - exact_bounds(rig.intrinsics(), StereoPair::horizontal, 0.3, 5.0, VisibleDistance::range)
                .p_min;
  const double cap_v =
      kPi -
      exact_bounds(rig.intrinsics(), StereoPair::vertical, 0.2, 5.0, VisibleDistance::range).p_min;
  Rng rng(8);
  const Vec4 eta(0, 0, -2, 0.2);
  double max_h = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p =
        from_rig(rig, eta, Vec3(rng.uniform(-1, 6), rng.uniform(-4, 4), rng.uniform(-4, 4)));
    const PointParallax pp = point_parallax(rig, eta, p);
    EXPECT_GE(pp.theta_h, 0.0);
    EXPECT_LE(pp.theta_h, cap_h);
    EXPECT_GE(pp.theta_v, 0.0);
    EXPECT_LE(pp.theta_v, cap_v);
    max_h = std::max(max_h, pp.theta_h);
  }
  EXPECT_GT(max_h, 0.2);
}

TEST(PointParallax, WiderBaselineGivesLargerParallax) {
  // Property over random points seen by both rigs: theta grows with B.
  // tan(theta) = B d / (r^2 - B^2/4), d the distance to the baseline line and r
  // the range from the rig centre.
  StereoRigParams narrow, wide;
  narrow.baseline_h = 1.0;  // Fig. 10(g): a 1 m wide vehicle
  wide.baseline_h = 2.0;    // Fig. 10(h): 2 m
  narrow.window = wide.window = ParallaxWindow::none;
  const StereoRig rn(narrow), rw(wide);
  Rng rng(21);
  int compared = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec4 eta(rng.uniform(-3, 3), rng.uniform(-3, 3), -2.0, rng.uniform(-kPi, kPi));
    const Vec3 p =
        from_rig(rn, eta, Vec3(rng.uniform(1.5, 5.0), rng.uniform(-2, 2), rng.uniform(-1.5, 1.5)));
    const PointParallax a = point_parallax(rn, eta, p), b = point_parallax(rw, eta, p);
    if (!a.visible_h || !b.visible_h) continue;
    ++compared;
    EXPECT_GT(b.theta_h, a.theta_h);
  }
  EXPECT_GT(compared, 1000);
}

// ---- visibility rules ---------------------------------------------------------

TEST(PointParallax, VisibilityRules) {
  const StereoRig rig;  // Upsilon = 5 m measured as range from the rig centre
  const Vec4 eta(2.0, 1.0, -1.0, 0.8);
  auto at = [&](double x, double y, double z) {
    return point_parallax(rig, eta, from_rig(rig, eta, Vec3(x, y, z)));
  };
  // Straight ahead at 4 m: seen by both pairs.
  EXPECT_TRUE(at(4.0, 0.0, 0.0).visible_h);
  EXPECT_TRUE(at(4.0, 0.0, 0.0).visible_v);
  EXPECT_GT(at(4.0, 0.0, 0.0).theta_h, 0.0);
  // Behind the cameras, even if in range.
  EXPECT_FALSE(at(-0.5, 0.0, 0.0).visible_h);
  EXPECT_EQ(at(-0.5, 0.0, 0.0).theta_v, 0.0);
  // Beyond Upsilon on the axis.
  EXPECT_FALSE(at(5.01, 0.0, 0.0).visible_h);
  EXPECT_EQ(at(5.01, 0.0, 0.0).theta_h, 0.0);
  EXPECT_TRUE(at(4.99, 0.0, 0.0).visible_h);
  // Outside the image: far to the side (65 deg field of view), or above it.
  EXPECT_FALSE(at(2.0, 2.0, 0.0).visible_h);
  EXPECT_FALSE(at(2.0, 0.0, 1.5).visible_v);
  // Inside A's image but not B's: left of B's left image edge (x_B / z < -cx/f).
  // At depth 1 m, B's edge is at lateral -0.15 + 0.634 = 0.484, A's at 0.784.
  const PointParallax only_a = at(1.0, 0.6, 0.0);
  EXPECT_FALSE(only_a.visible_h);
  EXPECT_TRUE(in_image(rig.intrinsics(),
                       pixel(rig, eta, Camera::a, from_rig(rig, eta, Vec3(1.0, 0.6, 0.0)))));
  // Nearer than the apex of the common view (0.237 m): no camera pair sees it.
  EXPECT_FALSE(at(0.2, 0.0, 0.0).visible_h);
}

TEST(PointParallax, RangeAndDepthReadingsOfUpsilon) {
  // Depth 4.5 m but range 5.4 m: inside Upsilon = 5 m only when it is read as depth.
  StereoRigParams p;
  const Vec3 r(4.5, 2.0, 2.0);
  const StereoRig by_range(p);
  p.visible_distance = VisibleDistance::depth;
  const StereoRig by_depth(p);
  const Vec4 eta(0, 0, -2, 0);
  EXPECT_FALSE(point_parallax(by_range, eta, from_rig(by_range, eta, r)).visible_h);
  EXPECT_TRUE(point_parallax(by_depth, eta, from_rig(by_depth, eta, r)).visible_h);
}

// ---- obstacles: batch path --------------------------------------------------

// Reference: maxima of point_parallax over the points, per sector, and counts.
ObstacleParallax reference_parallax(const StereoRig& rig, const Vec4& eta,
                                    const Eigen::Matrix3Xd& pts) {
  ObstacleParallax r;
  for (Eigen::Index j = 0; j < pts.cols(); ++j) {
    const PointParallax pp = point_parallax(rig, eta, pts.col(j));
    const Vec3 q = rig.world_to_rig(eta, pts.col(j));
    if (pp.theta_h > 0.0) {
      ++r.count_h;
      (q.y() >= 0.0 ? r.theta_h_left : r.theta_h_right) =
          std::max(q.y() >= 0.0 ? r.theta_h_left : r.theta_h_right, pp.theta_h);
    }
    if (pp.theta_v > 0.0) {
      ++r.count_v;
      (q.z() >= 0.0 ? r.theta_v_up : r.theta_v_down) =
          std::max(q.z() >= 0.0 ? r.theta_v_up : r.theta_v_down, pp.theta_v);
    }
  }
  r.theta_h = std::max(r.theta_h_left, r.theta_h_right);
  r.theta_v = std::max(r.theta_v_up, r.theta_v_down);
  return r;
}

void expect_same(const ObstacleParallax& a, const ObstacleParallax& b, double tol) {
  EXPECT_NEAR(a.theta_h, b.theta_h, tol);
  EXPECT_NEAR(a.theta_v, b.theta_v, tol);
  EXPECT_NEAR(a.theta_h_left, b.theta_h_left, tol);
  EXPECT_NEAR(a.theta_h_right, b.theta_h_right, tol);
  EXPECT_NEAR(a.theta_v_up, b.theta_v_up, tol);
  EXPECT_NEAR(a.theta_v_down, b.theta_v_down, tol);
  EXPECT_EQ(a.count_h, b.count_h);
  EXPECT_EQ(a.count_v, b.count_v);
}

TEST(ComputeParallax, MatchesPerPointReference) {
  // Random clouds, many points invisible, several blocks, every rig variant.
  Rng rng(99);
  for (int variant = 0; variant < 5; ++variant) {
    StereoRigParams p;
    if (variant == 1) p.visible_distance = VisibleDistance::depth;
    if (variant == 2) {
      p.visible_distance = VisibleDistance::depth;
      p.window = ParallaxWindow::paper;  // cuts points near the far image corners
    }
    if (variant == 3) {
      p.intrinsics.k1 = -0.15;
      p.intrinsics.k2 = 0.04;
      p.intrinsics.p1 = 1e-3;
      p.intrinsics.p2 = -2e-3;
      p.intrinsics.cx = 300.0;
    }
    if (variant == 4) {
      p.intrinsics.cx = 250.0;  // off-centre: the paper window rejects near points
      p.window = ParallaxWindow::paper;
    }
    const StereoRig rig(p);
    for (int trial = 0; trial < 8; ++trial) {
      const Vec4 eta(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-4, 0),
                     rng.uniform(-kPi, kPi));
      const Eigen::Index n = 50 + static_cast<Eigen::Index>(rng.below(900));
      Eigen::Matrix3Xd pts(3, n);
      for (Eigen::Index j = 0; j < n; ++j)
        pts.col(j) = from_rig(rig, eta,
                              Vec3(rng.uniform(-1, 6), rng.uniform(-3.5, 3.5), rng.uniform(-3, 3)));
      const ObstacleParallax got = parallax_of(rig, eta, pts),
                             want = reference_parallax(rig, eta, pts);
      expect_same(got, want, 1e-12);
      EXPECT_GT(got.count_h, 0);
    }
  }
}

TEST(ComputeParallax, MatchesReferenceOnSphereAndColumnSurfaces) {
  const StereoRig rig;
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  const Eigen::Matrix3Xd sphere = test::sphere_surface_points(Vec3(3.0, 0.8, -1.7), 1.0);
  const Eigen::Matrix3Xd column = test::column_surface_points(Vec3(2.8, -1.0, -4.0), 0.7, 2.7);
  for (const Eigen::Matrix3Xd* pts : {&sphere, &column}) {
    const ObstacleParallax got = parallax_of(rig, eta, *pts);
    expect_same(got, reference_parallax(rig, eta, *pts), 1e-12);
    EXPECT_GT(got.count_h, 10);
    EXPECT_GT(got.theta_h, 0.05);
  }
  EXPECT_EQ(sphere.cols(), 288);
  EXPECT_EQ(column.cols(), 24 * 10 + 1);
}

TEST(ComputeParallax, EmptyAndInvisibleObstaclesGiveZero) {
  const StereoRig rig;
  const Vec4 eta(0, 0, -2, 0);
  const ObstacleParallax empty = parallax_of(rig, eta, Eigen::Matrix3Xd(3, 0));
  EXPECT_EQ(empty.theta_h, 0.0);
  EXPECT_EQ(empty.count_v, 0);
  // A sphere behind the vehicle and one beyond Upsilon.
  for (const Vec3& c : {Vec3(-4.0, 0.0, -2.0), Vec3(8.0, 0.0, -2.0)}) {
    const ObstacleParallax o = parallax_of(rig, eta, test::sphere_surface_points(c, 1.0));
    EXPECT_EQ(o.theta_h, 0.0);
    EXPECT_EQ(o.theta_v, 0.0);
    EXPECT_EQ(o.count_h, 0);
  }
}

TEST(ComputeParallax, SectorsFollowTheSideOfTheRig) {
  const StereoRig rig;
  const Vec4 eta(1.0, 1.0, -2.0,
                 0.0);  // yaw 0: the sample grid is mirror symmetric in the rig frame
  // A small sphere ahead, to port and above: only the left and up sectors.
  const ObstacleParallax o = parallax_of(
      rig, eta, test::sphere_surface_points(from_rig(rig, eta, Vec3(3.0, 0.8, 0.6)), 0.3));
  EXPECT_GT(o.theta_h_left, 0.0);
  EXPECT_EQ(o.theta_h_right, 0.0);
  EXPECT_GT(o.theta_v_up, 0.0);
  EXPECT_EQ(o.theta_v_down, 0.0);
  EXPECT_EQ(o.theta_h, o.theta_h_left);
  // Mirrored to starboard and below.
  const ObstacleParallax m = parallax_of(
      rig, eta, test::sphere_surface_points(from_rig(rig, eta, Vec3(3.0, -0.8, -0.6)), 0.3));
  EXPECT_EQ(m.theta_h_left, 0.0);
  EXPECT_NEAR(m.theta_h_right, o.theta_h_left, test::tol::kDouble);
  EXPECT_NEAR(m.theta_v_down, o.theta_v_up, test::tol::kDouble);
}

TEST(ComputeParallax, SumOfEq18) {
  std::vector<ObstacleParallax> obs(3);
  obs[0].theta_h = 0.1;
  obs[0].theta_v = 0.05;
  obs[2].theta_h = 0.2;
  EXPECT_DOUBLE_EQ(parallax_sum(obs), 0.35);
  EXPECT_EQ(parallax_sum({}), 0.0);
}

// ---- Fig. 10(e)-(h): vehicle width --------------------------------------------

TEST(VehicleWidth, SonarIgnoresItParallaxGrowsWithIt) {
  // Cameras at the sides of a 1 m and a 2 m wide vehicle (baseline = width),
  // sonar on the centre line: same echo, larger parallax for the wider vehicle.
  StereoRigParams narrow, wide;
  narrow.baseline_h = 1.0;
  wide.baseline_h = 2.0;
  const StereoRig rn(narrow), rw(wide);
  const Sonar sonar;
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  const ObstacleShape s = ObstacleShape::sphere(Vec3(4.0, 0.3, -2.0), 0.5);
  const Eigen::Matrix3Xd pts = test::surface_points(s);
  const ObstacleParallax pn = parallax_of(rn, eta, pts), pw = parallax_of(rw, eta, pts);
  EXPECT_GT(pn.theta_h, 0.05);
  EXPECT_GT(pw.theta_h, 1.6 * pn.theta_h);
  const std::vector<ObstacleShape> world{s};
  const SonarReading echo = sonar.measure(eta, world);
  ASSERT_TRUE(echo.hit);
  EXPECT_NEAR(echo.range, std::hypot(4.0, 0.3) - 0.5, test::tol::kDouble);
}

// ---- Corollary 1: vertical parallax and depth ---------------------------------

TEST(Corollary1, RowsAreAffineInVehicleDepthColumnsDoNotMove) {
  // Eq. (48): for a fixed point at forward distance X from the rig, the rows in
  // C and D are v = cy + f (z_vehicle - z_p +/- B_V/2) / X, affine in the vehicle
  // depth with slope f / X (moving down, z decreasing, decreases v); the columns
  // and so the horizontal disparity u_A - u_B do not change at all.
  const StereoRig rig;
  const Vec3 p(5.0, 1.3, -2.4);
  const double x = 5.0 - 0.23;
  const Vec4 eta0(0.0, 1.0, -2.0, 0.0);
  const Vec2 c0 = pixel(rig, eta0, Camera::c, p), a0 = pixel(rig, eta0, Camera::a, p),
             b0 = pixel(rig, eta0, Camera::b, p);
  for (double dz = -1.0; dz <= 1.0; dz += 0.25) {
    const Vec4 eta(0.0, 1.0, -2.0 + dz, 0.0);
    EXPECT_NEAR(pixel(rig, eta, Camera::c, p).y() - c0.y(), 505.0 * dz / x,
                test::tol::kAccumulated);
    EXPECT_NEAR(pixel(rig, eta, Camera::d, p).y() - c0.y(), 505.0 * (dz - 0.2) / x,
                test::tol::kAccumulated);
    EXPECT_NEAR(pixel(rig, eta, Camera::a, p).x(), a0.x(), test::tol::kAccumulated);
    EXPECT_NEAR(pixel(rig, eta, Camera::a, p).x() - pixel(rig, eta, Camera::b, p).x(),
                a0.x() - b0.x(), test::tol::kAccumulated);
  }
}

TEST(Corollary1, VerticalParallaxOfAPointPeaksAtItsDepthAndFallsMonotonically) {
  // theta_V = atan2(B_V rho_h, r^2 - B_V^2/4) with rho_h the horizontal distance
  // from the rig (fixed under a depth change) and r^2 = rho_h^2 + dz^2: it is
  // even in the vertical offset dz and strictly decreasing in |dz|. The
  // horizontal parallax also changes with depth (its baseline distance grows
  // with dz), which is why theta_H alone cannot drive the depth.
  const StereoRig rig;
  const Vec3 p(4.0, 0.4, -2.0);
  auto at_depth = [&](double z) { return point_parallax(rig, Vec4(0.0, 0.0, z, 0.0), p); };
  const double peak = at_depth(-2.0).theta_v;
  double last = peak;
  for (double dz = 0.1; dz <= 1.2; dz += 0.1) {
    const PointParallax up = at_depth(-2.0 + dz), down = at_depth(-2.0 - dz);
    ASSERT_TRUE(up.visible_v && down.visible_v);
    EXPECT_LT(up.theta_v, last);
    EXPECT_NEAR(up.theta_v, down.theta_v, test::tol::kDouble);
    last = up.theta_v;
  }
  EXPECT_LT(last, 0.97 * peak);
}

TEST(Corollary1, ObstacleAboveRaisesVerticalParallaxAsTheVehicleClimbs) {
  // A sphere ahead whose centre is at z = -1: climbing from z = -3 towards it,
  // the largest theta_V (all in the up sector while the sphere is above the
  // rig) increases monotonically; past the centre the sphere is in both sectors.
  const StereoRig rig;
  const Eigen::Matrix3Xd pts = test::sphere_surface_points(Vec3(3.5, 0.0, -1.0), 0.8, 24, 48);
  double last = 0.0;
  for (double z = -3.0; z <= -1.85; z += 0.05) {
    const ObstacleParallax o = parallax_of(rig, Vec4(0.0, 0.0, z, 0.0), pts);
    EXPECT_GT(o.theta_v_up, last) << "z = " << z;
    EXPECT_EQ(o.theta_v_down, 0.0);
    last = o.theta_v_up;
  }
  const ObstacleParallax level = parallax_of(rig, Vec4(0.0, 0.0, -1.0, 0.0), pts);
  EXPECT_GT(level.theta_v_up, 0.0);
  EXPECT_GT(level.theta_v_down, 0.0);
}

// cameras.too_near: saturate. The default rig (f = 505 px, principal point at the centre of
// 640 x 480) sees nothing with both cameras of the horizontal pair nearer than its apex,
// b / (2 tan(half FOV)) = 0.15 / (320 / 505) = 0.2367 m ahead, and the largest angle it
// measures there is the camera's whole horizontal field of view, 2 atan(320 / 505) =
// 64.72 deg; the vertical pair's: 0.1 / (240 / 505) = 0.2104 m and 2 atan(240 / 505) =
// 50.82 deg.
TEST(TooNear, TheRigsApexAndLargestAngleAreTheFieldOfViewsClosedForms) {
  const StereoRig rig;
  EXPECT_NEAR(rig.near_limit(StereoPair::horizontal), 0.15 * 505.0 / 320.0, 1e-12);
  EXPECT_NEAR(rig.near_limit(StereoPair::vertical), 0.10 * 505.0 / 240.0, 1e-12);
  EXPECT_NEAR(rig.too_near_parallax(StereoPair::horizontal), 2.0 * std::atan(320.0 / 505.0), 1e-12);
  EXPECT_NEAR(rig.too_near_parallax(StereoPair::vertical), 2.0 * std::atan(240.0 / 505.0), 1e-12);
  EXPECT_NEAR(rig.view_cone_half_angle(), std::atan(240.0 / 505.0), 1e-12);
}

ObstacleParallax too_near_of(const StereoRig& rig, const Vec4& eta, const ObstacleShape& shape) {
  ObstacleParallax px = parallax_of(rig, eta, test::surface_points(shape));
  apply_too_near(rig, eta, shape, px);
  return px;
}

TEST(TooNear, SaturatesEachPairOnlyNearerThanItsOwnApex) {
  const StereoRig rig;
  const Vec4 eta(1.0, 2.0, -2.0, 0.7);
  const double th = rig.too_near_parallax(StereoPair::horizontal);
  const double tv = rig.too_near_parallax(StereoPair::vertical);
  const auto sphere_ahead = [&](double gap) {  // nearest face `gap` ahead of the rig centre
    return ObstacleShape::sphere(test::from_rig(rig, eta, Vec3(gap + 0.1, 0.02, 0.0)), 0.1);
  };
  // 0.22 m: inside the horizontal apex (0.2367), outside the vertical one (0.2104). The
  // cameras still see part of the sphere; the side it is on (its centre is 0.02 m to port)
  // is raised, the other sector and the vertical pair keep what they measured.
  const ObstacleParallax mid_seen = parallax_of(rig, eta, test::surface_points(sphere_ahead(0.22)));
  const ObstacleParallax mid = too_near_of(rig, eta, sphere_ahead(0.22));
  ASSERT_LT(mid_seen.theta_h, th);
  EXPECT_EQ(mid.theta_h, th);
  EXPECT_EQ(mid.theta_h_left, th);
  EXPECT_EQ(mid.theta_h_right, mid_seen.theta_h_right);
  EXPECT_EQ(mid.theta_v, mid_seen.theta_v);
  EXPECT_LT(mid.theta_v, tv);
  // 0.1 m: both pairs; the centre is level with the rig, which counts as up.
  const ObstacleParallax close_seen =
      parallax_of(rig, eta, test::surface_points(sphere_ahead(0.1)));
  const ObstacleParallax close = too_near_of(rig, eta, sphere_ahead(0.1));
  EXPECT_EQ(close.theta_h, th);
  EXPECT_EQ(close.theta_v, tv);
  EXPECT_EQ(close.theta_v_up, tv);
  EXPECT_EQ(close.theta_v_down, close_seen.theta_v_down);
  EXPECT_LT(close_seen.theta_v_down, tv);
  // 0.3 m: beyond both apexes, so what the cameras measure is left alone.
  const ObstacleParallax far = parallax_of(rig, eta, test::surface_points(sphere_ahead(0.3)));
  const ObstacleParallax far_sat = too_near_of(rig, eta, sphere_ahead(0.3));
  EXPECT_EQ(far_sat.theta_h, far.theta_h);
  EXPECT_EQ(far_sat.theta_v, far.theta_v);
}

TEST(TooNear, AnObstacleBesideTheRigIsNotTooNearButOneHoldingItIs) {
  const StereoRig rig;
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  // A column touching the rig's starboard side, 0.05 m from its centre and 90 deg off the
  // heading: outside the view cone (25.4 deg), so no camera would see it farther out either.
  const Vec3 beside = test::from_rig(rig, eta, Vec3(0.0, -0.35, 0.0));
  const ObstacleShape side = ObstacleShape::column(Vec3(beside.x(), beside.y(), -4.0), 0.3, 3.0);
  const ObstacleParallax s = too_near_of(rig, eta, side);
  EXPECT_EQ(s.theta_h, 0.0);
  EXPECT_EQ(s.theta_v, 0.0);
  // The rig centre inside a column whose axis is 0.1 m to starboard, below the column's top:
  // both pairs saturate, on the starboard and (level) the up side.
  const Vec3 axis = test::from_rig(rig, eta, Vec3(0.0, -0.1, 0.0));
  const ObstacleShape around = ObstacleShape::column(Vec3(axis.x(), axis.y(), -4.0), 0.3, 3.0);
  const ObstacleParallax in = too_near_of(rig, eta, around);
  EXPECT_EQ(in.theta_h_right, rig.too_near_parallax(StereoPair::horizontal));
  EXPECT_EQ(in.theta_h, rig.too_near_parallax(StereoPair::horizontal));
  EXPECT_EQ(in.theta_v_up, rig.too_near_parallax(StereoPair::vertical));
}

}  // namespace
}  // namespace auvplan::vision
