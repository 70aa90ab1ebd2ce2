// The shapes fitted to the detector's blobs of rendered pictures (shape_fit.hpp): each fit
// recovers the solid the renderer drew, a sphere's fit refuses a column's outline, and eq. (17)
// over the fitted shape is the geometric parallax.

#include "auvplan/perception/shape_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numbers>

#include "auvplan/io/config.hpp"
#include "auvplan/perception/accuracy.hpp"
#include "auvplan/vision/camera_intrinsics.hpp"
#include "auvplan/vision/parallax.hpp"
#include "auvplan/world/surface_grid.hpp"
#include "scenes.hpp"

namespace auvplan::perception {
namespace {

using test::open_water;

constexpr double kDegrees = 180.0 / std::numbers::pi;

/// Both pairs of one pose measured in the renderer's default water (haze, noise), the blobs
/// kept.
struct Measured {
  vision::StereoRig rig;
  PairMeasurement h, v;
};

Measured measure(const world::ScenarioParams& scene, const Vec4& eta) {
  Measured m;
  const Renderer renderer(m.rig);
  const auto views = render_rig(renderer, scene, eta, 5);
  m.h = measure_pair(m.rig, vision::StereoPair::horizontal, views[0].image, views[1].image, {}, {},
                     true);
  m.v = measure_pair(m.rig, vision::StereoPair::vertical, views[2].image, views[3].image, {}, {},
                     true);
  return m;
}

std::pair<BlobView, BlobView> pair_views(const PairMeasurement& pm, const MatchedObstacle& m,
                                         vision::StereoPair pair) {
  const bool h = pair == vision::StereoPair::horizontal;
  return {BlobView{pm.first_blobs, pm.first[static_cast<std::size_t>(m.first)], m.first,
                   h ? vision::Camera::a : vision::Camera::c},
          BlobView{pm.second_blobs, pm.second[static_cast<std::size_t>(m.second)], m.second,
                   h ? vision::Camera::b : vision::Camera::d}};
}

/// Eq. (17) of both pairs over `shape`'s surface grid, as the geometric cameras take it.
vision::ObstacleParallax geometric_parallax(const vision::StereoRig& rig, const Vec4& eta,
                                            const ObstacleShape& shape) {
  vision::ParallaxWorkspace ws;
  vision::ObstacleParallax out;
  vision::compute_parallax(rig, eta, world::surface_points(shape, {}), ws, out);
  return out;
}

/// Eq. (17) of the horizontal pair over `shape`'s surface grid, deg.
double theta_h_deg(const vision::StereoRig& rig, const Vec4& eta, const ObstacleShape& shape) {
  return geometric_parallax(rig, eta, shape).theta_h * kDegrees;
}

// A sphere off the heading, the vehicle yawed: both pairs' outlines give its centre within
// 2 cm and its radius within 1 cm; the column fit does not take the lone sphere's place
// (fit_shapes tries the sphere first) and the sphere fit is in the world frame.
TEST(ShapeFitTest, ASpheresOutlinesGiveItsCentreAndRadius) {
  const ObstacleShape truth = ObstacleShape::sphere(Vec3(3.2, 0.9, -1.7), 0.5);
  const Vec4 eta(0.1, 0.2, -2.0, 0.25);
  const Measured m = measure(open_water({truth}), eta);
  for (const auto& [pm, pair] : {std::pair{&m.h, vision::StereoPair::horizontal},
                                 std::pair{&m.v, vision::StereoPair::vertical}}) {
    ASSERT_EQ(pm->matches.size(), 1u);
    const auto [first, second] = pair_views(*pm, pm->matches[0], pair);
    const std::optional<ObstacleShape> fit = fit_sphere(m.rig, eta, first, second);
    ASSERT_TRUE(fit.has_value());
    EXPECT_EQ(fit->kind, ShapeKind::sphere);
    EXPECT_LT((fit->center - truth.center).norm(), 0.02);
    EXPECT_NEAR(fit->radius, truth.radius, 0.01);
  }
}

// A column standing on the floor, its lid above the cameras (one blob: the lid's face does
// not show) and its foot in view: the sides in A and B give the axis within 12 cm (at 6 m a
// pixel of disparity is Z^2 / (f B) = 24 cm of range, so half a pixel) and the radius within
// 1 cm, the rims its lid and foot within 5 cm; its outline is no circle, so no sphere fits it.
TEST(ShapeFitTest, AColumnsSidesAndRimsGiveItsAxisRadiusAndEnds) {
  const ObstacleShape truth = ObstacleShape::column(Vec3(6.0, -0.4, -4.0), 0.45, 3.2);
  const Vec4 eta(0.0, 0.0, -2.0, -0.1);
  const Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.matches.size(), 1u);
  const auto [a, b] = pair_views(m.h, m.h.matches[0], vision::StereoPair::horizontal);
  EXPECT_FALSE(fit_sphere(m.rig, eta, a, b).has_value());
  const std::optional<ObstacleShape> fit = fit_column(m.rig, eta, a, b);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->kind, ShapeKind::column);
  EXPECT_LT((fit->center.head<2>() - truth.center.head<2>()).norm(), 0.12);
  EXPECT_NEAR(fit->radius, truth.radius, 0.01);
  EXPECT_NEAR(fit->center.z(), truth.center.z(), 0.05);
  EXPECT_NEAR(fit->center.z() + fit->height, truth.center.z() + truth.height, 0.05);
}

