#include "auvplan/perception/accuracy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numbers>

#include "auvplan/vision/parallax.hpp"
#include "auvplan/world/surface_grid.hpp"
#include "perception/scenes.hpp"

namespace auvplan::perception {
namespace {

using test::open_water;

LabelImage labels(int w, int h) {
  return LabelImage{w, h, std::vector<std::uint16_t>(static_cast<std::size_t>(w) * h, 0)};
}
void fill(LabelImage& img, int u0, int u1, int v0, int v1, std::uint16_t id) {
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) img.ids[static_cast<std::size_t>(v) * img.width + u] = id;
}

// A 40 x 20 picture's truth: obstacle 0 (label 1) in a 10 x 10 square, obstacle 1 (label 2)
// in a 10 x 6 strip.
LabelImage square_and_strip() {
  LabelImage truth = labels(40, 20);
  fill(truth, 0, 10, 0, 10, 1);
  fill(truth, 20, 30, 0, 6, 2);
  return truth;
}

// The square and the strip, and obstacle 2 (label 3) in 4 pixels. Blob 1 covers the strip and
// 40 background pixels (60 of 100 show obstacle 1); blob 2 covers only background.
TEST(AccuracyTest, BlobsAreNamedByTheMajorityOfTheirPixels) {
  LabelImage truth = square_and_strip(), blobs = labels(40, 20);
  fill(truth, 35, 37, 15, 17, 3);
  fill(blobs, 20, 30, 0, 10, 1);
  fill(blobs, 0, 10, 12, 20, 2);
  const std::vector<int> sources = blob_sources(truth, blobs, 2);
  EXPECT_EQ(sources, (std::vector<int>{1, -1}));
  // Visible from 50 px: obstacles 0 (100 px) and 1 (60 px), not 2 (4 px); 1 is found.
  const PictureScore s = score_picture(truth, blobs, sources, 3, 50);
  EXPECT_EQ(s.visible, 2);
  EXPECT_EQ(s.found, 1);
  EXPECT_EQ(s.false_blobs, 1);
  // Obstacle 0's pixels are in no blob, and it covers 100 of 800 px.
  EXPECT_EQ(s.missed, (std::array<int, kMissCauses>{0, 0, 1, 0}));
  EXPECT_EQ(s.split, 0);
  EXPECT_THROW(blob_sources(truth, labels(39, 20), 2), ConfigError);
  EXPECT_THROW(score_picture(truth, labels(39, 20), sources, 3, 50), ConfigError);
}

// The square (obstacle 0) under two blobs that each mostly show it (a nearer obstacle in
// front can cut it so, as can the detector): it is found, and split; obstacle 1 (60 px) under
// one blob is not.
TEST(AccuracyTest, AnObstacleThatTwoBlobsShowIsSplit) {
  const LabelImage truth = square_and_strip();
  LabelImage blobs = labels(40, 20);
  fill(blobs, 0, 10, 0, 4, 1);
  fill(blobs, 0, 10, 6, 10, 2);
  fill(blobs, 20, 30, 0, 6, 3);
  const std::vector<int> sources = blob_sources(truth, blobs, 3);
  ASSERT_EQ(sources, (std::vector<int>{0, 0, 1}));
  const PictureScore s = score_picture(truth, blobs, sources, 2, 50);
  EXPECT_EQ(s.found, 2);
  EXPECT_EQ(s.split, 1);
  AccuracySummary sum;
  PoseAccuracy pose;
  pose.pictures = {s, s, PictureScore{}, PictureScore{}};
  sum.add(pose);
  EXPECT_EQ(sum.solids.split, 2);
}

// A 20 x 10 picture: obstacles 0 and 1 (40 px each) side by side under one blob with 20 px
// of water, which the tie names after obstacle 0, so 1 is merged; obstacle 2 (40 px) under
// a blob of 60 px of water, a false detection. In a 10 x 10 picture without blobs, an
// obstacle of 60 px fills it and one of 20 px is unsegmented.
TEST(AccuracyTest, MissedObstaclesAreCountedByWhereTheirPixelsWent) {
  LabelImage truth = labels(20, 10), blobs = labels(20, 10);
  fill(truth, 0, 4, 0, 10, 1);
  fill(truth, 4, 8, 0, 10, 2);
  fill(truth, 10, 14, 0, 10, 3);
  fill(blobs, 0, 10, 0, 10, 1);
  fill(blobs, 10, 20, 0, 10, 2);
  const std::vector<int> sources = blob_sources(truth, blobs, 2);
  ASSERT_EQ(sources, (std::vector<int>{0, -1}));
  const PictureScore s = score_picture(truth, blobs, sources, 3, 10);
  EXPECT_EQ(s.visible, 3);
  EXPECT_EQ(s.found, 1);
  EXPECT_EQ(s.missed, (std::array<int, kMissCauses>{1, 1, 0, 0}));

  LabelImage full = labels(10, 10);
  fill(full, 0, 10, 0, 6, 1);
  fill(full, 0, 10, 6, 8, 2);
  const PictureScore f = score_picture(full, labels(10, 10), {}, 2, 10);
  EXPECT_EQ(f.missed, (std::array<int, kMissCauses>{0, 0, 1, 1}));

  PoseAccuracy pose;
  pose.pictures = {s, f, s, PictureScore{}};
  AccuracySummary sum;
  sum.add(pose);
  const AccuracySummary once = sum;
  sum.add(once);
  EXPECT_EQ(sum.solids.missed_by(MissCause::merged), 4);
  EXPECT_EQ(sum.solids.missed_by(MissCause::in_false_blob), 4);
  EXPECT_EQ(sum.solids.missed_by(MissCause::unsegmented), 2);
  EXPECT_EQ(sum.solids.missed_by(MissCause::fills_picture), 2);
  EXPECT_EQ(sum.solids.visible - sum.solids.found, 12);
}

// Obstacle 0 stands alone; 1 touches the picture's right border; 2 and 3 touch each other
// (one hides the other) only diagonally at first, which 4-neighbours do not count, then along
// a side; 4 is not in the picture. Only 0 is shown whole.
TEST(AccuracyTest, AnObstacleIsWholeWhenItTouchesNeitherABorderNorAnother) {
  LabelImage truth = labels(40, 20);
  fill(truth, 2, 8, 2, 8, 1);
  fill(truth, 34, 40, 2, 8, 2);
  fill(truth, 12, 16, 10, 14, 3);
  fill(truth, 16, 20, 14, 18, 4);
  EXPECT_EQ(whole_obstacles(truth, 5), (std::vector<bool>{true, false, true, true, false}));
  fill(truth, 16, 20, 10, 14, 4);
  EXPECT_EQ(whole_obstacles(truth, 5), (std::vector<bool>{true, false, false, false, false}));
  truth.ids.pop_back();
  EXPECT_THROW(whole_obstacles(truth, 5), ConfigError);
}

// The window's samples of obstacles shown whole in both pictures are also counted apart.
TEST(AccuracyTest, WholeObstaclesWindowErrorsAreASubsetOfTheWindows) {
  PoseAccuracy pose;
  const double deg = std::numbers::pi / 180.0;
  pose.parallax = {{0, vision::StereoPair::horizontal, 10.0 * deg, 9.0 * deg, true},
                   {1, vision::StereoPair::horizontal, 10.0 * deg, 7.0 * deg, false},
                   {2, vision::StereoPair::horizontal, 0.0, 0.0, true},
                   {0, vision::StereoPair::vertical, 5.0 * deg, 5.5 * deg, true}};
  AccuracySummary s;
  s.add(pose);
  EXPECT_EQ(s.window_error_h_deg.size(), 2u);
  ASSERT_EQ(s.whole_window_error_h_deg.size(), 1u);
  EXPECT_NEAR(s.whole_window_error_h_deg[0], 1.0, 1e-12);
  ASSERT_EQ(s.whole_window_error_v_deg.size(), 1u);
  EXPECT_NEAR(s.whole_window_error_v_deg[0], 0.5, 1e-12);
  AccuracySummary total;
  total.add(s);
  total.add(s);
  EXPECT_EQ(total.whole_window_error_h_deg.size(), 2u);
  EXPECT_EQ(total.whole_window_error_v_deg.size(), 2u);
}

// A sample outside Corollary 2's window (both values 0) is in the overall errors, not in the
// window's; a sample with either value nonzero is in both.
TEST(AccuracyTest, WindowErrorsLeaveOutTheSamplesOutsideTheWindow) {
  PoseAccuracy pose;
  const double deg = std::numbers::pi / 180.0;
  pose.parallax = {{0, vision::StereoPair::horizontal, 0.0, 0.0},
                   {1, vision::StereoPair::horizontal, 10.0 * deg, 9.0 * deg},
                   {2, vision::StereoPair::horizontal, 0.0, 2.0 * deg},
                   {0, vision::StereoPair::vertical, 0.0, 0.0}};
  AccuracySummary s;
  s.add(pose);
  ASSERT_EQ(s.error_h_deg.size(), 3u);
  ASSERT_EQ(s.window_error_h_deg.size(), 2u);
  EXPECT_NEAR(s.window_error_h_deg[0], 1.0, 1e-12);
  EXPECT_NEAR(s.window_error_h_deg[1], 2.0, 1e-12);
  EXPECT_EQ(s.error_v_deg.size(), 1u);
  EXPECT_TRUE(s.window_error_v_deg.empty());
  AccuracySummary total;
  total.add(s);
  total.add(s);
  EXPECT_EQ(total.window_error_h_deg.size(), 4u);
}

// Two spheres in clear, noiseless water ahead of the vehicle, apart: every picture shows both,
// the detector finds both without a false blob, both pairs match them, and the detected
// parallax is the geometric one of eq. (17) within the centre-versus-nearest-point
// difference (the detector measures blob centres and extremes, the geometry the nearest
// surface point), under a degree at these ranges.
TEST(AccuracyTest, SeparateSpheresAreFoundAndMeasured) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(3.0, 0.5, -2.0), 0.25),
                  ObstacleShape::sphere(Vec3(3.5, -0.6, -1.6), 0.3)});
  const Renderer renderer(vision::StereoRig{}, test::clear_water());
  const PoseAccuracy pose =
      measure_pose(renderer, scene, world::surface_points(scene.obstacles, {}),
                   Vec4(0.0, 0.0, -2.0, 0.0), 1, AccuracyParams{});
  for (const PictureScore& s : pose.pictures) {
    EXPECT_EQ(s.visible, 2);
    EXPECT_EQ(s.found, 2);
    EXPECT_EQ(s.false_blobs, 0);
  }
  EXPECT_EQ(pose.mismatched, 0);
  ASSERT_EQ(pose.parallax.size(), 4u);
  AccuracySummary sum;
  sum.add(pose);
  EXPECT_EQ(sum.solids.rate(), 1.0);
  EXPECT_EQ(sum.false_picture_rate(), 0.0);
  ASSERT_EQ(sum.error_h_deg.size(), 2u);
  for (double e : sum.error_h_deg) EXPECT_LT(e, 1.0);
  for (double e : sum.error_v_deg) EXPECT_LT(e, 1.0);
  // Every obstacle is matched once, so (18)'s sums are the samples' sums.
  std::array<double, 2> geometric{}, detected{};
  for (const ParallaxSample& s : pose.parallax) {
    const std::size_t k = s.pair == vision::StereoPair::horizontal ? 0 : 1;
    geometric[k] += s.geometric;
    detected[k] += s.detected;
  }
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_GT(pose.sum_geometric[k], 0.0);
    EXPECT_DOUBLE_EQ(pose.sum_geometric[k], geometric[k]);
    EXPECT_DOUBLE_EQ(pose.sum_detected[k], detected[k]);
    EXPECT_EQ(pose.unmatched[k], 0);
  }
  EXPECT_THROW(measure_pose(renderer, scene, {}, Vec4(0.0, 0.0, -2.0, 0.0), 1, {}), ConfigError);
}

