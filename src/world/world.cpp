#include "auvplan/world/world.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>
#include <variant>

#include "auvplan/core/validate.hpp"
#include "world/key_path.hpp"

namespace auvplan::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// FCL's GJK stops when an iteration improves the distance by less than this (m).
// With FCL's own GJK (GST_INDEP) the error stays within a few times this value;
// FCL's libccd GJK at the same setting has a tail up to ~6e-6 m on a column's
// curved side, and its fcl::distance() path news two objects per call.
constexpr double kGjkTolerance = 1e-10;

// One obstacle in FCL form: the shape, centred as FCL wants it.
struct Entry {
  std::variant<fcl::Sphered, fcl::Cylinderd> shape;
  fcl::Transform3d tf;  // sphere centre, or the column's axis midpoint (FCL cylinders are centred)
  Vec3 bound_center;    // broad-phase bounding sphere
  double cull_distance_sq = 0.0;  // m^2, (sensing_range + bound radius + hull half-diagonal)^2
};

// Penetration depth of a disc (N = 2) or ball (N = 3) of radius rho, centre q,
// into the centred box of half-extents h: rho minus the centre's distance to
// the box when the centre is outside, rho plus its distance to the nearest face
// when inside. Negative when they are apart.
template <int N>
double round_into_box_depth(const Eigen::Matrix<double, N, 1>& q,
                            const Eigen::Matrix<double, N, 1>& h, double rho) noexcept {
  const Eigen::Matrix<double, N, 1> clamped = q.cwiseMax(-h).cwiseMin(h);
  const double outside = (q - clamped).norm();
  if (outside > 0.0) return rho - outside;
  return rho + (h - q.cwiseAbs()).minCoeff();
}

fcl::Transform3d hull_transform(const Vec3& position, double yaw) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = position;
  return tf;
}

}  // namespace

struct World::Impl {
  std::vector<Obstacle> obstacles;
  HullParams hull;
  double sensing_range = 0.0;
  double half_diag = 0.0;
  fcl::Boxd box{1.0, 1.0, 1.0};
  std::vector<Entry> entries;
  fcl::DistanceRequestd request{false, false, 0.0, 0.0, kGjkTolerance, fcl::GST_INDEP};

  // Separation distance for a pair FCL sees as apart; -1 when the box and the
  // obstacle intersect or touch. Sphere-box is FCL's closed form, column-box
  // its GJK; neither allocates.
  double separation(const Entry& e, const fcl::Transform3d& tf_box) const noexcept {
    fcl::DistanceResultd result;
    if (const auto* sphere = std::get_if<fcl::Sphered>(&e.shape))
      return fcl::distance(&box, tf_box, sphere, e.tf, request, result);
    return fcl::distance(&box, tf_box, &std::get<fcl::Cylinderd>(e.shape), e.tf, request, result);
  }

  // Penetration depth (>= 0) of a pair FCL reports in contact, in closed form.
  // FCL 0.7's signed distance (libccd EPA) is not used: on some poses it trips
  // an assertion that aborts the process (Debian's libfcl keeps asserts) or
  // loops forever (fcl issues #322, #578), and it allocates.
  double penetration(const Obstacle& o, const Vec3& p, double yaw) const noexcept;
};

double World::Impl::penetration(const Obstacle& o, const Vec3& p, double yaw) const noexcept {
  const ObstacleShape& s = o.shape;
  const Vec3 h = 0.5 * hull.size;
  const double c = std::cos(yaw), sn = std::sin(yaw);
  // Obstacle centre in the box frame (rotation by -yaw about z).
  const Vec3 d = s.center - p;
  const Vec3 q(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y(), d.z());
  if (s.kind == ShapeKind::sphere) return std::max(0.0, round_into_box_depth<3>(q, h, s.radius));
  // The hull stays level and the column is vertical, so their Minkowski
  // difference is a prism: (rectangle - disc) x (z interval). The origin's
  // depth in a product set is the smaller of its depths in the two factors.
  const double depth_xy = round_into_box_depth<2>(q.head<2>(), h.head<2>(), s.radius);
  const double depth_z =
      std::min(p.z() + h.z() - s.center.z(), s.center.z() + s.height - (p.z() - h.z()));
  return std::max(0.0, std::min(depth_xy, depth_z));
}

