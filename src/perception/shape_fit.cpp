#include "auvplan/perception/shape_fit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "auvplan/core/validate.hpp"
#include "auvplan/vision/camera_intrinsics.hpp"
#include "auvplan/vision/parallax.hpp"
#include "auvplan/world/surface_grid.hpp"

namespace auvplan::perception {

namespace {

// px: the margin round a blob's box over which silhouette_overlap compares (at least; a
// quarter of the box's side where that is more), so that a fitted shape far larger than the
// blob shows.
constexpr int kOverlapMarginPx = 4;
// The fewest pixels silhouette_overlap samples where the box and margin hold as many: a
// regular grid whose step is the largest whole number of pixels that leaves this many, so
// between 1024 and 4096 of them.
constexpr double kOverlapSamples = 1024.0;

// Fewest rows that make a side line of a column.
constexpr int kMinSideRows = 1;
// A sphere's outline must span enough of its circle to fix it: the rays' spread across the
// arc's chord at least this share of their spread along it (a full circle gives 1, an arc
// of +-31 degrees about 0.02, a straight side 0).
constexpr double kMinArcSpread = 0.02;

/// A camera at a pose: its optical centre and its pixel rays, world frame.
class CameraFrame {
 public:
  CameraFrame(const vision::StereoRig& rig, const Vec4& eta, vision::Camera cam)
      : k_(rig.intrinsics()) {
    const vision::CameraPose pose = rig.camera_pose(eta, cam);
    to_world_ = pose.rotation.transpose();
    origin_ = -to_world_ * pose.translation;
  }
  const Vec3& origin() const noexcept { return origin_; }
  /// The unit ray through the continuous pixel point (u, v).
  Vec3 ray(double u, double v) const noexcept {
    const Vec2 xn = vision::pixel_to_normalized(k_, Vec2(u, v));
    return (to_world_ * Vec3(xn.x(), xn.y(), 1.0)).normalized();
  }
  /// The pixel of a world point, NaN behind the camera.
  Vec2 pixel(const Vec3& p) const noexcept {
    const Vec3 q = to_world_.transpose() * (p - origin_);
    if (!(q.z() > 0.0)) return Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    return vision::normalized_to_pixel(k_, Vec2(q.x() / q.z(), q.y() / q.z()));
  }

 private:
  const vision::CameraIntrinsics& k_;
  Mat3 to_world_;
  Vec3 origin_;
};

/// The blob's pixel box, inclusive.
struct Box {
  int x0, x1, y0, y1;
};
Box box_of(const Detection& d) {
  return {static_cast<int>(std::floor(d.left.x())), static_cast<int>(std::floor(d.right.x())),
          static_cast<int>(std::floor(d.top.y())), static_cast<int>(std::floor(d.bottom.y()))};
}

/// The check every public fit starts with: the blob image is the rig's picture size and the
/// detection's box lies inside it (the scans index it unchecked).
void require_view(const vision::StereoRig& rig, const BlobView& blob) {
  const vision::CameraIntrinsics& k = rig.intrinsics();
  const LabelImage& l = blob.blobs;
  if (l.width != k.width || l.height != k.height || !l.well_formed())
    throw ConfigError("shape fit: camera " + vision::to_string(blob.camera) + "'s blob image is " +
                      std::to_string(l.width) + " x " + std::to_string(l.height) +
                      " px; expected the cameras' " + std::to_string(k.width) + " x " +
                      std::to_string(k.height) + " px");
  const Detection& d = blob.detection;
  const auto inside = [&](const Vec2& q) {
    return q.x() >= 0.0 && q.y() >= 0.0 && q.x() < l.width && q.y() < l.height;
  };
  if (!(inside(d.left) && inside(d.right) && inside(d.top) && inside(d.bottom) &&
        d.left.x() <= d.right.x() && d.top.y() <= d.bottom.y()))
    throw ConfigError("shape fit: camera " + vision::to_string(blob.camera) + "'s detection " +
                      std::to_string(blob.index) + " does not lie inside its " +
                      std::to_string(l.width) + " x " + std::to_string(l.height) + " px picture");
}

/// The tangent cone of one picture's outline: apex, unit axis and cos of the half angle.
struct Cone {
  Vec3 apex, axis;
  double cos_half = 1.0;
};

/// Least squares r . w = 1 over `rays`, NaN where they do not fix a cone whose half angle is
/// in (0, 90) degrees.
struct ConeFit {
  Vec3 w = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  double cos_half = 0.0, sin_half = 0.0;
  bool ok() const noexcept { return w.allFinite(); }
  /// px: how far ray r lies off the cone (angle times the focal length).
  double off_px(const Vec3& r, double f_px) const noexcept {
    return std::abs(r.dot(w) / w.norm() - cos_half) / sin_half * f_px;
  }
};

ConeFit fit_cone(const std::vector<Vec3>& rays, const std::vector<char>& kept) {
  Mat3 rr = Mat3::Zero();
  Vec3 r_sum = Vec3::Zero();
  int n = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!kept[i]) continue;
    rr.noalias() += rays[i] * rays[i].transpose();
    r_sum += rays[i];
    ++n;
  }
  ConeFit fit;
  if (n < 3) return fit;
  // The outline must span enough of a circle to fix one.
  const Vec3 mean = r_sum / n;
  const Eigen::SelfAdjointEigenSolver<Mat3> spread(rr / n - mean * mean.transpose());
  // Ascending: along the axis, across the arc's chord, along it.
  const Vec3 ev = spread.eigenvalues();
  if (!(ev(1) >= kMinArcSpread * ev(2))) return fit;
  const Vec3 w = rr.fullPivLu().solve(r_sum);
  if (!(w.norm() > 1.0)) return fit;
  fit.w = w;
  fit.cos_half = 1.0 / w.norm();
  fit.sin_half = std::sqrt(1.0 - fit.cos_half * fit.cos_half);
  return fit;
}

// The outline's trimmed fit: a sphere's blob can show a straight cut (where the water's
// surface or the detector's cut from a neighbour ends it), which the trimming drops. Each of
// kTrimRounds rounds refits to the share kMinKept of the edges nearest the last cone; the
// final fit takes back every edge within kTakeBack root mean square offsets (at least a
// pixel), and at least kMinKept of the edges must be on it.
constexpr int kTrimRounds = 6;
constexpr double kMinKept = 0.6;
constexpr double kTakeBack = 3.0;

// px: an outline pixel this near another blob is not the obstacle's own edge; the
// detector's cuts between touching obstacles leave a gap of up to this many pixels.
constexpr int kOtherReach = 2;

/// Whether a pixel of another blob lies within kOtherReach of (x, y).
bool near_other_blob(const LabelImage& l, std::uint16_t id, int x, int y) {
  for (int yy = std::max(0, y - kOtherReach); yy <= std::min(l.height - 1, y + kOtherReach); ++yy) {
    const std::uint16_t* row = l.ids.data() + static_cast<std::size_t>(yy) * l.width;
    for (int xx = std::max(0, x - kOtherReach); xx <= std::min(l.width - 1, x + kOtherReach); ++xx)
      if (row[xx] != 0 && row[xx] != id) return true;
  }
  return false;
}