world::Obstacle obstacle(const ObstacleShape& shape) { return world::Obstacle{"", shape}; }

// Overlap joins obstacles into solids, through others too; touching does not. Solids are
// numbered in the order of their first obstacle.
TEST(AccuracyTest, SolidsJoinOverlappingObstacles) {
  const std::vector<world::Obstacle> obstacles = {
      obstacle(ObstacleShape::sphere(Vec3(10, 0, -2), 1)),      // 0: alone
      obstacle(ObstacleShape::sphere(Vec3(0, 0, -2), 1)),       // 1
      obstacle(ObstacleShape::column(Vec3(1.5, 0, -4), 1, 3)),  // 2: into 1
      obstacle(ObstacleShape::sphere(Vec3(3.2, 0, -2), 1)),     // 3: into 2, not 1
      obstacle(ObstacleShape::sphere(Vec3(12, 0, -2), 1)),      // 4: touches 0
      obstacle(ObstacleShape::column(Vec3(-3, 0, -4), 1, 3)),   // 5: alone
  };
  EXPECT_EQ(solids_of(obstacles), (std::vector<int>{0, 1, 1, 1, 2, 3}));
  EXPECT_TRUE(solids_of({}).empty());
  LabelImage truth = labels(6, 1);
  truth.ids = {0, 1, 2, 3, 4, 6};
  EXPECT_EQ(solid_labels(truth, solids_of(obstacles)).ids,
            (std::vector<std::uint16_t>{0, 1, 2, 2, 2, 4}));
  truth.ids[0] = 7;
  EXPECT_THROW(solid_labels(truth, solids_of(obstacles)), ConfigError);
}