// A side line 8 px inside the wall (A's blob shaved on its left, as a detector that stops
// short of the edge would leave it): the four lines disagree by more than the silhouette test
// allows, so the fit is the three lines of the other sides, and it keeps the axis within
// 12 cm and the radius within 1.5 cm (without the test, the four lines' least squares put the
// axis 0.79 m off and the radius 8 cm low).
TEST(ShapeFitTest, AWrongSideLineIsLeftOutByTheSilhouetteTest) {
  const ObstacleShape truth = ObstacleShape::column(Vec3(6.0, -0.4, -4.0), 0.45, 3.2);
  const Vec4 eta(0.0, 0.0, -2.0, -0.1);
  const Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.matches.size(), 1u);
  const auto [a, b] = pair_views(m.h, m.h.matches[0], vision::StereoPair::horizontal);
  constexpr int kShave = 8;
  LabelImage shaved = a.blobs;
  const auto id = static_cast<std::uint16_t>(a.index + 1);
  for (int y = 0; y < shaved.height; ++y) {
    std::uint16_t* row = shaved.ids.data() + static_cast<std::size_t>(y) * shaved.width;
    const int first = static_cast<int>(std::find(row, row + shaved.width, id) - row);
    for (int x = first; x < std::min(shaved.width, first + kShave) && row[x] == id; ++x) row[x] = 0;
  }
  Detection d = a.detection;
  d.left.x() += kShave;
  const std::optional<ObstacleShape> fit =
      fit_column(m.rig, eta, BlobView{shaved, d, a.index, a.camera}, b);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT((fit->center.head<2>() - truth.center.head<2>()).norm(), 0.12);
  EXPECT_NEAR(fit->radius, truth.radius, 0.015);
}

// A column taller than the pictures: its lid is above the top border, so the fitted column
// ends where the ray through the picture's top row meets the near wall (within 5 cm of that
// height on the true column), holding every point the pictures could count; eq. (17) over it
// is the geometric value within 0.1 degrees.
TEST(ShapeFitTest, AColumnCutByTheBorderEndsWhereThePictureDoes) {
  const ObstacleShape truth = ObstacleShape::column(Vec3(4.0, 0.2, -4.0), 0.5, 3.9);
  const Vec4 eta(0.0, 0.0, -3.4, 0.0);
  const Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.matches.size(), 1u);
  const auto [a, b] = pair_views(m.h, m.h.matches[0], vision::StereoPair::horizontal);
  ASSERT_LT(a.detection.top.y(), 1.0);  // the lid is out of the picture
  const std::optional<ObstacleShape> fit = fit_column(m.rig, eta, a, b);
  ASSERT_TRUE(fit.has_value());
  // The top row's ray at the blob's middle column, from A, onto the true near wall.
  const vision::CameraPose pose = m.rig.camera_pose(eta, vision::Camera::a);
  const Vec3 origin = test::camera_world(m.rig, eta, vision::Camera::a);
  const double xm =
      std::floor(0.5 * (std::floor(a.detection.left.x()) + std::floor(a.detection.right.x())));
  const Vec2 xn = vision::pixel_to_normalized(m.rig.intrinsics(), Vec2(xm + 0.5, 0.0));
  const Vec3 ray = (pose.rotation.transpose() * Vec3(xn.x(), xn.y(), 1.0)).normalized();
  const Vec2 d = ray.head<2>(), w = origin.head<2>() - truth.center.head<2>();
  const double qa = d.squaredNorm(), qb = d.dot(w),
               qc = w.squaredNorm() - truth.radius * truth.radius;
  const double t = (-qb - std::sqrt(qb * qb - qa * qc)) / qa;
  EXPECT_NEAR(fit->center.z() + fit->height, origin.z() + t * ray.z(), 0.05);
  EXPECT_NEAR(fit->center.z(), truth.center.z(), 0.05);  // the foot shows
  const double geometric = theta_h_deg(m.rig, eta, truth);
  ASSERT_GT(geometric, 0.0);
  EXPECT_NEAR(theta_h_deg(m.rig, eta, *fit), geometric, 0.1);
}

