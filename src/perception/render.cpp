#include "auvplan/perception/render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "auvplan/core/validate.hpp"

namespace auvplan::perception {

namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

void in_unit_box(const IssueSink& sink, const std::string& key, const Vec3& v, double hi) {
  for (int i = 0; i < 3; ++i) sink.in_range(key + "[" + std::to_string(i) + "]", v(i), 0.0, hi);
}

/// The rays o + s d, d = to_world (x, y, 1), of n pixels of one row: the rotation's entries
/// and the origin as plain scalars, so that a loop over the row keeps them in registers.
struct RowRays {
  const double* x;
  const double* y;
  int n;
  double m00, m01, m02, m10, m11, m12, m20, m21, m22;
  double ox, oy, oz;

  RowRays(const double* x_, const double* y_, int n_, const Mat3& m, const Vec3& o)
      : x(x_),
        y(y_),
        n(n_),
        m00(m(0, 0)),
        m01(m(0, 1)),
        m02(m(0, 2)),
        m10(m(1, 0)),
        m11(m(1, 1)),
        m12(m(1, 2)),
        m20(m(2, 0)),
        m21(m(2, 1)),
        m22(m(2, 2)),
        ox(o.x()),
        oy(o.y()),
        oz(o.z()) {}

  /// The direction d of ray k.
  void direction(int k, double& dx, double& dy, double& dz) const {
    dx = m00 * x[k] + m01 * y[k] + m02;
    dy = m10 * x[k] + m11 * y[k] + m12;
    dz = m20 * x[k] + m21 * y[k] + m22;
  }
};

/// root[k] = sqrt(max(disc[k], 0)) in place, in Eigen's vector sqrt: a loop calling std::sqrt
/// does not vectorise, since std::sqrt may set errno.
void clamped_sqrt(double* v, int n) {
  Eigen::Map<Eigen::ArrayXd> a(v, n);
  a = a.max(0.0).sqrt();
}

/// The nearest hit (s > 0) of each ray of a row with a sphere, s[k] (kNoHit for none), and
/// nz[k] the outward normal's z there. Two branch-free passes round the square root, so
/// that the compiler vectorises them; the second recomputes the ray (cheaper than storing it).
void cast_sphere(const ObstacleShape& sh, const RowRays r, double* __restrict s,
                 float* __restrict nz) {
  const double cx = r.ox - sh.center.x(), cy = r.oy - sh.center.y(), cz = r.oz - sh.center.z();
  const double c = cx * cx + cy * cy + cz * cz - sh.radius * sh.radius, inv_r = 1.0 / sh.radius;
  const auto quadratic = [&](int k, double& a, double& b, double& dz) {
    double dx, dy;
    r.direction(k, dx, dy, dz);
    a = dx * dx + dy * dy + dz * dz;
    b = cx * dx + cy * dy + cz * dz;
  };
  for (int k = 0; k < r.n; ++k) {
    double a, b, dz;
    quadratic(k, a, b, dz);
    s[k] = b * b - a * c;
  }
  clamped_sqrt(s, r.n);
  for (int k = 0; k < r.n; ++k) {
    double a, b, dz;
    quadratic(k, a, b, dz);
    const double disc = b * b - a * c, root = s[k];
    const double near = (-b - root) / a, far = (-b + root) / a;
    const double hit = near > 0.0 ? near : far;  // the camera inside sees the inner wall
    s[k] = disc >= 0.0 && hit > 0.0 ? hit : kNoHit;
    nz[k] = static_cast<float>((cz + hit * dz) * inv_r);
  }
}

/// The same for a floor-standing column: its wall between the floor and its top, and the
/// top disc.
void cast_column(const ObstacleShape& sh, const RowRays r, double* __restrict s,
                 float* __restrict nz) {
  const double bottom = sh.center.z(), top = sh.center.z() + sh.height;
  const double r2 = sh.radius * sh.radius;
  const double cx = r.ox - sh.center.x(), cy = r.oy - sh.center.y(), oz = r.oz;
  const double c = cx * cx + cy * cy - r2;
  for (int k = 0; k < r.n; ++k) {
    double dx, dy, dz;
    r.direction(k, dx, dy, dz);
    const double a = dx * dx + dy * dy, b = cx * dx + cy * dy;
    s[k] = b * b - a * c;
  }
  clamped_sqrt(s, r.n);
  for (int k = 0; k < r.n; ++k) {
    double dx, dy, dz;
    r.direction(k, dx, dy, dz);
    const double a = dx * dx + dy * dy, b = cx * dx + cy * dy;
    const double disc = b * b - a * c, root = s[k];
    const double near = (-b - root) / a, far = (-b + root) / a;
    const double z_near = oz + near * dz, z_far = oz + far * dz;
    // & rather than &&: no short circuit, so no branch in the loop.
    const bool side = (a > 0.0) & (disc >= 0.0);
    const bool near_ok = side & (near > 0.0) & (z_near >= bottom) & (z_near <= top);
    const bool far_ok = side & (far > 0.0) & (z_far >= bottom) & (z_far <= top);
    const double beyond = far_ok ? far : kNoHit;
    const double wall = near_ok ? near : beyond;
    const double lid = (top - oz) / dz;
    const double px = cx + lid * dx, py = cy + lid * dy;
    const bool lid_ok = (dz != 0.0) & (lid > 0.0) & (px * px + py * py <= r2) & (lid < wall);
    const float facing = dz < 0.0 ? 1.0f : -1.0f;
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

/// One axis: tan(a -/+ b), a = atan2(offset, z), b = asin(R / hypot(offset, z)).
void axis_bounds(double offset, double z, double radius, double& lo, double& hi) {
  const double a = std::atan2(offset, z), b = std::asin(radius / std::hypot(offset, z));
  constexpr double kQuarter = 1.5707963267948966;
  lo = a - b <= -kQuarter ? -kNoHit : std::tan(a - b);
  hi = a + b >= kQuarter ? kNoHit : std::tan(a + b);
}

/// A column's bounds from the eight corners of its bounding box when all are in front of the
/// camera (the box's picture lies within their projections' hull): much tighter than its
/// bounding sphere's, whose radius a tall column makes large.
bool column_box_bounds(const ObstacleShape& sh, const vision::CameraPose& pose, ScreenBounds& b) {
  constexpr double kMinDepth = 1e-3;  // m
  b.x0 = b.y0 = kNoHit;
  b.x1 = b.y1 = -kNoHit;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p(sh.center.x() + ((corner & 1) ? sh.radius : -sh.radius),
                 sh.center.y() + ((corner & 2) ? sh.radius : -sh.radius),
                 sh.center.z() + ((corner & 4) ? sh.height : 0.0));
    const Vec3 c = pose.rotation * p + pose.translation;
    if (c.z() < kMinDepth) return false;
    b.x0 = std::min(b.x0, c.x() / c.z());
    b.x1 = std::max(b.x1, c.x() / c.z());
    b.y0 = std::min(b.y0, c.y() / c.z());
    b.y1 = std::max(b.y1, c.y() / c.z());
  }
  return true;
}

/// A row's casts against one obstacle into the picture: a pixel takes the hit where it is
/// nearer than the nearest so far (depth kNoHit where none), inside the bounds (a folded
/// pixel's NaN ray fails both tests). Ties keep the earlier obstacle.
void merge_nearer(const ScreenBounds& bounds, const RowRays r, std::uint16_t id,
                  const double* __restrict s, const float* __restrict nz, double* __restrict depth,
                  float* __restrict normal_z, std::uint16_t* __restrict label) {
  const bool all = bounds.all;
  const double x0 = bounds.x0, x1 = bounds.x1, y0 = bounds.y0, y1 = bounds.y1;
  for (int k = 0; k < r.n; ++k) {
    const bool inside = all | ((r.x[k] >= x0) & (r.x[k] <= x1) & (r.y[k] >= y0) & (r.y[k] <= y1));
    const bool nearer = inside & (s[k] < depth[k]);
    depth[k] = nearer ? s[k] : depth[k];
    normal_z[k] = nearer ? nz[k] : normal_z[k];
    label[k] = nearer ? id : label[k];
  }
}

ScreenBounds screen_bounds(const ObstacleShape& sh, const vision::CameraPose& pose) {
  const bool sphere = sh.kind == ShapeKind::sphere;
  if (ScreenBounds box; !sphere && column_box_bounds(sh, pose, box)) return box;
  const Vec3 centre = sphere ? sh.center : sh.center + Vec3(0.0, 0.0, 0.5 * sh.height);
  const double radius = sphere ? sh.radius : std::hypot(sh.radius, 0.5 * sh.height);
  const Vec3 c = pose.rotation * centre + pose.translation;
  ScreenBounds b;
  if (c.z() < -radius) {
    b.none = true;
  } else if (c.z() <= radius || std::hypot(c.x(), c.z()) <= radius ||
             std::hypot(c.y(), c.z()) <= radius) {
    b.all = true;
  } else {
    axis_bounds(c.x(), c.z(), radius, b.x0, b.x1);
    axis_bounds(c.y(), c.z(), radius, b.y0, b.y1);
  }
  return b;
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
  rays_x_.resize(n);
  rays_y_.resize(n);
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
        rays_x_(i) = rays_y_(i) = std::numeric_limits<double>::quiet_NaN();
        folded_.push_back(i);
        ray_x_(i) = ray_y_(i) = 0.0f;
      } else {
        rays_x_(i) = xn.x();
        rays_y_(i) = xn.y();
        ray_x_(i) = static_cast<float>(xn.x());
        ray_y_(i) = static_cast<float>(xn.y());
        auto& [lo, hi] = row_y_[static_cast<std::size_t>(v)];
        lo = std::min(lo, xn.y());
        hi = std::max(hi, xn.y());
        auto& [left, right] = col_x_[static_cast<std::size_t>(u)];
        left = std::min(left, xn.x());
        right = std::max(right, xn.x());
      }
      ray_norm_(i) = std::sqrt(ray_x_(i) * ray_x_(i) + ray_y_(i) * ray_y_(i) + 1.0f);
    }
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

Vec3 downwelling(const WaterParams& w, const world::ScenarioParams& scene, double z) {
  return (-w.attenuation * std::max(0.0, scene.surface_z - z)).array().exp().matrix();
}

}  // namespace