/// The rays through the blob's own outline edges (pixel edges between the blob and open
/// water, away from other blobs and the picture's border) into `rays`.
void outline_rays(const CameraFrame& cam, const BlobView& blob, std::vector<Vec3>& rays) {
  const LabelImage& l = blob.blobs;
  const auto id = static_cast<std::uint16_t>(blob.index + 1);
  const Box b = box_of(blob.detection);
  const int w = l.width;
  rays.clear();
  for (int y = std::max(1, b.y0); y <= std::min(l.height - 2, b.y1); ++y) {
    const std::uint16_t* row = l.ids.data() + static_cast<std::size_t>(y) * w;
    for (int x = std::max(1, b.x0); x <= std::min(w - 2, b.x1); ++x) {
      if (row[x] != id) continue;
      const std::uint16_t around[4] = {row[x - 1], row[x + 1], row[x - w], row[x + w]};
      if (std::none_of(std::begin(around), std::end(around),
                       [](std::uint16_t o) { return o == 0; }))
        continue;
      if (near_other_blob(l, id, x, y)) continue;
      if (around[0] == 0) rays.push_back(cam.ray(x, y + 0.5));
      if (around[1] == 0) rays.push_back(cam.ray(x + 1.0, y + 0.5));
      if (around[2] == 0) rays.push_back(cam.ray(x + 0.5, y));
      if (around[3] == 0) rays.push_back(cam.ray(x + 0.5, y + 1.0));
    }
  }
}

/// The tangent cone of the blob's outline, fitted with trimming (kTrimRounds, kTakeBack).
/// Kept when at least min_edges edges show, kMinKept of them stay on the final cone and
/// their root mean square offset is within sphere_residual_px.
std::optional<Cone> outline_cone(const vision::StereoRig& rig, const Vec4& eta,
                                 const BlobView& blob, const ShapeFitParams& p) {
  thread_local std::vector<Vec3> rays;
  thread_local std::vector<char> kept;
  thread_local std::vector<double> off, scratch;
  const CameraFrame cam(rig, eta, blob.camera);
  outline_rays(cam, blob, rays);
  const std::size_t n = rays.size();
  if (n < static_cast<std::size_t>(p.min_edges)) return std::nullopt;
  const double f = rig.intrinsics().f_px;
  kept.assign(n, 1);
  off.resize(n);
  const auto offsets = [&](const ConeFit& cone) {
    for (std::size_t i = 0; i < n; ++i) off[i] = cone.off_px(rays[i], f);
  };
  // The offset below which `share` of the edges lie.
  const auto quantile = [&](double share) {
    scratch.assign(off.begin(), off.end());
    const auto k = std::min(n - 1, static_cast<std::size_t>(share * static_cast<double>(n)));
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k),
                     scratch.end());
    return scratch[k];
  };
  const auto keep_within = [&](double limit) {
    for (std::size_t i = 0; i < n; ++i) kept[i] = off[i] <= limit;
  };
  ConeFit fit = fit_cone(rays, kept);
  for (int round = 0; round < kTrimRounds && fit.ok(); ++round) {
    offsets(fit);
    keep_within(quantile(kMinKept));
    fit = fit_cone(rays, kept);
  }
  // The kept edges' count and root mean square offset from `cone`.
  const auto kept_offsets = [&](const ConeFit& cone) {
    offsets(cone);
    double sq = 0.0;
    std::size_t stay = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (kept[i]) {
        sq += off[i] * off[i];
        ++stay;
      }
    return std::pair{stay, std::sqrt(sq / static_cast<double>(std::max<std::size_t>(stay, 1)))};
  };
  if (!fit.ok()) return std::nullopt;
  keep_within(std::max(1.0, kTakeBack * kept_offsets(fit).second));
  fit = fit_cone(rays, kept);
  if (!fit.ok()) return std::nullopt;
  const auto [stay, rms] = kept_offsets(fit);
  if (!(static_cast<double>(stay) >= kMinKept * static_cast<double>(n))) return std::nullopt;
  if (!(rms <= p.sphere_residual_px)) return std::nullopt;
  return Cone{cam.origin(), fit.w.normalized(), fit.cos_half};
}

/// One side line of a column in one picture, averaged over its rows: the top view's left
/// normal of the rays, n . o, and the rows.
struct SideLine {
  Vec2 normal = Vec2::Zero();
  double offset = 0.0;
  int rows = 0;
};

/// What one picture shows of a column: its side lines (left, right), the rays through the
/// blob's top and bottom at its middle column and whether open water lies beyond each (a rim)
/// or the picture's border or another blob (a cut), and the top-view directions of the rays
/// through the blob's outermost left and right edges.
struct ColumnView {
  Vec3 origin = Vec3::Zero();
  std::array<SideLine, 2> sides{};
  std::array<Vec3, 2> end_rays{};
  std::array<bool, 2> rim{};
  bool has_ends = false;
  std::array<Vec2, 2> extremes{};
};

/// The first and last pixel of the blob on row y inside the box; -1 when the row has none,
/// and each end -1 unless open water (label 0, inside the picture) lies beyond it.
std::pair<int, int> own_row_ends(const LabelImage& l, std::uint16_t id, const Box& b, int y) {
  const std::uint16_t* row = l.ids.data() + static_cast<std::size_t>(y) * l.width;
  int lo = b.x0, hi = b.x1;
  while (lo <= b.x1 && row[lo] != id) ++lo;
  if (lo > b.x1) return {-1, -1};
  while (row[hi] != id) --hi;
  const bool left_open = lo > 0 && row[lo - 1] == 0;
  const bool right_open = hi < l.width - 1 && row[hi + 1] == 0;
  return {left_open ? lo : -1, right_open ? hi : -1};
}

/// The blob's side lines: the rows whose own end lies within a pixel of the outermost own
/// end (the wall's silhouette, not the lid's rounded corners).
void side_lines(const CameraFrame& cam, const BlobView& blob, std::array<SideLine, 2>& sides) {
  const LabelImage& l = blob.blobs;
  const auto id = static_cast<std::uint16_t>(blob.index + 1);
  const Box b = box_of(blob.detection);
  const int y0 = std::max(1, b.y0), y1 = std::min(l.height - 2, b.y1);
  int outer_left = std::numeric_limits<int>::max(), outer_right = -1;
  for (int y = y0; y <= y1; ++y) {
    const auto [lo, hi] = own_row_ends(l, id, b, y);
    if (lo >= 0) outer_left = std::min(outer_left, lo);
    if (hi >= 0) outer_right = std::max(outer_right, hi);
  }
  const Vec2 o = cam.origin().head<2>();
  const auto add = [&](SideLine& s, double u, double v) {
    const Vec2 d = cam.ray(u, v).head<2>().normalized();
    const Vec2 n(-d.y(), d.x());
    s.normal += n;
    s.offset += n.dot(o);
    ++s.rows;
  };
  for (int y = y0; y <= y1; ++y) {
    const auto [lo, hi] = own_row_ends(l, id, b, y);
    if (lo >= 0 && lo <= outer_left + 1) add(sides[0], lo, y + 0.5);
    if (hi >= 0 && hi >= outer_right - 1) add(sides[1], hi + 1.0, y + 0.5);
  }
  for (SideLine& side : sides)
    if (side.rows > 0) {
      side.normal /= side.rows;
      side.offset /= side.rows;
    }
}

/// Per column of the box, the blob's first and last row there (first > last where it has
/// none), found in one pass along the rows.
void column_extents(const LabelImage& l, std::uint16_t id, const Box& b, std::vector<int>& first,
                    std::vector<int>& last) {
  const auto n = static_cast<std::size_t>(b.x1 - b.x0 + 1);
  first.assign(n, std::numeric_limits<int>::max());
  last.assign(n, -1);
  for (int y = b.y0; y <= b.y1; ++y) {
    const std::uint16_t* row = l.ids.data() + static_cast<std::size_t>(y) * l.width;
    for (int x = b.x0; x <= b.x1; ++x) {
      if (row[x] != id) continue;
      const auto i = static_cast<std::size_t>(x - b.x0);
      first[i] = std::min(first[i], y);
      last[i] = y;
    }
  }
}