// A column that the port border cuts in both pictures, so only its starboard side shows:
// the two side lines leave its radius free, and the lid's rim (above the cameras, its near
// side) fixes it: radius within 3 cm, axis within 12 cm; eq. (17) over the fit within
// 0.2 degrees of the geometric value.
TEST(ShapeFitTest, AColumnSeenFromOneSideTakesItsRadiusFromTheRim) {
  const ObstacleShape truth = ObstacleShape::column(Vec3(3.5, 1.9, -4.0), 0.6, 2.5);
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  const Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.matches.size(), 1u);
  const auto [a, b] = pair_views(m.h, m.h.matches[0], vision::StereoPair::horizontal);
  ASSERT_LT(a.detection.left.x(), 1.0);  // cut by the port border in both pictures
  ASSERT_LT(b.detection.left.x(), 1.0);
  const std::optional<ObstacleShape> fit = fit_column(m.rig, eta, a, b);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->radius, truth.radius, 0.03);
  EXPECT_LT((fit->center.head<2>() - truth.center.head<2>()).norm(), 0.12);
  EXPECT_NEAR(fit->center.z() + fit->height, truth.center.z() + truth.height, 0.05);
  const double geometric = theta_h_deg(m.rig, eta, truth);
  ASSERT_GT(geometric, 0.0);
  EXPECT_NEAR(theta_h_deg(m.rig, eta, *fit), geometric, 0.2);
}

// fit_shapes on both pairs: the horizontal match gets the column from A and B, the vertical
// match (whose level cameras cannot fix a column's distance) the same column by its silhouette;
// eq. (17) over the fitted column is the geometric value within 0.1 degrees (the axis comes
// out 4 cm far at 4 m), and the shapes model reads it.
TEST(ShapeFitTest, FittedShapesGiveTheGeometricParallaxOfBothPairs) {
  const ObstacleShape truth = ObstacleShape::column(Vec3(4.0, 0.3, -4.0), 0.5, 3.0);
  const Vec4 eta(0.0, 0.0, -2.5, 0.0);
  Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.matches.size(), 1u);
  ASSERT_EQ(m.v.matches.size(), 1u);
  fit_shapes(m.rig, m.h, m.v);
  const vision::ObstacleParallax geometric = geometric_parallax(m.rig, eta, truth);
  ASSERT_GT(geometric.theta_h, 0.0);
  ASSERT_GT(geometric.theta_v, 0.0);
  const MatchedObstacle& h = m.h.matches[0];
  const MatchedObstacle& v = m.v.matches[0];
  ASSERT_TRUE(h.shape.has_value());
  ASSERT_TRUE(v.shape.has_value());
  EXPECT_EQ(h.shape->kind, ShapeKind::column);
  EXPECT_EQ(v.shape->kind, ShapeKind::column);
  EXPECT_NEAR(h.theta_shape * kDegrees, geometric.theta_h * kDegrees, 0.1);
  EXPECT_NEAR(v.theta_shape * kDegrees, geometric.theta_v * kDegrees, 0.1);
  EXPECT_EQ(window_parallax(h, ParallaxModel::shapes), h.theta_shape);
  EXPECT_EQ(window_parallax(h, ParallaxModel::points), h.theta_windowed);
  // The column's nearest point, rig frame: its face toward the rig, 4.0 - 0.5 - mount_x ahead.
  const Vec3& near = nearest_located(h, ParallaxModel::shapes);
  EXPECT_NEAR(near.norm(), std::hypot(4.0 - m.rig.params().mount_x, 0.3) - 0.5, 0.05);
  EXPECT_TRUE(within_visible_distance(m.rig, h, ParallaxModel::shapes));
}