/// Per-thread scratch of one picture: the radiance per channel (planar), the path length of
/// each pixel's ray to the floor or surface, and the nearest obstacle hit of every pixel
/// (`depth`, kNoHit where none).
struct Renderer::Scratch {
  Eigen::ArrayXf dz, path, floor_weight, radiance[3];
  std::vector<double> depth, row_s;  // row_s, row_nz: one row's casts against one obstacle
  std::vector<float> normal_z, row_nz;
  // The obstacle pixels that stay obstacle, shaded together: index, path length through the
  // water, depth of the hit below the surface, Lambert factor.
  std::vector<Eigen::Index> lit;
  Eigen::ArrayXf lit_path, lit_below, lit_shade, lit_radiance;
  Eigen::ArrayXd ray_dz, ray_length;  // world z and length of each pixel's ray (x, y, 1)
  std::vector<float> interleaved;
  std::vector<ScreenBounds> bounds;
};

void Renderer::shade_background(const world::ScenarioParams& scene, const Mat3& to_world,
                                const Vec3& origin, Scratch& sc) const {
  const WaterParams& w = water_;
  // Where a ray meets the floor or the surface needs only its world z, the last row of the
  // rotation applied to (x, y, 1): one pass over all pixels, in float.
  const float a = static_cast<float>(to_world(2, 0)), b = static_cast<float>(to_world(2, 1)),
              c = static_cast<float>(to_world(2, 2));
  sc.dz = a * ray_x_ + b * ray_y_ + c;
  const float below = static_cast<float>(scene.floor_z - origin.z());
  const float above = static_cast<float>(scene.surface_z - origin.z());
  // Written with min/max only (Eigen 3.4 does not vectorise select): below < 0 < above, so
  // the larger of below / dz and above / dz is the distance to the plane the ray meets. A
  // horizontal ray (dz = 0) sees the water as far as kFar; floor_weight is 1 exactly for the
  // rays that go down.
  constexpr float kFar = 1e6f;  // m
  sc.path = (below / sc.dz).max(above / sc.dz).min(kFar) * ray_norm_;
  sc.floor_weight = (sc.dz * -1e30f).max(0.0f).min(1.0f);
  const Vec3 floor_lit = w.floor_albedo.cwiseProduct(downwelling(w, scene, scene.floor_z));
  for (int ch = 0; ch < 3; ++ch) {
    const float back = static_cast<float>(w.backscatter(ch));
    const float floor_gap = static_cast<float>(floor_lit(ch)) - back;
    const float surface_gap = static_cast<float>(w.surface_radiance(ch)) - back;
    sc.radiance[ch] = back + (sc.floor_weight * (floor_gap - surface_gap) + surface_gap) *
                                 (-static_cast<float>(w.attenuation(ch)) * sc.path).exp();
    for (const Eigen::Index i : folded_) sc.radiance[ch](i) = back;
  }
}