// The sweep along x finds what testing every pair finds.
TEST(AccuracyTest, SolidsAgreeWithEveryPairTested) {
  Rng rng(3);
  int joined = 0;  // obstacles that share a solid with an earlier one
  for (int scene = 0; scene < 20; ++scene) {
    std::vector<world::Obstacle> obstacles;
    for (int i = 0; i < 60; ++i) {
      const Vec3 c(rng.uniform(0, 20), rng.uniform(0, 20), rng.uniform(-4, 0));
      obstacles.push_back(obstacle(rng.uniform(0, 1) < 0.5
                                       ? ObstacleShape::sphere(c, rng.uniform(0.2, 1.5))
                                       : ObstacleShape::column(c, rng.uniform(0.2, 1.5), 2)));
    }
    const std::vector<int> solid = solids_of(obstacles);
    // Same solid exactly when some chain of overlapping pairs joins the two: grown by hand.
    std::vector<int> reference(obstacles.size(), -1);
    int next = 0;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (reference[i] >= 0) continue;
      std::vector<std::size_t> stack = {i};
      reference[i] = next;
      while (!stack.empty()) {
        const std::size_t k = stack.back();
        stack.pop_back();
        for (std::size_t q = 0; q < obstacles.size(); ++q)
          if (reference[q] < 0 && overlaps(obstacles[k].shape, obstacles[q].shape)) {
            reference[q] = next;
            stack.push_back(q);
          }
      }
      ++next;
    }
    EXPECT_EQ(solid, reference) << scene;
    joined += static_cast<int>(obstacles.size()) - next;
  }
  EXPECT_GT(joined, 100);  // chains of overlaps occur, so the joining is tested
}

