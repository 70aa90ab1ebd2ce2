#include "auvplan/perception/detect.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/perception/accuracy.hpp"
#include "auvplan/world/surface_grid.hpp"
#include "perception/scenes.hpp"

namespace auvplan::perception {
namespace {

using test::camera_world;
using test::open_water;
using vision::Camera;
using vision::StereoPair;

constexpr double kDeg = 180.0 / std::numbers::pi;

// A 640 x 480 picture of water that darkens with depth (row), with an orange disc of
// radius r px centred at (u, v): the pixels whose centres are within r.
Image picture_with_disc(double u, double v, double r) {
  Image img{640, 480, std::vector<std::uint8_t>(3 * 640 * 480)};
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      const bool in = std::hypot(x + 0.5 - u, y + 0.5 - v) <= r;
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * 640 + static_cast<std::size_t>(x));
      const auto water = static_cast<std::uint8_t>(200 - y / 4);
      img.bgr[i] = in ? 40 : water;                                       // B
      img.bgr[i + 1] = in ? 120 : static_cast<std::uint8_t>(water - 60);  // G
      img.bgr[i + 2] = in ? 230 : 20;                                     // R
    }
  return img;
}

// The paper's pool experiment (Sec. IV-B, Fig. 16): the obstacle's centre at (278, 158) in
// the left picture and (183, 205) in the right, f = 505 px, centre (320, 240), give
// theta_A = 94.7, theta_B = 74.9 and theta_H = 10.4 degrees. The pair is not rectified (the
// centres are 47 rows apart), so the single blobs match without an epipolar test.
TEST(DetectTest, RecoversFig16ParallaxFromThePicturesAlone) {
  const std::vector<Detection> left = detect_obstacles(picture_with_disc(278, 158, 40));
  const std::vector<Detection> right = detect_obstacles(picture_with_disc(183, 205, 40));
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(right.size(), 1u);
  EXPECT_NEAR(left[0].centre.x(), 278.0, 0.05);
  EXPECT_NEAR(left[0].centre.y(), 158.0, 0.05);
  EXPECT_NEAR(right[0].centre.x(), 183.0, 0.05);
  EXPECT_NEAR(right[0].centre.y(), 205.0, 0.05);
  EXPECT_NEAR(left[0].left.x(), 278.0 - 39.5, 0.01);
  EXPECT_NEAR(left[0].left.y(), 158.0, 0.01);
  MatchParams unrectified;
  unrectified.rectified = false;
  const std::vector<MatchedObstacle> m =
      match_pair(vision::StereoRig(), StereoPair::horizontal, left, right, unrectified);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].angles.first * kDeg, 94.7, 0.2);
  EXPECT_NEAR(m[0].angles.second * kDeg, 74.9, 0.2);
  EXPECT_NEAR(m[0].theta * kDeg, 10.4, 0.2);
  // A rectified pair refuses it: 47 rows apart is not one epipolar line.
  EXPECT_TRUE(match_pair(vision::StereoRig(), StereoPair::horizontal, left, right).empty());
}

// The pose of docs/perception/README.md's spurious reading, as detections: picture A shows a
// near column over every row (rows 0-479), picture B the same column in two pieces (rows 1-263
// and 344-478) and a 13-row sliver of a far obstacle near A's centre row (rows 249-261). The
// sliver's centre is the nearest to A's, and half the height difference let it past the centre
// test; in a rectified pair an obstacle spans the same rows in both pictures but where something
// hides an end, so the column pairs with the piece whose top agrees, and the sliver with nothing.
TEST(DetectTest, ARectifiedMatchNeedsOneEndOnTheSameRow) {
  const auto blob = [](double left, double right, double top, double bottom, int area) {
    Detection d;
    d.centre = Vec2(0.5 * (left + right), 0.5 * (top + bottom));
    d.left = Vec2(left, d.centre.y());
    d.right = Vec2(right, d.centre.y());
    d.top = Vec2(d.centre.x(), top);
    d.bottom = Vec2(d.centre.x(), bottom);
    d.area_px = area;
    d.mean_rgb = Vec3(25, 44, 22);
    return d;
  };
  const std::vector<Detection> a = {blob(291.5, 639.5, 0.5, 479.5, 165110)};
  Detection sliver = blob(0.5, 94.5, 249.5, 261.5, 1194);
  sliver.mean_rgb = Vec3(14, 63, 44);
  const std::vector<Detection> b = {blob(200.5, 639.5, 1.5, 263.5, 113585),
                                    blob(200.5, 639.5, 344.5, 478.5, 58330), sliver};
  const auto m = match_pair(vision::StereoRig(), StereoPair::horizontal, a, b);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].first, 0);
  EXPECT_EQ(m[0].second, 0);  // the upper piece, whose top row agrees with the column's
  // Alone, the sliver does not match the column at all (its ends are 249 and 218 rows off).
  EXPECT_TRUE(match_pair(vision::StereoRig(), StereoPair::horizontal, a, {sliver}).empty());
}

TEST(DetectTest, SmallBlobsAndFlatWaterGiveNothing) {
  EXPECT_TRUE(detect_obstacles(picture_with_disc(300, 200, 3.0)).empty());  // 28 px < 50
  EXPECT_TRUE(detect_obstacles(picture_with_disc(-100, -100, 1.0)).empty());
}

