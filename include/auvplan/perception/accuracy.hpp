#pragma once
// How well the detector (detect.hpp) finds what the renderer (render.hpp) drew, pose by pose:
// each picture's blobs scored against the renderer's label image (the ground truth, used here
// and nowhere in the detector), and each pair's matched parallax against the geometric
// parallax of vision/parallax.hpp, the value the environment observes. Issue 15's targets:
// >= 98% of the obstacles that cover >= 50 px found, false detections in <= 1% of the
// pictures, |theta error| median <= 0.5 deg and 95th percentile <= 2 deg.

#include <array>
#include <cstdint>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/image.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/perception/detect.hpp"
#include "auvplan/perception/render.hpp"
#include "auvplan/perception/shape_fit.hpp"
#include "auvplan/world/scenario.hpp"

namespace auvplan::perception {

/// Upper bound of the poses of one accuracy measurement.
inline constexpr int kMaxAccuracyPoses = 1'000'000;

/// Where a measurement's blobs come from: the detector (what the environment's rendered source
/// uses), or the renderer's labels, one blob per obstacle (detections_of_labels), which scores
/// the matcher and its points on perfect blobs.
enum class Segmentation { detector, labels };

struct AccuracyParams {
  int min_visible_px = 50;  // px: an obstacle counts as visible in a picture from here, [1, 10^8]
  Segmentation segmentation = Segmentation::detector;
  DetectorParams detector;  // with Segmentation::labels, only its min_area_px counts
  MatchParams match;
  ParallaxModel model = ParallaxModel::points;  // what a match's parallax is taken over
  ShapeFitParams shape_fit;                     // with ParallaxModel::shapes
  // true: a match whose nearest located point is beyond Upsilon reads 0, as the environment's
  // rendered source counts it (what the planner observes); false: the matcher's value as it is.
  bool range_test = true;
};

/// All problems of `p`.
Issues validate(const AccuracyParams& p);

/// Each obstacle's solid, 0 .. solids - 1 in the order of each solid's first obstacle:
/// obstacles that share volume (core/shapes.hpp's overlaps), directly or through others, are
/// one solid. The generator lets obstacles overlap (world/scenario_generator.hpp); where two
/// do, the picture shows one body, and where their surfaces meet there is no depth edge to
/// separate them, so the scores below count solids (docs/MODEL.md, "Solids").
std::vector<int> solids_of(const std::vector<world::Obstacle>& obstacles);

/// `truth` with each obstacle label 1 .. solid_of.size() replaced by its solid's, 1 .. solids.
/// Throws ConfigError for a label beyond the obstacles.
LabelImage solid_labels(const LabelImage& truth, const std::vector<int>& solid_of);

/// The obstacle (scenario index) each of the `detections` blobs of `blobs` mostly shows, by
/// the majority of its pixels in `truth`; -1 when most of them show no obstacle. Throws
/// ConfigError when the two label images differ in size.
std::vector<int> blob_sources(const LabelImage& truth, const LabelImage& blobs, int detections);

/// Why a visible obstacle was not found, by where most of its pixels went (ties in this
/// order): into blobs that mostly show another obstacle (the cut between the two failed),
/// into blobs that mostly show no obstacle, or into no blob at all; of those last, whether it
/// covers at least half of the picture, where too little background is left to tell it from.
enum class MissCause : std::size_t { merged, in_false_blob, unsegmented, fills_picture };
inline constexpr std::size_t kMissCauses = 4;

/// One picture: the obstacles visible in it, those some blob mostly shows, the blobs that
/// mostly show no obstacle (false detections), the visible obstacles missed, by cause, and
/// those that two or more blobs mostly show (split: a nearer obstacle in front can do that, as
/// can the detector; each of the blobs is a match of its own, whose parallax the environment
/// sums).
struct PictureScore {
  int visible = 0;
  int found = 0;
  int false_blobs = 0;
  int split = 0;
  std::array<int, kMissCauses> missed{};  // indexed by MissCause
};

/// Scores the picture's detections, `blobs` (their label image) and `sources` (blob_sources
/// of them), against `truth`, whose labels name obstacles 0 .. obstacles - 1 as
/// 1 .. obstacles. ConfigError when the label images differ in size.
PictureScore score_picture(const LabelImage& truth, const LabelImage& blobs,
                           const std::vector<int>& sources, int obstacles, int min_visible_px);

/// Per obstacle (scenario index, labels 1 .. obstacles in `truth`): whether the picture shows
/// it whole, its pixels touching neither a border of the picture nor another obstacle's
/// pixels (4-neighbours): where the matcher's points (the blob's centre and extremes) are all
/// the obstacle's own. Throws ConfigError for a malformed `truth`.
std::vector<bool> whole_obstacles(const LabelImage& truth, int obstacles);

/// PictureScore's detection counts summed over pictures.
struct DetectionCounts {
  int visible = 0;
  int found = 0;
  std::array<int, kMissCauses> missed{};  // visible but not found, by MissCause
  int split = 0;                          // visible and mostly shown by 2+ blobs

