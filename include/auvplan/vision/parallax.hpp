#pragma once
// Binocular parallax of obstacles, paper Sec. III-A Steps 2-4, eqs. (8)-(18).
//
// Angles (13)-(16). The paper takes absolute pixel offsets in (10), which loses
// the side of the image centre a point is on, and arctan(f_ij / d) in (13)-(16)
// is then at most pi/2. We keep the sign. With dx = u - cx, dy = v - cy of the
// undistorted pixel,
//   theta_A = atan2(sqrt(f^2 + dy_A^2),  dx_A)   (angle at A between the ray to the
//                                                 point and the baseline A -> B = +x_cam)
//   theta_B = atan2(sqrt(f^2 + dy_B^2), -dx_B)   (at B, towards A = -x_cam)
//   theta_C = atan2(sqrt(f^2 + dx_C^2),  dy_C)   (at C, towards D = +y_cam, down)
//   theta_D = atan2(sqrt(f^2 + dx_D^2), -dy_D)   (at D, towards C = -y_cam)
// Each is an interior angle of the triangle (camera 1, camera 2, point), so
// pi - theta_A - theta_B is exactly the vergence angle the baseline subtends at the
// point. They agree with (13)-(16) when the point lies between the two optical
// axes; outside, the angle at the camera on the far side exceeds pi/2 and
// (13)-(16) return its supplement, so pi - P is no longer the vergence angle.
// The paper's own experiment (Sec. IV-B, theta_A = 94.7 deg) can only come from
// the signed form.

#include <span>

#include "auvplan/core/shapes.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/vision/stereo_rig.hpp"

namespace auvplan::vision {

/// The two angles of a pair at its cameras (rad, in (0, pi)): (theta_A, theta_B)
/// for the horizontal pair, (theta_C, theta_D) for the vertical one.
struct PairAngles {
  double first = 0.0;   // rad, theta_A or theta_C
  double second = 0.0;  // rad, theta_B or theta_D
};

/// Signed eqs. (13)-(14) from the pixels of one point in A and B, as measured
/// (distorted when the intrinsics have distortion: they are undistorted first).
PairAngles horizontal_angles(const CameraIntrinsics& k, const Vec2& px_a,
                             const Vec2& px_b) noexcept;

/// Signed eqs. (15)-(16) from the pixels of one point in C and D (see above).
PairAngles vertical_angles(const CameraIntrinsics& k, const Vec2& px_c, const Vec2& px_d) noexcept;

/// The rig-frame point (body axes, origin at the mount point, m) whose pixels are
/// `px_first` in A (or C) and `px_second` in B (or D), as measured (undistorted first).
/// The cameras of a pair share their axes, so the depth is the baseline over the
/// disparity of the normalized coordinates along it; NaN when that disparity is not
/// positive (the rays do not meet in front of the rig).
Vec3 triangulate(const StereoRig& rig, StereoPair pair, const Vec2& px_first,
                 const Vec2& px_second) noexcept;

/// Eq. (17): pi - P when bounds.p_min <= P <= bounds.p_max, else 0, with
/// P = first + second. Result in [0, pi).
double windowed_parallax(const PairAngles& angles, const PairBounds& bounds) noexcept;

/// Parallax of a single world point through the full pixel pipeline: project
/// with all four cameras, apply the visibility rules, undistort, eqs. (13)-(17).
/// The reference for compute_parallax (which must agree with it) and for tests.
struct PointParallax {
  bool visible_h = false;  // in front of A and B, inside both images, within Upsilon
  bool visible_v = false;  // same for C and D
  double p_h = 0.0;        // rad, theta_A + theta_B (NaN when not visible_h)
  double p_v = 0.0;        // rad, theta_C + theta_D (NaN when not visible_v)
  double theta_h = 0.0;    // rad, eq. (17) horizontal, 0 when not visible_h or outside the window
  double theta_v = 0.0;    // rad, eq. (17) vertical
};

/// See PointParallax. `p_world` in the inertial frame (m), eta = (x, y, z, psi).
PointParallax point_parallax(const StereoRig& rig, const Vec4& eta, const Vec3& p_world) noexcept;

/// Parallax of one obstacle from its discretised surface (Step 1, Fig. 5): the
/// maxima of eq. (17) over its points, overall and per sector, and counts.
/// Sectors are decided in the rig frame: left = port side (y >= 0), right = y < 0
/// for the horizontal pair; up (z >= 0) and down (z < 0) for the vertical pair.
/// No occlusion is modelled (as in the paper): every surface point in view counts.
struct ObstacleParallax {
  double theta_h = 0.0;        // rad, theta_{H,k#} = max of theta_H over the points, [0, pi)
  double theta_v = 0.0;        // rad, theta_{V,k#}
  double theta_h_left = 0.0;   // rad, max of theta_H over points on the port side
  double theta_h_right = 0.0;  // rad, max over points on the starboard side
  double theta_v_up = 0.0;     // rad, max of theta_V over points above the rig centre
  double theta_v_down = 0.0;   // rad, max over points below
  int count_h = 0;             // points visible to A and B and inside the window
  int count_v = 0;             // points visible to C and D and inside the window
};

/// Scratch for compute_parallax. Points are processed in blocks of kBlock
/// columns, so one workspace serves obstacles of any size and the hot path never
/// allocates. Not shared between threads.
class ParallaxWorkspace {
 public:
  static constexpr Eigen::Index kBlock = 256;  // points per block (8 KB of keys)
  /// Builds the scratch (fixed size, no heap). Build once, reuse every step.
  ParallaxWorkspace();

 private:
  friend void compute_parallax(const StereoRig&, const Vec4&,
                               const Eigen::Ref<const Eigen::Matrix3Xd>&, ParallaxWorkspace&,
                               ObstacleParallax&) noexcept;
  // Per sector, a monotone key of the vergence angle of each point of a block
  // (+inf where the point does not contribute): left, right, up, down.
  Eigen::Array<double, kBlock, 4> keys_;
};

/// Eqs. (8)-(17) for one obstacle: writes `out` from its surface points
/// (3 x N, inertial frame, m; any N, N = 0 gives zeros) seen from pose
/// eta = (x, y, z, psi). Same result as the max of point_parallax() over the
/// points (to rounding). No allocation when `points_world` is a Matrix3Xd or a
/// block of contiguous columns of one.
void compute_parallax(const StereoRig& rig, const Vec4& eta,
                      const Eigen::Ref<const Eigen::Matrix3Xd>& points_world, ParallaxWorkspace& ws,
                      ObstacleParallax& out) noexcept;

/// TooNear::saturate for one obstacle (its solid `shape`, inertial frame) at pose eta: for
/// each pair whose apex the solid comes nearer than inside the rig's view cone (cone_range
/// from the rig centre along the heading, 0 when the solid holds the centre), raises the
/// pair's theta and the sector on the obstacle's side (its centre's, or a column's axis at
/// the rig's height: port when rig y >= 0, up when rig z >= 0) to too_near_parallax().
/// What compute_parallax measured stays where it is larger.
void apply_too_near(const StereoRig& rig, const Vec4& eta, const ObstacleShape& shape,
                    ObstacleParallax& px) noexcept;

/// The sum in eq. (18) over the obstacles in view, sum_k (theta_{H,k} + theta_{V,k})
/// (rad, >= 0). r_avoid(k) of eq. (18) is minus this sum; the reward module
/// applies its weight K2.
double parallax_sum(std::span<const ObstacleParallax> obstacles) noexcept;

}  // namespace auvplan::vision