// A near column as wide as the pictures' view: A (port) shows only its port side and B only
// its starboard side, the other cut by the border. The horizontal pair's own lines are those
// two and the corners where the lid's rim runs into each border, and the column they fix has
// a radius 1 m too large; no fit of its own explains its blobs. C and D, midway between A and B,
// show both sides, and the column tangent to the lines of both pairs (the wall seen from three
// places along the baseline, the rim corners left out) is the true one: axis within 3 cm,
// radius within 2 cm, eq. (17) of both pairs within 0.1 degrees.
TEST(ShapeFitTest, AColumnThatNeitherPairFixesAloneIsFittedToBoth) {
  const ObstacleShape truth = ObstacleShape::column(Vec3(4.04, 0.0, -4.0), 2.0, 2.5);
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.matches.size(), 1u);
  ASSERT_EQ(m.v.matches.size(), 1u);
  const auto [a, b] = pair_views(m.h, m.h.matches[0], vision::StereoPair::horizontal);
  const double right_border = m.rig.intrinsics().width - 1.0;
  ASSERT_GT(a.detection.right.x(), right_border);  // A: starboard side cut
  ASSERT_LT(b.detection.left.x(), 1.0);            // B: port side cut
  const std::optional<ObstacleShape> alone = fit_column(m.rig, eta, a, b);
  ASSERT_TRUE(alone.has_value());
  EXPECT_GT(alone->radius, truth.radius + 0.5);
  EXPECT_LT(std::min(silhouette_overlap(m.rig, eta, *alone, a),
                     silhouette_overlap(m.rig, eta, *alone, b)),
            ShapeFitParams{}.min_overlap);

  fit_shapes(m.rig, m.h, m.v);
  const vision::ObstacleParallax geometric = geometric_parallax(m.rig, eta, truth);
  ASSERT_GT(geometric.theta_h, 0.0);
  ASSERT_GT(geometric.theta_v, 0.0);
  for (const MatchedObstacle* match : {&m.h.matches[0], &m.v.matches[0]}) {
    ASSERT_TRUE(match->shape.has_value());
    EXPECT_EQ(match->shape->kind, ShapeKind::column);
    EXPECT_LT((match->shape->center.head<2>() - truth.center.head<2>()).norm(), 0.03);
    EXPECT_NEAR(match->shape->radius, truth.radius, 0.02);
  }
  EXPECT_NEAR(m.h.matches[0].theta_shape * kDegrees, geometric.theta_h * kDegrees, 0.1);
  EXPECT_NEAR(m.v.matches[0].theta_shape * kDegrees, geometric.theta_v * kDegrees, 0.1);
}

// C and D stand at one place, so their side lines alone fix no column; where no horizontal
// match measures a column (the matcher left its blobs in A and B unpaired), the lines of its
// lone blob in A, half the baseline away, with C's and D's do: axis within 3 cm, radius
// within 2 cm, eq. (17) of the vertical pair within 0.1 degrees. Without A's and B's blobs
// the vertical match has no shape.
TEST(ShapeFitTest, AVerticalMatchIsFittedWithALoneBlobOfTheHorizontalPair) {
  const ObstacleShape truth = ObstacleShape::column(Vec3(2.0, 0.0, -4.0), 0.3, 2.5);
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.first.size(), 1u);
  ASSERT_EQ(m.v.matches.size(), 1u);
  m.h.matches.clear();
  PairMeasurement blind = m.h;
  fit_shapes(m.rig, m.h, m.v);
  const MatchedObstacle& v = m.v.matches[0];
  ASSERT_TRUE(v.shape.has_value());
  EXPECT_EQ(v.shape->kind, ShapeKind::column);
  EXPECT_LT((v.shape->center.head<2>() - truth.center.head<2>()).norm(), 0.03);
  EXPECT_NEAR(v.shape->radius, truth.radius, 0.02);
  const vision::ObstacleParallax geometric = geometric_parallax(m.rig, eta, truth);
  ASSERT_GT(geometric.theta_v, 0.0);
  EXPECT_NEAR(v.theta_shape * kDegrees, geometric.theta_v * kDegrees, 0.1);

  blind.first.clear();
  blind.second.clear();
  m.v.matches[0].shape.reset();
  fit_shapes(m.rig, blind, m.v);
  EXPECT_FALSE(m.v.matches[0].shape.has_value());
}