World::World(std::vector<Obstacle> obstacles, const HullParams& hull, double sensing_range)
    : impl_(std::make_unique<Impl>()) {
  // Validate everything first so one exception lists every problem.
  Issues issues;
  IssueSink sink(issues);
  IssueSink obstacle_sink = sink.sub("obstacles");
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    obstacle_sink.include(detail::bracket(i), validate(obstacles[i]));
  sink.include("hull", validate(hull));
  sink.positive("sensing_range", sensing_range);
  if (!issues.empty()) throw ConfigError("World: " + format_issues(issues));

  Impl& m = *impl_;
  m.obstacles = std::move(obstacles);
  m.hull = hull;
  m.sensing_range = sensing_range;
  m.half_diag = half_diagonal(hull);
  m.box = fcl::Boxd(hull.size.x(), hull.size.y(), hull.size.z());

  // FCL geometry and broad-phase spheres, once.
  m.entries.reserve(m.obstacles.size());
  for (const Obstacle& o : m.obstacles) {
    const ObstacleShape& s = o.shape;
    Entry e{fcl::Sphered(s.radius), fcl::Transform3d::Identity(), s.center, 0.0};
    double bound_radius = s.radius;
    if (s.kind == ShapeKind::column) {
      e.shape = fcl::Cylinderd(s.radius, s.height);
      e.bound_center = s.center + Vec3(0.0, 0.0, 0.5 * s.height);
      bound_radius = std::hypot(s.radius, 0.5 * s.height);
    }
    e.tf.translation() = e.bound_center;
    const double cull = sensing_range + bound_radius + m.half_diag;
    e.cull_distance_sq = cull * cull;
    m.entries.push_back(std::move(e));
  }
}

World::~World() = default;
World::World(const World& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
World& World::operator=(const World& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

std::size_t World::size() const noexcept { return impl_->obstacles.size(); }
const std::vector<Obstacle>& World::obstacles() const noexcept { return impl_->obstacles; }
const HullParams& World::hull() const noexcept { return impl_->hull; }
double World::sensing_range() const noexcept { return impl_->sensing_range; }
double World::hull_half_diagonal() const noexcept { return impl_->half_diag; }

ClearanceResult World::make_result() const {
  ClearanceResult r;
  r.clearance.assign(size(), kInf);
  r.min_clearance = kInf;
  return r;
}

namespace {
// Shared tail of both queries: NaN everywhere for a non-finite pose.
void fill_nan(ClearanceResult& out) noexcept {
  for (double& c : out.clearance) c = kNaN;
  out.min_clearance = kNaN;
  out.nearest = -1;
  out.collision = false;
  out.narrow_phase_calls = 0;
}
}  // namespace

void World::query(const Vec3& position, double yaw, ClearanceResult& out) const noexcept {
  const Impl& m = *impl_;
  AUVPLAN_CHECK(out.clearance.size() == m.entries.size(),
                "ClearanceResult sized for " << out.clearance.size() << " obstacles, world has "
                                             << m.entries.size() << "; use World::make_result()");
  // GJK on NaN input would spin to its iteration limit; report NaN instead.
  if (!position.allFinite() || !std::isfinite(yaw)) {
    fill_nan(out);
    return;
  }
  const fcl::Transform3d tf_box = hull_transform(position, yaw);

  out.min_clearance = kInf;
  out.nearest = -1;
  out.collision = false;
  out.narrow_phase_calls = 0;
  for (std::size_t i = 0; i < m.entries.size(); ++i) {
    const Entry& e = m.entries[i];
    // Broad phase: a bounding sphere this far away cannot be within range.
    if ((position - e.bound_center).squaredNorm() > e.cull_distance_sq) {
      out.clearance[i] = kInf;
      continue;
    }
    // Narrow phase: distance when apart, signed depth when in contact.
    ++out.narrow_phase_calls;
    double d = m.separation(e, tf_box);
    if (!(d > 0.0)) {
      d = -m.penetration(m.obstacles[i], position, yaw);
      out.collision = true;
    } else if (d > m.sensing_range) {
      d = kInf;
    }
    out.clearance[i] = d;
    if (d < out.min_clearance) {
      out.min_clearance = d;
      out.nearest = static_cast<int>(i);
    }
  }
}

void World::query_point(const Vec3& position, ClearanceResult& out) const noexcept {
  const Impl& m = *impl_;
  AUVPLAN_CHECK(out.clearance.size() == m.entries.size(),
                "ClearanceResult sized for " << out.clearance.size() << " obstacles, world has "
                                             << m.entries.size() << "; use World::make_result()");
  if (!position.allFinite()) {
    fill_nan(out);
    return;
  }
  out.min_clearance = kInf;
  out.nearest = -1;
  out.collision = false;
  out.narrow_phase_calls = 0;
  for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
    double d = m.obstacles[i].shape.distance_to(position);
    if (d <= 0.0) out.collision = true;
    if (d > m.sensing_range) d = kInf;
    out.clearance[i] = d;
    if (d < out.min_clearance) {
      out.min_clearance = d;
      out.nearest = static_cast<int>(i);
    }
  }
}

std::size_t World::in_range(const Vec3& position, std::span<std::size_t> out) const noexcept {
  const Impl& m = *impl_;
  AUVPLAN_CHECK(out.size() >= m.obstacles.size(), "in_range buffer holds "
                                                      << out.size() << " indices, world has "
                                                      << m.obstacles.size() << " obstacles");
  std::size_t n = 0;
  for (std::size_t i = 0; i < m.obstacles.size(); ++i)
    if (m.obstacles[i].shape.distance_to(position) <= m.sensing_range) out[n++] = i;
  return n;
}

}  // namespace auvplan::world
