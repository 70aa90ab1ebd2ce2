#include "auvplan/perception/render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "auvplan/core/validate.hpp"

namespace auvplan::perception {

namespace {

constexpr float kNoHit = std::numeric_limits<float>::infinity();

void in_unit_box(const IssueSink& sink, const std::string& key, const Vec3& v, double hi) {
  for (int i = 0; i < 3; ++i) sink.in_range(key + "[" + std::to_string(i) + "]", v(i), 0.0, hi);
}

/// The rays o + s d, d = to_world (x, y, 1), of n pixels of one row, in float: the rotation's
/// entries as plain scalars, so that a loop over the row keeps them in registers. The origin
/// stays double; a cast takes it off the obstacle's centre before rounding, so float keeps
/// micrometres at any place in the scene.
struct RowRays {
  const float* x;
  const float* y;
  int n;
  float m00, m01, m02, m10, m11, m12, m20, m21, m22;
  Vec3 origin;

  RowRays(const float* x_, const float* y_, int n_, const Mat3& m, const Vec3& o)
      : x(x_),
        y(y_),
        n(n_),
        m00(static_cast<float>(m(0, 0))),
        m01(static_cast<float>(m(0, 1))),
        m02(static_cast<float>(m(0, 2))),
        m10(static_cast<float>(m(1, 0))),
        m11(static_cast<float>(m(1, 1))),
        m12(static_cast<float>(m(1, 2))),
        m20(static_cast<float>(m(2, 0))),
        m21(static_cast<float>(m(2, 1))),
        m22(static_cast<float>(m(2, 2))),
        origin(o) {}