struct RenderedPair {
  RenderedView first, second;
};
RenderedPair render_pair(const world::ScenarioParams& scene, const Vec4& eta, StereoPair pair,
                         const WaterParams& water = {}, std::uint64_t seed = 3) {
  const vision::StereoRig rig;
  const Renderer renderer(rig, water);
  Rng rng(seed);
  RenderedPair out;
  renderer.render(scene, eta, pair == StereoPair::horizontal ? Camera::a : Camera::c, rng,
                  out.first);
  renderer.render(scene, eta, pair == StereoPair::horizontal ? Camera::b : Camera::d, rng,
                  out.second);
  return out;
}

// Through the default water (attenuation, backscatter, noise), a sphere ahead is found in
// both pictures of each pair, matched, and its parallax is the geometric one of its centre:
// within 0.4 deg, since a sphere's silhouette is an ellipse whose centroid lies outward of
// the centre's projection (0.31 deg at 1.5 m for this 0.25 m sphere, 0.1 deg at 4 m).
TEST(DetectTest, RenderedSphereGivesTheGeometricParallaxOfItsCentre) {
  const vision::StereoRig rig;
  const Vec4 eta(0.0, 0.0, -2.0, 0.3);
  const Vec3 ahead(std::cos(0.3), std::sin(0.3), 0.0);
  for (const double distance : {1.5, 2.5, 4.0}) {
    const Vec3 centre = eta.head<3>() + (0.23 + distance) * ahead + Vec3(0.0, 0.0, 0.15);
    const world::ScenarioParams scene = open_water({ObstacleShape::sphere(centre, 0.25)});
    const vision::PointParallax truth = vision::point_parallax(rig, eta, centre);
    for (const StereoPair pair : {StereoPair::horizontal, StereoPair::vertical}) {
      const RenderedPair pics = render_pair(scene, eta, pair);
      const auto a = detect_obstacles(pics.first.image), b = detect_obstacles(pics.second.image);
      ASSERT_EQ(a.size(), 1u) << distance;
      ASSERT_EQ(b.size(), 1u) << distance;
      const auto m = match_pair(rig, pair, a, b);
      ASSERT_EQ(m.size(), 1u) << distance;
      const double geometric =
          std::numbers::pi - (pair == StereoPair::horizontal ? truth.p_h : truth.p_v);
      EXPECT_NEAR(m[0].theta * kDeg, geometric * kDeg, 0.4) << distance;
    }
  }
}

// Two spheres side by side on one row and a third higher up: each detection in A is matched
// with the detection in B of the same obstacle (read off the label images). Without sensor
// noise: with it, the lit half of the spheres at the camera's height, where the water's colour
// changes fastest, is cut into fragments by noise-triggered depth edges, and in 24 of 60
// noise seeds one sphere comes out as two blobs (docs/perception/README.md). This test is
// of the matcher, so it must not depend on the noise draw.
TEST(DetectTest, MatchesSeveralObstaclesOfARectifiedPair) {
  const vision::StereoRig rig;
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(3.5, 0.6, -2.0), 0.25),
                  ObstacleShape::sphere(Vec3(3.0, -0.5, -2.0), 0.25),
                  ObstacleShape::sphere(Vec3(4.0, 0.0, -1.2), 0.3)});
  WaterParams noiseless;
  noiseless.noise_sigma = 0.0;
  const RenderedPair pics = render_pair(scene, eta, StereoPair::horizontal, noiseless);
  const auto a = detect_obstacles(pics.first.image), b = detect_obstacles(pics.second.image);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  const auto m = match_pair(rig, StereoPair::horizontal, a, b);
  ASSERT_EQ(m.size(), 3u);
  const auto label = [](const RenderedView& v, const Detection& d) {
    return v.labels.at(static_cast<int>(d.centre.x()), static_cast<int>(d.centre.y()));
  };
  for (const MatchedObstacle& o : m) {
    const std::uint16_t id = label(pics.first, a[static_cast<std::size_t>(o.first)]);
    EXPECT_NE(id, 0);
    EXPECT_EQ(id, label(pics.second, b[static_cast<std::size_t>(o.second)]));
  }
}

TEST(DetectTest, NoFalseDetectionsInOpenWater) {
  const world::ScenarioParams scene = open_water({});
  for (const double z : {-0.5, -2.0, -3.5})
    for (const StereoPair pair : {StereoPair::horizontal, StereoPair::vertical}) {
      const RenderedPair pics = render_pair(scene, Vec4(0, 0, z, 0.0), pair, {}, 11);
      EXPECT_TRUE(detect_obstacles(pics.first.image).empty()) << z;
      EXPECT_TRUE(detect_obstacles(pics.second.image).empty()) << z;
    }
}

TEST(DetectTest, BadParametersAndImagesAreRefused) {
  DetectorParams p;
  p.min_area_px = 0;
  p.min_contrast = 0.0;
  p.neck_depth_px = -1.0;
  try {
    detect_obstacles(picture_with_disc(300, 200, 30), p);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("min_area_px"), std::string::npos) << m;
    EXPECT_NE(m.find("min_contrast"), std::string::npos) << m;
    EXPECT_NE(m.find("neck_depth_px"), std::string::npos) << m;
  }
  Image broken{10, 10, std::vector<std::uint8_t>(5)};
  EXPECT_THROW(detect_obstacles(broken), ConfigError);
  MatchParams mp;
  mp.epipolar_tolerance_px = -1.0;
  EXPECT_THROW(match_pair(vision::StereoRig(), StereoPair::horizontal, {}, {}, mp), ConfigError);
}

}  // namespace
}  // namespace auvplan::perception