/// The label at (x, y), 0 outside the picture.
std::uint16_t label_at(const LabelImage& l, int x, int y) {
  if (x < 0 || y < 0 || x >= l.width || y >= l.height) return 0;
  return l.ids[static_cast<std::size_t>(y) * l.width + x];
}

ColumnView column_view(const vision::StereoRig& rig, const Vec4& eta, const BlobView& blob) {
  const LabelImage& l = blob.blobs;
  const auto id = static_cast<std::uint16_t>(blob.index + 1);
  const CameraFrame cam(rig, eta, blob.camera);
  const Detection& d = blob.detection;
  ColumnView v;
  v.origin = cam.origin();
  side_lines(cam, blob, v.sides);
  v.extremes = {cam.ray(d.left.x() - 0.5, d.left.y()).head<2>(),
                cam.ray(d.right.x() + 0.5, d.right.y()).head<2>()};
  const Box b = box_of(d);
  const int xm = (b.x0 + b.x1) / 2;
  int top = b.y0, bottom = b.y1;
  while (top <= b.y1 && label_at(l, xm, top) != id) ++top;
  while (bottom >= top && label_at(l, xm, bottom) != id) --bottom;
  if (top > b.y1) return v;
  v.has_ends = true;
  v.end_rays = {cam.ray(xm + 0.5, top), cam.ray(xm + 0.5, bottom + 1.0)};
  v.rim = {top > 0 && label_at(l, xm, top - 1) == 0,
           bottom < l.height - 1 && label_at(l, xm, bottom + 1) == 0};
  return v;
}

/// Where the line origin + t ray crosses the wall of the vertical cylinder (c, r): t at the
/// near and the far crossing; nullopt when it misses or runs along the axis.
std::optional<std::pair<double, double>> wall_crossings(const Vec3& origin, const Vec3& ray,
                                                        const Vec2& c, double r) {
  const Vec2 d = ray.head<2>(), w = origin.head<2>() - c;
  const double a = d.squaredNorm(), half_b = d.dot(w), cc = w.squaredNorm() - r * r;
  const double disc = half_b * half_b - a * cc;
  if (!(disc >= 0.0) || !(a > 0.0)) return std::nullopt;
  const double root = std::sqrt(disc);
  return std::pair{(-half_b - root) / a, (-half_b + root) / a};
}

/// Where a ray from `origin` meets the wall of the vertical cylinder (c, r): the heights at
/// its near and far crossings, NaN when it misses.
std::pair<double, double> wall_heights(const Vec3& origin, const Vec3& ray, const Vec2& c,
                                       double r) {
  const auto t = wall_crossings(origin, ray, c, r);
  if (!t) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return {origin.z() + t->first * ray.z(), origin.z() + t->second * ray.z()};
}

/// The height of a column's end seen along `ray` at the blob's top (`top`) or bottom. A rim
/// seen from above the lid is its far side, from below its near side; the foot's is its near
/// side. Where the picture's border or another blob cuts the blob, the end is where the ray
/// meets the near wall: past a border no point is in the picture, so a shape that ends there
/// holds every point the pictures could count (past another blob, which the geometric
/// cameras see through, it is a guess; going on through the other blob was tried and not
/// kept, docs/perception/README.md).
double end_height(const Vec3& origin, const Vec3& ray, bool top, bool rim, const Vec2& c,
                  double r) {
  const auto [near_z, far_z] = wall_heights(origin, ray, c, r);
  if (rim && top && origin.z() > far_z) return far_z;
  return near_z;
}