  /// The direction d of ray k.
  void direction(int k, float& dx, float& dy, float& dz) const {
    dx = m00 * x[k] + m01 * y[k] + m02;
    dy = m10 * x[k] + m11 * y[k] + m12;
    dz = m20 * x[k] + m21 * y[k] + m22;
  }
};

/// sqrt(max(v, 0)). This file is built with -fno-math-errno (CMakeLists.txt): std::sqrt may
/// otherwise set errno, and a loop calling it does not vectorise.
inline float clamped_sqrt(float v) { return std::sqrt(std::max(v, 0.0f)); }

/// The nearest hit (s > 0) of each ray of a row with a sphere, s[k] (kNoHit for none), and
/// nz[k] the outward normal's z there, in one branch-free pass that the compiler vectorises.
void cast_sphere(const ObstacleShape& sh, const RowRays r, float* __restrict s,
                 float* __restrict nz) {
  const Vec3 oc = r.origin - sh.center;
  const float cx = static_cast<float>(oc.x()), cy = static_cast<float>(oc.y()),
              cz = static_cast<float>(oc.z());
  const float c = static_cast<float>(oc.squaredNorm() - sh.radius * sh.radius);
  const float inv_r = static_cast<float>(1.0 / sh.radius);
  for (int k = 0; k < r.n; ++k) {
    float dx, dy, dz;
    r.direction(k, dx, dy, dz);
    const float a = dx * dx + dy * dy + dz * dz, b = cx * dx + cy * dy + cz * dz;
    const float disc = b * b - a * c, root = clamped_sqrt(disc), inv_a = 1.0f / a;
    const float near = (-b - root) * inv_a, far = (-b + root) * inv_a;
    const float hit = near > 0.0f ? near : far;  // the camera inside sees the inner wall
    s[k] = disc >= 0.0f && hit > 0.0f ? hit : kNoHit;
    nz[k] = (cz + hit * dz) * inv_r;
  }
}

/// The same for a floor-standing column: its wall between the floor and its top, and the
/// top disc. Heights are taken from the camera (bottom and top minus its z).
void cast_column(const ObstacleShape& sh, const RowRays r, float* __restrict s,
                 float* __restrict nz) {
  const float bottom = static_cast<float>(sh.center.z() - r.origin.z());
  const float top = static_cast<float>(sh.center.z() + sh.height - r.origin.z());
  const float r2 = static_cast<float>(sh.radius * sh.radius);
  const double ocx = r.origin.x() - sh.center.x(), ocy = r.origin.y() - sh.center.y();
  const float cx = static_cast<float>(ocx), cy = static_cast<float>(ocy);
  const float c = static_cast<float>(ocx * ocx + ocy * ocy - sh.radius * sh.radius);
  for (int k = 0; k < r.n; ++k) {
    float dx, dy, dz;
    r.direction(k, dx, dy, dz);
    const float a = dx * dx + dy * dy, b = cx * dx + cy * dy;
    const float disc = b * b - a * c, root = clamped_sqrt(disc), inv_a = 1.0f / a;
    const float near = (-b - root) * inv_a, far = (-b + root) * inv_a;
    const float z_near = near * dz, z_far = far * dz;
    // & rather than &&: no short circuit, so no branch in the loop.
    const bool side = (a > 0.0f) & (disc >= 0.0f);
    const bool near_ok = side & (near > 0.0f) & (z_near >= bottom) & (z_near <= top);
    const bool far_ok = side & (far > 0.0f) & (z_far >= bottom) & (z_far <= top);
    const float beyond = far_ok ? far : kNoHit;
    const float wall = near_ok ? near : beyond;
    const float lid = top / dz;
    const float px = cx + lid * dx, py = cy + lid * dy;
    const bool lid_ok = (dz != 0.0f) & (lid > 0.0f) & (px * px + py * py <= r2) & (lid < wall);
    const float facing = dz < 0.0f ? 1.0f : -1.0f;
    s[k] = lid_ok ? lid : wall;
    nz[k] = lid_ok ? facing : 0.0f;
  }
}

/// The rectangle of normalised image coordinates (x/z, y/z) outside which no ray can meet an
/// obstacle: the exact per-axis bounds of its bounding sphere's projection. `all` when the
/// camera is within the sphere's reach along an axis, `none` when it is wholly behind.
struct ScreenBounds {
  bool none = false, all = false;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// One axis: tan(a -/+ b), a = atan2(offset, z), b = asin(R / hypot(offset, z)).
void axis_bounds(double offset, double z, double radius, double& lo, double& hi) {
  const double a = std::atan2(offset, z), b = std::asin(radius / std::hypot(offset, z));
  constexpr double kQuarter = 1.5707963267948966;
  lo = a - b <= -kQuarter ? -kUnbounded : std::tan(a - b);
  hi = a + b >= kQuarter ? kUnbounded : std::tan(a + b);
}

// The plane in front of the camera at which a box is cut before its corners are projected, m.
// What lies nearer than it is in view only within the view's pyramid from the camera to that
// plane, which reaches kNearCut |(x, y, 1)| from the camera at most: 1.3 cm for the default
// rig's 640 x 480 at f = 505 px.
constexpr double kNearCut = 0.01;

/// The bounds of a world axis-aligned box [lo, hi] (the obstacle's bounding box): the
/// projections of its part at least kNearCut in front of the camera, whose corners are the
/// box's corners there and the points where its edges cross that plane; the central projection
/// maps a convex body in front of the camera into the hull of its corners' projections. The
/// rest of the box is in view only where it meets the pyramid of the view nearer than the cut,
/// which lies within `near_reach` of the camera (Renderer::near_reach_): a box that close
/// takes `all`, one
/// wholly nearer than the cut and not that close `none`. Before, an obstacle whose box reached
/// behind the camera took its bounding sphere's bounds, and a camera within reach of it `all`:
/// over 300 random poses of the paper scenario every picture cast about one obstacle over all
/// its pixels.
ScreenBounds box_bounds(const Vec3& lo, const Vec3& hi, const vision::CameraPose& pose,
                        const Vec3& camera, double near_reach) {
  ScreenBounds b;
  if ((camera.cwiseMax(lo).cwiseMin(hi) - camera).norm() <= near_reach) {
    b.all = true;
    return b;
  }
  std::array<Vec3, 8> corner;
  for (int k = 0; k < 8; ++k)
    corner[static_cast<std::size_t>(k)] =
        pose.rotation *
            Vec3((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z()) +
        pose.translation;
  b.x0 = b.y0 = kUnbounded;
  b.x1 = b.y1 = -kUnbounded;
  const auto take = [&](const Vec3& c) {
    b.x0 = std::min(b.x0, c.x() / c.z());
    b.x1 = std::max(b.x1, c.x() / c.z());
    b.y0 = std::min(b.y0, c.y() / c.z());
    b.y1 = std::max(b.y1, c.y() / c.z());
  };
  for (std::size_t k = 0; k < 8; ++k) {
    const Vec3& c = corner[k];
    if (c.z() >= kNearCut) take(c);
    for (const std::size_t bit : {1, 2, 4}) {  // the edges from c to corners with the bit set
      if (k & bit) continue;
      const Vec3& d = corner[k | bit];
      if ((c.z() < kNearCut) != (d.z() < kNearCut))
        take(c + (kNearCut - c.z()) / (d.z() - c.z()) * (d - c));
    }
  }
  b.none = b.x0 > b.x1;  // no part of the box as far as the cut
  return b;
}

/// A row's casts against one obstacle into the picture: a pixel takes the hit where it is
/// nearer than the nearest so far (depth kNoHit where none), inside the bounds (a folded
/// pixel's NaN ray fails both tests). Ties keep the earlier obstacle. The bounds are rounded
/// outwards to float, so that no ray inside them in double falls outside.
struct FloatBounds {
  bool all;
  float x0, x1, y0, y1;

  explicit FloatBounds(const ScreenBounds& b)
      : all(b.all), x0(down(b.x0)), x1(up(b.x1)), y0(down(b.y0)), y1(up(b.y1)) {}
  static float down(double v) { return std::nextafter(static_cast<float>(v), -kNoHit); }
  static float up(double v) { return std::nextafter(static_cast<float>(v), kNoHit); }
};

void merge_nearer(const FloatBounds bounds, const RowRays r, std::uint16_t id,
                  const float* __restrict s, const float* __restrict nz, float* __restrict depth,
                  float* __restrict normal_z, std::uint16_t* __restrict label) {
  const bool all = bounds.all;
  const float x0 = bounds.x0, x1 = bounds.x1, y0 = bounds.y0, y1 = bounds.y1;
  for (int k = 0; k < r.n; ++k) {
    const bool inside = all | ((r.x[k] >= x0) & (r.x[k] <= x1) & (r.y[k] >= y0) & (r.y[k] <= y1));
    const bool nearer = inside & (s[k] < depth[k]);
    depth[k] = nearer ? s[k] : depth[k];
    normal_z[k] = nearer ? nz[k] : normal_z[k];
    label[k] = nearer ? id : label[k];
  }
}

/// A sphere wholly in front of the camera takes the exact bounds of its projection; any other
/// obstacle its bounding box's (box_bounds).
ScreenBounds screen_bounds(const ObstacleShape& sh, const vision::CameraPose& pose,
                           const Vec3& camera, double near_reach) {
  if (sh.kind == ShapeKind::sphere) {
    const Vec3 c = pose.rotation * sh.center + pose.translation;
    const double radius = sh.radius;
    if (c.z() < -radius) {
      ScreenBounds b;
      b.none = true;
      return b;
    }
    if (c.z() > radius && std::hypot(c.x(), c.z()) > radius && std::hypot(c.y(), c.z()) > radius) {
      ScreenBounds b;
      axis_bounds(c.x(), c.z(), radius, b.x0, b.x1);
      axis_bounds(c.y(), c.z(), radius, b.y0, b.y1);
      return b;
    }
    const Vec3 reach = Vec3::Constant(radius);
    return box_bounds(sh.center - reach, sh.center + reach, pose, camera, near_reach);
  }
  return box_bounds(sh.center - Vec3(sh.radius, sh.radius, 0.0),
                    sh.center + Vec3(sh.radius, sh.radius, sh.height), pose, camera, near_reach);
}

}  // namespace

Issues validate(const WaterParams& w) {
  Issues issues;
  IssueSink sink(issues);
  in_unit_box(sink, "attenuation", w.attenuation, 10.0);
  in_unit_box(sink, "backscatter", w.backscatter, 1.0);
  in_unit_box(sink, "obstacle_albedo", w.obstacle_albedo, 1.0);
  in_unit_box(sink, "floor_albedo", w.floor_albedo, 1.0);
  in_unit_box(sink, "surface_radiance", w.surface_radiance, 1.0);
  sink.in_range("ambient", w.ambient, 0.0, 1.0);
  sink.in_range("noise_sigma", w.noise_sigma, 0.0, 64.0);
  return issues;
}

Renderer::Renderer(const vision::StereoRig& rig, const WaterParams& water)
    : rig_(rig), water_(water) {
  if (Issues issues = validate(water); !issues.empty())
    throw ConfigError("perception: " + format_issues(issues));
  const vision::CameraIntrinsics& k = rig_.intrinsics();
  if (k.width > kMaxImageSide || k.height > kMaxImageSide)
    throw ConfigError("perception: a " + std::to_string(k.width) + " x " +
                      std::to_string(k.height) + " picture; the renderer takes sides of at most " +
                      std::to_string(kMaxImageSide) + " px");
  const Eigen::Index n = static_cast<Eigen::Index>(k.width) * k.height;
  cast_x_.resize(n);
  cast_y_.resize(n);
  ray_x_.resize(n);
  ray_y_.resize(n);
  ray_norm_.resize(n);
  const std::pair<double, double> empty = {std::numeric_limits<double>::infinity(),
                                           -std::numeric_limits<double>::infinity()};
  row_y_.assign(static_cast<std::size_t>(k.height), empty);
  col_x_.assign(static_cast<std::size_t>(k.width), empty);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      // Pixel u covers [u, u + 1) (vision::in_image), so its ray goes through u + 0.5.
      const Vec2 xn = vision::pixel_to_normalized(k, Vec2(u + 0.5, v + 0.5));
      const Eigen::Index i = static_cast<Eigen::Index>(v) * k.width + u;
      if (xn.squaredNorm() > rig_.monotone_radius_sq()) {
        cast_x_(i) = cast_y_(i) = std::numeric_limits<float>::quiet_NaN();
        folded_.push_back(i);
        ray_x_(i) = ray_y_(i) = 0.0f;
      } else {
        cast_x_(i) = ray_x_(i) = static_cast<float>(xn.x());
        cast_y_(i) = ray_y_(i) = static_cast<float>(xn.y());
        auto& [lo, hi] = row_y_[static_cast<std::size_t>(v)];
        lo = std::min(lo, xn.y());
        hi = std::max(hi, xn.y());
        auto& [left, right] = col_x_[static_cast<std::size_t>(u)];
        left = std::min(left, xn.x());
        right = std::max(right, xn.x());
      }
      ray_norm_(i) = std::sqrt(ray_x_(i) * ray_x_(i) + ray_y_(i) * ray_y_(i) + 1.0f);
    }
  // A row or column whose every pixel folds has the empty range (inf, -inf); when all do,
  // the reach is infinite and every obstacle cast over the whole picture.
  const auto farthest = [](const std::vector<std::pair<double, double>>& ranges) {
    double lo = kUnbounded, hi = -kUnbounded;
    for (const auto& [first, last] : ranges) lo = std::min(lo, first), hi = std::max(hi, last);
    return std::max(std::abs(lo), std::abs(hi));
  };
  const double widest = farthest(col_x_), tallest = farthest(row_y_);
  near_reach_ = kNearCut * std::sqrt(1.0 + widest * widest + tallest * tallest);
}

namespace {

/// Standard normal deviates in units of 1/kNoiseUnit, drawn once from a fixed seed: a picture's
/// noise is a run of them from a seeded offset (see render.hpp).
constexpr std::size_t kNoiseTable = std::size_t{1} << 22;
constexpr float kNoiseUnit = 4096.0f;

const std::vector<std::int16_t>& noise_table() {
  static const std::vector<std::int16_t> table = [] {
    std::vector<std::int16_t> t(kNoiseTable);
    Rng rng(0x6e6f697365ULL);
    for (std::int16_t& z : t)
      z = static_cast<std::int16_t>(
          std::lround(std::clamp(rng.normal(), -7.99, 7.99) * kNoiseUnit));
    return t;
  }();
  return table;
}

}  // namespace

/// Per-thread scratch of one picture: the nearest obstacle hit of every pixel (`depth` along
/// the ray (x, y, 1), kNoHit where none, and the normal's z there), one row's casts against
/// one obstacle, per row the columns cast (`cast_span`, first and last; empty where none),
/// and per pixel what the shading needs.
struct Renderer::Scratch {
  std::vector<float> depth, normal_z, row_s, row_nz;
  std::vector<ScreenBounds> bounds;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> cast_span;
  // path: metres of water from what the pixel shows to the camera; extra: the metres the
  // light came down to an obstacle from the surface (0 elsewhere); seen: 255 times what the
  // pixel shows, then what reaches the camera.
  Eigen::ArrayXf path, extra, seen[3];
};

void Renderer::cast_obstacles(const world::ScenarioParams& scene, const vision::CameraPose& pose,
                              const Mat3& to_world, const Vec3& origin, Scratch& sc,
                              LabelImage& labels) const {
  sc.bounds.clear();
  for (const world::Obstacle& o : scene.obstacles)
    sc.bounds.push_back(screen_bounds(o.shape, pose, origin, near_reach_));
  // Every pixel starts with no hit, so a cast's nearer hits merge in one branch-free pass.
  sc.depth.assign(static_cast<std::size_t>(ray_x_.size()), kNoHit);
  sc.normal_z.assign(sc.depth.size(), 0.0f);
  const int width = rig_.intrinsics().width;
  sc.row_s.resize(static_cast<std::size_t>(width));
  sc.row_nz.resize(static_cast<std::size_t>(width));
  sc.cast_span.assign(row_y_.size(), {width, -1});
  for (std::size_t j = 0; j < scene.obstacles.size(); ++j) {
    const ScreenBounds& bounds = sc.bounds[j];
    if (bounds.none) continue;
    const ObstacleShape& sh = scene.obstacles[j].shape;
    // The columns whose rays may reach into the bounds' x range.
    Eigen::Index u0 = width, u1 = -1;
    for (Eigen::Index u = 0; u < width; ++u) {
      const auto& [left, right] = col_x_[static_cast<std::size_t>(u)];
      if (bounds.all || (right >= bounds.x0 && left <= bounds.x1)) {
        u0 = std::min(u0, u);
        u1 = u;
      }
    }
    const std::uint16_t id = static_cast<std::uint16_t>(j + 1);
    const FloatBounds merge_bounds(bounds);
    for (std::size_t v = 0; v < row_y_.size() && u0 <= u1; ++v) {
      if (!bounds.all && (row_y_[v].second < bounds.y0 || row_y_[v].first > bounds.y1)) continue;
      const Eigen::Index first = static_cast<Eigen::Index>(v) * width + u0;
      auto& [span_first, span_last] = sc.cast_span[v];
      span_first = std::min(span_first, u0);
      span_last = std::max(span_last, u1);
      const RowRays rays{cast_x_.data() + first, cast_y_.data() + first,
                         static_cast<int>(u1 - u0 + 1), to_world, origin};
      if (sh.kind == ShapeKind::sphere)
        cast_sphere(sh, rays, sc.row_s.data(), sc.row_nz.data());
      else
        cast_column(sh, rays, sc.row_s.data(), sc.row_nz.data());
      merge_nearer(merge_bounds, rays, id, sc.row_s.data(), sc.row_nz.data(),
                   sc.depth.data() + first, sc.normal_z.data() + first, labels.ids.data() + first);
    }
  }
}

namespace {

/// What one picture's shading pass needs besides the per-pixel arrays.
struct ShadeConstants {
  float rz0, rz1, rz2;  // the last row of the camera-to-world rotation: a ray's world z
  float below, above;   // the floor's and the surface's z, from the camera
  float ambient;
  // 255 times: the obstacles' albedo (R, G, B); the floor's lit through the water above it,
  // albedo e^(-c depth); the surface's radiance.
  float obstacle[3], floor[3], surface[3];
};

/// Per pixel, branch-free (a free function with restrict pointers, so that it vectorises): the
/// ray's world z, the distance along it to the floor or the surface (the larger of the two
/// quotients, since the floor is below and the surface above; kFar for a horizontal ray), and
/// which of them or an obstacle is nearest. The length of the ray (x, y, 1) is the same in the
/// world, a rotation of it. The floor's and the surface's light came down through the same
/// water wherever they are seen, so only an obstacle's `extra` varies. Not inlined: inlined,
/// GCC 12 lost the pointers' restrict and would not vectorise for the alias checks it needed.
[[gnu::noinline]] void shade_geometry(Eigen::Index n, const ShadeConstants k,
                                      const float* __restrict xs, const float* __restrict ys,
                                      const float* __restrict norm, const float* __restrict depth,
                                      const float* __restrict nz, std::uint16_t* __restrict ids,
                                      float* __restrict path, float* __restrict extra,
                                      float* __restrict al0, float* __restrict al1,
                                      float* __restrict al2) {
  constexpr float kFar = 1e6f;  // m
  const float direct = 1.0f - k.ambient;
  for (Eigen::Index i = 0; i < n; ++i) {
    const float dz = k.rz0 * xs[i] + k.rz1 * ys[i] + k.rz2, per_dz = 1.0f / dz;
    const float plane = std::min(std::max(k.below * per_dz, k.above * per_dz), kFar);
    const bool hit = depth[i] <= plane;  // an obstacle nearer than the floor or the surface
    const float s = hit ? depth[i] : plane;
    ids[i] = hit ? ids[i] : std::uint16_t{0};
    path[i] = s * norm[i];
    extra[i] = hit ? std::max(0.0f, k.above - s * dz) : 0.0f;
    const float lit = k.ambient + direct * std::max(0.0f, nz[i]);
    const bool floor = dz < 0.0f;
    al0[i] = hit ? k.obstacle[0] * lit : floor ? k.floor[0] : k.surface[0];
    al1[i] = hit ? k.obstacle[1] * lit : floor ? k.floor[1] : k.surface[1];
    al2[i] = hit ? k.obstacle[2] * lit : floor ? k.floor[2] : k.surface[2];
  }
}

}  // namespace

void Renderer::shade(const world::ScenarioParams& scene, const Mat3& to_world, const Vec3& origin,
                     Scratch& sc, LabelImage& labels) const {
  const WaterParams& w = water_;
  const Eigen::Index n = ray_x_.size();
  sc.path.resize(n);
  sc.extra.resize(n);
  for (Eigen::ArrayXf& a : sc.seen) a.resize(n);
  ShadeConstants k{};
  k.rz0 = static_cast<float>(to_world(2, 0));
  k.rz1 = static_cast<float>(to_world(2, 1));
  k.rz2 = static_cast<float>(to_world(2, 2));
  k.below = static_cast<float>(scene.floor_z - origin.z());
  k.above = static_cast<float>(scene.surface_z - origin.z());
  k.ambient = static_cast<float>(w.ambient);
  const double depth = scene.surface_z - scene.floor_z;
  for (int ch = 0; ch < 3; ++ch) {
    k.obstacle[ch] = static_cast<float>(255.0 * w.obstacle_albedo(ch));
    k.floor[ch] =
        static_cast<float>(255.0 * w.floor_albedo(ch) * std::exp(-w.attenuation(ch) * depth));
    k.surface[ch] = static_cast<float>(255.0 * w.surface_radiance(ch));
  }
  shade_geometry(n, k, ray_x_.data(), ray_y_.data(), ray_norm_.data(), sc.depth.data(),
                 sc.normal_z.data(), labels.ids.data(), sc.path.data(), sc.extra.data(),
                 sc.seen[0].data(), sc.seen[1].data(), sc.seen[2].data());
  // albedo e^(-c (extra + path)) + backscatter (1 - e^(-c path)): what the pixel shows, lit
  // through the water above it and seen through the water between, over the veiling light.
  // An obstacle's e^(-c extra) is taken only on the columns cast: elsewhere extra is 0.
  const int width = rig_.intrinsics().width;
  for (int ch = 0; ch < 3; ++ch) {
    const float c = static_cast<float>(w.attenuation(ch));
    const float back = static_cast<float>(255.0 * w.backscatter(ch));
    Eigen::ArrayXf& seen = sc.seen[ch];
    for (std::size_t v = 0; v < sc.cast_span.size(); ++v) {
      const auto [first, last] = sc.cast_span[v];
      if (first > last) continue;
      const Eigen::Index at = static_cast<Eigen::Index>(v) * width + first,
                         count = last - first + 1;
      seen.segment(at, count) *= (-c * sc.extra.segment(at, count)).exp();
    }
    seen = back + (-c * sc.path).exp() * (seen - back);
    for (const Eigen::Index i : folded_) seen(i) = back;
  }
}

namespace {

/// Pixels [from, to) into bytes B, G, R from `seen` (R, G, B), with `noise`[3 j + c] times
/// `scale` added to channel c of the run's pixel j (none without Noisy). max(0, NaN) is 0: no
/// NaN reaches the cast. Restrict: a byte pointer may alias anything, and the compiler would
/// not vectorise.
template <bool Noisy>
void write_run(std::size_t from, std::size_t to, const float* __restrict r,
               const float* __restrict g, const float* __restrict b,
               const std::int16_t* __restrict noise, float scale, std::uint8_t* __restrict out) {
  const auto to_byte = [](float v) {
    return static_cast<std::uint8_t>(std::min(255.0f, std::max(0.0f, v)) + 0.5f);
  };
  const auto noise_at = [&](std::size_t k) { return Noisy ? scale * noise[k] : 0.0f; };
  for (std::size_t i = from, k = 0; i < to; ++i, k += 3) {
    out[3 * i] = to_byte(b[i] + noise_at(k));
    out[3 * i + 1] = to_byte(g[i] + noise_at(k + 1));
    out[3 * i + 2] = to_byte(r[i] + noise_at(k + 2));
  }
}

}  // namespace

void Renderer::write_pixels(Rng& rng, Scratch& sc, Image& image) const {
  const std::size_t n = static_cast<std::size_t>(ray_x_.size());
  const float *r = sc.seen[0].data(), *g = sc.seen[1].data(), *b = sc.seen[2].data();
  std::uint8_t* px = image.bgr.data();
  if (water_.noise_sigma <= 0.0) {
    write_run<false>(0, n, r, g, b, nullptr, 0.0f, px);
    return;
  }
  const std::vector<std::int16_t>& table = noise_table();
  const float scale = static_cast<float>(water_.noise_sigma) / kNoiseUnit;
  // The picture's samples take the table's from its offset on, wrapping round its end: in runs
  // of whole pixels that read it contiguously (and vectorise), the one pixel across the wrap
  // from a copy of its three.
  std::size_t at = noise_offset(rng), done = 0;
  while (done < n) {
    const std::size_t whole = std::min(n - done, (kNoiseTable - at) / 3);
    write_run<true>(done, done + whole, r, g, b, table.data() + at, scale, px);
    done += whole;
    at += 3 * whole;
    if (done == n) break;
    std::array<std::int16_t, 3> across{};
    for (std::size_t c = 0; c < 3; ++c) across[c] = table[(at + c) % kNoiseTable];
    write_run<true>(done, done + 1, r, g, b, across.data(), scale, px);
    done += 1;
    at = (at + 3) % kNoiseTable;
  }
}

std::size_t Renderer::noise_offset(Rng& rng) const {
  return water_.noise_sigma > 0.0 ? rng.below(kNoiseTable) : 0;
}

void Renderer::skip(Rng& rng) const { noise_offset(rng); }

void Renderer::render(const world::ScenarioParams& scene, const Vec4& eta, vision::Camera cam,
                      Rng& rng, RenderedView& out) const {
  if (scene.obstacles.size() > kMaxLabel)
    throw ConfigError("render: " + std::to_string(scene.obstacles.size()) +
                      " obstacles; a label image names at most " + std::to_string(kMaxLabel));
  const vision::CameraIntrinsics& k = rig_.intrinsics();
  const Eigen::Index n = ray_x_.size();
  out.image.width = out.labels.width = k.width;
  out.image.height = out.labels.height = k.height;
  out.image.bgr.resize(3 * static_cast<std::size_t>(n));
  out.labels.ids.assign(static_cast<std::size_t>(n), 0);

  const vision::CameraPose pose = rig_.camera_pose(eta, cam);
  const Mat3 to_world = pose.rotation.transpose();
  const Vec3 origin = -to_world * pose.translation;
  thread_local Scratch sc;
  cast_obstacles(scene, pose, to_world, origin, sc, out.labels);
  shade(scene, to_world, origin, sc, out.labels);
  write_pixels(rng, sc, out.image);
}
std::array<RenderedView, 4> render_rig(const Renderer& renderer, const world::ScenarioParams& scene,
                                       const Vec4& eta, std::uint64_t seed) {
  const Vec3 p = eta.head<3>();
  const auto& b = scene.bounds;
  if (!eta.allFinite() || (p.array() < b.min.array()).any() || (p.array() > b.max.array()).any()) {
    const auto point = [](const Vec3& v) {
      std::ostringstream s;
      s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
      return s.str();
    };
    std::ostringstream msg;
    msg << "the pose " << point(p) << " is outside the scenario's bounds " << point(b.min) << " to "
        << point(b.max) << "; expected a pose in the water";
    throw ConfigError(msg.str());
  }
  std::array<RenderedView, 4> views;
  Rng rng(seed);
  const vision::Camera cams[] = {vision::Camera::a, vision::Camera::b, vision::Camera::c,
                                 vision::Camera::d};
  for (std::size_t i = 0; i < 4; ++i) renderer.render(scene, eta, cams[i], rng, views[i]);
  return views;
}

}  // namespace auvplan::perception