void Renderer::shade_obstacles(const world::ScenarioParams& scene, const vision::CameraPose& pose,
                               const Mat3& to_world, const Vec3& origin, Scratch& sc,
                               LabelImage& labels) const {
  sc.bounds.clear();
  for (const world::Obstacle& o : scene.obstacles)
    sc.bounds.push_back(screen_bounds(o.shape, pose));
  // Every pixel starts with no hit, so a cast's nearer hits merge in one branch-free pass.
  sc.depth.assign(static_cast<std::size_t>(ray_x_.size()), kNoHit);
  sc.normal_z.resize(sc.depth.size());
  const int width = rig_.intrinsics().width;
  sc.row_s.resize(static_cast<std::size_t>(width));
  sc.row_nz.resize(static_cast<std::size_t>(width));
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
    for (std::size_t v = 0; v < row_y_.size() && u0 <= u1; ++v) {
      if (!bounds.all && (row_y_[v].second < bounds.y0 || row_y_[v].first > bounds.y1)) continue;
      const Eigen::Index first = static_cast<Eigen::Index>(v) * width + u0;
      const RowRays rays{rays_x_.data() + first, rays_y_.data() + first,
                         static_cast<int>(u1 - u0 + 1), to_world, origin};
      if (sh.kind == ShapeKind::sphere)
        cast_sphere(sh, rays, sc.row_s.data(), sc.row_nz.data());
      else
        cast_column(sh, rays, sc.row_s.data(), sc.row_nz.data());
      merge_nearer(bounds, rays, id, sc.row_s.data(), sc.row_nz.data(), sc.depth.data() + first,
                   sc.normal_z.data() + first, labels.ids.data() + first);
    }
  }
  shade_obstacle_pixels(scene, to_world, origin, sc, labels);
}