namespace auvplan::perception {
namespace {

// A 640 x 480 picture of water that darkens with depth (row) plus seeded noise of sigma 3 grey
// levels, painted over by `paint(x, y, bgr)` where it returns true.
template <typename Paint>
Image painted_water(Paint paint) {
  Image img{640, 480, std::vector<std::uint8_t>(3 * 640 * 480)};
  Rng rng(11);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      std::array<double, 3> bgr = {200.0 - y / 4.0, 140.0 - y / 4.0, 20.0};
      paint(x, y, bgr);
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * 640 + static_cast<std::size_t>(x));
      for (int c = 0; c < 3; ++c)
        img.bgr[i + static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::clamp(
            std::lround(bgr[static_cast<std::size_t>(c)] + 3.0 * rng.normal()), 0L, 255L));
    }
  return img;
}

// A hand-made detection: its box's extremes, each on its centre's row or column.
Detection box_blob(double left, double right, double top, double bottom, Vec2 centre,
                   int area = 20000) {
  Detection d;
  d.centre = centre;
  d.left = Vec2(left, centre.y()), d.right = Vec2(right, centre.y());
  d.top = Vec2(centre.x(), top), d.bottom = Vec2(centre.x(), bottom);
  d.area_px = area;
  return d;
}

// A near obstacle covering 70% of every row it is on (x in [40, 488), y in [150, 330)): a
// row's median is then the obstacle's colour, but the background tracked down the picture
// stays the water's, so the obstacle is found with its true extent.
TEST(DetectTest, ObstacleWiderThanHalfThePictureIsFound) {
  const Image img = painted_water([](int x, int y, std::array<double, 3>& bgr) {
    if (x < 40 || x >= 488 || y < 150 || y >= 330) return;
    bgr = {40.0, 90.0, 60.0};
  });
  const auto d = detect_obstacles(img);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].area_px, 448 * 180, 448 * 180 / 100);
  EXPECT_NEAR(d[0].left.x(), 40.5, 1.0);
  EXPECT_NEAR(d[0].right.x(), 487.5, 1.0);
  EXPECT_NEAR(d[0].top.y(), 150.5, 1.0);
  EXPECT_NEAR(d[0].bottom.y(), 329.5, 1.0);
}

// A disc in front of a farther, hazier one: centres and radii (u, v, r) in px.
struct Disc {
  double u, v, r;
  bool holds(int x, int y) const { return std::hypot(x + 0.5 - u, y + 0.5 - v) <= r; }
};
Image near_and_far_discs(const Disc& near, const Disc& far) {
  return painted_water([&](int x, int y, std::array<double, 3>& bgr) {
    if (near.holds(x, y))
      bgr = {30.0, 80.0, 40.0};
    else if (far.holds(x, y))
      bgr = {90.0, 110.0, 45.0};
  });
}

// A near column covering 80%, then all but 12 px, of every row, the water showing only in a
// strip at the right: tracked from any seed the column holds on every row as well as the water
// does, and it explains more of the picture. The water is the least red of the two (its
// veiling light has lost its red; the column keeps some), so the column is the obstacle and
// the strip is not a detection. (The detector of commit 66f40aa took the 80% column for the
// water and found the strip; that of 8fa666d needed 32 px of water in a row to follow it.)
TEST(DetectTest, ColumnCoveringMostOfEveryRowIsFoundAndTheWaterBesideItIsNot) {
  for (const int edge : {512, 628}) {
    const Image img = painted_water([&](int x, int, std::array<double, 3>& bgr) {
      if (x < edge) bgr = {30.0, 45.0, 40.0};  // B, G, R: a wall in shade
    });
    const auto d = detect_obstacles(img);
    ASSERT_EQ(d.size(), 1u) << edge;
    EXPECT_NEAR(d[0].area_px, edge * 480, edge * 480 / 100) << edge;
    EXPECT_NEAR(d[0].right.x(), edge - 0.5, 1.0) << edge;
  }
}

// A near disc in front of a farther one, overlapping: their colours differ (the farther one is
// seen through more water), so the depth-edge cut splits them into two detections, each with
// its own centre. The far disc's visible part is a crescent, whose notch the near disc fills:
// it is not split at that notch. Without the cut (edge_contrast = 0) the union's two notches
// where the outlines cross, open water, still split it; without both, it is one blob.
TEST(DetectTest, OverlappingObstaclesAtDifferentDistancesAreSeparated) {
  const Image img = near_and_far_discs({300, 240, 80}, {400, 220, 70});
  const auto d = detect_obstacles(img);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].centre.x(), 300.0, 2.0);  // the near disc, whole: the larger blob
  EXPECT_NEAR(d[0].centre.y(), 240.0, 2.0);
  EXPECT_GT(d[1].centre.x(), 410.0);  // the far disc's visible part lies right of the near one
  DetectorParams no_cut;
  no_cut.edge_contrast = 0.0;
  const auto by_necks = detect_obstacles(img, no_cut);
  ASSERT_EQ(by_necks.size(), 2u);
  EXPECT_LT(by_necks[0].centre.x(), by_necks[1].centre.x());  // the near disc's piece is larger
  no_cut.neck_depth_px = 0.0;
  EXPECT_EQ(detect_obstacles(img, no_cut).size(), 1u);
}

