#include "auvplan/vision/parallax.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/core/angles.hpp"
#include "auvplan/vision/sonar.hpp"

namespace auvplan::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The hot loop ranks points by key = cot(gamma) |cot(gamma)|, gamma = pi - P the
// vergence angle: the key decreases strictly with gamma on (0, pi) and needs no
// square root (a libm sqrt call would stop the loop from vectorising). The window
// of eq. (17) on P becomes a window on the key: cot(pi - P) = -cot(P).
double key_of_p(double p) {
  if (p <= 0.0) return -kInf;
  if (p >= kPi) return kInf;
  const double c = -std::cos(p) / std::sin(p);
  return c * std::abs(c);
}

// Vergence angle in (0, pi) from its key; 0 for "no point" (+inf).
inline double angle_from_key(double key) {
  if (!(key < kInf)) return 0.0;
  return std::atan2(1.0, std::copysign(std::sqrt(std::abs(key)), key));
}

// Constants of one compute_parallax call.
struct Kernel {
  double c, s, tx, ty, tz, mount_x;               // pose: yaw cos/sin, position, rig offset
  double hb, vb, bh2, bv2;                        // half baselines, squared baselines
  double f, cx, cy, width, height;                // intrinsics
  double k1, k2, p1, p2, r2_fold;                 // distortion
  double u2, lateral_weight;                      // visible distance: x^2 + w (y^2 + z^2) <= u2
  double key_lo_h, key_hi_h, key_lo_v, key_hi_v;  // eq. (17) window as keys
};

// True when the distorted pixel of normalized coordinates (x, y) is inside the
// image and (x, y) is within the radius where the lens model folds.
inline bool distorted_in_image(const Kernel& q, double x, double y) {
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (q.k1 + r2 * q.k2);
  const double xd = x * radial + 2.0 * q.p1 * x * y + q.p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + q.p1 * (r2 + 2.0 * y * y) + 2.0 * q.p2 * x * y;
  const double u = q.cx + q.f * xd, v = q.cy + q.f * yd;
  return (r2 <= q.r2_fold) & (u >= 0.0) & (u < q.width) & (v >= 0.0) & (v < q.height);
}

// One block of points: per point and sector, the key of its vergence angle when
// it contributes to eq. (17), else +inf. Written as one branch-free loop so
// that the compiler vectorises it; the maxima are then vectorised reductions.
template <bool kDistort>
void block_keys(const Kernel& q, const double* pts, Eigen::Index stride, Eigen::Index m,
                double* key_left, double* key_right, double* key_up, double* key_down, int& count_h,
                int& count_v) {
  int n_h = 0, n_v = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    // World -> rig frame (body axes at the mount point).
    const double* p = pts + i * stride;
    const double dx = p[0] - q.tx, dy = p[1] - q.ty;
    const double x = q.c * dx + q.s * dy - q.mount_x;
    const double y = -q.s * dx + q.c * dy;
    const double z = p[2] - q.tz;
    // Normalized image coordinates in each camera, cam = (-y_b, -z_b, x_b) about
    // the camera centre; A and B share the row, C and D share the column.
    const double inv = 1.0 / x;
    const double xa = (q.hb - y) * inv, xb = (-q.hb - y) * inv, yh = -z * inv;
    const double xv = -y * inv, yc = (q.vb - z) * inv, yd = (-q.vb - z) * inv;
    // Visibility: in front, within Upsilon, inside both images of the pair.
    const bool near = (x > 0.0) & (x * x + q.lateral_weight * (y * y + z * z) <= q.u2);
    bool in_h, in_v;
    if constexpr (kDistort) {
      in_h = distorted_in_image(q, xa, yh) & distorted_in_image(q, xb, yh);
      in_v = distorted_in_image(q, xv, yc) & distorted_in_image(q, xv, yd);
    } else {
      const double ua = q.cx + q.f * xa, ub = q.cx + q.f * xb, vh = q.cy + q.f * yh;
      const double uv = q.cx + q.f * xv, vc = q.cy + q.f * yc, vd = q.cy + q.f * yd;
      in_h = (ua >= 0.0) & (ua < q.width) & (ub >= 0.0) & (ub < q.width) & (vh >= 0.0) &
             (vh < q.height);
      in_v = (uv >= 0.0) & (uv < q.width) & (vc >= 0.0) & (vc < q.height) & (vd >= 0.0) &
             (vd < q.height);
    }
    // Vergence angle gamma = pi - theta_A - theta_B. With theta_A = atan2(s, xa),
    // theta_B = atan2(s, -xb), s = sqrt(1 + yh^2) (eqs. (13)-(14) divided by f):
    // sin(gamma) = s (xa - xb), cos(gamma) = xa xb + s^2, xa - xb = B_H / x, so
    // cot(gamma) |cot(gamma)| = n |n| / ((B_H / x)^2 s^2) with n = xa xb + s^2.
    // Same for C, D with the roles of the image axes swapped.
    const double sh2 = 1.0 + yh * yh, sv2 = 1.0 + xv * xv;
    const double nh = xa * xb + sh2, nv = yc * yd + sv2;
    const double key_h = nh * std::abs(nh) / (q.bh2 * inv * inv * sh2);
    const double key_v = nv * std::abs(nv) / (q.bv2 * inv * inv * sv2);
    // Eq. (17) window, then the sector of the point.
    const bool ok_h = near & in_h & (key_h >= q.key_lo_h) & (key_h <= q.key_hi_h);
    const bool ok_v = near & in_v & (key_v >= q.key_lo_v) & (key_v <= q.key_hi_v);
    const double kh = ok_h ? key_h : kInf, kv = ok_v ? key_v : kInf;
    const bool left = y >= 0.0, up = z >= 0.0;
    key_left[i] = left ? kh : kInf;
    key_right[i] = left ? kInf : kh;
    key_up[i] = up ? kv : kInf;
    key_down[i] = up ? kInf : kv;
    n_h += ok_h;
    n_v += ok_v;
  }
  count_h += n_h;
  count_v += n_v;
}

}  // namespace

