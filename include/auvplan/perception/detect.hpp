#pragma once
// Obstacles found in one camera picture, from the picture alone (no labels, no geometry), and
// matched across a stereo pair; then the parallax of each matched obstacle through the signed
// eqs. (13)-(17) of vision/parallax.hpp (paper Sec. IV-B: the obstacle's centre pixel in the
// left and the right picture gives theta_A, theta_B and theta_H, Fig. 16).
//
// Segmentation. The vehicle only yaws (eq. (1)), so the cameras stay level and the water, the
// floor and the surface change down the picture but not along a row. Each row's background
// colour is tracked from a seed row up and down the picture: the median of the row's pixels
// near the neighbouring row's background, so an obstacle that covers most of a row stays
// foreground while some water shows beside it. Tracks start from the top and bottom rows'
// medians and from what departs from them, and each row takes the least red of the colours
// the tracks hold there (water absorbs red fastest, so its veiling light is the least red
// colour in the picture). A pixel is an obstacle when a channel departs
// from its row's background by more than a threshold (the larger of min_contrast and
// noise_factor robust standard deviations of the background pixels' departures). Depth edges
// (jumps of the smoothed colour, where two obstacles at different distances meet) cut the
// mask; the parts grow back to their rims, and parts that meet without a step in colour (a
// shading ramp: a ramp plus a step fitted across their border finds no step) join again.
// A 3 x 3 opening removes single noisy pixels, and each 8-connected blob of at least
// min_area_px pixels is one detection. An obstacle that fills every row it is on, that the
// water has coloured like itself, or that meets another at nearly its distance and colour, is
// not found (docs/MODEL.md, "Perception"; docs/perception/README.md).

#include <optional>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/image.hpp"
#include "auvplan/core/shapes.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/vision/parallax.hpp"

