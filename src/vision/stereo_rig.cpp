#include "auvplan/vision/stereo_rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include "auvplan/core/validate.hpp"

namespace auvplan::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Body -> OpenCV camera axes: cam = (-y_b, -z_b, x_b).
Mat3 body_to_camera_axes() {
  Mat3 r;
  r << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return r;
}

// The window of eq. (17) a rig uses for one pair.
PairBounds select_window(const StereoRigParams& p, StereoPair pair) {
  const double b = pair == StereoPair::horizontal ? p.baseline_h : p.baseline_v;
  switch (p.window) {
    case ParallaxWindow::paper:
      return paper_bounds(p.intrinsics, pair, b, p.max_visible_distance);
    case ParallaxWindow::exact:
      if (!p.intrinsics.has_distortion()) {
        PairBounds w =
            exact_bounds(p.intrinsics, pair, b, p.max_visible_distance, p.visible_distance);
        // The bounds are an infimum and a supremum of the visible set; widen them
        // by far more than rounding so that no visible point is ever rejected.
        w.p_min -= 1e-9;
        w.p_max += 1e-9;
        return w;
      }
      [[fallthrough]];
    case ParallaxWindow::none:
      break;
  }
  return {-kInf, kInf};
}

}  // namespace

std::string to_string(Camera cam) {
  switch (cam) {
    case Camera::a:
      return "A";
    case Camera::b:
      return "B";
    case Camera::c:
      return "C";
    case Camera::d:
      return "D";
  }
  return "?";
}

std::string to_string(ParallaxWindow w) {
  switch (w) {
    case ParallaxWindow::exact:
      return "exact";
    case ParallaxWindow::paper:
      return "paper";
    case ParallaxWindow::none:
      return "none";
  }
  return "?";
}

std::string to_string(TooNear t) { return t == TooNear::unseen ? "unseen" : "saturate"; }

bool parse_too_near(const std::string& text, TooNear& out) {
  if (text == "unseen")
    out = TooNear::unseen;
  else if (text == "saturate")
    out = TooNear::saturate;
  else
    return false;
  return true;
}

bool parse_parallax_window(const std::string& text, ParallaxWindow& out) {
  if (text == "exact")
    out = ParallaxWindow::exact;
  else if (text == "paper")
    out = ParallaxWindow::paper;
  else if (text == "none")
    out = ParallaxWindow::none;
  else
    return false;
  return true;
}

Issues validate(const StereoRigParams& p) {
  Issues issues;
  IssueSink sink(issues);
  sink.include("intrinsics", validate(p.intrinsics));
  sink.positive("baseline_h", p.baseline_h);
  sink.positive("baseline_v", p.baseline_v);
  sink.positive("max_visible_distance", p.max_visible_distance);
  sink.finite("mount_x", p.mount_x);
  if (!issues.empty()) return issues;
  // A pair sees nothing nearer than the apex of its common field of view.
  const struct {
    StereoPair pair;
    double baseline;
    const char* name;
  } pairs[] = {{StereoPair::horizontal, p.baseline_h, "horizontal"},
               {StereoPair::vertical, p.baseline_v, "vertical"}};
  for (const auto& q : pairs) {
    const double near = common_fov_near_limit(p.intrinsics, q.pair, q.baseline, p.visible_distance);
    if (!(p.max_visible_distance > near))
      sink.add("max_visible_distance",
               std::string("must exceed the nearest point both cameras of the ") + q.name +
                   " pair see (" + IssueSink::num(near) + " m, measured as " +
                   to_string(p.visible_distance) + "), got " +
                   IssueSink::num(p.max_visible_distance));
  }
  return issues;
}