// A sphere standing on a narrower column, both one colour (at one distance, the walls in
// shade): no colour tells them apart, but their union has a notch on either side of the neck,
// 23 px deep, filled with water. It is cut at the neck: the upper piece is the disc, its
// centre within 1.5 px of the disc's (the cut leaves the 4 px of the disc's cap below the
// neck to the column), the lower the column, within 2% of its area. Without the split, one.
TEST(DetectTest, ASphereOnAColumnOfOneColourIsCutAtTheNeck) {
  const Image img = painted_water([](int x, int y, std::array<double, 3>& bgr) {
    const bool disc = std::hypot(x + 0.5 - 320.0, y + 0.5 - 210.0) <= 50.0;
    const bool column = x >= 300 && x < 340 && y >= 250 && y < 420;
    if (disc || column) bgr = {40.0, 90.0, 60.0};
  });
  const auto d = detect_obstacles(img);
  ASSERT_EQ(d.size(), 2u);
  const Detection& sphere = d[0].centre.y() < d[1].centre.y() ? d[0] : d[1];
  const Detection& column = d[0].centre.y() < d[1].centre.y() ? d[1] : d[0];
  EXPECT_NEAR(sphere.centre.x(), 320.0, 1.5);
  EXPECT_NEAR(sphere.centre.y(), 210.0, 1.5);
  EXPECT_NEAR(column.centre.x(), 320.0, 1.5);
  EXPECT_NEAR(column.area_px, 40 * 164, 40 * 164 / 50);  // rows 256-419 below the neck
  EXPECT_GT(column.top.y(), 250.0);
  DetectorParams no_split;
  no_split.neck_depth_px = 0.0;
  EXPECT_EQ(detect_obstacles(img, no_split).size(), 1u);
}

// Two column walls of one colour (in shade, at nearly one distance) in the painted water: a
// near one at x in [250, 330), y in [100, 400), and a far one's visible part at x in
// [x0, x1), y in [y0, y1).
Image near_wall_and(int x0, int x1, int y0, int y1) {
  return painted_water([=](int x, int y, std::array<double, 3>& bgr) {
    const bool near = x >= 250 && x < 330 && y >= 100 && y < 400;
    const bool far = x >= x0 && x < x1 && y >= y0 && y < y1;
    if (near || far) bgr = {40.0, 90.0, 60.0};
  });
}

// A column right behind a nearer one, both one colour (walls in shade at nearly one distance):
// the far one's top shows 4 px below the near one's, too shallow a notch, and its foot 40 px
// above, a notch 30 px deep. The lone notch's cut goes up the near column's side, which the
// outline leaves it along, not straight on from the notch's chord (a diagonal through the near
// column): the far piece is the rectangle beside the near one, within 2% of its area.
TEST(DetectTest, AColumnBehindANearerOneIsCutAlongTheNearOnesSide) {
  const Image img = near_wall_and(300, 380, 104, 360);
  const auto d = detect_obstacles(img);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].area_px, 80 * 300, 80 * 300 / 50);
  EXPECT_NEAR(d[1].area_px, 50 * 256, 50 * 256 / 50);
  EXPECT_NEAR(d[1].centre.x(), 355.0, 1.5);
  EXPECT_GT(d[1].left.x(), 329.0);
  EXPECT_NEAR(d[1].top.y(), 104.5, 1.5);
}

// A far column's sliver, 4 px wide, beside a near column's side, both one colour: its notches
// are only as deep as it is wide (3 px), shallower than neck_depth_px, but a vertical side twice
// neck_depth_px long leaves each, so they count, and the cut between them goes down the near
// one's side: the sliver is a blob of its own. Without the split, one blob.
TEST(DetectTest, AFarColumnsSliverBesideANearOnesSideIsCutOff) {
  const Image img = near_wall_and(330, 334, 150, 300);
  const auto d = detect_obstacles(img);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].area_px, 80 * 300, 80 * 300 / 50);
  EXPECT_GE(d[1].area_px, 3 * 150);
  EXPECT_LE(d[1].area_px, 4 * 150);
  EXPECT_GT(d[1].left.x(), 329.0);
  EXPECT_NEAR(d[1].top.y(), 150.5, 1.5);
  EXPECT_NEAR(d[1].bottom.y(), 299.5, 1.5);
  DetectorParams no_split;
  no_split.neck_depth_px = 0.0;
  EXPECT_EQ(detect_obstacles(img, no_split).size(), 1u);
}

// Convex shapes have no notch: a disc, a rectangle and a disc cut by the picture's border are
// one detection each, as is a rendered sphere whose lit top the mask
// loses to the water above it (RenderedSphereGivesTheGeometricParallaxOfItsCentre, at 2.5 m:
// its notch is water by the mask, but departs from the background more than the water does).
TEST(DetectTest, ConvexBlobsAreNotSplit) {
  for (const auto& [u, v, r] : {std::array<double, 3>{320, 240, 90}, {20, 240, 120}}) {
    const Image img = painted_water([&](int x, int y, std::array<double, 3>& bgr) {
      if (std::hypot(x + 0.5 - u, y + 0.5 - v) <= r) bgr = {40.0, 90.0, 60.0};
    });
    EXPECT_EQ(detect_obstacles(img).size(), 1u) << u;
  }
  const Image box = painted_water([](int x, int y, std::array<double, 3>& bgr) {
    if (x >= 100 && x < 400 && y >= 100 && y < 300) bgr = {40.0, 90.0, 60.0};
  });
  EXPECT_EQ(detect_obstacles(box).size(), 1u);
}