PairAngles horizontal_angles(const CameraIntrinsics& k, const Vec2& px_a,
                             const Vec2& px_b) noexcept {
  // Undistorted pixel offsets from the principal point (X_o, Y_o), eq. (10) signed.
  const Vec2 a = k.f_px * pixel_to_normalized(k, px_a), b = k.f_px * pixel_to_normalized(k, px_b);
  const double f2 = k.f_px * k.f_px;
  return {std::atan2(std::sqrt(f2 + a.y() * a.y()), a.x()),
          std::atan2(std::sqrt(f2 + b.y() * b.y()), -b.x())};
}

PairAngles vertical_angles(const CameraIntrinsics& k, const Vec2& px_c, const Vec2& px_d) noexcept {
  const Vec2 c = k.f_px * pixel_to_normalized(k, px_c), d = k.f_px * pixel_to_normalized(k, px_d);
  const double f2 = k.f_px * k.f_px;
  return {std::atan2(std::sqrt(f2 + c.x() * c.x()), c.y()),
          std::atan2(std::sqrt(f2 + d.x() * d.x()), -d.y())};
}

Vec3 triangulate(const StereoRig& rig, StereoPair pair, const Vec2& px_first,
                 const Vec2& px_second) noexcept {
  const StereoRigParams& p = rig.params();
  const Vec2 n1 = pixel_to_normalized(p.intrinsics, px_first);
  const Vec2 n2 = pixel_to_normalized(p.intrinsics, px_second);
  const bool h = pair == StereoPair::horizontal;
  // A -> B is +x of A's camera frame, C -> D is +y of C's (stereo_rig.hpp).
  const double disparity = h ? n1.x() - n2.x() : n1.y() - n2.y();
  if (!(disparity > 0.0)) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  const double z = (h ? p.baseline_h : p.baseline_v) / disparity;
  const Vec3 cam(z * n1.x(), z * n1.y(), z);  // in the first camera's frame
  // Camera axes to body axes: body = (z_cam, -x_cam, -y_cam), plus the camera's offset.
  const Vec3 first_body = rig.camera_position_body(h ? Camera::a : Camera::c);
  return Vec3(cam.z(), -cam.x(), -cam.y()) + first_body - Vec3(p.mount_x, 0.0, 0.0);
}

double windowed_parallax(const PairAngles& angles, const PairBounds& bounds) noexcept {
  const double p = angles.first + angles.second;
  return (p >= bounds.p_min && p <= bounds.p_max) ? kPi - p : 0.0;
}

PointParallax point_parallax(const StereoRig& rig, const Vec4& eta, const Vec3& p_world) noexcept {
  const CameraIntrinsics& k = rig.intrinsics();
  // Pixel of the point in each camera; `seen` when in front and inside the image.
  Vec2 px[4];
  bool seen[4];
  for (int j = 0; j < 4; ++j) {
    const CameraPose pose = rig.camera_pose(eta, static_cast<Camera>(j));
    Vec3 pc;
    pc.noalias() = pose.rotation * p_world;
    pc += pose.translation;
    const Vec2 xn(pc.x() / pc.z(), pc.y() / pc.z());
    seen[j] = pc.z() > 0.0 && xn.squaredNorm() <= rig.monotone_radius_sq();
    px[j] = seen[j] ? normalized_to_pixel(k, xn) : Vec2(kNaN, kNaN);
    seen[j] = seen[j] && in_image(k, px[j]);
  }
  const bool in_range = rig.within_visible_distance(rig.world_to_rig(eta, p_world));
  PointParallax out;
  out.visible_h = in_range && seen[0] && seen[1];
  out.visible_v = in_range && seen[2] && seen[3];
  out.p_h = out.p_v = kNaN;
  if (out.visible_h) {
    const PairAngles a = horizontal_angles(k, px[0], px[1]);
    out.p_h = a.first + a.second;
    out.theta_h = windowed_parallax(a, rig.window(StereoPair::horizontal));
  }
  if (out.visible_v) {
    const PairAngles a = vertical_angles(k, px[2], px[3]);
    out.p_v = a.first + a.second;
    out.theta_v = windowed_parallax(a, rig.window(StereoPair::vertical));
  }
  return out;
}