/// The angle from direction a to direction b in the top view, counter-clockwise, (-pi, pi].
double turn(const Vec2& a, const Vec2& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

// px: how far a fitted column's silhouette may lie from a side line it was fitted to, and
// inside a blob's outermost edge on a side it was not (a cut or a nearer obstacle hides the
// wall's own edge there, so the wall reaches at least that far).
constexpr double kSideTolerancePx = 1.5;

/// Whether the vertical cylinder (c, r) is what the picture shows: its silhouette's edges on
/// the side lines, and reaching at least the blob's outermost edges.
bool silhouette_agrees(const ColumnView& v, const Vec2& c, double r, double tolerance_rad) {
  const Vec2 to_axis = c - v.origin.head<2>();
  const double dist = to_axis.norm();
  if (!(dist > r)) return false;
  const double half = std::asin(r / dist);
  // Counter-clockwise is to the picture's left (port): the silhouette spans
  // [-half, +half] about the axis's bearing.
  for (std::size_t s = 0; s < 2; ++s) {
    const double edge = s == 0 ? half : -half;
    const double seen = turn(to_axis, v.extremes[s]);
    const double outside = s == 0 ? seen - edge : edge - seen;  // > 0: the blob reaches beyond
    if (outside > tolerance_rad) return false;
    if (v.sides[s].rows == 0) continue;
    const Vec2 n = v.sides[s].normal;
    const double along = std::sqrt(dist * dist - r * r);
    const double off = n.dot(c) + (s == 0 ? r : -r) - v.sides[s].offset;
    if (!(std::abs(off) / along <= tolerance_rad)) return false;
  }
  return true;
}

/// The column's lid and foot from both pictures' ends: the mean of the rims seen, else the
/// highest (lowest) cut end.
std::optional<std::pair<double, double>> column_ends(std::span<const ColumnView> views,
                                                     const Vec2& c, double r) {
  std::array<double, 2> rim_sum{},
      cut{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::array<int, 2> rims{};
  for (const ColumnView& v : views) {
    if (!v.has_ends) continue;
    for (std::size_t e = 0; e < 2; ++e) {
      const double z = end_height(v.origin, v.end_rays[e], e == 0, v.rim[e], c, r);
      if (!std::isfinite(z)) return std::nullopt;
      if (v.rim[e]) {
        rim_sum[e] += z;
        ++rims[e];
      } else {
        cut[e] = e == 0 ? std::max(cut[e], z) : std::min(cut[e], z);
      }
    }
  }
  const double lid = rims[0] > 0 ? rim_sum[0] / rims[0] : cut[0];
  const double foot = rims[1] > 0 ? rim_sum[1] / rims[1] : cut[1];
  if (!std::isfinite(lid) || !std::isfinite(foot) || !(lid > foot)) return std::nullopt;
  return std::pair{lid, foot};
}

}  // namespace

Issues validate(const ShapeFitParams& p) {
  Issues issues;
  const IssueSink sink(issues);
  if (!(p.sphere_residual_px > 0.0 && p.sphere_residual_px <= 100.0))
    sink.add("sphere_residual_px",
             "must be in (0, 100], got " + IssueSink::num(p.sphere_residual_px));
  sink.in_range("min_edges", p.min_edges, 3, 1e6);
  sink.in_range("min_overlap", p.min_overlap, 0.0, 1.0);
  return issues;
}

std::optional<ObstacleShape> fit_sphere(const vision::StereoRig& rig, const Vec4& eta,
                                        const BlobView& first, const BlobView& second,
                                        const ShapeFitParams& p) {
  require_view(rig, first);
  require_view(rig, second);
  const std::optional<Cone> c1 = outline_cone(rig, eta, first, p);
  if (!c1) return std::nullopt;
  const std::optional<Cone> c2 = outline_cone(rig, eta, second, p);
  if (!c2) return std::nullopt;
  // The closest points of the two axes.
  const Vec3 &d1 = c1->axis, &d2 = c2->axis, r = c1->apex - c2->apex;
  const double b = d1.dot(d2), d = d1.dot(r), e = d2.dot(r), den = 1.0 - b * b;
  if (!(den > 1e-12)) return std::nullopt;
  const double t1 = (b * e - d) / den, t2 = (e - b * d) / den;
  if (!(t1 > 0.0 && t2 > 0.0)) return std::nullopt;
  const Vec3 centre = 0.5 * (c1->apex + t1 * d1 + c2->apex + t2 * d2);
  const auto radius = [&](const Cone& c) {
    return (centre - c.apex).norm() * std::sqrt(1.0 - c.cos_half * c.cos_half);
  };
  const double r1 = radius(*c1), r2 = radius(*c2);
  // The two pictures must see one sphere.
  if (!(std::abs(r1 - r2) <= 0.25 * std::max(r1, r2))) return std::nullopt;
  const double radius_m = 0.5 * (r1 + r2);
  if (!(radius_m > 0.01 && radius_m < 20.0)) return std::nullopt;
  return ObstacleShape::sphere(centre, radius_m);
}

namespace {

/// The cylinder tangent to the side lines that `use` picks (bit 2 * view + side), by least
/// squares: n . c + s R = n . o, s = +1 for a left side (the wall lies right of the ray), -1
/// for a right side. nullopt unless three lines at least fix it.
std::optional<std::pair<Vec2, double>> tangent_cylinder(std::span<const ColumnView> views,
                                                        unsigned use) {
  Mat3 normal_eq = Mat3::Zero();
  Vec3 rhs = Vec3::Zero();
  int lines = 0;
  for (std::size_t cam = 0; cam < views.size(); ++cam)
    for (std::size_t s = 0; s < 2; ++s) {
      const SideLine& side = views[cam].sides[s];
      if (!(use >> (2 * cam + s) & 1u)) continue;
      const Vec3 row(side.normal.x(), side.normal.y(), s == 0 ? 1.0 : -1.0);
      normal_eq.noalias() += row * row.transpose();
      rhs += row * side.offset;
      ++lines;
    }
  if (lines < 3) return std::nullopt;
  const Eigen::FullPivLU<Mat3> lu(normal_eq);
  if (!lu.isInvertible()) return std::nullopt;
  const Vec3 x = lu.solve(rhs);
  if (!(x.z() > 0.02 && x.z() < 20.0)) return std::nullopt;
  return std::pair{Vec2(x.head<2>()), x.z()};
}

/// A ray from a camera through a pixel edge on a blob's top or bottom boundary, where open
/// water lies beyond: through a rim of the lid or the foot.
struct RimRay {
  Vec3 origin, ray;
  bool top = true;
};

/// The blob's rim rays, each column of its box whose first (last) pixel has open water above
/// (below) it inside the picture, away from other blobs.
void rim_rays(const vision::StereoRig& rig, const Vec4& eta, const BlobView& blob,
              std::vector<RimRay>& out) {
  const LabelImage& l = blob.blobs;
  const auto id = static_cast<std::uint16_t>(blob.index + 1);
  const CameraFrame cam(rig, eta, blob.camera);
  const Box b = box_of(blob.detection);
  thread_local std::vector<int> first, last;
  column_extents(l, id, b, first, last);
  for (int x = std::max(1, b.x0); x <= std::min(l.width - 2, b.x1); ++x) {
    const auto i = static_cast<std::size_t>(x - b.x0);
    const int top = first[i], bottom = last[i];
    if (top > bottom) continue;
    if (top > 0 && label_at(l, x, top - 1) == 0 && !near_other_blob(l, id, x, top))
      out.push_back({cam.origin(), cam.ray(x + 0.5, top), true});
    if (bottom < l.height - 1 && label_at(l, x, bottom + 1) == 0 &&
        !near_other_blob(l, id, x, bottom))
      out.push_back({cam.origin(), cam.ray(x + 0.5, bottom + 1.0), false});
  }
}

/// How far the rim rays are from meeting the vertical cylinder (c, r) at one height per rim:
/// the mean over both rims of the heights' variance (m^2); +inf when more than a tenth of the
/// rays miss the wall (a ray at the rim's end, where it meets the side, may miss a cylinder a
/// little too narrow).
double rim_spread(const std::vector<RimRay>& rims, const Vec2& c, double r) {
  std::array<double, 2> sum{}, sq{};
  std::array<int, 2> n{};
  std::size_t missed = 0;
  for (const RimRay& rim : rims) {
    const double z = end_height(rim.origin, rim.ray, rim.top, true, c, r);
    if (!std::isfinite(z)) {
      ++missed;
      continue;
    }
    const std::size_t k = rim.top ? 0 : 1;
    sum[k] += z;
    sq[k] += z * z;
    ++n[k];
  }
  if (10 * missed > rims.size()) return std::numeric_limits<double>::infinity();
  double spread = 0.0;
  int rims_seen = 0;
  for (std::size_t k = 0; k < 2; ++k)
    if (n[k] > 0) {
      spread += sq[k] / n[k] - (sum[k] / n[k]) * (sum[k] / n[k]);
      ++rims_seen;
    }
  return rims_seen > 0 ? spread / rims_seen : std::numeric_limits<double>::infinity();
}

// m: the radii searched for a column seen from one side.
constexpr double kMinRadius = 0.05, kMaxRadius = 5.0;

/// A column of which both pictures show the same side only (`side`: 0 left, 1 right): the two
/// side lines leave one unknown, the radius, with the axis c(R) on both lines' tangency; the
/// radius is the one at which the rims' rays meet the wall at one height per rim (a log grid,
/// then golden-section refinement).
std::optional<std::pair<Vec2, double>> one_sided_cylinder(const std::array<ColumnView, 2>& views,
                                                          std::size_t side,
                                                          const std::vector<RimRay>& rims,
                                                          int min_rays) {
  if (rims.size() < static_cast<std::size_t>(min_rays)) return std::nullopt;
  const SideLine &l0 = views[0].sides[side], &l1 = views[1].sides[side];
  Eigen::Matrix2d n;
  n << l0.normal.x(), l0.normal.y(), l1.normal.x(), l1.normal.y();
  const Eigen::FullPivLU<Eigen::Matrix2d> lu(n);
  if (!lu.isInvertible()) return std::nullopt;
  const double s = side == 0 ? 1.0 : -1.0;
  const auto axis = [&](double r) -> Vec2 {
    return lu.solve(Eigen::Vector2d(l0.offset - s * r, l1.offset - s * r));
  };
  const auto cost = [&](double log_r) {
    return rim_spread(rims, axis(std::exp(log_r)), std::exp(log_r));
  };
  constexpr int kGrid = 48;
  const double lo = std::log(kMinRadius), hi = std::log(kMaxRadius), step = (hi - lo) / kGrid;
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kGrid; ++i)
    if (const double c = cost(lo + i * step); c < best_cost) {
      best_cost = c;
      best = i;
    }
  if (best < 0) return std::nullopt;
  double a = lo + std::max(0, best - 1) * step, b = lo + std::min(kGrid, best + 1) * step;
  constexpr double kGolden = 0.6180339887498949;
  for (int it = 0; it < 30; ++it) {
    const double m1 = b - kGolden * (b - a), m2 = a + kGolden * (b - a);
    if (cost(m1) < cost(m2))
      b = m2;
    else
      a = m1;
  }
  const double r = std::exp(0.5 * (a + b));
  if (!std::isfinite(cost(std::log(r)))) return std::nullopt;
  return std::pair{axis(r), r};
}

/// The side lines `views` show (bit 2 * view + side).
unsigned seen_sides(std::span<const ColumnView> views) {
  unsigned seen = 0;
  for (std::size_t cam = 0; cam < views.size(); ++cam)
    for (std::size_t s = 0; s < 2; ++s)
      if (views[cam].sides[s].rows >= kMinSideRows) seen |= 1u << (2 * cam + s);
  return seen;
}

/// The rows of the side lines `use` picks.
int rows_of(std::span<const ColumnView> views, unsigned use) {
  int rows = 0;
  for (std::size_t cam = 0; cam < views.size(); ++cam)
    for (std::size_t s = 0; s < 2; ++s)
      if (use >> (2 * cam + s) & 1u) rows += views[cam].sides[s].rows;
  return rows;
}

/// The sets of side lines side_line_fits tries, in order: all of `views`'; each less one line
/// (when four or more); with `drop_two`, also each less two (when five or more), and then all
/// of them by the rows they keep, most first: a lid's corner is a line of a row or two, a
/// wall's of many.
std::vector<unsigned> line_sets(std::span<const ColumnView> views, bool drop_two) {
  const unsigned seen = seen_sides(views);
  const int bits = 2 * static_cast<int>(views.size());
  std::vector<unsigned> sets = {seen};
  if (std::popcount(seen) < 4) return sets;
  for (int i = 0; i < bits; ++i) sets.push_back(seen & ~(1u << i));
  if (!drop_two) return sets;
  if (std::popcount(seen) >= 5)
    for (int i = 0; i < bits; ++i)
      for (int j = i + 1; j < bits; ++j)
        if ((seen >> i & 1u) && (seen >> j & 1u)) sets.push_back(seen & ~(1u << i) & ~(1u << j));
  std::stable_sort(sets.begin(), sets.end(),
                   [&](unsigned x, unsigned y) { return rows_of(views, x) > rows_of(views, y); });
  return sets;
}

/// Each column tangent to the side lines of `views` that agrees with every view's silhouette,
/// to `take` until it returns true (then true): from all the lines `allowed` picks, else from
/// each set of them less one (when four or more), or less two (`drop_two`, when five or
/// more): a line may be a lid's corner or a neighbour's edge, and the silhouette test tells.
template <typename Allowed, typename Take>
bool side_line_fits(const vision::StereoRig& rig, std::span<const ColumnView> views, bool drop_two,
                    Allowed allowed, Take take) {
  const double tolerance = kSideTolerancePx / rig.intrinsics().f_px;
  for (const unsigned use : line_sets(views, drop_two)) {
    if (!allowed(use)) continue;
    const auto cylinder = tangent_cylinder(views, use);
    if (!cylinder) continue;
    const auto [c, r] = *cylinder;
    bool agrees = true;
    for (std::size_t cam = 0; cam < views.size() && agrees; ++cam) {
      ColumnView used = views[cam];
      for (std::size_t s = 0; s < 2; ++s)
        if (!(use >> (2 * cam + s) & 1u)) used.sides[s].rows = 0;
      agrees = silhouette_agrees(used, c, r, tolerance);
    }
    if (!agrees) continue;
    const auto ends = column_ends(views, c, r);
    if (!ends) continue;
    if (take(
            ObstacleShape::column(Vec3(c.x(), c.y(), ends->second), r, ends->first - ends->second)))
      return true;
  }
  return false;
}

/// Each column that the blobs' side lines fix, in the order fit_column prefers them, to
/// `take` until it returns true: from all the side lines, else each three of four, when the
/// fit agrees with both silhouettes; then, where both pictures show one side only, from the
/// rims.
template <typename Take>
void each_column_fit(const vision::StereoRig& rig, const Vec4& eta, const BlobView& a,
                     const BlobView& b, const ShapeFitParams& p, Take take) {
  require_view(rig, a);
  require_view(rig, b);
  const std::array<ColumnView, 2> views = {column_view(rig, eta, a), column_view(rig, eta, b)};
  const auto every_set = [](unsigned) { return true; };
  if (side_line_fits(rig, views, false, every_set, take)) return;
  // One side in both pictures: the rims fix the radius.
  thread_local std::vector<RimRay> rims;
  rims.clear();
  for (std::size_t side = 0; side < 2; ++side) {
    if (views[0].sides[side].rows < kMinSideRows || views[1].sides[side].rows < kMinSideRows)
      continue;
    if (rims.empty()) {
      rim_rays(rig, eta, a, rims);
      rim_rays(rig, eta, b, rims);
    }
    const auto cylinder = one_sided_cylinder(views, side, rims, p.min_edges);
    if (!cylinder) continue;
    // No silhouette test here: the two lines hold by construction, and on the side both
    // pictures cut the blob ends where a border or the detector's cut from a touching
    // neighbour ends it, a few pixels of which the blob can keep; tested, refusing those fits
    // cost more than the wrong fits it stopped (docs/perception/README.md, session 26).
    const auto [c, r] = *cylinder;
    const auto ends = column_ends(views, c, r);
    if (!ends) continue;
    if (take(
            ObstacleShape::column(Vec3(c.x(), c.y(), ends->second), r, ends->first - ends->second)))
      return;
  }
}

}  // namespace