// A disc shaded from bright on top to dark below (a lit sphere) changes colour steeply but
// without a jump: the cut marks it, and the parts join again across the ramp.
TEST(DetectTest, ShadingRampDoesNotSplitAnObstacle) {
  const Image img = painted_water([](int x, int y, std::array<double, 3>& bgr) {
    if (std::hypot(x + 0.5 - 320.0, y + 0.5 - 240.0) > 90.0) return;
    const double lit = (330.0 - y) / 180.0;  // 1 at the top, 0 at the bottom
    bgr = {20.0 + 60.0 * lit, 60.0 + 150.0 * lit, 40.0 + 60.0 * lit};
  });
  const auto d = detect_obstacles(img);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].centre.x(), 320.0, 1.0);
}

// A far disc peeking out beside a near one shows 2,579 px, under 4% of the near disc's 70,686:
// it is an obstacle of its own, not a sliver of the near one (the detector of commit 1a2c30b
// gave parts under 5% back to the largest part of their blob, and lost such obstacles).
TEST(DetectTest, AFarObstaclePeekingBesideANearOneIsFound) {
  const Image img = near_and_far_discs({300, 240, 150}, {465, 240, 32});
  const auto d = detect_obstacles(img);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].centre.x(), 300.0, 2.0);
  EXPECT_GT(d[1].centre.x(), 455.0);  // the visible crescent lies right of x = 450
  EXPECT_NEAR(d[1].centre.y(), 240.0, 2.0);
  EXPECT_NEAR(d[1].area_px, 2579, 60);  // the crescent's area, pi 32^2 less the lens
}

// The paper scenario's sphere S1, 8 m off, seen just above the top of column C2, 1.6 m off
// (a pose of `auvplan perception-accuracy` where the detector of commit 1a2c30b merged them):
// their colours meet in a jump of about 60 grey levels, but regrowth after the cut leaves the
// two parts touching up to a few pixels off the true edge, where both touching pixels show
// the column. Fitted along a line across the border, the jump is there, and each obstacle is
// a blob of its own under every noise seed (judging each border alone, without the greedy
// merging, joins them under seed 4 through a small part between them).
TEST(DetectTest, ASphereSeenAboveANearColumnTopIsNotMergedIntoIt) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(3.0, 7.0, -1.3), 1.0),
                  ObstacleShape::column(Vec3(3.0, 0.5, -4.0), 0.7, 2.7)});
  const vision::StereoRig rig;
  const Renderer renderer(rig);
  const Vec4 eta(2.487, -1.092, -1.174, 1.636);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng(seed);
    RenderedView view;
    renderer.render(scene, eta, Camera::b, rng, view);
    LabelImage blobs;
    const auto d = detect_obstacles(view.image, {}, &blobs);
    const std::vector<int> sources = blob_sources(view.labels, blobs, static_cast<int>(d.size()));
    for (const int obstacle : {0, 1})
      EXPECT_NE(std::find(sources.begin(), sources.end(), obstacle), sources.end())
          << "obstacle " << obstacle << ", seed " << seed;
  }
}

// What the environment observes is theta_windowed, which the geometric cameras take as the
// largest over the sphere's surface: the face nearest the rig, not the centre. The centre
// alone reads 0.8-1.9 deg low here (at 2.5 and 1.5 m); the face, triangulated and taken off
// by the radius, is within 0.5 deg and less than half the centre's error (at 4 m both are
// within 0.1 deg; the surface grid's own maximum is a sample, and a pixel of disparity is a
// few centimetres of depth).
TEST(DetectTest, RenderedSphereGivesTheGeometricParallaxOfItsNearestFace) {
  const vision::StereoRig rig;
  const Vec4 eta(0.0, 0.0, -2.0, 0.3);
  const Vec3 ahead(std::cos(0.3), std::sin(0.3), 0.0);
  for (const double distance : {1.5, 2.5, 4.0}) {
    const Vec3 centre = eta.head<3>() + (0.23 + distance) * ahead + Vec3(0.0, 0.0, 0.15);
    const ObstacleShape sphere = ObstacleShape::sphere(centre, 0.25);
    const world::ScenarioParams scene = open_water({sphere});
    vision::ParallaxWorkspace ws;
    vision::ObstacleParallax truth;
    vision::compute_parallax(rig, eta, world::surface_points(sphere, world::SurfaceGridParams{}),
                             ws, truth);
    for (const StereoPair pair : {StereoPair::horizontal, StereoPair::vertical}) {
      const RenderedPair pics = render_pair(scene, eta, pair);
      const auto m = match_pair(rig, pair, detect_obstacles(pics.first.image),
                                detect_obstacles(pics.second.image));
      ASSERT_EQ(m.size(), 1u) << distance;
      const double geometric = pair == StereoPair::horizontal ? truth.theta_h : truth.theta_v;
      ASSERT_GT(geometric, 0.0);
      const double face_error = std::abs(m[0].theta_windowed - geometric) * kDeg;
      const double centre_error = std::abs(m[0].theta - geometric) * kDeg;
      EXPECT_LT(face_error, 0.5) << distance;
      if (distance < 3.0) {
        EXPECT_LT(face_error, 0.5 * centre_error) << distance;
      }
      EXPECT_NEAR(m[0].nearest_rig.norm(), distance - 0.25, 0.2) << distance;
    }
  }
}