void Renderer::shade_obstacle_pixels(const world::ScenarioParams& scene, const Mat3& to_world,
                                     const Vec3& origin, Scratch& sc, LabelImage& labels) const {
  const WaterParams& w = water_;
  // The rays' geometry for every pixel in branch-free passes (cheaper than a division and a
  // square root per obstacle pixel in a loop that picks them out); then the obstacle pixels
  // that the floor or the surface does not hide.
  const Eigen::Index all = ray_x_.size();
  sc.ray_dz.resize(all);
  sc.ray_length.resize(all);
  const double floor_gap = scene.floor_z - origin.z(), surface_gap = scene.surface_z - origin.z();
  const double m00 = to_world(0, 0), m01 = to_world(0, 1), m02 = to_world(0, 2);
  const double m10 = to_world(1, 0), m11 = to_world(1, 1), m12 = to_world(1, 2);
  const double m20 = to_world(2, 0), m21 = to_world(2, 1), m22 = to_world(2, 2);
  const double* xs = rays_x_.data();
  const double* ys = rays_y_.data();
  std::uint16_t* ids = labels.ids.data();
  const double* depth = sc.depth.data();
  for (Eigen::Index i = 0; i < all; ++i) {
    const double dx = m00 * xs[i] + m01 * ys[i] + m02;
    const double dy = m10 * xs[i] + m11 * ys[i] + m12;
    const double dz = m20 * xs[i] + m21 * ys[i] + m22;
    const double plane = dz < 0.0 ? floor_gap / dz : dz > 0.0 ? surface_gap / dz : kNoHit;
    ids[i] = plane < depth[i] ? std::uint16_t{0} : ids[i];  // the floor or the surface is nearer
    sc.ray_dz(i) = dz;
    sc.ray_length(i) = dx * dx + dy * dy + dz * dz;
  }
  sc.ray_length = sc.ray_length.sqrt();
  sc.lit.clear();
  sc.lit_path.resize(all);
  sc.lit_below.resize(all);
  sc.lit_shade.resize(all);
  for (Eigen::Index i = 0; i < all; ++i) {
    const std::size_t at = static_cast<std::size_t>(i);
    if (ids[i] == 0) continue;
    const Eigen::Index m = static_cast<Eigen::Index>(sc.lit.size());
    sc.lit.push_back(i);
    sc.lit_path(m) = static_cast<float>(depth[at] * sc.ray_length(i));
    sc.lit_below(m) = static_cast<float>(
        std::max(0.0, scene.surface_z - (origin.z() + depth[at] * sc.ray_dz(i))));
    sc.lit_shade(m) =
        static_cast<float>(w.ambient + (1.0 - w.ambient) * std::max(0.0f, sc.normal_z[at]));
  }
  // albedo shade e^(-c (below + path)) + backscatter (1 - e^(-c path)): the light comes down
  // `below` metres to the hit, then `path` metres to the camera.
  const Eigen::Index n = static_cast<Eigen::Index>(sc.lit.size());
  for (int ch = 0; ch < 3; ++ch) {
    const float c = static_cast<float>(w.attenuation(ch));
    const float back = static_cast<float>(w.backscatter(ch));
    const float albedo = static_cast<float>(w.obstacle_albedo(ch));
    const auto path = sc.lit_path.head(n);
    sc.lit_radiance = albedo * sc.lit_shade.head(n) * (-c * (sc.lit_below.head(n) + path)).exp() +
                      back * (1.0f - (-c * path).exp());
    float* __restrict out = sc.radiance[ch].data();
    const float* __restrict lit = sc.lit_radiance.data();
    const Eigen::Index* __restrict at = sc.lit.data();
    for (Eigen::Index m = 0; m < n; ++m) out[at[m]] = lit[m];
  }
}