std::optional<ObstacleShape> fit_column(const vision::StereoRig& rig, const Vec4& eta,
                                        const BlobView& a, const BlobView& b,
                                        const ShapeFitParams& p) {
  std::optional<ObstacleShape> first;
  each_column_fit(rig, eta, a, b, p, [&](const ObstacleShape& s) {
    first = s;
    return true;
  });
  return first;
}

namespace {

// px: how far a blob may reach beyond the silhouette of the shape it is taken to show.
constexpr double kShowsTolerancePx = 3.0;

/// The pixel box of a vertical cylinder's silhouette in `cam`: across, its tangent bearings
/// (as the turns of the rays through the box's sides from the bearing to the axis); down, the
/// rows of its lid's and foot's nearest and farthest points along that bearing.
struct SilhouetteBox {
  double left_turn, right_turn;  // rad, counter-clockwise from the axis's bearing
  double top_row, bottom_row;    // px
};

std::optional<SilhouetteBox> column_silhouette(const CameraFrame& cam,
                                               const ObstacleShape& column) {
  const Vec2 to_axis = column.center.head<2>() - cam.origin().head<2>();
  const double dist = to_axis.norm();
  if (!(dist > column.radius)) return std::nullopt;
  const double half = std::asin(column.radius / dist);
  const Vec2 u = to_axis / dist;
  double top = std::numeric_limits<double>::infinity(), bottom = -top;
  for (const double along : {dist - column.radius, dist + column.radius})
    for (const double z : {column.center.z(), column.center.z() + column.height}) {
      const Vec2 xy = cam.origin().head<2>() + along * u;
      const Vec2 px = cam.pixel(Vec3(xy.x(), xy.y(), z));
      if (!px.allFinite()) return std::nullopt;
      top = std::min(top, px.y());
      bottom = std::max(bottom, px.y());
    }
  return SilhouetteBox{half, -half, top, bottom};
}

}  // namespace