// A near column that the top and bottom borders cut, both its sides in view: in a rectified
// horizontal pair those borders cut the same rows, so the same part of it, from both
// pictures, and the centroids are a pair of one point; so the match's nearest located point is
// its face (the centres less the half width), where the geometric cameras' largest angle is.
// The silhouette's sides alone (all the match had before) are tangent points, farther than the
// face: from 1.5 to 3 m they read 2.6 to 0.6 deg low, the face 0.65 to 0.06 deg high.
TEST(DetectTest, AColumnCutAcrossTheBaselineIsMeasuredAtItsFace) {
  const vision::StereoRig rig;
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  for (const double distance : {1.5, 2.0, 2.5, 3.0}) {
    const ObstacleShape column = ObstacleShape::column(Vec3(0.23 + distance, 0.1, -4.0), 0.3, 3.5);
    const world::ScenarioParams scene = open_water({column});
    vision::ParallaxWorkspace ws;
    vision::ObstacleParallax truth;
    vision::compute_parallax(rig, eta, world::surface_points(column, world::SurfaceGridParams{}),
                             ws, truth);
    const RenderedPair pics = render_pair(scene, eta, StereoPair::horizontal);
    const std::vector<Detection> a = detect_obstacles(pics.first.image);
    const std::vector<Detection> b = detect_obstacles(pics.second.image);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    ASSERT_LT(a[0].top.y(), 1.0);  // cut by the top and bottom borders, not by the sides
    ASSERT_GT(a[0].bottom.y(), rig.intrinsics().height - 1.0);
    ASSERT_GT(b[0].left.x(), 1.0);
    const auto m = match_pair(rig, StereoPair::horizontal, a, b);
    ASSERT_EQ(m.size(), 1u);
    const vision::PairAngles l = vision::horizontal_angles(rig.intrinsics(), a[0].left, b[0].left);
    const vision::PairAngles r =
        vision::horizontal_angles(rig.intrinsics(), a[0].right, b[0].right);
    const double sides = std::numbers::pi - std::min(l.first + l.second, r.first + r.second);
    const double face_error = std::abs(m[0].theta_windowed - truth.theta_h) * kDeg;
    EXPECT_NEAR(m[0].nearest_rig.norm(), distance - 0.3, 0.1) << distance;
    EXPECT_LT(face_error, 0.7) << distance;
    EXPECT_LT(face_error, 0.5 * std::abs(sides - truth.theta_h) * kDeg) << distance;
  }
}

// A blob cut by a picture's border ends where the picture does: its centroid and its extreme
// on that border are not points of the obstacle, so the parallax and the nearest point come
// from the extremes that are. Horizontal pair: a column cut by A's left border, whose right
// edge is whole in both pictures (20 px of disparity) while the centroids differ by 10 px.
// Vertical pair: a blob cut by the top border, so its left and right extremes (the means of
// its first and last columns) are cut differently in C and D; only the bottom counts.
TEST(DetectTest, ABlobCutByTheBorderIsMeasuredOnTheExtremesThatAreTheObstacles) {
  const vision::StereoRig rig;
  const auto blob = [](Vec2 centre, Vec2 left, Vec2 right, Vec2 top, Vec2 bottom) {
    Detection d;
    d.centre = centre, d.left = left, d.right = right, d.top = top, d.bottom = bottom;
    d.area_px = 5000;
    return d;
  };
  const Detection a = blob({150, 240}, {0.5, 240}, {300.5, 240}, {150, 100.5}, {150, 380.5});
  const Detection b = blob({140, 240}, {0.5, 240}, {280.5, 240}, {140, 100.5}, {140, 380.5});
  const auto h = match_pair(rig, StereoPair::horizontal, {a}, {b});
  ASSERT_EQ(h.size(), 1u);
  const vision::PairAngles right = vision::horizontal_angles(rig.intrinsics(), a.right, b.right);
  EXPECT_NEAR(h[0].theta_windowed,
              vision::windowed_parallax(right, rig.window(StereoPair::horizontal)), 1e-9);
  const Vec3 edge = vision::triangulate(rig, StereoPair::horizontal, a.right, b.right);
  EXPECT_NEAR((h[0].nearest_rig - edge).norm(), 0.0, 1e-12);
  EXPECT_NEAR(edge.x(), 0.3 * 505.0 / 20.0, 1e-9);  // depth = baseline x f / disparity

  const Detection c = blob({320, 150}, {200.5, 60}, {440.5, 70}, {320, 0.5}, {320, 300.5});
  const Detection d = blob({320, 140}, {200.5, 45}, {440.5, 50}, {320, 0.5}, {320, 285.5});
  const auto v = match_pair(rig, StereoPair::vertical, {c}, {d});
  ASSERT_EQ(v.size(), 1u);
  const vision::PairAngles bottom = vision::vertical_angles(rig.intrinsics(), c.bottom, d.bottom);
  EXPECT_NEAR(v[0].theta_windowed,
              vision::windowed_parallax(bottom, rig.window(StereoPair::vertical)), 1e-9);
  const Vec3 low = vision::triangulate(rig, StereoPair::vertical, c.bottom, d.bottom);
  EXPECT_NEAR((v[0].nearest_rig - low).norm(), 0.0, 1e-12);
}