// A vertical match takes the horizontal pair's column only where the match's blobs lie within
// its silhouette across and share a row with it: the column's own blobs do; not its mirror
// image across the heading, a copy behind the cameras, one a third as wide, or one standing
// a metre above its lid.
TEST(ShapeFitTest, AVerticalMatchTakesOnlyAColumnWhoseSilhouetteHoldsItsBlobs) {
  const ObstacleShape column = ObstacleShape::column(Vec3(4.0, 0.8, -4.0), 0.4, 3.0);
  const vision::StereoRig rig;
  const Vec4 eta(0.0, 0.0, -2.5, 0.0);
  const Measured m = measure(open_water({column}), eta);
  ASSERT_EQ(m.v.matches.size(), 1u);
  const auto [c, d] = pair_views(m.v, m.v.matches[0], vision::StereoPair::vertical);
  EXPECT_TRUE(shows_within(rig, eta, column, c));
  EXPECT_TRUE(shows_within(rig, eta, column, d));
  ObstacleShape elsewhere = column;
  elsewhere.center.y() = -0.8;  // mirrored across the heading: the other side of the picture
  EXPECT_FALSE(shows_within(rig, eta, elsewhere, c));
  ObstacleShape behind = column;
  behind.center.x() = -4.0;
  EXPECT_FALSE(shows_within(rig, eta, behind, c));
  ObstacleShape narrow = column;
  narrow.radius /= 3.0;
  EXPECT_FALSE(shows_within(rig, eta, narrow, c));
  ObstacleShape above = column;
  above.center.z() += column.height + 1.0;
  EXPECT_FALSE(shows_within(rig, eta, above, c));
}

// silhouette_overlap scores a shape by the blob it should explain: the true sphere covers its
// blob (at least 0.95); one moved sideways by two radii misses it (at most 0.05); one of twice
// the radius covers the box and its margin, about pi/4 of the box over 1.5^2 of it, 0.35
// (0.25-0.5). Pixels of another blob are left out, not counted against the shape: with half the
// blob relabelled as a neighbour's the true sphere still scores 0.95, with that half made open
// water about 0.5.
TEST(ShapeFitTest, SilhouetteOverlapScoresHowWellAShapeExplainsItsBlob) {
  const ObstacleShape truth = ObstacleShape::sphere(Vec3(3.2, 0.9, -1.7), 0.5);
  const Vec4 eta(0.1, 0.2, -2.0, 0.25);
  const Measured m = measure(open_water({truth}), eta);
  ASSERT_EQ(m.h.matches.size(), 1u);
  const auto [a, b] = pair_views(m.h, m.h.matches[0], vision::StereoPair::horizontal);
  EXPECT_GE(silhouette_overlap(m.rig, eta, truth, a), 0.95);
  EXPECT_GE(silhouette_overlap(m.rig, eta, truth, b), 0.95);
  ObstacleShape aside = truth;
  aside.center += Vec3(0.0, 2.0 * truth.radius, 0.0);
  EXPECT_LE(silhouette_overlap(m.rig, eta, aside, a), 0.05);
  ObstacleShape larger = truth;
  larger.radius *= 2.0;
  const double large = silhouette_overlap(m.rig, eta, larger, a);
  EXPECT_GT(large, 0.25);
  EXPECT_LT(large, 0.5);
  const auto halved = [&](std::uint16_t label) {
    LabelImage l = a.blobs;
    const auto id = static_cast<std::uint16_t>(a.index + 1);
    const int middle = static_cast<int>(a.detection.centre.x());
    for (int y = 0; y < l.height; ++y)
      for (int x = middle; x < l.width; ++x)
        if (std::uint16_t& at = l.ids[static_cast<std::size_t>(y) * l.width + x]; at == id)
          at = label;
    return l;
  };
  const LabelImage neighbour = halved(2), water = halved(0);
  EXPECT_GE(
      silhouette_overlap(m.rig, eta, truth, BlobView{neighbour, a.detection, a.index, a.camera}),
      0.95);
  const double cut =
      silhouette_overlap(m.rig, eta, truth, BlobView{water, a.detection, a.index, a.camera});
  EXPECT_GT(cut, 0.4);
  EXPECT_LT(cut, 0.6);
}