bool shows_within(const vision::StereoRig& rig, const Vec4& eta, const ObstacleShape& shape,
                  const BlobView& blob) {
  require_view(rig, blob);
  const CameraFrame cam(rig, eta, blob.camera);
  const Detection& d = blob.detection;
  if (shape.kind == ShapeKind::sphere) {
    const Vec2 px = cam.pixel(shape.center);
    return px.x() >= d.left.x() - 1.0 && px.x() <= d.right.x() + 1.0 && px.y() >= d.top.y() - 1.0 &&
           px.y() <= d.bottom.y() + 1.0;
  }
  const std::optional<SilhouetteBox> box = column_silhouette(cam, shape);
  if (!box) return false;
  const double tolerance = kShowsTolerancePx / rig.intrinsics().f_px;
  const Vec2 to_axis = shape.center.head<2>() - cam.origin().head<2>();
  const double left = turn(to_axis, cam.ray(d.left.x() - 0.5, d.left.y()).head<2>());
  const double right = turn(to_axis, cam.ray(d.right.x() + 0.5, d.right.y()).head<2>());
  return left <= box->left_turn + tolerance && right >= box->right_turn - tolerance &&
         d.bottom.y() + 0.5 >= box->top_row && d.top.y() - 0.5 <= box->bottom_row;
}

namespace {

/// Whether the ray o + t d (t > 0) meets the solid `shape`.
bool ray_meets(const ObstacleShape& shape, const Vec3& o, const Vec3& d) {
  if (shape.kind == ShapeKind::sphere) {
    const Vec3 oc = o - shape.center;
    const double b = oc.dot(d), c = oc.squaredNorm() - shape.radius * shape.radius;
    const double disc = b * b - d.squaredNorm() * c;
    return disc >= 0.0 && -b + std::sqrt(disc) > 0.0;
  }
  // The ray's stretch inside the infinite cylinder, then inside the slab of its heights.
  const Vec2 axis = shape.center.head<2>();
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  if (d.head<2>().squaredNorm() > 0.0) {
    const auto wall = wall_crossings(o, d, axis, shape.radius);
    if (!wall) return false;
    t0 = std::max(t0, wall->first);
    t1 = std::min(t1, wall->second);
  } else if ((o.head<2>() - axis).squaredNorm() > shape.radius * shape.radius) {
    return false;
  }
  const double z0 = shape.center.z() - o.z(), z1 = z0 + shape.height;
  if (d.z() != 0.0) {
    const double s0 = z0 / d.z(), s1 = z1 / d.z();
    t0 = std::max(t0, std::min(s0, s1));
    t1 = std::min(t1, std::max(s0, s1));
  } else if (z0 > 0.0 || z1 < 0.0) {
    return false;
  }
  return t0 <= t1;
}

}  // namespace