// A border along the baseline cuts an obstacle at different points in the two pictures (blobs
// of the paper scenario's accuracy poses 22 and 3). A near column cut by the left border of A
// and B, over rows 0-462 and 0-458: its centroids are 6.6 rows apart, beyond the tolerance and
// the slack of 2, while its top and bottom agree. A blob cut by the top border of C and D over
// columns 131-581 and 176-530, whose ends are 45 and 51 columns apart and centroids 2.3. Each
// pairs; without the cut both tests must hold, and the second pair's ends do not agree.
TEST(DetectTest, ABorderAlongTheBaselineLetsTheCentresOrTheEndsDisagree) {
  const vision::StereoRig rig;
  const Detection a = box_blob(0.5, 342.5, 0.5, 462.5, {167.2, 223.4});
  const Detection b = box_blob(0.5, 266.5, 0.5, 458.5, {127.6, 216.8});
  EXPECT_EQ(match_pair(rig, StereoPair::horizontal, {a}, {b}).size(), 1u);
  const Detection c = box_blob(131.5, 581.5, 0.5, 114.5, {354.4, 46.5});
  const Detection d = box_blob(176.5, 530.5, 0.5, 72.5, {352.1, 29.3});
  EXPECT_EQ(match_pair(rig, StereoPair::vertical, {c}, {d}).size(), 1u);
  // The same blobs clear of the border along the baseline.
  Detection c_whole = c, d_whole = d;
  c_whole.top.y() = d_whole.top.y() = 10.5;
  EXPECT_TRUE(match_pair(rig, StereoPair::vertical, {c_whole}, {d_whole}).empty());
  // Cut, a sliver whose centre is 5.5 px off and whose ends disagree still does not pair.
  const Detection sliver = box_blob(300.5, 420.5, 0.5, 60.5, {359.9, 25.0});
  EXPECT_TRUE(match_pair(rig, StereoPair::vertical, {c}, {sliver}).empty());
}

// A near column's foot runs below the bottom border of A and B (blobs of the paper scenario's
// accuracy pose 417, seed 1): each picture shows another part of it above the border, and the
// centroids are 9.3 rows apart, beyond the tolerance, while the tops agree to the row. They
// pair; so does the same at the top border, and the vertical pair's blobs cut by a side
// border. Tops 6 rows apart do not, nor do blobs of which only one reaches the border.
TEST(DetectTest, BlobsCutByTheSameBorderAcrossTheBaselinePairByTheirFreeEnds) {
  const vision::StereoRig rig;
  const Detection a = box_blob(272.5, 443.5, 238.5, 479.5, {370.2, 320.0}, 25000);
  const Detection b = box_blob(246.5, 416.5, 238.5, 479.5, {345.4, 329.3}, 25000);
  EXPECT_EQ(match_pair(rig, StereoPair::horizontal, {a}, {b}).size(), 1u);
  const auto flipped = [](Detection d) {  // the same blob mirrored top to bottom
    const double height = 480.0;
    d.centre.y() = height - d.centre.y();
    const double top = height - d.bottom.y(), bottom = height - d.top.y();
    d.top.y() = top, d.bottom.y() = bottom;
    return d;
  };
  EXPECT_EQ(match_pair(rig, StereoPair::horizontal, {flipped(a)}, {flipped(b)}).size(), 1u);
  // Rows for columns, moved 160 px right: C and D cut by the right border.
  const auto transposed = [](const Detection& d) {
    constexpr double kShift = 160.0;
    Detection t = d;
    t.centre = Vec2(d.centre.y() + kShift, d.centre.x());
    t.left = Vec2(d.top.y() + kShift, d.centre.x()),
    t.right = Vec2(d.bottom.y() + kShift, d.centre.x());
    t.top = Vec2(t.centre.x(), d.left.x()), t.bottom = Vec2(t.centre.x(), d.right.x());
    return t;
  };
  EXPECT_EQ(match_pair(rig, StereoPair::vertical, {transposed(a)}, {transposed(b)}).size(), 1u);
  Detection lower = b;
  lower.top.y() += 6.0;
  EXPECT_TRUE(match_pair(rig, StereoPair::horizontal, {a}, {lower}).empty());
  Detection clear = b;
  clear.bottom.y() = 470.5;
  EXPECT_TRUE(match_pair(rig, StereoPair::horizontal, {a}, {clear}).empty());
}

// A column 0.4 m in radius whose top is 1 m below the rig, 2.8 m ahead: each pair's pictures
// show its lit lid and its shaded wall as two blobs (the depth-edge cut takes their colour step
// for a depth edge), each matched. They are one obstacle, counted once in (18). The bottom
// border cuts the wall along the vertical pair's baseline, so its centroids are at different
// points of it in C and D (triangulated 5.7 m off, the lid 2.9 m): that pair's range is its
// nearest located point's.
TEST(DetectTest, AColumnsLidAndWallSeenFromAboveAreOneObstacle) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::column(Vec3(3.0, 0.0, -4.0), 0.4, 2.0)});
  const Renderer renderer{vision::StereoRig{}, WaterParams{}};
  const auto views = render_rig(renderer, scene, Vec4(0.0, 0.0, -1.0, 0.0), 1);
  for (const StereoPair pair : {StereoPair::horizontal, StereoPair::vertical}) {
    const std::size_t a = pair == StereoPair::horizontal ? 0 : 2;
    const PairMeasurement m =
        measure_pair(renderer.rig(), pair, views[a].image, views[a + 1].image);
    ASSERT_EQ(m.first.size(), 2u) << a;
    ASSERT_EQ(m.matches.size(), 2u) << a;
    const std::vector<int> same =
        same_obstacle_as(renderer.rig(), pair, m.matches, m.first, m.second);
    EXPECT_EQ(same, (std::vector<int>{0, 0})) << a;
    const std::vector<double> values = {m.matches[0].theta_windowed, m.matches[1].theta_windowed};
    EXPECT_GT(values[1], 0.0);
    EXPECT_DOUBLE_EQ(sum_per_obstacle(same, values), std::max(values[0], values[1]));
  }
}