// fit_shapes takes the candidate that explains the blobs best unless one explains them at
// least min_overlap first: over two columns and a sphere seen from four poses, each horizontal
// match's shape explains its blobs at least as well as the first fit does (up to min_overlap),
// and with min_overlap 0 it is that first fit (the sphere, else fit_column's).
TEST(ShapeFitTest, FitShapesTakesTheFitThatExplainsTheBlobsBest) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::column(Vec3(4.0, 0.9, -4.0), 0.5, 2.2),
                  ObstacleShape::column(Vec3(5.5, -1.2, -4.0), 0.7, 3.1),
                  ObstacleShape::sphere(Vec3(3.0, -0.3, -1.5), 0.4)});
  int compared = 0;
  for (const Vec4& eta : {Vec4(0.0, 0.0, -2.0, 0.0), Vec4(0.5, 0.2, -1.6, 0.15),
                          Vec4(-0.5, -0.3, -2.6, -0.2), Vec4(1.0, 0.0, -1.2, 0.05)}) {
    Measured m = measure(scene, eta);
    PairMeasurement first = m.h, unused = m.v;
    ShapeFitParams first_fit;
    first_fit.min_overlap = 0.0;
    fit_shapes(m.rig, first, unused, first_fit);
    fit_shapes(m.rig, m.h, m.v);
    for (std::size_t i = 0; i < m.h.matches.size(); ++i) {
      const auto [a, b] = pair_views(m.h, m.h.matches[i], vision::StereoPair::horizontal);
      const Vec4 at_origin = Vec4::Zero();
      const auto explains = [&](const ObstacleShape& s) {
        return std::min(silhouette_overlap(m.rig, at_origin, s, a),
                        silhouette_overlap(m.rig, at_origin, s, b));
      };
      const std::optional<ObstacleShape>& chosen = m.h.matches[i].shape;
      const std::optional<ObstacleShape>& old = first.matches[i].shape;
      ASSERT_EQ(chosen.has_value(), old.has_value());
      if (!old) continue;
      const std::optional<ObstacleShape> sphere = fit_sphere(m.rig, at_origin, a, b);
      const std::optional<ObstacleShape> column = fit_column(m.rig, at_origin, a, b);
      const ObstacleShape& expected_first = sphere ? *sphere : *column;
      EXPECT_EQ(old->center, expected_first.center);
      EXPECT_EQ(old->radius, expected_first.radius);
      EXPECT_GE(explains(*chosen), std::min(ShapeFitParams{}.min_overlap, explains(*old)));
      ++compared;
    }
  }
  EXPECT_GE(compared, 8);
}

/// Pose k of perception-accuracy's paper scenario with seed 1 (random_free_pose from Rng(1),
/// its noise seed Rng::derived(1, k + 1)), rendered through the default rig in its water.
struct PaperPose {
  io::ScenarioFile file =
      io::load_scenario(std::string(AUVPLAN_SOURCE_DIR) + "/configs/scenarios/paper_sim.yaml");
  Renderer renderer{vision::StereoRig{}, file.water ? *file.water : WaterParams{}};
  Vec4 eta = Vec4::Zero();
  std::uint64_t seed = 0;

  explicit PaperPose(int k) : seed(Rng::derived(1, static_cast<std::uint64_t>(k) + 1).next_u64()) {
    Rng rng(1);
    for (int i = 0; i <= k; ++i) eta = random_free_pose(file.scenario, 0.5, rng);
  }
};

// Pose 530 of perception-accuracy's paper scenario (seed 1): a column's first fit (from its
// side lines) reads eq. (17) 4.7 degrees off the geometric value; of its candidates, the fit
// that explains the blobs best reads it within 0.1 degrees.
TEST(ShapeFitTest, TheBestExplanationMendsAWrongFirstFitOnThePaperScenario) {
  const PaperPose at(530);
  const auto surfaces = world::surface_points(at.file.scenario.obstacles, {});
  const auto error_deg = [&](double min_overlap) {
    AccuracyParams p;
    p.model = ParallaxModel::shapes;
    p.shape_fit.min_overlap = min_overlap;
    const PoseAccuracy pose =
        measure_pose(at.renderer, at.file.scenario, surfaces, at.eta, at.seed, p);
    for (const ParallaxSample& q : pose.parallax)
      if (q.obstacle == 2 && q.pair == vision::StereoPair::horizontal)
        return std::abs(q.detected - q.geometric) * kDegrees;
    ADD_FAILURE() << "no horizontal sample of obstacle 2";
    return 0.0;
  };
  EXPECT_GT(error_deg(0.0), 4.0);
  EXPECT_LT(error_deg(ShapeFitParams{}.min_overlap), 0.1);
}

