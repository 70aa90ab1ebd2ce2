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

/// The nearest hit of a ray o + s d (s > 0) with one obstacle, and the outward normal there.
struct Hit {
  double s = kNoHit;
  Vec3 normal = Vec3::UnitZ();
};

void hit_sphere(const ObstacleShape& sh, const Vec3& o, const Vec3& d, Hit& best) {
  const Vec3 oc = o - sh.center;
  const double a = d.squaredNorm(), b = oc.dot(d), c = oc.squaredNorm() - sh.radius * sh.radius;
  const double disc = b * b - a * c;
  if (disc < 0.0) return;
  const double root = std::sqrt(disc);
  double s = (-b - root) / a;
  if (s <= 0.0) s = (-b + root) / a;  // the camera is inside: it sees the inner wall
  if (s <= 0.0 || s >= best.s) return;
  best.s = s;
  best.normal = (o + s * d - sh.center) / sh.radius;
}

void hit_column(const ObstacleShape& sh, const Vec3& o, const Vec3& d, Hit& best) {
  const double top = sh.center.z() + sh.height;
  const double ox = o.x() - sh.center.x(), oy = o.y() - sh.center.y();
  const double a = d.x() * d.x() + d.y() * d.y(), b = ox * d.x() + oy * d.y();
  const double c = ox * ox + oy * oy - sh.radius * sh.radius;
  if (a > 0.0) {
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      for (const double s : {(-b - root) / a, (-b + root) / a}) {
        const double z = o.z() + s * d.z();
        if (s > 0.0 && s < best.s && z >= sh.center.z() && z <= top) {
          best.s = s;
          best.normal = Vec3(ox + s * d.x(), oy + s * d.y(), 0.0) / sh.radius;
          break;
        }
      }
    }
  }
  if (d.z() != 0.0) {  // the top disc
    const double s = (top - o.z()) / d.z();
    const double px = ox + s * d.x(), py = oy + s * d.y();
    if (s > 0.0 && s < best.s && px * px + py * py <= sh.radius * sh.radius) {
      best.s = s;
      best.normal = Vec3(0.0, 0.0, d.z() < 0.0 ? 1.0 : -1.0);
    }
  }
}

/// The rectangle of normalised image coordinates (x/z, y/z) outside which no ray can meet an
/// obstacle: the exact per-axis bounds of its bounding sphere's projection. `all` when the
/// camera is within the sphere's reach along an axis, `none` when it is wholly behind.
struct ScreenBounds {
  bool none = false, all = false;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;

  bool may_hit(const Vec2& xn) const {
    return all || (!none && xn.x() >= x0 && xn.x() <= x1 && xn.y() >= y0 && xn.y() <= y1);
  }
};

/// One axis: tan(a -/+ b), a = atan2(offset, z), b = asin(R / hypot(offset, z)).
void axis_bounds(double offset, double z, double radius, double& lo, double& hi) {
  const double a = std::atan2(offset, z), b = std::asin(radius / std::hypot(offset, z));
  constexpr double kQuarter = 1.5707963267948966;
  lo = a - b <= -kQuarter ? -kNoHit : std::tan(a - b);
  hi = a + b >= kQuarter ? kNoHit : std::tan(a + b);
}

ScreenBounds screen_bounds(const ObstacleShape& sh, const vision::CameraPose& pose) {
  const bool sphere = sh.kind == ShapeKind::sphere;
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
  rays_.resize(2, static_cast<Eigen::Index>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      // Pixel u covers [u, u + 1) (vision::in_image), so its ray goes through u + 0.5.
      const Vec2 xn = vision::pixel_to_normalized(k, Vec2(u + 0.5, v + 0.5));
      const bool folds = xn.squaredNorm() > rig_.monotone_radius_sq();
      rays_.col(static_cast<Eigen::Index>(v) * k.width + u) =
          folds ? Vec2::Constant(std::numeric_limits<double>::quiet_NaN()) : xn;
    }
}