double silhouette_overlap(const vision::StereoRig& rig, const Vec4& eta, const ObstacleShape& shape,
                          const BlobView& blob) {
  require_view(rig, blob);
  const CameraFrame cam(rig, eta, blob.camera);
  const LabelImage& l = blob.blobs;
  const auto id = static_cast<std::uint16_t>(blob.index + 1);
  const Box b = box_of(blob.detection);
  const int grow_x = std::max(kOverlapMarginPx, (b.x1 - b.x0 + 1) / 4);
  const int grow_y = std::max(kOverlapMarginPx, (b.y1 - b.y0 + 1) / 4);
  const int x0 = std::max(0, b.x0 - grow_x), x1 = std::min(l.width - 1, b.x1 + grow_x);
  const int y0 = std::max(0, b.y0 - grow_y), y1 = std::min(l.height - 1, b.y1 + grow_y);
  const long area = static_cast<long>(x1 - x0 + 1) * (y1 - y0 + 1);
  const int step =
      std::max(1, static_cast<int>(std::sqrt(static_cast<double>(area) / kOverlapSamples)));
  long both = 0, either = 0;
  for (int y = y0; y <= y1; y += step)
    for (int x = x0; x <= x1; x += step) {
      const std::uint16_t at = l.ids[static_cast<std::size_t>(y) * l.width + x];
      if (at != 0 && at != id) continue;  // another blob: it may hide the shape
      const bool shown = ray_meets(shape, cam.origin(), cam.ray(x + 0.5, y + 0.5));
      const bool own = at == id;
      both += shown && own;
      either += shown || own;
    }
  return either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

namespace {

/// The point of `shape` nearest `p`.
Vec3 nearest_on(const ObstacleShape& shape, const Vec3& p) {
  if (shape.kind == ShapeKind::sphere)
    return shape.center + shape.radius * (p - shape.center).normalized();
  const Vec2 off = p.head<2>() - shape.center.head<2>();
  const Vec2 xy = off.norm() > shape.radius
                      ? Vec2(shape.center.head<2>() + shape.radius * off.normalized())
                      : Vec2(p.head<2>());
  return Vec3(xy.x(), xy.y(), std::clamp(p.z(), shape.center.z(), shape.center.z() + shape.height));
}

/// Eq. (17) over the fitted shape, its nearest point, onto the match.
void take_shape(const vision::StereoRig& rig, vision::StereoPair pair, const ObstacleShape& shape,
                vision::ParallaxWorkspace& ws, MatchedObstacle& m) {
  const Vec4 at_origin = Vec4::Zero();
  vision::ObstacleParallax out;
  vision::compute_parallax(rig, at_origin, world::surface_points(shape, {}), ws, out);
  const Vec3 rig_centre(rig.params().mount_x, 0.0, 0.0);
  m.shape = shape;
  m.theta_shape = pair == vision::StereoPair::horizontal ? out.theta_h : out.theta_v;
  m.nearest_shape_rig = nearest_on(shape, rig_centre) - rig_centre;
}

void require_blobs(const vision::StereoRig& rig, const PairMeasurement& m, const char* pair) {
  if (m.first.empty() && m.second.empty()) return;
  const vision::CameraIntrinsics& k = rig.intrinsics();
  for (const LabelImage* l : {&m.first_blobs, &m.second_blobs})
    if (l->width != k.width || l->height != k.height || !l->well_formed())
      throw ConfigError(std::string("fit_shapes: the ") + pair +
                        " pair's blob images are missing or not the cameras' " +
                        std::to_string(k.width) + " x " + std::to_string(k.height) +
                        " px; expected measure_pair with keep_blobs");
}

/// The shape that explains a pair's two blobs best (silhouette_overlap, the smaller of the
/// two), of those offered to it: the first offered that explains both at least `enough` ends
/// the search (offer returns true then).
class BestExplanation {
 public:
  BestExplanation(const vision::StereoRig& rig, const BlobView& first, const BlobView& second,
                  double enough)
      : rig_(rig), first_(first), second_(second), enough_(enough) {}

  /// With `floor`, a shape that explains either blob under it is not a candidate.
  bool offer(const ObstacleShape& s, double floor = 0.0) {
    const Vec4 at_origin = Vec4::Zero();
    const double o = std::min(silhouette_overlap(rig_, at_origin, s, first_),
                              silhouette_overlap(rig_, at_origin, s, second_));
    last_best_ = o >= floor && o > overlap_;
    if (last_best_) {
      best_ = s;
      overlap_ = o;
    }
    return done();
  }
  /// Whether the last shape offered became the best.
  bool last_best() const noexcept { return last_best_; }
  bool done() const noexcept { return overlap_ >= enough_; }
  const std::optional<ObstacleShape>& best() const noexcept { return best_; }

 private:
  const vision::StereoRig& rig_;
  BlobView first_, second_;
  double enough_;
  std::optional<ObstacleShape> best_;
  double overlap_ = -1.0;
  bool last_best_ = false;
};

/// One picture's blobs of a group of matches merged into the first member's: its label takes
/// the other members' pixels (inside their boxes), its detection their extremes.
void merge_into(LabelImage& blobs, Detection& merged, std::uint16_t id, const Detection& member,
                std::uint16_t member_id) {
  const Box b = box_of(member);
  for (int y = b.y0; y <= b.y1; ++y) {
    std::uint16_t* row = blobs.ids.data() + static_cast<std::size_t>(y) * blobs.width;
    std::replace(row + b.x0, row + b.x1 + 1, member_id, id);
  }
  if (member.left.x() < merged.left.x()) merged.left = member.left;
  if (member.right.x() > merged.right.x()) merged.right = member.right;
  if (member.top.y() < merged.top.y()) merged.top = member.top;
  if (member.bottom.y() > merged.bottom.y()) merged.bottom = member.bottom;
}

/// Offers each horizontal match still without a fit that explains it well (`own`, one per
/// match) the columns fitted to the merged blobs of its group, where the matcher takes two or
/// more matches for one obstacle (same_obstacle_as: a column's lit lid and shaded wall that the
/// depth-edge cut parted): alone, the wall's blob may show no rim and the lid's no side, and
/// together they fix the column.
void offer_group_fits(const vision::StereoRig& rig, const PairMeasurement& h,
                      const ShapeFitParams& p, std::vector<BestExplanation>& own) {
  if (h.matches.empty()) return;
  const std::vector<int> same =
      same_obstacle_as(rig, vision::StereoPair::horizontal, h.matches, h.first, h.second);
  for (std::size_t root = 0; root < same.size(); ++root) {
    if (same[root] != static_cast<int>(root)) continue;
    std::vector<std::size_t> members;
    for (std::size_t i = root; i < same.size(); ++i)
      if (same[i] == static_cast<int>(root)) members.push_back(i);
    const auto all_done = [&] {
      return std::all_of(members.begin(), members.end(),
                         [&](std::size_t i) { return own[i].done(); });
    };
    if (members.size() < 2 || all_done()) continue;
    const MatchedObstacle& r = h.matches[root];
    LabelImage first = h.first_blobs, second = h.second_blobs;
    Detection first_d = h.first[static_cast<std::size_t>(r.first)];
    Detection second_d = h.second[static_cast<std::size_t>(r.second)];
    for (const std::size_t i : members) {
      const MatchedObstacle& m = h.matches[i];
      merge_into(first, first_d, static_cast<std::uint16_t>(r.first + 1),
                 h.first[static_cast<std::size_t>(m.first)],
                 static_cast<std::uint16_t>(m.first + 1));
      merge_into(second, second_d, static_cast<std::uint16_t>(r.second + 1),
                 h.second[static_cast<std::size_t>(m.second)],
                 static_cast<std::uint16_t>(m.second + 1));
    }
    const BlobView a{first, first_d, r.first, vision::Camera::a};
    const BlobView b{second, second_d, r.second, vision::Camera::b};
    each_column_fit(rig, Vec4::Zero(), a, b, p, [&](const ObstacleShape& s) {
      for (const std::size_t i : members)
        if (!own[i].done()) own[i].offer(s);
      return all_done();
    });
  }
}

/// Offers each horizontal match still without a fit that explains it well (`own`, one per
/// match) the columns tangent to its side lines and those of a vertical match's blobs
/// together, at least one line from each pair, and records per vertical match in
/// `for_vertical` those the horizontal match takes as its best so far (ours). C and D stand midway
/// between A and B, so in the top view their side lines are the wall seen from a third place along
/// the baseline: where A and B leave the column one line short (a near column that each picture's
/// border cuts on a different side), C or D supplies it. A vertical match of another obstacle gives
/// lines no column is tangent to, and the silhouette test refuses them.
void offer_joint_fits(const vision::StereoRig& rig, const PairMeasurement& h,
                      const PairMeasurement& v, std::vector<BestExplanation>& own,
                      std::vector<std::vector<ObstacleShape>>& for_vertical) {
  for_vertical.assign(v.matches.size(), {});
  if (v.matches.empty()) return;
  const Vec4 at_origin = Vec4::Zero();
  const auto view = [&](const PairMeasurement& pm, bool first, int index, vision::Camera cam) {
    const auto i = static_cast<std::size_t>(index);
    return column_view(rig, at_origin,
                       BlobView{first ? pm.first_blobs : pm.second_blobs,
                                first ? pm.first[i] : pm.second[i], index, cam});
  };
  std::vector<std::optional<std::array<ColumnView, 2>>> vertical_views(v.matches.size());
  const auto vertical_view = [&](std::size_t j) -> const std::array<ColumnView, 2>& {
    if (!vertical_views[j])
      vertical_views[j] = {view(v, true, v.matches[j].first, vision::Camera::c),
                           view(v, false, v.matches[j].second, vision::Camera::d)};
    return *vertical_views[j];
  };
  // C stands midway between A and B and the cameras are level, so a point's column in C is
  // the mean of its columns in A and B: C's blob of the same obstacle overlaps the columns
  // from A's blob to B's (within the silhouette test's tolerance).
  const auto may_show_same = [&](const MatchedObstacle& hm, const MatchedObstacle& vm) {
    const Detection &a = h.first[static_cast<std::size_t>(hm.first)],
                    &b = h.second[static_cast<std::size_t>(hm.second)],
                    &c = v.first[static_cast<std::size_t>(vm.first)];
    return c.right.x() + kSideTolerancePx >= std::min(a.left.x(), b.left.x()) &&
           c.left.x() - kSideTolerancePx <= std::max(a.right.x(), b.right.x());
  };
  for (std::size_t i = 0; i < h.matches.size(); ++i) {
    if (own[i].done()) continue;
    // Lines of one side only, even from three places, fix the radius only through their
    // second differences in bearing, a fraction of a pixel at the baseline's scale: taken
    // only where the match has no fit of its own (the rims of each_column_fit do better).
    const bool one_side = !own[i].best().has_value();
    const auto from_both_pairs = [one_side](unsigned use) {
      constexpr unsigned kLeft = 0x55u, kRight = 0xAAu, kAB = 0x0Fu, kCD = 0xF0u;
      return (use & kAB) && (use & kCD) && (one_side || ((use & kLeft) && (use & kRight)));
    };
    const MatchedObstacle& m = h.matches[i];
    std::array<ColumnView, 4> views = {view(h, true, m.first, vision::Camera::a),
                                       view(h, false, m.second, vision::Camera::b)};
    for (std::size_t j = 0; j < v.matches.size() && !own[i].done(); ++j) {
      if (!may_show_same(m, v.matches[j])) continue;
      views[2] = vertical_view(j)[0];
      views[3] = vertical_view(j)[1];
      // Two lines may be wrong (the corners where a lid's rim runs into the border in A and
      // in B), and with four pictures enough are left. The first set whose column agrees
      // with all four silhouettes is the pair's: scoring every such set's explanation cost a
      // sixth of the perception step and read no better (docs/perception/README.md).
      side_line_fits(rig, views, true, from_both_pairs, [&](const ObstacleShape& s) {
        own[i].offer(s);
        // A column is fitted to four blobs and must explain both pairs: the vertical match
        // scores only C and D, and a column that A and B show it wrong can explain those two
        // well (a small column just ahead of the rig, fitted to a cut blob's sides).
        if (own[i].last_best()) for_vertical[j].push_back(s);
        return true;
      });
    }
  }
}

// How well a horizontal match's column must explain both of a vertical match's blobs to be its
// candidate although they do not lie within its silhouette (shows_within: within 3 px across,
// sharing a row down), as where the vertical pair's blobs were cut apart otherwise than the
// horizontal pair's. Over 5000 paper poses, 0.5 changed more samples but read some 20-35 deg
// off, and 0.95 few (docs/perception/README.md).
constexpr double kOtherColumnOverlap = 0.8;

/// Whether a match of the pair takes detection `index` of A (`first`), else of B.
bool matched(const PairMeasurement& h, bool first, int index) {
  return std::any_of(h.matches.begin(), h.matches.end(), [&](const MatchedObstacle& m) {
    return (first ? m.first : m.second) == index;
  });
}

// How well a column fitted to a vertical match and a blob of A or B that no horizontal match
// takes must explain that blob. Such a blob is in no match that says it is the same obstacle,
// and at 0.8 (kOtherColumnOverlap) a few such fits over 5000 paper poses were tiny columns
// just ahead of the rig, read 14-46 deg off (docs/perception/README.md, session 29).
constexpr double kLoneOverlap = 0.95;

/// A blob of A or B that no horizontal match takes, and what it shows of a column.
struct LoneBlob {
  BlobView blob;
  ColumnView view;
};

/// The horizontal pair's lone blobs, A's first.
std::vector<LoneBlob> lone_blobs(const vision::StereoRig& rig, const PairMeasurement& h) {
  std::vector<LoneBlob> lone;
  for (const bool first : {true, false}) {
    const std::vector<Detection>& detections = first ? h.first : h.second;
    for (std::size_t i = 0; i < detections.size(); ++i) {
      const int index = static_cast<int>(i);
      if (matched(h, first, index)) continue;
      const BlobView blob{first ? h.first_blobs : h.second_blobs, detections[i], index,
                          first ? vision::Camera::a : vision::Camera::b};
      lone.push_back({blob, column_view(rig, Vec4::Zero(), blob)});
    }
  }
  return lone;
}

/// Offers a vertical match (`e`, its blobs `c` and `d`) the columns tangent to the side lines
/// of its blobs and of one `lone` blob of A or of B (ours). C and D stand at one place and A
/// and B each half the baseline from it, so with A's (or B's) lines the wall is seen from two
/// places. A near column that only one of A and B shows, or whose blobs in A and B the matcher
/// did not pair, leaves the vertical pair, which fixes no column alone, nothing else. Lines of
/// both sides, at least one from each place; the column must agree with all three
/// silhouettes, explain the lone blob at least kLoneOverlap and C and D at least
/// kOtherColumnOverlap.
void offer_lone_view_fits(const vision::StereoRig& rig, const std::vector<LoneBlob>& lone,
                          const BlobView& c, const BlobView& d, BestExplanation& e) {
  const Vec4 at_origin = Vec4::Zero();
  const auto from_both_places = [](unsigned use) {
    constexpr unsigned kLeft = 0x15u, kRight = 0x2Au, kLone = 0x03u, kCD = 0x3Cu;
    return (use & kLone) && (use & kCD) && (use & kLeft) && (use & kRight);
  };
  std::array<ColumnView, 3> views = {ColumnView{}, column_view(rig, at_origin, c),
                                     column_view(rig, at_origin, d)};
  for (std::size_t i = 0; i < lone.size() && !e.done(); ++i) {
    views[0] = lone[i].view;
    side_line_fits(rig, views, true, from_both_places, [&](const ObstacleShape& s) {
      if (silhouette_overlap(rig, at_origin, s, lone[i].blob) >= kLoneOverlap)
        e.offer(s, kOtherColumnOverlap);
      return true;
    });
  }
}

/// Whether both blobs lie within the shape's silhouette (shows_within).
bool shows_both(const vision::StereoRig& rig, const ObstacleShape& shape, const BlobView& first,
                const BlobView& second) {
  const Vec4 at_origin = Vec4::Zero();
  return shows_within(rig, at_origin, shape, first) && shows_within(rig, at_origin, shape, second);
}

}  // namespace

void fit_shapes(const vision::StereoRig& rig, PairMeasurement& horizontal,
                PairMeasurement& vertical, const ShapeFitParams& p) {
  if (Issues issues = validate(p); !issues.empty())
    throw ConfigError("shape fit: " + format_issues(issues));
  require_blobs(rig, horizontal, "horizontal");
  require_blobs(rig, vertical, "vertical");
  const Vec4 at_origin = Vec4::Zero();
  vision::ParallaxWorkspace ws;
  const auto views = [](const PairMeasurement& pm, const MatchedObstacle& m, vision::Camera c1,
                        vision::Camera c2) {
    return std::pair{
        BlobView{pm.first_blobs, pm.first[static_cast<std::size_t>(m.first)], m.first, c1},
        BlobView{pm.second_blobs, pm.second[static_cast<std::size_t>(m.second)], m.second, c2}};
  };
  // A horizontal match's candidates: the sphere, the columns in fit_column's order, then
  // those of its group's merged blobs.
  std::vector<BestExplanation> own;
  own.reserve(horizontal.matches.size());
  for (const MatchedObstacle& m : horizontal.matches) {
    const auto [a, b] = views(horizontal, m, vision::Camera::a, vision::Camera::b);
    BestExplanation& e = own.emplace_back(rig, a, b, p.min_overlap);
    const std::optional<ObstacleShape> sphere = fit_sphere(rig, at_origin, a, b, p);
    if (!(sphere && e.offer(*sphere)))
      each_column_fit(rig, at_origin, a, b, p, [&](const ObstacleShape& s) { return e.offer(s); });
  }
  offer_group_fits(rig, horizontal, p, own);
  std::vector<std::vector<ObstacleShape>> joint;
  offer_joint_fits(rig, horizontal, vertical, own, joint);
  for (std::size_t i = 0; i < own.size(); ++i)
    if (own[i].best())
      take_shape(rig, vision::StereoPair::horizontal, *own[i].best(), ws, horizontal.matches[i]);
  // C and D stand at one horizontal position, so their sides alone fix no column: a vertical
  // match takes its own sphere, a horizontal match's column (one whose silhouette holds its
  // blobs, or that explains them well), or one fitted to both pairs.
  std::optional<std::vector<LoneBlob>> lone;
  for (std::size_t j = 0; j < vertical.matches.size(); ++j) {
    MatchedObstacle& m = vertical.matches[j];
    const auto [c, d] = views(vertical, m, vision::Camera::c, vision::Camera::d);
    BestExplanation e(rig, c, d, p.min_overlap);
    if (const std::optional<ObstacleShape> sphere = fit_sphere(rig, at_origin, c, d, p))
      e.offer(*sphere);
    std::vector<const ObstacleShape*> outside;  // the columns whose silhouette fails the blobs
    for (const MatchedObstacle& h : horizontal.matches) {
      if (e.done() || !h.shape || h.shape->kind != ShapeKind::column) continue;
      if (shows_both(rig, *h.shape, c, d))
        e.offer(*h.shape);
      else
        outside.push_back(&*h.shape);
    }
    for (const ObstacleShape& s : joint[j])
      if (!e.done()) e.offer(s);
    for (const ObstacleShape* s : outside)
      if (!e.done()) e.offer(*s, kOtherColumnOverlap);
    if (!e.done()) {
      if (!lone) lone = lone_blobs(rig, horizontal);  // once, and only where a match needs them
      offer_lone_view_fits(rig, *lone, c, d, e);
    }
    if (e.best()) take_shape(rig, vision::StereoPair::vertical, *e.best(), ws, m);
  }
}

}  // namespace auvplan::perception