// Two overlapping spheres ahead make one solid: each picture shows one visible solid, found,
// and two visible obstacles; the matches are scored by obstacle, against the eq. (17) of the
// obstacle their blobs mostly show.
TEST(AccuracyTest, OverlappingSpheresAreFoundAsOneSolid) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(3.0, 0.2, -2.0), 0.3),
                  ObstacleShape::sphere(Vec3(3.4, -0.1, -1.9), 0.3)});
  const Renderer renderer(vision::StereoRig{}, test::clear_water());
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  const auto surfaces = world::surface_points(scene.obstacles, {});
  const PoseAccuracy pose = measure_pose(renderer, scene, surfaces, eta, 1, AccuracyParams{});
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(pose.pictures[c].visible, 1);
    EXPECT_EQ(pose.pictures[c].found, 1);
    EXPECT_EQ(pose.pictures[c].false_blobs, 0);
    EXPECT_EQ(pose.shape_pictures[c].visible, 2);
  }
  ASSERT_FALSE(pose.parallax.empty());
  vision::ParallaxWorkspace ws;
  std::array<vision::ObstacleParallax, 2> g;
  for (std::size_t j = 0; j < 2; ++j)
    vision::compute_parallax(renderer.rig(), eta, surfaces[j], ws, g[j]);
  for (const ParallaxSample& s : pose.parallax) {
    const auto j = static_cast<std::size_t>(s.obstacle);
    ASSERT_LT(j, 2u);
    EXPECT_EQ(s.geometric, s.pair == vision::StereoPair::horizontal ? g[j].theta_h : g[j].theta_v);
  }
  AccuracySummary sum;
  sum.add(pose);
  EXPECT_EQ(sum.solids.visible, 4);
  EXPECT_EQ(sum.shapes.visible, 8);
  EXPECT_EQ(sum.solids.rate(), 1.0);
  EXPECT_EQ(sum.shapes.found + sum.shapes.missed_by(MissCause::merged) +
                sum.shapes.missed_by(MissCause::in_false_blob) +
                sum.shapes.missed_by(MissCause::unsegmented) +
                sum.shapes.missed_by(MissCause::fills_picture),
            8);
}

