#pragma once
// The obstacle's shape fitted to its blobs, and eq. (17) over the fitted shape: the parallax
// model `shapes` (ours). The matcher's points (detect.hpp) fail where the picture's border cuts
// an obstacle: eq. (17) peaks at the face nearest the rig, and a cut blob's centre and
// extremes are not points of it (docs/perception/README.md, "The window's error taken
// apart"). The scene holds two solids of known form (Definition 1), so the outlines fix them:
// - a sphere's outline is a circle of the sphere's tangent cone from each camera: the rays
//   r through its own outline edges satisfy r . w = 1 with w = axis / cos(alpha), linear
//   least squares; the two cameras' axes meet at the centre, at distance D, and R = D sin alpha;
// - a floor-standing column's sides are vertical lines, each a plane tangent to the wall:
//   in the top view, n . c -/+ R = n . o for the left and right sides, where n is the ray's
//   left normal and o the camera, linear in the axis c and the radius R. A level pair of
//   cameras gives the same line twice, so the sides come from the horizontal pair A/B (three
//   of its four side lines), the lid's and the foot's rims from where a ray through the
//   blob's top and bottom meets the wall.
// An outline edge is the obstacle's own when its pixel is not on the picture's border and has
// no 4-neighbour in another blob. The vehicle only yaws (eq. (1)), so a column's axis is
// vertical in every camera.

#include <optional>

#include "auvplan/core/error.hpp"
#include "auvplan/core/image.hpp"
#include "auvplan/core/shapes.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/perception/detect.hpp"
#include "auvplan/vision/stereo_rig.hpp"

namespace auvplan::perception {

struct ShapeFitParams {
  /// px: the largest root mean square distance of a blob's own outline edges from the circle
  /// of the fitted cone, for the blob to be a sphere's (a column's corners lie far off any
  /// circle), (0, 100]
  double sphere_residual_px = 0.75;
  /// Fewest own outline edges per picture for a sphere, and fewest rim rays over both
  /// pictures for a column seen from one side, [3, 10^6]
  int min_edges = 12;
  /// A fit that explains both of a match's blobs at least this well (silhouette_overlap, the
  /// smaller of the two) is taken at once; else fit_shapes takes the candidate that explains
  /// them best. 0: the first fit, as fit_column orders them (a match with none still gets
  /// the columns fitted to both pairs). [0, 1]
  double min_overlap = 0.95;
};

/// All problems of `p`.
Issues validate(const ShapeFitParams& p);

/// One blob of one camera's picture, as the detector gave it.
struct BlobView {
  const LabelImage& blobs;     // the detector's blob image of the picture (detect_obstacles)
  const Detection& detection;  // the blob's description
  int index = 0;               // the detection's index; its pixels are labelled index + 1
  vision::Camera camera = vision::Camera::a;
};

/// The sphere whose tangent cones from the two cameras are the blobs' outlines, at vehicle
/// pose `eta` (world frame); nullopt when either outline has fewer than min_edges own edges,
/// spans too little of a circle to fix one, keeps less than 60% of its edges on the trimmed
/// fit or lies farther from it than sphere_residual_px, or when the two axes do not meet in
/// front of both cameras or give radii more than 25% apart. Throws ConfigError when a blob
/// image is not the rig's picture size or a detection's box leaves it.
std::optional<ObstacleShape> fit_sphere(const vision::StereoRig& rig, const Vec4& eta,
                                        const BlobView& first, const BlobView& second,
                                        const ShapeFitParams& p = {});

/// The floor-standing column whose wall the side ends of the blobs in A and B touch, at pose
/// `eta` (world frame): from three or four of the side lines when the fit agrees with both
/// silhouettes, else, where both pictures show one side only, with the radius at which the
/// rim rays (at least min_edges) meet the wall at one height per rim. Its lid and foot are
/// where the rims at the blobs' middle columns meet the wall, and an end that a border or
/// another blob cuts where the ray through the blob's end meets the near wall. nullopt when
/// nothing fixes the column or the radius is outside (0.02, 20) m. Throws as fit_sphere.
std::optional<ObstacleShape> fit_column(const vision::StereoRig& rig, const Vec4& eta,
                                        const BlobView& a, const BlobView& b,
                                        const ShapeFitParams& p = {});

/// Whether `blob` lies within a column's silhouette in `blob.camera`'s picture at pose `eta`:
/// between its tangent bearings across (within 3 px) and sharing a row with it down (between
/// the rows of its lid's and foot's nearest and farthest points; an end the horizontal pair
/// saw cut may lie inside what this camera shows); for a sphere, its centre inside the blob's
/// box. How a vertical pair's match finds the column the horizontal pair fitted. Throws as
/// fit_sphere.
bool shows_within(const vision::StereoRig& rig, const Vec4& eta, const ObstacleShape& shape,
                  const BlobView& blob);

/// How well `shape` explains `blob`: over the blob's box and a margin round it (a quarter of
/// its side, at least 4 px; every pixel, or a regular grid of 1024 to 4096 of them in a larger
/// region), the pixels whose ray meets the shape and are the blob's, over those that are
/// either, leaving out pixels of other blobs (a nearer obstacle may hide the shape there). 1 for
/// a perfect fit, 0 for none. Throws as fit_sphere.
double silhouette_overlap(const vision::StereoRig& rig, const Vec4& eta, const ObstacleShape& shape,
                          const BlobView& blob);

/// ParallaxModel::shapes on both pairs' measurements at one pose (measure_pair with
/// keep_blobs; either may be empty). Each horizontal match's candidates are the sphere fitted
/// to its blobs in A and B, the columns in fit_column's order, then, when the matcher takes it
/// and others for one obstacle (same_obstacle_as: a column's lid and wall), the columns
/// fitted to the group's blobs merged, then the columns tangent to its side lines and a
/// vertical match's together (C and D stand midway between A and B: the wall seen from a
/// third place); each vertical match's the sphere fitted in C and D, the horizontal matches'
/// columns within whose silhouette both its blobs lie (shows_within), the columns fitted to its
/// lines and a horizontal match's that the horizontal match took, then the other horizontal
/// columns, each only if it explains both blobs at least 0.8, then the columns fitted to its
/// lines and those of a blob in A or B that no horizontal match takes (the wall from two
/// places), each only if it explains that blob at least 0.95 and C and D at least 0.8. Each later
/// kind is offered only while nothing explains the match well. A match takes the first candidate
/// that explains both of its blobs at least p.min_overlap (silhouette_overlap), else the one that
/// explains them best: the first fit that passes its own tests can be a wrong one (a lid's corner
/// taken for a side, a neighbour's edge), and the pictures tell. Sets MatchedObstacle::shape,
/// theta_shape and nearest_shape_rig (pose 0). Throws ConfigError when a measurement with
/// detections holds no blob images of the rig's picture size, or for invalid `p`.
void fit_shapes(const vision::StereoRig& rig, PairMeasurement& horizontal,
                PairMeasurement& vertical, const ShapeFitParams& p = {});

}  // namespace auvplan::perception
