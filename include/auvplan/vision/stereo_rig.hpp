#pragma once
// The two binocular pairs on the front of the vehicle (paper Sec. II-A, Fig. 2,
// and Sec. III-A, Figs. 4-5): geometry, world -> camera transforms, projection.
//
// Frames.
// * Inertial: the paper's, z up, surface at z = 0. The vehicle pose is
//   eta = (x, y, z, psi) of eq. (1); only yaw rotates the body.
// * Body: x forward (surge), y to port (left), z up; J(psi) of eq. (1) rotates
//   body to inertial about z.
// * Rig: body axes with the origin at the mount point M = (mount_x, 0, 0)_body on
//   the bow, the centre of both pairs.
// * Camera (OpenCV): x right, y down, z forward along body x, so a body vector
//   maps to cam = (-y_b, -z_b, x_b).
// Cameras, all looking along body x, at rig positions
//   A (left)  = (0, +B_H/2, 0),   B (right) = (0, -B_H/2, 0),
//   C (upper) = (0, 0, +B_V/2),   D (lower) = (0, 0, -B_V/2).
// So the baseline A -> B is +x of A's camera frame and C -> D is +y (down) of C's.

#include <string>

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/vision/camera_intrinsics.hpp"
#include "auvplan/vision/parallax_bounds.hpp"

namespace auvplan::vision {

/// The four cameras (see the file comment): A left, B right (horizontal pair),
/// C upper, D lower (vertical pair).
enum class Camera { a, b, c, d };

/// "A", "B", "C" or "D".
std::string to_string(Camera cam);

/// Which bounds eq. (17) applies. `exact`: exact_bounds() for the rig's
/// VisibleDistance (with lens distortion the closed form does not hold and this
/// behaves as `none`); since the visibility rules already drop every point
/// outside the visible set, the exact window never rejects a visible point and
/// serves as a consistency check. `paper`: paper_bounds(), as printed.
/// `none`: no window.
enum class ParallaxWindow { exact, paper, none };

/// "exact", "paper" or "none".
std::string to_string(ParallaxWindow w);
/// Parses "exact", "paper" or "none"; returns false on anything else.
bool parse_parallax_window(const std::string& text, ParallaxWindow& out);

/// What eq. (18) reads for an obstacle nearer than a pair can see (docs/MODEL.md, "Too near
/// to see"). `unseen`, as printed: only points both cameras see count, so an obstacle at the
/// bow, or around the rig in contact, reads 0. `saturate` (ours): an obstacle whose solid
/// enters the cameras' view nearer than the apex of the pair's common field of view, or
/// holds the rig centre, reads the largest vergence angle the pair can measure
/// (too_near_parallax()); the view is the largest circular cone about the heading inside
/// every camera's picture. The environment applies it (geometric cameras only).
enum class TooNear { unseen, saturate };

/// "unseen" or "saturate".
std::string to_string(TooNear t);
/// Parses "unseen" or "saturate"; returns false on anything else.
bool parse_too_near(const std::string& text, TooNear& out);

/// Parameters of the camera rig. The paper prints none of these; the defaults
/// are for a BlueROV2-sized vehicle (0.46 m long, 0.34 m wide): cameras on the
/// bow, B_H = 0.3 m apart across and B_V = 0.2 m apart vertically, and a visible
/// distance of 5 m for clear coastal water.
struct StereoRigParams {
  CameraIntrinsics intrinsics;        // shared by A, B, C, D
  double baseline_h = 0.3;            // m, B_H, distance A-B along body y, > 0
  double baseline_v = 0.2;            // m, B_V, distance C-D along body z, > 0
  double max_visible_distance = 5.0;  // m, Upsilon, > near limit of each pair's common view
  double mount_x = 0.23;              // m, body x of the rig centre (half hull length), finite
  VisibleDistance visible_distance = VisibleDistance::range;  // how Upsilon is measured
  ParallaxWindow window = ParallaxWindow::exact;              // bounds used in eq. (17)
  TooNear too_near = TooNear::unseen;                         // obstacles nearer than the view
};

/// All problems of `p`, paths like "intrinsics.f_px" or "max_visible_distance".
/// Besides signs and finiteness it requires Upsilon to exceed the near limit of
/// both pairs' common field of view, else a pair could never see a point.
Issues validate(const StereoRigParams& p);

/// Rigid transform from the inertial frame to one camera frame:
/// x_cam = rotation * x_world + translation.
struct CameraPose {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();  // m
};

/// Immutable model of the rig built from validated parameters.
class StereoRig {
 public:
  /// Validates `params`; throws ConfigError listing every issue.
  explicit StereoRig(const StereoRigParams& params = {});

  /// The validated parameters the rig was built from.
  const StereoRigParams& params() const noexcept { return params_; }
  /// The intrinsics shared by the four cameras.
  const CameraIntrinsics& intrinsics() const noexcept { return params_.intrinsics; }

  /// Position of a camera's optical centre in the body frame (m).
  Vec3 camera_position_body(Camera cam) const noexcept;

  /// Inertial -> camera transform for pose eta = (x, y, z, psi) (m, m, m, rad).
  CameraPose camera_pose(const Vec4& eta, Camera cam) const noexcept;

  /// A world point in the rig frame (body axes, origin at the mount point), m.
  Vec3 world_to_rig(const Vec4& eta, const Vec3& p_world) const noexcept;

  /// True when a rig-frame point is within Upsilon of the rig centre, measured as
  /// params().visible_distance says (range: |p| <= Upsilon; depth: x <= Upsilon).
  bool within_visible_distance(const Vec3& p_rig) const noexcept;

  /// Projects world points (3 x N, inertial, m) with camera `cam` at pose eta into
  /// `out` (3 x N): rows u, v (px, with distortion) and the depth z_cam (m). For
  /// z_cam <= 0 (behind the camera) u and v are NaN. A pixel is also NaN when its
  /// undistorted radius is beyond monotone_radius_sq(), where the lens model folds.
  /// Allocation-free; `out` must have N columns.
  void project(const Vec4& eta, Camera cam, const Eigen::Ref<const Eigen::Matrix3Xd>& points_world,
               Eigen::Ref<Eigen::Matrix3Xd> out) const noexcept;

  /// The window of eq. (17) in use for a pair (p_min = -inf, p_max = +inf for none).
  const PairBounds& window(StereoPair pair) const noexcept {
    return pair == StereoPair::horizontal ? window_h_ : window_v_;
  }

  /// Range from the pair centre to the apex of its common field of view (m): nothing
  /// nearer is seen by both cameras. This and the two below are the closed forms without
  /// lens distortion (common_fov_near_limit, exact_bounds).
  double near_limit(StereoPair pair) const noexcept {
    return pair == StereoPair::horizontal ? near_limit_h_ : near_limit_v_;
  }
  /// The largest vergence angle the pair can measure, pi - P at the apex (rad): what a
  /// too-near obstacle reads under TooNear::saturate.
  double too_near_parallax(StereoPair pair) const noexcept {
    return pair == StereoPair::horizontal ? too_near_h_ : too_near_v_;
  }
  /// Half-angle of the largest circular cone about the optical axis inside every
  /// camera's picture (rad), without distortion.
  double view_cone_half_angle() const noexcept { return view_cone_; }

  /// monotone_radius_sq() of the intrinsics, cached.
  double monotone_radius_sq() const noexcept { return r2_fold_; }

 private:
  StereoRigParams params_;
  PairBounds window_h_, window_v_;
  double r2_fold_;
  double near_limit_h_, near_limit_v_, too_near_h_, too_near_v_, view_cone_;
};

}  // namespace auvplan::vision