// Two columns side by side whose blobs touch, at one range: their outer sides differ, so they
// stay two obstacles. A lid and wall 1.5 m apart in range are not one either.
TEST(DetectTest, TouchingBlobsOfDifferentWidthsOrRangesAreTwoObstacles) {
  const auto blob = [](double left, double right, double top, double bottom) {
    Detection d;
    d.left = Vec2(left, 0.5 * (top + bottom)), d.right = Vec2(right, 0.5 * (top + bottom));
    d.top = Vec2(0.5 * (left + right), top), d.bottom = Vec2(0.5 * (left + right), bottom);
    return d;
  };
  const auto match = [](int i, double range) {
    MatchedObstacle m;
    m.first = m.second = i;
    m.centre_rig = Vec3(range, 0.0, 0.0);
    m.half_width_m = 0.4;
    return m;
  };
  const std::vector<Detection> side_by_side = {blob(100.5, 200.5, 50.5, 400.5),
                                               blob(201.5, 330.5, 60.5, 420.5)};
  EXPECT_EQ(same_obstacle_as(vision::StereoRig(), StereoPair::horizontal,
                             {match(0, 3.0), match(1, 3.1)}, side_by_side, side_by_side),
            (std::vector<int>{0, 1}));
  const std::vector<Detection> lid_and_wall = {blob(274.5, 421.5, 399.5, 452.5),
                                               blob(274.5, 421.5, 434.5, 479.5)};
  EXPECT_EQ(same_obstacle_as(vision::StereoRig(), StereoPair::horizontal,
                             {match(0, 2.9), match(1, 3.1)}, lid_and_wall, lid_and_wall),
            (std::vector<int>{0, 0}));
  EXPECT_EQ(same_obstacle_as(vision::StereoRig(), StereoPair::horizontal,
                             {match(0, 2.9), match(1, 4.4)}, lid_and_wall, lid_and_wall),
            (std::vector<int>{0, 1}));
  // Eq. (18) per obstacle: the largest of each group, summed.
  EXPECT_DOUBLE_EQ(sum_per_obstacle({0, 0, 2}, {0.1, 0.3, 0.2}), 0.5);
  EXPECT_THROW(sum_per_obstacle({0, 0}, {0.1, 0.3, 0.2}), Error);
  EXPECT_THROW(sum_per_obstacle({0, 2, 2}, {0.1, 0.3, 0.2}), Error);
}

// The ideal segmenter's blobs are the labels' pixels: a 10 x 10 square (label 1), a 10 x 6
// strip (label 2) and 4 px (label 3, under min_area_px), each region one colour.
TEST(DetectTest, DetectionsOfLabelsDescribeEachLabelsPixels) {
  LabelImage truth{40, 20, std::vector<std::uint16_t>(40 * 20, 0)};
  Image img{40, 20, std::vector<std::uint8_t>(3 * 40 * 20, 100)};
  const auto fill = [&](int u0, int u1, int v0, int v1, std::uint16_t id) {
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * 40 + static_cast<std::size_t>(u);
        truth.ids[i] = id;
        img.bgr[3 * i] = static_cast<std::uint8_t>(10 * id);  // B
      }
  };
  fill(20, 30, 0, 6, 2);
  fill(0, 10, 0, 10, 1);
  fill(35, 37, 15, 17, 3);
  LabelImage blobs;
  const std::vector<Detection> d = detections_of_labels(img, truth, 5, &blobs);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].area_px, 100);
  EXPECT_EQ(d[0].centre, Vec2(5.0, 5.0));
  EXPECT_EQ(d[0].left, Vec2(0.5, 5.0));
  EXPECT_EQ(d[0].right, Vec2(9.5, 5.0));
  EXPECT_EQ(d[0].top, Vec2(5.0, 0.5));
  EXPECT_EQ(d[0].bottom, Vec2(5.0, 9.5));
  EXPECT_EQ(d[0].mean_rgb, Vec3(100.0, 100.0, 10.0));
  EXPECT_EQ(d[1].area_px, 60);
  EXPECT_EQ(d[1].centre, Vec2(25.0, 3.0));
  EXPECT_EQ(d[1].mean_rgb, Vec3(100.0, 100.0, 20.0));
  // The blob image numbers them largest first; the 4 px are in none.
  EXPECT_EQ(blobs.at(3, 3), 1);
  EXPECT_EQ(blobs.at(25, 2), 2);
  EXPECT_EQ(blobs.at(35, 15), 0);
  EXPECT_EQ(detections_of_labels(img, truth, 4).size(), 3u);
  EXPECT_THROW(detections_of_labels(img, LabelImage{39, 20, truth.ids}, 5), ConfigError);
  EXPECT_THROW(detections_of_labels(img, truth, 0), ConfigError);
}

// On a rendered sphere alone in clear water the detector's blob is the label's: the same
// pixels to within its outline, so the same centre within a tenth of a pixel.
TEST(DetectTest, TheDetectorsBlobOfALoneSphereIsItsLabel) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(3.0, 0.2, -2.1), 0.4)});
  const Renderer renderer(vision::StereoRig{}, test::clear_water());
  const auto views = render_rig(renderer, scene, Vec4(0.0, 0.0, -2.0, 0.0), 1);
  for (const RenderedView& view : views) {
    const std::vector<Detection> found = detect_obstacles(view.image);
    const std::vector<Detection> ideal = detections_of_labels(view.image, view.labels, 50);
    ASSERT_EQ(found.size(), 1u);
    ASSERT_EQ(ideal.size(), 1u);
    EXPECT_NEAR(found[0].area_px, ideal[0].area_px, 0.02 * ideal[0].area_px);
    EXPECT_LT((found[0].centre - ideal[0].centre).norm(), 0.1);
  }
}

}  // namespace
}  // namespace auvplan::perception