namespace auvplan::perception {

struct DetectorParams {
  double min_contrast = 12.0;  // grey levels, smallest departure from the row background, [1, 255]
  double noise_factor = 5.0;   // robust standard deviations above which a pixel departs, [0, 100]
  int min_area_px = 50;        // px, smallest blob kept, [1, 10^8]
  // Smallest |dx| + |dy| (Sobel, grey levels, on the picture smoothed by a 5 x 5 Gaussian)
  // that cuts the mask as a depth edge, so that overlapping obstacles give separate blobs;
  // never below 2.5 noise sigmas. [0, 2040]; 0 = no cut.
  double edge_contrast = 10.0;
  // Depth of the notches at which a blob is split in two, px: a notch this deep in its
  // outline, mostly open water, marks two obstacles joined in one colour (a sphere on a
  // column, two columns side by side); so does one a quarter as deep that a vertical side
  // twice this long leaves (a far column's sliver beside a near one). The blob is cut between
  // its two deepest such notches, or across from a lone one: up or down the vertical side it
  // leaves along, if any, else straight on from its chord. In pixels, as min_area_px: a
  // smaller picture wants it smaller (docs/perception/README.md). [0, 10^4]; 0 = no split.
  double neck_depth_px = 5.0;
};

/// All problems of `p`, paths like "min_area_px".
Issues validate(const DetectorParams& p);

/// One blob. Pixel coordinates are continuous, as vision::in_image has them: pixel (i, j)
/// covers [i, i + 1) x [j, j + 1), so its centre is (i + 0.5, j + 0.5).
struct Detection {
  Vec2 centre = Vec2::Zero();  // px, mean of the blob's pixel centres
  // The extreme points: the mean of the pixel centres on the blob's first column (left),
  // last column (right), first row (top) and last row (bottom).
  Vec2 left = Vec2::Zero();      // px
  Vec2 right = Vec2::Zero();     // px
  Vec2 top = Vec2::Zero();       // px
  Vec2 bottom = Vec2::Zero();    // px
  int area_px = 0;               // px, pixels in the blob
  Vec3 mean_rgb = Vec3::Zero();  // grey levels, mean colour (for matching by appearance)
};

/// The obstacles in `image`, largest first. With `blobs`, also which pixels each one is made
/// of: blobs->at(x, y) = k + 1 for detection k, 0 elsewhere (what the accuracy measurement
/// scores against the renderer's labels). Throws ConfigError for an invalid `p` or an image
/// whose buffer does not match its size. At most 65,535 detections are labelled.
std::vector<Detection> detect_obstacles(const Image& image, const DetectorParams& p = {},
                                        LabelImage* blobs = nullptr);

/// The ideal segmenter: one detection per label of `labels` (the renderer's ground truth,
/// render.hpp) that covers at least `min_area_px` pixels, described as detect_obstacles
/// describes its blobs (the colours from `image`), largest first, and with `blobs` their label
/// image. What the matcher makes of perfect blobs, which separates the detector's errors from
/// the measurement's (perception-accuracy --segmentation labels). Throws ConfigError when the
/// label image is not the picture's size or min_area_px < 1.
std::vector<Detection> detections_of_labels(const Image& image, const LabelImage& labels,
                                            int min_area_px, LabelImage* blobs = nullptr);

struct MatchParams {
  /// px, largest difference of the centres across the epipolar direction (rows for the
  /// horizontal pair, columns for the vertical), beyond the blobs' own size difference, [0, 10^4]
  double epipolar_tolerance_px = 4.0;
  /// false: the pair is not rectified (Fig. 16's pair is not: its centres differ by 47 rows),
  /// so only the order of the blobs along the baseline is used, and a single blob in each
  /// picture always matches.
  bool rectified = true;
};

/// All problems of `p`.
Issues validate(const MatchParams& p);

/// One obstacle seen by both cameras of a pair: its detections and its parallax.
struct MatchedObstacle {
  int first = 0;              // index into the first camera's detections (A or C)
  int second = 0;             // index into the second camera's (B or D)
  vision::PairAngles angles;  // rad, (theta_A, theta_B) or (theta_C, theta_D) of the centres
  double theta = 0.0;         // rad, pi - P of the centres, P = theta_A + theta_B
  // The points of a blob that are the obstacle's own: each extreme point that is not on a
  // border (a blob cut by the picture's edge ends where the picture does), and its centre when
  // the blob touches no border, or, for the horizontal pair, no side border (the top and
  // bottom borders cut the same rows of both pictures, so the same part of the obstacle). A
  // pair of points counts when it is the obstacle's own in both pictures. When no pair counts
  // (an obstacle cut on every side), all five do.
  double theta_windowed = 0.0;     // rad, eq. (17): the largest pi - P inside the rig's window
                                   // of the counted pairs and of nearest_rig, else 0
  Vec3 centre_rig = Vec3::Zero();  // m, the centres triangulated (vision::triangulate), rig
                                   // frame; NaN when their disparity is not positive. For a
                                   // sphere or a column this is near its centre or axis.
  double half_width_m = 0.0;       // m, half the first blob's width at that depth: the
                                   // radius of a sphere or column when no side border cuts
                                   // the blob
  // m, rig frame: the nearest point located on the obstacle, the face (centre_rig less
  // half_width_m along its ray, where the geometric cameras' largest vergence angle is) when
  // the centres count, else the nearest of the counted extreme pairs triangulated; NaN
  // when none is in front of the rig.
  Vec3 nearest_rig = Vec3::Zero();
  // ParallaxModel::shapes (fit_shapes in shape_fit.hpp): the shape fitted to the blobs, in
  // the world of the vehicle at pose 0 (body axes, origin at the vehicle); eq. (17) over its
  // surface as the geometric cameras sample it (rad); and its point nearest the rig centre
  // (m, rig frame). No shape where none fits.
  std::optional<ObstacleShape> shape;
  double theta_shape = 0.0;
  Vec3 nearest_shape_rig = Vec3::Zero();
};

/// Which points the rendered cameras' eq. (17) is taken over (cameras.parallax_model).
/// `points` (ours, the default): the matcher's points, each blob's centre and extremes
/// (MatchedObstacle::theta_windowed). `shapes` (ours): the sphere or column fitted to the
/// blobs (shape_fit.hpp), its surface sampled as the geometric cameras sample it; the
/// matcher's points where no shape fits.
enum class ParallaxModel { points, shapes };

/// "points" or "shapes".
std::string to_string(ParallaxModel m);
/// Parses "points" or "shapes"; false on anything else.
bool parse_parallax_model(const std::string& text, ParallaxModel& out);

/// The match's eq. (17) value under `model`: theta_shape where a shape fits and the model is
/// `shapes`, else theta_windowed.
double window_parallax(const MatchedObstacle& m, ParallaxModel model) noexcept;
/// Its nearest located point under `model` (nearest_shape_rig or nearest_rig), rig frame.
const Vec3& nearest_located(const MatchedObstacle& m, ParallaxModel model) noexcept;

/// The range test of the rendered cameras: true when the match's nearest located point
/// (nearest_located) is finite and within Upsilon of the rig, where the geometric cameras
/// count surface points.
bool within_visible_distance(const vision::StereoRig& rig, const MatchedObstacle& m,
                             ParallaxModel model = ParallaxModel::points) noexcept;

/// Matches the detections of a pair's first camera (A of the horizontal pair, C of the
/// vertical) with the second's (B or D) and measures each match. A point is seen further
/// along the baseline in the first camera than in the second (u_A > u_B, v_C > v_D), so a
/// candidate must have a positive disparity; rectified pairs must also agree across it: the
/// centres within the tolerance and the blobs' size difference, and one pair of ends within
/// the tolerance; where a border along the baseline cuts either blob, so that each picture
/// shows a part the other does not, either the centres within the tolerance or the ends; where
/// both blobs reach the same border across it (the bottom of A and B: a near column's foot)
/// and not the other, their free ends within the tolerance also suffice, since the two pictures
/// show different parts of the obstacle above that border and its centres can lie rows apart.
/// Each detection matches at most once, nearest first (rows, colour).
std::vector<MatchedObstacle> match_pair(const vision::StereoRig& rig, vision::StereoPair pair,
                                        const std::vector<Detection>& first,
                                        const std::vector<Detection>& second,
                                        const MatchParams& p = {});

/// Per match, the index of the first match (in `matches`' order) that shows the same obstacle:
/// its own unless, in both pictures, its blob and another match's touch (boxes at most a
/// pixel apart) with their left and right ends within a tenth of the wider one's width, at
/// nearly one range (within the larger half width; the triangulated centres', or the nearest
/// located point's of a match cut by a border along the baseline), as a column's lit lid and
/// shaded wall do when the depth-edge cut parts them. Eq. (18) sums each obstacle once, by the
/// largest value of its matches. `matches` are match_pair's of `first` and `second`.
std::vector<int> same_obstacle_as(const vision::StereoRig& rig, vision::StereoPair pair,
                                  const std::vector<MatchedObstacle>& matches,
                                  const std::vector<Detection>& first,
                                  const std::vector<Detection>& second);

/// Eq. (18)'s sum over a pair's matches, each obstacle once (same_obstacle_as): the largest
/// of `values` (one per match, rad) per obstacle, summed. Throws Error unless `same_as` has
/// one entry per value, each naming a match at or before its own.
double sum_per_obstacle(const std::vector<int>& same_as, const std::vector<double>& values);

/// Detection in both pictures of a pair and their matches (what `auvplan parallax` prints).
struct PairMeasurement {
  std::vector<Detection> first, second;  // A and B, or C and D
  std::vector<MatchedObstacle> matches;
  LabelImage first_blobs, second_blobs;  // the detections' blob images, when kept
};

/// detect_obstacles on each picture, then match_pair; with `keep_blobs`, the blob images too
/// (what fit_shapes reads). Throws ConfigError when a picture's size is not the rig's image
/// size (naming the camera), or for invalid parameters.
PairMeasurement measure_pair(const vision::StereoRig& rig, vision::StereoPair pair,
                             const Image& first, const Image& second,
                             const DetectorParams& detector = {}, const MatchParams& match = {},
                             bool keep_blobs = false);

}  // namespace auvplan::perception