StereoRig::StereoRig(const StereoRigParams& params) : params_(params) {
  const Issues issues = validate(params);
  if (!issues.empty())
    throw ConfigError("invalid stereo rig parameters:\n" + format_issues(issues));
  window_h_ = select_window(params_, StereoPair::horizontal);
  window_v_ = select_window(params_, StereoPair::vertical);
  r2_fold_ = vision::monotone_radius_sq(params_.intrinsics);
  const CameraIntrinsics& k = params_.intrinsics;
  for (const auto& [pair, b, near, largest] :
       {std::tuple{StereoPair::horizontal, params_.baseline_h, &near_limit_h_, &too_near_h_},
        std::tuple{StereoPair::vertical, params_.baseline_v, &near_limit_v_, &too_near_v_}}) {
    *near = common_fov_near_limit(k, pair, b, VisibleDistance::range);
    *largest = std::numbers::pi -
               exact_bounds(k, pair, b, params_.max_visible_distance, VisibleDistance::range).p_min;
  }
  const double inner =
      std::min({k.cx, k.width - k.cx, k.cy, k.height - k.cy});  // px to the nearest edge
  view_cone_ = std::atan2(inner, k.f_px);
}

Vec3 StereoRig::camera_position_body(Camera cam) const noexcept {
  const double hb = 0.5 * params_.baseline_h, vb = 0.5 * params_.baseline_v;
  switch (cam) {
    case Camera::a:
      return {params_.mount_x, hb, 0.0};
    case Camera::b:
      return {params_.mount_x, -hb, 0.0};
    case Camera::c:
      return {params_.mount_x, 0.0, vb};
    case Camera::d:
      return {params_.mount_x, 0.0, -vb};
  }
  return {params_.mount_x, 0.0, 0.0};
}

CameraPose StereoRig::camera_pose(const Vec4& eta, Camera cam) const noexcept {
  // x_cam = R_cb (R_z(psi)^T (x_w - t) - c_b), with c_b the camera in the body frame.
  const double c = std::cos(eta(3)), s = std::sin(eta(3));
  Mat3 world_to_body;
  world_to_body << c, s, 0, -s, c, 0, 0, 0, 1;
  CameraPose pose;
  pose.rotation.noalias() = body_to_camera_axes() * world_to_body;
  const Vec3 t = eta.head<3>();
  const Vec3 offset = world_to_body * t + camera_position_body(cam);
  pose.translation.noalias() = -body_to_camera_axes() * offset;
  return pose;
}

Vec3 StereoRig::world_to_rig(const Vec4& eta, const Vec3& p_world) const noexcept {
  const double c = std::cos(eta(3)), s = std::sin(eta(3));
  const double dx = p_world.x() - eta(0), dy = p_world.y() - eta(1);
  return {c * dx + s * dy - params_.mount_x, -s * dx + c * dy, p_world.z() - eta(2)};
}

bool StereoRig::within_visible_distance(const Vec3& p_rig) const noexcept {
  const double u = params_.max_visible_distance;
  if (params_.visible_distance == VisibleDistance::depth) return p_rig.x() <= u;
  return p_rig.squaredNorm() <= u * u;
}

void StereoRig::project(const Vec4& eta, Camera cam,
                        const Eigen::Ref<const Eigen::Matrix3Xd>& points_world,
                        Eigen::Ref<Eigen::Matrix3Xd> out) const noexcept {
  AUVPLAN_CHECK(out.cols() == points_world.cols(), "project: output has " << out.cols()
                                                                          << " columns, expected "
                                                                          << points_world.cols());
  const CameraPose pose = camera_pose(eta, cam);
  const CameraIntrinsics& k = params_.intrinsics;
  // Rigid transform of all points at once, then the lens per point.
  out.noalias() = pose.rotation * points_world;
  out.colwise() += pose.translation;
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    const double z = out(2, j);
    const Vec2 xn(out(0, j) / z, out(1, j) / z);
    if (!(z > 0.0) || xn.squaredNorm() > r2_fold_) {
      out(0, j) = out(1, j) = kNaN;
      continue;
    }
    out.block<2, 1>(0, j) = normalized_to_pixel(k, xn);
  }
}

}  // namespace auvplan::vision