// Pose 67 of perception-accuracy's paper scenario (seed 1): the detector parts column C1's lit
// lid from its shaded wall, and the matcher takes the two matches for one obstacle
// (same_obstacle_as). Neither blob pair fixes a column alone, and no sphere fits either; the
// column fitted to the two merged gives both matches eq. (17) within 0.05 degrees of the
// geometric value, where the points model reads them 0.5 degrees low.
TEST(ShapeFitTest, AColumnsLidAndWallTogetherFixTheColumnNeitherFixesAlone) {
  const PaperPose at(67);
  const vision::StereoRig& rig = at.renderer.rig();
  const auto views = render_rig(at.renderer, at.file.scenario, at.eta, at.seed);
  PairMeasurement h = measure_pair(rig, vision::StereoPair::horizontal, views[0].image,
                                   views[1].image, {}, {}, true);
  PairMeasurement none;
  fit_shapes(rig, h, none);
  const std::vector<int> source =
      blob_sources(views[0].labels, h.first_blobs, static_cast<int>(h.first.size()));
  vision::ParallaxWorkspace ws;
  vision::ObstacleParallax geometric;
  constexpr int kColumn = 2;  // C1, after S1 and S2
  vision::compute_parallax(
      rig, at.eta, world::surface_points(at.file.scenario.obstacles, {})[kColumn], ws, geometric);
  int parts = 0;
  for (const MatchedObstacle& m : h.matches) {
    if (source[static_cast<std::size_t>(m.first)] != kColumn) continue;
    ++parts;
    const auto [a, b] = pair_views(h, m, vision::StereoPair::horizontal);
    EXPECT_FALSE(fit_sphere(rig, Vec4::Zero(), a, b).has_value());
    EXPECT_FALSE(fit_column(rig, Vec4::Zero(), a, b).has_value());
    ASSERT_TRUE(m.shape.has_value());
    EXPECT_EQ(m.shape->kind, ShapeKind::column);
    EXPECT_NEAR(m.theta_shape * kDegrees, geometric.theta_h * kDegrees, 0.05);
    EXPECT_LT(m.theta_windowed * kDegrees, geometric.theta_h * kDegrees - 0.5);
  }
  EXPECT_EQ(parts, 2);
}