ParallaxWorkspace::ParallaxWorkspace() { keys_.setConstant(kInf); }

void compute_parallax(const StereoRig& rig, const Vec4& eta,
                      const Eigen::Ref<const Eigen::Matrix3Xd>& points_world, ParallaxWorkspace& ws,
                      ObstacleParallax& out) noexcept {
  const StereoRigParams& p = rig.params();
  const CameraIntrinsics& k = p.intrinsics;
  const PairBounds& wh = rig.window(StereoPair::horizontal);
  const PairBounds& wv = rig.window(StereoPair::vertical);
  const double u = p.max_visible_distance;
  const Kernel q{.c = std::cos(eta(3)),
                 .s = std::sin(eta(3)),
                 .tx = eta(0),
                 .ty = eta(1),
                 .tz = eta(2),
                 .mount_x = p.mount_x,
                 .hb = 0.5 * p.baseline_h,
                 .vb = 0.5 * p.baseline_v,
                 .bh2 = p.baseline_h * p.baseline_h,
                 .bv2 = p.baseline_v * p.baseline_v,
                 .f = k.f_px,
                 .cx = k.cx,
                 .cy = k.cy,
                 .width = static_cast<double>(k.width),
                 .height = static_cast<double>(k.height),
                 .k1 = k.k1,
                 .k2 = k.k2,
                 .p1 = k.p1,
                 .p2 = k.p2,
                 .r2_fold = rig.monotone_radius_sq(),
                 .u2 = u * u,
                 .lateral_weight = p.visible_distance == VisibleDistance::range ? 1.0 : 0.0,
                 .key_lo_h = key_of_p(wh.p_min),
                 .key_hi_h = key_of_p(wh.p_max),
                 .key_lo_v = key_of_p(wv.p_min),
                 .key_hi_v = key_of_p(wv.p_max)};
  const bool distort = k.has_distortion();

  // Smallest key (largest vergence angle) per sector over all blocks.
  double best[4] = {kInf, kInf, kInf, kInf};
  int count_h = 0, count_v = 0;
  const Eigen::Index n = points_world.cols(), stride = points_world.outerStride();
  for (Eigen::Index j0 = 0; j0 < n; j0 += ParallaxWorkspace::kBlock) {
    const Eigen::Index m = std::min(ParallaxWorkspace::kBlock, n - j0);
    const double* pts = points_world.data() + j0 * stride;
    double* keys = ws.keys_.data();
    constexpr Eigen::Index kB = ParallaxWorkspace::kBlock;
    if (distort)
      block_keys<true>(q, pts, stride, m, keys, keys + kB, keys + 2 * kB, keys + 3 * kB, count_h,
                       count_v);
    else
      block_keys<false>(q, pts, stride, m, keys, keys + kB, keys + 2 * kB, keys + 3 * kB, count_h,
                        count_v);
    for (int s = 0; s < 4; ++s) best[s] = std::min(best[s], ws.keys_.col(s).head(m).minCoeff());
  }

  out.theta_h_left = angle_from_key(best[0]);
  out.theta_h_right = angle_from_key(best[1]);
  out.theta_v_up = angle_from_key(best[2]);
  out.theta_v_down = angle_from_key(best[3]);
  out.theta_h = std::max(out.theta_h_left, out.theta_h_right);
  out.theta_v = std::max(out.theta_v_up, out.theta_v_down);
  out.count_h = count_h;
  out.count_v = count_v;
}

double parallax_sum(std::span<const ObstacleParallax> obstacles) noexcept {
  double sum = 0.0;
  for (const ObstacleParallax& o : obstacles) sum += o.theta_h + o.theta_v;
  return sum;
}

void apply_too_near(const StereoRig& rig, const Vec4& eta, const ObstacleShape& shape,
                    ObstacleParallax& px) noexcept {
  const double c = std::cos(eta(3)), s = std::sin(eta(3)), mount = rig.params().mount_x;
  const Vec3 centre(eta(0) + c * mount, eta(1) + s * mount, eta(2));
  const double range = cone_range(shape, centre, eta(3), rig.view_cone_half_angle());
  Vec3 middle = shape.center;
  if (shape.kind == ShapeKind::column)
    middle.z() = std::clamp(centre.z(), shape.center.z(), shape.center.z() + shape.height);
  const Vec3 side = rig.world_to_rig(eta, middle);
  if (range < rig.near_limit(StereoPair::horizontal)) {
    const double t = rig.too_near_parallax(StereoPair::horizontal);
    px.theta_h = std::max(px.theta_h, t);
    double& sector = side.y() >= 0.0 ? px.theta_h_left : px.theta_h_right;
    sector = std::max(sector, t);
  }
  if (range < rig.near_limit(StereoPair::vertical)) {
    const double t = rig.too_near_parallax(StereoPair::vertical);
    px.theta_v = std::max(px.theta_v, t);
    double& sector = side.z() >= 0.0 ? px.theta_v_up : px.theta_v_down;
    sector = std::max(sector, t);
  }
}

}  // namespace auvplan::vision