  void add(const PictureScore& s) noexcept;
  void add(const DetectionCounts& o) noexcept;
  double rate() const noexcept;  // found / visible (NaN when nothing was visible)
  int missed_by(MissCause c) const noexcept { return missed[static_cast<std::size_t>(c)]; }
};

/// The columns of `surface` (obstacle `obstacle`'s points, scenario index, world frame) that
/// both cameras of `pair` show at pose `eta`: each point faces the camera (the shapes are
/// convex, so the camera is outside the surface's tangent plane there) and lies inside the
/// picture within a pixel of a pixel that `first` and `second` (the pair's label images)
/// label as the obstacle, so no nearer obstacle hides it. Eq. (17) over these points is what
/// a perfect pair of pictures could measure; over every surface point (no occlusion, as in
/// the paper) it is what the environment observes. ConfigError for label images that are not
/// the rig's image size.
Eigen::Matrix3Xd points_shown_in_both(const vision::StereoRig& rig, vision::StereoPair pair,
                                      const Vec4& eta, const ObstacleShape& shape,
                                      const Eigen::Matrix3Xd& surface, int obstacle,
                                      const LabelImage& first, const LabelImage& second);

/// A matched obstacle of a pair whose two blobs show the same obstacle.
struct ParallaxSample {
  int obstacle = 0;
  vision::StereoPair pair = vision::StereoPair::horizontal;
  double geometric = 0.0;  // rad, theta_H (or theta_V) of eq. (17) by compute_parallax
  double detected = 0.0;   // rad, window_parallax of the match under AccuracyParams::model
  bool whole = false;      // whole_obstacles in both pictures of the pair
  double shown = 0.0;      // rad, eq. (17) over the points both pictures show
                           // (points_shown_in_both)
  ShapeKind kind = ShapeKind::sphere;  // the obstacle's
  // ParallaxModel::shapes: the kind of the shape fitted to the match (none where none fits).
  std::optional<ShapeKind> fitted = std::nullopt;
};

struct PoseAccuracy {
  std::array<PictureScore, 4> pictures;        // cameras A, B, C, D, by solid (solids_of)
  std::array<PictureScore, 4> shape_pictures;  // the same by obstacle, each shape on its own
  std::vector<ParallaxSample> parallax;
  int mismatched = 0;  // matches whose blobs show different obstacles, or none
  // Per pair (horizontal, vertical), what the planner gets: eq. (18)'s sum as the
  // environment's rendered source takes it (every match's value, a mismatched one's and each
  // part's of an obstacle that two blobs show included) and as the geometric cameras do
  // (every obstacle's), rad; and the obstacles whose geometric value is positive but that no
  // match of their own measured (ParallaxSample covers only matched ones).
  std::array<double, 2> sum_detected{}, sum_geometric{};
  std::array<int, 2> unmatched{};
};

/// Renders the rig at `eta` (noise from `seed`), detects, matches and scores: the pictures by
/// solid (solids_of) and by obstacle, the matches by obstacle (a match's blobs show the
/// obstacle that most of their pixels show, and its parallax is scored against that
/// obstacle's). `surfaces` holds each scenario obstacle's surface points
/// (world::surface_points).
PoseAccuracy measure_pose(const Renderer& renderer, const world::ScenarioParams& scene,
                          const std::vector<Eigen::Matrix3Xd>& surfaces, const Vec4& eta,
                          std::uint64_t seed, const AccuracyParams& p);

/// Totals over poses.
struct AccuracySummary {
  int poses = 0;
  int pictures = 0;
  DetectionCounts solids;  // by solid (PoseAccuracy::pictures)
  DetectionCounts shapes;  // by obstacle, each shape on its own (PoseAccuracy::shape_pictures)
  int pictures_with_false = 0;
  int false_blobs = 0;
  int mismatched = 0;
  std::vector<double> error_h_deg;  // |detected - geometric| of the horizontal samples, deg
  std::vector<double> error_v_deg;  // the vertical ones
  // The same over the samples inside Corollary 2's window (geometric or detected value not
  // 0): outside it both are 0 and the error is exact, which pulls the median of all to 0.
  std::vector<double> window_error_h_deg;
  std::vector<double> window_error_v_deg;
  // The window's samples of obstacles that both pictures show whole (ParallaxSample::whole).
  std::vector<double> whole_window_error_h_deg;
  std::vector<double> whole_window_error_v_deg;
  // Against the points both pictures show (ParallaxSample::shown): |detected - shown| where
  // either is not 0, and how far the geometric value is from what the pictures show,
  // |shown - geometric| where either is not 0 (faces a nearer obstacle hides; compute_parallax
  // counts only points inside both pictures, so the borders hide none it counts).
  std::vector<double> shown_window_error_h_deg;
  std::vector<double> shown_window_error_v_deg;
  std::vector<double> hidden_gap_h_deg;
  std::vector<double> hidden_gap_v_deg;
  // Per pose, eq. (18)'s sum detected less geometric (PoseAccuracy::sum_detected), deg, where
  // either is not 0.
  std::vector<double> sum_difference_h_deg;
  std::vector<double> sum_difference_v_deg;
  int unmatched_h = 0;  // PoseAccuracy::unmatched, summed
  int unmatched_v = 0;
  // ParallaxModel::shapes, per pair (horizontal, vertical), over the samples inside the
  // window: those fitted with the obstacle's own kind, with the other kind, and not fitted.
  std::array<int, 2> fitted_right{}, fitted_wrong{}, unfitted{};

  double false_picture_rate() const noexcept;  // pictures_with_false / pictures
  void add(const PoseAccuracy& pose);
  void add(const AccuracySummary& other);
};

/// measure_pose at `poses` (in [1, kMaxAccuracyPoses]) poses of `scene` drawn by
/// random_free_pose (margin 0.5 m) from Rng(seed), pose i's sensor noise from
/// Rng::derived(seed, i + 1): the same poses and noise for every renderer, so a sweep over
/// the water compares like with like.
AccuracySummary measure_accuracy(const Renderer& renderer, const world::ScenarioParams& scene,
                                 const std::vector<Eigen::Matrix3Xd>& surfaces, int poses,
                                 std::uint64_t seed, const AccuracyParams& p);

/// A uniform pose in the scenario's bounds, heading uniform in (-pi, pi], whose cameras' centre
/// is at least `margin` m from every obstacle, the floor and the surface (redrawn otherwise;
/// throws Error after 10^5 draws).
Vec4 random_free_pose(const world::ScenarioParams& scene, double margin, Rng& rng);

}  // namespace auvplan::perception