void Renderer::write_pixels(Rng& rng, Scratch& sc, Image& image) const {
  const std::size_t n = static_cast<std::size_t>(ray_x_.size()), samples = 3 * n;
  sc.interleaved.resize(samples);
  for (std::size_t i = 0; i < n; ++i)  // radiance is R, G, B; the image B, G, R
    for (std::size_t c = 0; c < 3; ++c)
      sc.interleaved[3 * i + c] = 255.0f * sc.radiance[2 - c](static_cast<Eigen::Index>(i));
  std::uint8_t* px = image.bgr.data();
  // max(0, NaN) is 0: no NaN reaches the cast.
  const auto to_byte = [](float v) {
    return static_cast<std::uint8_t>(std::min(255.0f, std::max(0.0f, v)) + 0.5f);
  };
  if (water_.noise_sigma <= 0.0) {
    for (std::size_t k = 0; k < samples; ++k) px[k] = to_byte(sc.interleaved[k]);
    return;
  }
  const std::vector<std::int16_t>& table = noise_table();
  const float scale = static_cast<float>(water_.noise_sigma) / kNoiseUnit;
  const std::size_t offset = noise_offset(rng);
  // In runs that wrap round the table, so each loop reads it contiguously (and vectorises).
  // Restrict: a byte pointer may alias anything, and the compiler would not vectorise.
  const auto add = [&](std::size_t from, std::size_t to, std::size_t at) {
    std::uint8_t* __restrict out = px + from;
    const float* __restrict radiance = sc.interleaved.data() + from;
    const std::int16_t* __restrict noise = table.data() + at;
    for (std::size_t k = 0; k < to - from; ++k) out[k] = to_byte(radiance[k] + scale * noise[k]);
  };
  std::size_t done = 0;
  for (std::size_t at = offset; done < samples; at = 0) {
    const std::size_t run = std::min(samples - done, kNoiseTable - at);
    add(done, done + run, at);
    done += run;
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
  shade_background(scene, to_world, origin, sc);
  shade_obstacles(scene, pose, to_world, origin, sc, out.labels);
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
