#pragma once
// Bounds of the window of eq. (17): the range of P = theta_1 + theta_2 over the
// points a stereo pair can see (Corollary 2 of the paper, and the exact bounds).
//
// Notation for a pair (first camera, second camera) = (A, B) or (C, D): B is the
// baseline length, Upsilon the maximum visible distance, and in normalized image
// units (pixels / f)
//   t1 = extent of the first camera's image towards the second camera
//        (A: (width - cx)/f, C: (height - cy)/f),
//   t2 = extent of the second camera's image towards the first
//        (B: cx/f, D: cy/f),
//   tp = largest extent across the baseline (horizontal pair: max(cy, height - cy)/f,
//        vertical pair: max(cx, width - cx)/f).
// The vergence angle of a point is gamma = pi - P, the angle the baseline
// subtends at it.
//
// What we found about Corollary 2 (docs/MODEL.md, "Parallax window"):
// * P_min = 2 atan(f/X_o) is exact only when the principal point is centred
//   (X_o = width/2). In general the infimum is atan(1/t1) + atan(1/t2), reached at
//   the apex of the common field of view, where the edge rays of the two images
//   cross, at depth B / (t1 + t2) (0.237 m for the default rig).
// * P_max = pi/2 + atan(f/X_o) + atan((X_o Upsilon - f B)/(f Upsilon)) is the value at
//   the point on the first camera's image edge, on the pair's own plane (image row
//   cy for the horizontal pair), at DEPTH Upsilon along the optical axis, with a
//   centred principal point. It is not the supremum for either reading of Upsilon:
//   - Upsilon as depth: points at the image corners (rows 0 or height) at depth
//     Upsilon are farther and give a larger P (default rig: 3.09982 vs the paper's
//     3.09762 rad);
//   - Upsilon as range from the rig centre: the edge point at depth Upsilon lies at
//     range 1.17 Upsilon, outside the visible set, so the supremum is smaller
//     (3.09011 vs 3.09762 rad for the horizontal pair of the default rig).
//   exact_bounds() gives the supremum for both readings.

#include <string>

#include "auvplan/vision/camera_intrinsics.hpp"

namespace auvplan::vision {

/// The two binocular pairs: horizontal (A left, B right, baseline B_H along body
/// y) and vertical (C upper, D lower, baseline B_V along body z).
enum class StereoPair { horizontal, vertical };

/// How the maximum visible distance Upsilon is measured.
/// `range`: Euclidean distance from the rig centre (the mount point midway between
/// the cameras of each pair) to the point, the line-of-sight length through water
/// that limits visibility. `depth`: distance along the optical axis (body x), the
/// reading under which the paper's Corollary 2 was derived.
enum class VisibleDistance { range, depth };

/// "range" or "depth".
std::string to_string(VisibleDistance v);
/// Parses "range" or "depth"; returns false on anything else.
bool parse_visible_distance(const std::string& text, VisibleDistance& out);

/// Window on P = theta_1 + theta_2 (rad): a point contributes pi - P to eq. (17)
/// when p_min <= P <= p_max, else 0.
struct PairBounds {
  double p_min = 0.0;  // rad
  double p_max = 0.0;  // rad
};

/// The window exactly as printed in eq. (17) / Corollary 2:
/// p_min = 2 atan(f/X_o), p_max = pi/2 + atan(f/X_o) + atan((X_o Upsilon - f B)/(f Upsilon)),
/// with X_o = cx for the horizontal pair and Y_o = cy for the vertical pair.
PairBounds paper_bounds(const CameraIntrinsics& k, StereoPair pair, double baseline,
                        double upsilon) noexcept;

/// Infimum and supremum of P over the points in front of both cameras of the
/// pair, inside both images (pinhole, no distortion) and within Upsilon measured
/// as `mode` says. Preconditions: baseline > 0 and Upsilon above
/// common_fov_near_limit() (otherwise no point is visible and the result is
/// meaningless).
///   p_min = atan(1/t1) + atan(1/t2) (apex of the common field of view).
///   range: the vergence angle is smallest on the sphere |p| = Upsilon at the point
///     of the first (or second) camera's edge ray on the pair's plane,
///     gamma = atan2(B Z, Upsilon^2 - B^2/4) with Z the depth of that point,
///     Z = (B t + sqrt(B^2 t^2 - 4 (1 + t^2)(B^2/4 - Upsilon^2))) / (2 (1 + t^2)), t = t1, t2.
///   depth: it is smallest at depth Upsilon on an edge of the image, on the pair's
///     plane (s = 1) or at an image corner (s^2 = 1 + tp^2),
///     gamma = atan2(B s, Upsilon (s^2 + t^2) - B t), t = t1, t2.
///   p_max = pi - (smallest gamma).
PairBounds exact_bounds(const CameraIntrinsics& k, StereoPair pair, double baseline, double upsilon,
                        VisibleDistance mode) noexcept;

/// Distance (measured as `mode` says) from the pair centre to the apex of the
/// pair's common field of view, the nearest point both cameras can see. Upsilon
/// must exceed it, else the pair never sees anything.
double common_fov_near_limit(const CameraIntrinsics& k, StereoPair pair, double baseline,
                             VisibleDistance mode) noexcept;

}  // namespace auvplan::vision