// (18)'s sums per pose: a pair with nothing on either side is left out, as the window's
// samples are; the others' differences are kept with their sign, in degrees.
TEST(AccuracyTest, SumDifferencesLeaveOutPairsWithNothingInView) {
  const double deg = std::numbers::pi / 180.0;
  PoseAccuracy pose;
  pose.sum_detected = {3.0 * deg, 0.0};
  pose.sum_geometric = {5.0 * deg, 0.0};
  pose.unmatched = {1, 2};
  AccuracySummary s;
  s.add(pose);
  ASSERT_EQ(s.sum_difference_h_deg.size(), 1u);
  EXPECT_NEAR(s.sum_difference_h_deg[0], -2.0, 1e-12);
  EXPECT_TRUE(s.sum_difference_v_deg.empty());
  EXPECT_EQ(s.unmatched_h, 1);
  EXPECT_EQ(s.unmatched_v, 2);
  AccuracySummary total;
  total.add(s);
  total.add(s);
  EXPECT_EQ(total.sum_difference_h_deg.size(), 2u);
  EXPECT_EQ(total.unmatched_v, 4);
}

// A sphere whose nearest face is 5.15 m from the rig, beyond Upsilon = 5 m: the geometric
// cameras see none of it, yet its centre's parallax (0.3 / 5.6 rad = 3.07 deg) passes
// Corollary 2's window for the horizontal pair, whose far bound (2.95 deg) is at the
// picture's edge. The environment's rendered source drops it by its
// triangulated range, and so does the measurement unless told not to.
TEST(AccuracyTest, AMatchBeyondUpsilonReadsZeroUnderTheRangeTest) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(0.23 + 5.6, 0.0, -2.0), 0.45)});
  const Renderer renderer(vision::StereoRig{}, test::clear_water());
  const auto surfaces = world::surface_points(scene.obstacles, {});
  AccuracyParams as_is;
  as_is.range_test = false;
  const PoseAccuracy raw =
      measure_pose(renderer, scene, surfaces, Vec4(0.0, 0.0, -2.0, 0.0), 1, as_is);
  const PoseAccuracy tested =
      measure_pose(renderer, scene, surfaces, Vec4(0.0, 0.0, -2.0, 0.0), 1, AccuracyParams{});
  ASSERT_EQ(raw.parallax.size(), 2u);
  ASSERT_EQ(tested.parallax.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(raw.parallax[k].geometric, 0.0);
    EXPECT_EQ(tested.parallax[k].detected, 0.0) << k;
    // The vertical pair's shorter baseline puts this sphere below its window already.
    if (raw.parallax[k].pair == vision::StereoPair::horizontal) {
      EXPECT_GT(raw.parallax[k].detected, 0.0);
    }
  }
}