// Pose 649 of perception-accuracy's paper scenario (seed 1): the horizontal pair fits column
// C2 (eq. (17) within 0.05 degrees), but the vertical pair's blobs of it do not lie within
// that column's silhouette (D's is cut by the top border where A's and B's are not). The
// column explains both at least kOtherColumnOverlap (0.8), so the vertical match takes it
// and reads theta_V within 0.05 degrees, where the points model reads it 3.6 degrees low.
TEST(ShapeFitTest, AVerticalMatchTakesAColumnThatExplainsItsBlobsOutsideItsSilhouette) {
  const PaperPose at(649);
  const vision::StereoRig& rig = at.renderer.rig();
  const auto views = render_rig(at.renderer, at.file.scenario, at.eta, at.seed);
  PairMeasurement h = measure_pair(rig, vision::StereoPair::horizontal, views[0].image,
                                   views[1].image, {}, {}, true);
  PairMeasurement v =
      measure_pair(rig, vision::StereoPair::vertical, views[2].image, views[3].image, {}, {}, true);
  fit_shapes(rig, h, v);
  constexpr int kColumn = 3;  // C2, after S1, S2 and C1
  const vision::ObstacleParallax geometric = geometric_parallax(
      rig, at.eta, at.file.scenario.obstacles[static_cast<std::size_t>(kColumn)].shape);
  const std::vector<int> in_a =
      blob_sources(views[0].labels, h.first_blobs, static_cast<int>(h.first.size()));
  const auto fitted = std::find_if(h.matches.begin(), h.matches.end(), [&](const auto& m) {
    return in_a[static_cast<std::size_t>(m.first)] == kColumn && m.shape.has_value();
  });
  ASSERT_NE(fitted, h.matches.end());
  EXPECT_NEAR(fitted->theta_shape * kDegrees, geometric.theta_h * kDegrees, 0.05);
  const std::vector<int> source =
      blob_sources(views[2].labels, v.first_blobs, static_cast<int>(v.first.size()));
  int parts = 0;
  for (const MatchedObstacle& m : v.matches) {
    if (source[static_cast<std::size_t>(m.first)] != kColumn) continue;
    ++parts;
    ASSERT_TRUE(m.shape.has_value());
    EXPECT_EQ(m.shape->kind, ShapeKind::column);
    EXPECT_EQ(m.shape->center, fitted->shape->center);  // the horizontal pair's own column
    const auto [c, d] = pair_views(v, m, vision::StereoPair::vertical);
    EXPECT_FALSE(shows_within(rig, Vec4::Zero(), *m.shape, c) &&
                 shows_within(rig, Vec4::Zero(), *m.shape, d));
    EXPECT_GE(std::min(silhouette_overlap(rig, Vec4::Zero(), *m.shape, c),
                       silhouette_overlap(rig, Vec4::Zero(), *m.shape, d)),
              0.8);
    EXPECT_NEAR(m.theta_shape * kDegrees, geometric.theta_v * kDegrees, 0.05);
    EXPECT_LT(m.theta_windowed * kDegrees, geometric.theta_v * kDegrees - 3.0);
  }
  EXPECT_EQ(parts, 1);
}

TEST(ShapeFitTest, BadParametersAndMissingBlobsAreErrors) {
  ShapeFitParams p;
  p.sphere_residual_px = 0.0;
  p.min_edges = 2;
  p.min_overlap = 1.5;
  const Issues issues = validate(p);
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].path, "sphere_residual_px");
  EXPECT_EQ(issues[1].path, "min_edges");
  EXPECT_EQ(issues[2].path, "min_overlap");
  const world::ScenarioParams scene = open_water({ObstacleShape::sphere(Vec3(3, 0, -2), 0.5)});
  Measured m = measure(scene, Vec4(0.0, 0.0, -2.0, 0.0));
  ASSERT_FALSE(m.h.matches.empty());
  m.h.first_blobs = {};
  try {
    fit_shapes(m.rig, m.h, m.v);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("horizontal pair's blob images"), std::string::npos);
  }
  EXPECT_THROW(fit_shapes(m.rig, m.h, m.v, p), ConfigError);
  // The public fits check what they scan: a blob image of another size, a box outside it.
  const Measured good = measure(scene, Vec4(0.0, 0.0, -2.0, 0.0));
  const auto [a, b] = pair_views(good.h, good.h.matches[0], vision::StereoPair::horizontal);
  const LabelImage small{4, 4, std::vector<std::uint16_t>(16, 0)};
  EXPECT_THROW(
      fit_sphere(good.rig, Vec4::Zero(), BlobView{small, a.detection, 0, vision::Camera::a}, b),
      ConfigError);
  Detection off_picture = a.detection;
  off_picture.right.x() = 1e6;
  EXPECT_THROW(fit_column(good.rig, Vec4::Zero(),
                          BlobView{a.blobs, off_picture, a.index, vision::Camera::a}, b),
               ConfigError);
  off_picture.right.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(shows_within(good.rig, Vec4::Zero(), ObstacleShape::sphere(Vec3(3, 0, -2), 0.5),
                            BlobView{a.blobs, off_picture, a.index, vision::Camera::a}),
               ConfigError);
  PairMeasurement empty_h, empty_v;  // nothing matched: nothing to fit, no blobs needed
  EXPECT_NO_THROW(fit_shapes(m.rig, empty_h, empty_v));
  ParallaxModel model = ParallaxModel::points;
  EXPECT_TRUE(parse_parallax_model("shapes", model));
  EXPECT_EQ(model, ParallaxModel::shapes);
  EXPECT_EQ(to_string(model), "shapes");
  EXPECT_FALSE(parse_parallax_model("blobs", model));
  EXPECT_EQ(model, ParallaxModel::shapes);
}

}  // namespace
}  // namespace auvplan::perception