void Renderer::render(const world::ScenarioParams& scene, const Vec4& eta, vision::Camera cam,
                      Rng& rng, RenderedView& out) const {
  if (scene.obstacles.size() > kMaxLabel)
    throw ConfigError("render: " + std::to_string(scene.obstacles.size()) +
                      " obstacles; a label image names at most " + std::to_string(kMaxLabel));
  const vision::CameraIntrinsics& k = rig_.intrinsics();
  const std::size_t n = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  out.image.width = out.labels.width = k.width;
  out.image.height = out.labels.height = k.height;
  out.image.bgr.resize(3 * n);
  out.labels.ids.resize(n);

  const vision::CameraPose pose = rig_.camera_pose(eta, cam);
  // Reused across calls, so a render allocates nothing once it has seen its largest scene.
  thread_local std::vector<ScreenBounds> bounds;
  bounds.clear();
  for (const world::Obstacle& o : scene.obstacles) bounds.push_back(screen_bounds(o.shape, pose));
  const Mat3 to_world = pose.rotation.transpose();
  const Vec3 origin = -to_world * pose.translation;
  const WaterParams& w = water_;
  // Light reaching depth z from the surface, per channel (R, G, B).
  const auto downwelling = [&](double z) {
    return (-w.attenuation * std::max(0.0, scene.surface_z - z)).array().exp().matrix();
  };

  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 xn = rays_.col(static_cast<Eigen::Index>(i));
    Vec3 radiance = w.backscatter;
    std::uint16_t label = 0;
    if (std::isfinite(xn.x())) {
      const Vec3 d = to_world * Vec3(xn.x(), xn.y(), 1.0);
      Hit hit;
      std::size_t hit_obstacle = scene.obstacles.size();
      for (std::size_t j = 0; j < scene.obstacles.size(); ++j) {
        if (!bounds[j].may_hit(xn)) continue;
        const double before = hit.s;
        const ObstacleShape& sh = scene.obstacles[j].shape;
        if (sh.kind == ShapeKind::sphere)
          hit_sphere(sh, origin, d, hit);
        else
          hit_column(sh, origin, d, hit);
        if (hit.s < before) hit_obstacle = j;
      }
      Vec3 albedo = w.obstacle_albedo, source = Vec3::Zero();
      if (d.z() < 0.0 && (scene.floor_z - origin.z()) / d.z() < hit.s) {
        hit.s = (scene.floor_z - origin.z()) / d.z();
        hit.normal = Vec3::UnitZ();
        albedo = w.floor_albedo;
        hit_obstacle = scene.obstacles.size();
      } else if (d.z() > 0.0 && (scene.surface_z - origin.z()) / d.z() < hit.s) {
        hit.s = (scene.surface_z - origin.z()) / d.z();
        source = w.surface_radiance;
        hit_obstacle = scene.obstacles.size();
      }
      if (hit.s < kNoHit) {
        const Vec3 p = origin + hit.s * d;
        if (source.isZero()) {
          const double shade = w.ambient + (1.0 - w.ambient) * std::max(0.0, hit.normal.z());
          source = albedo.cwiseProduct(downwelling(p.z())) * shade;
        }
        const Vec3 through = (-w.attenuation * (hit.s * d.norm())).array().exp().matrix();
        radiance =
            source.cwiseProduct(through) + w.backscatter.cwiseProduct(Vec3::Ones() - through);
        if (hit_obstacle < scene.obstacles.size())
          label = static_cast<std::uint16_t>(hit_obstacle + 1);
      }
    }
    out.labels.ids[i] = label;
    for (int c = 0; c < 3; ++c) {  // radiance is R, G, B; the image B, G, R
      const double value =
          255.0 * radiance(2 - c) + (w.noise_sigma > 0 ? w.noise_sigma * rng.normal() : 0.0);
      out.image.bgr[3 * i + static_cast<std::size_t>(c)] =
          static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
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