// An obstacle hidden behind a nearer one is not visible; one whose picture the detector
// merges with its neighbour's is visible but not found: the measurement tells them apart.
TEST(AccuracyTest, OcclusionIsNotCountedAsAMiss) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(2.0, 0.0, -2.0), 0.5),
                  ObstacleShape::sphere(Vec3(5.0, 0.0, -2.0), 0.2)});
  const Renderer renderer(vision::StereoRig{}, test::clear_water());
  const PoseAccuracy pose =
      measure_pose(renderer, scene, world::surface_points(scene.obstacles, {}),
                   Vec4(0.0, 0.0, -2.0, 0.0), 1, AccuracyParams{});
  for (const PictureScore& s : pose.pictures) {
    EXPECT_EQ(s.visible, 1);
    EXPECT_EQ(s.found, 1);
  }
  // The geometric cameras model no occlusion: the hidden sphere's face, 4.57 m from the rig, is
  // within Upsilon and in its window, so its parallax enters the geometric sum, and no match of its
  // own measures it.
  EXPECT_EQ(pose.unmatched[0], 1);
  ASSERT_EQ(pose.parallax.size(), 2u);
  EXPECT_GT(pose.sum_geometric[0], pose.parallax[0].geometric);
}

TEST(AccuracyTest, RandomPosesKeepTheirMargin) {
  const world::ScenarioParams scene =
      open_water({ObstacleShape::sphere(Vec3(0.0, 0.0, -2.0), 1.0),
                  ObstacleShape::column(Vec3(2.0, 2.0, -4.0), 0.5, 2.0)});
  world::ScenarioParams s = scene;
  s.bounds.min = Vec3(-3.0, -3.0, -3.5);
  s.bounds.max = Vec3(3.0, 3.0, -0.5);
  Rng rng(4);
  for (int i = 0; i < 500; ++i) {
    const Vec4 eta = random_free_pose(s, 0.4, rng);
    EXPECT_GE((eta.head<3>() - Vec3(0.0, 0.0, -2.0)).norm(), 1.4);
    // The column (radius 0.5, top at z = -2): beside it, above it, or off its top rim.
    const double beyond_side = std::hypot(eta.x() - 2.0, eta.y() - 2.0) - 0.5;
    const double above_top = eta.z() + 2.0;
    const double to_column = beyond_side <= 0.0 ? above_top
                             : above_top <= 0.0 ? beyond_side
                                                : std::hypot(beyond_side, above_top);
    EXPECT_GE(to_column, 0.4 - 1e-12) << eta.transpose();
    EXPECT_GE(eta.z(), -3.6);
    EXPECT_LE(eta.z(), -0.4);
    EXPECT_GT(eta[3], -M_PI - 1e-12);
    EXPECT_LE(eta[3], M_PI);
  }
}

// With the renderer's labels for blobs every visible obstacle is found, nothing else is, and
// no obstacle is two blobs; the matches are then the matcher's alone, and two separate
// spheres' parallax is measured as the detector's blobs measure it.
TEST(AccuracyTest, LabelSegmentationFindsEveryVisibleObstacle) {
  world::ScenarioParams scene = open_water({ObstacleShape::sphere(Vec3(3.0, 0.5, -2.0), 0.25),
                                            ObstacleShape::sphere(Vec3(3.5, -0.6, -1.6), 0.3),
                                            ObstacleShape::column(Vec3(4.0, 1.4, -4.0), 0.3, 3.0),
                                            ObstacleShape::sphere(Vec3(6.0, 0.2, -2.0), 0.5)});
  const Renderer renderer(vision::StereoRig{}, test::clear_water());
  const auto surfaces = world::surface_points(scene.obstacles, {});
  AccuracyParams ideal;
  ideal.segmentation = Segmentation::labels;
  scene.bounds.min = Vec3(-1.0, -2.0, -3.5);
  scene.bounds.max = Vec3(2.0, 2.0, -0.5);
  Rng rng(3);
  int visible = 0;
  for (int i = 0; i < 10; ++i) {
    const Vec4 eta = random_free_pose(scene, 0.5, rng);
    const PoseAccuracy pose = measure_pose(renderer, scene, surfaces, eta, 1, ideal);
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_EQ(pose.shape_pictures[c].found, pose.shape_pictures[c].visible) << i << c;
      EXPECT_EQ(pose.shape_pictures[c].false_blobs, 0);
      EXPECT_EQ(pose.shape_pictures[c].split, 0);
      visible += pose.shape_pictures[c].visible;
    }
  }
  EXPECT_GE(visible, 20);  // headings are uniform, so many pictures show open water
  const Vec4 ahead(0.0, 0.0, -2.0, 0.0);
  const world::ScenarioParams two =
      open_water({scene.obstacles[0].shape, scene.obstacles[1].shape});
  const auto two_surfaces = world::surface_points(two.obstacles, {});
  const PoseAccuracy by_labels = measure_pose(renderer, two, two_surfaces, ahead, 1, ideal);
  const PoseAccuracy by_detector = measure_pose(renderer, two, two_surfaces, ahead, 1, {});
  ASSERT_EQ(by_labels.parallax.size(), 4u);
  ASSERT_EQ(by_detector.parallax.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(by_labels.parallax[k].obstacle, by_detector.parallax[k].obstacle);
    EXPECT_NEAR(by_labels.parallax[k].detected, by_detector.parallax[k].detected, 0.002) << k;
  }
}

// A far sphere whose face a nearer one hides: the points both pictures show leave the face
// out, so eq. (17) over them is below the geometric value (no occlusion), and every point
// they keep faces both cameras. A sphere alone is shown where it faces the cameras, and its
// value over those points is the geometric one: eq. (17) peaks on its face.
TEST(AccuracyTest, PointsShownInBothLeaveOutWhatANearerObstacleHides) {
  const ObstacleShape far = ObstacleShape::sphere(Vec3(4.6, 0.0, -2.0), 1.0);
  const ObstacleShape near = ObstacleShape::sphere(Vec3(2.0, 0.0, -2.0), 0.3);
  const Renderer renderer(vision::StereoRig{}, test::clear_water());
  const vision::StereoRig& rig = renderer.rig();
  const Vec4 eta(0.0, 0.0, -2.0, 0.0);
  vision::ParallaxWorkspace ws;
  const auto theta_h = [&](const Eigen::Matrix3Xd& points) {
    vision::ObstacleParallax out;
    vision::compute_parallax(rig, eta, points, ws, out);
    return out.theta_h;
  };
  const world::ScenarioParams both = open_water({far, near});
  const Eigen::Matrix3Xd surface = world::surface_points(far, {});
  const auto hidden = render_rig(renderer, both, eta, 1);
  const Eigen::Matrix3Xd shown =
      points_shown_in_both(rig, vision::StereoPair::horizontal, eta, far, surface, 0,
                           hidden[0].labels, hidden[1].labels);
  EXPECT_GT(shown.cols(), 10);
  EXPECT_LT(shown.cols(), surface.cols() / 2);
  EXPECT_GT(theta_h(surface), 0.0);
  EXPECT_LT(theta_h(shown), theta_h(surface) - 0.002);
  for (Eigen::Index i = 0; i < shown.cols(); ++i)
    for (const vision::Camera cam : {vision::Camera::a, vision::Camera::b})
      EXPECT_GT((shown.col(i) - far.center).dot(test::camera_world(rig, eta, cam) - shown.col(i)),
                0.0);
  const auto alone = render_rig(renderer, open_water({far}), eta, 1);
  const Eigen::Matrix3Xd seen = points_shown_in_both(rig, vision::StereoPair::horizontal, eta, far,
                                                     surface, 0, alone[0].labels, alone[1].labels);
  EXPECT_GT(seen.cols(), shown.cols());
  EXPECT_DOUBLE_EQ(theta_h(seen), theta_h(surface));
  // The same points under another obstacle's label are not shown.
  EXPECT_EQ(points_shown_in_both(rig, vision::StereoPair::horizontal, eta, far, surface, 1,
                                 alone[0].labels, alone[1].labels)
                .cols(),
            0);
  EXPECT_THROW(points_shown_in_both(rig, vision::StereoPair::horizontal, eta, far, surface, 0,
                                    LabelImage{}, alone[1].labels),
               ConfigError);
}

}  // namespace
}  // namespace auvplan::perception
