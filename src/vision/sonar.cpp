#include "auvplan/vision/sonar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/core/validate.hpp"

namespace auvplan::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double sphere_cone_range(const Vec3& centre, double rho, const Vec3& apex, const Vec3& axis,
                         double beta) {
  const Vec3 w = centre - apex;
  const double d = w.norm();
  if (d <= rho) return 0.0;
  // Centre direction inside the cone: the nearest point of the sphere is on the
  // line to the centre, hence inside the cone too.
  const double cos_alpha = std::clamp(w.dot(axis) / d, -1.0, 1.0);
  if (cos_alpha >= std::cos(beta)) return d - rho;
  // Otherwise the nearest point is on the cone ray at angle beta towards the
  // centre (the one closest to it): its first intersection with the sphere.
  const double delta = std::acos(cos_alpha) - beta;
  const double along = d * std::cos(delta), across = d * std::sin(delta);
  if (along <= 0.0 || across > rho) return kInf;
  return along - std::sqrt(rho * rho - across * across);
}

// Column (vertical cylinder with flat caps). Coordinates about the apex:
// a along the cone axis u (horizontal), b along v = z x u (to the left), z up.
// The column's axis is at (ca, cb), radius rho, spanning z in [z0, z1].
double column_cone_range(double ca, double cb, double rho, double z0, double z1, double beta) {
  const double rh = std::hypot(ca, cb);
  if (rh <= rho && z0 <= 0.0 && z1 >= 0.0) return 0.0;
  // 1) The nearest point of the solid (its projection): if it is in the cone it
  // is the answer.
  const double shrink = rh > rho ? 1.0 - rho / rh : 0.0;
  const double qa = ca * shrink, qb = cb * shrink, qz = std::clamp(0.0, z0, z1);
  const double qd = std::sqrt(qa * qa + qb * qb + qz * qz);
  const double cos_beta = std::cos(beta), tan_beta = std::tan(beta);
  if (qa >= cos_beta * qd) return qd;
  // 2) Else the nearest point q* of solid-in-cone is on the cone surface (were
  // it inside, it would be a local, hence the global, nearest point of the
  // convex solid). There |q| = a / cos(beta), so we need the smallest a at which
  // the cone's circle of radius a tan(beta) in the plane {a} meets the column's
  // cross-section, the rectangle |b - cb| <= w(a) = sqrt(rho^2 - (a - ca)^2),
  // z in [z0, z1]. At the first such a the circle touches the rectangle's point
  // nearest to the axis (the rectangle cannot lie inside the circle there, else
  // the projection of step 1 would be in the cone), so a* is the first root of
  //   g(a) = hypot(max(0, |cb| - w(a)), dz) - a tan(beta),  dz = dist(0, [z0, z1]),
  // a convex function (w is concave): golden-section down to a point with
  // g <= 0, then bisection for the root on the decreasing part.
  const double a_lo = std::max(0.0, ca - rho), a_hi = ca + rho;
  if (a_hi <= 0.0) return kInf;
  const double dz = std::max({0.0, z0, -z1}), acb = std::abs(cb);
  const auto g = [&](double a) {
    const double w = std::sqrt(std::max(0.0, rho * rho - (a - ca) * (a - ca)));
    return std::hypot(std::max(0.0, acb - w), dz) - a * tan_beta;
  };
  const double tol = 1e-13 * (1.0 + a_hi);
  double root_hi = a_lo;
  if (g(a_lo) > 0.0) {
    constexpr double kInvPhi = 0.6180339887498949;
    double lo = a_lo, hi = a_hi;
    double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
    double g1 = g(x1), g2 = g(x2);
    bool found = false;
    for (int it = 0; it < 200 && hi - lo > tol; ++it) {
      if (g1 <= 0.0 || g2 <= 0.0) {
        root_hi = g1 <= 0.0 ? x1 : x2;
        found = true;
        break;
      }
      if (g1 < g2) {
        hi = x2;
        x2 = x1;
        g2 = g1;
        x1 = hi - kInvPhi * (hi - lo);
        g1 = g(x1);
      } else {
        lo = x1;
        x1 = x2;
        g1 = g2;
        x2 = lo + kInvPhi * (hi - lo);
        g2 = g(x2);
      }
    }
    if (!found) return kInf;
    // g(a_lo) > 0 >= g(root_hi) and g decreases on [a_lo, root_hi].
    double lo_b = a_lo, hi_b = root_hi;
    for (int it = 0; it < 200 && hi_b - lo_b > tol; ++it) {
      const double mid = 0.5 * (lo_b + hi_b);
      (g(mid) <= 0.0 ? hi_b : lo_b) = mid;
    }
    root_hi = hi_b;
  }
  return root_hi / cos_beta;
}

}  // namespace

Issues validate(const SonarParams& p) {
  Issues issues;
  IssueSink sink(issues);
  if (!(std::isfinite(p.half_angle) && p.half_angle > 0.0 && p.half_angle < 0.5 * kPi))
    sink.add("half_angle", "must be in (0, pi/2) rad, got " + IssueSink::num(p.half_angle));
  sink.positive("max_range", p.max_range);
  sink.finite("mount_x", p.mount_x);
  return issues;
}

double cone_range(const ObstacleShape& shape, const Vec3& apex, double psi,
                  double half_angle) noexcept {
  const double c = std::cos(psi), s = std::sin(psi);
  if (shape.kind == ShapeKind::sphere)
    return sphere_cone_range(shape.center, shape.radius, apex, Vec3(c, s, 0.0), half_angle);
  const double dx = shape.center.x() - apex.x(), dy = shape.center.y() - apex.y();
  const double z0 = shape.center.z() - apex.z();
  return column_cone_range(c * dx + s * dy, -s * dx + c * dy, shape.radius, z0, z0 + shape.height,
                           half_angle);
}

Sonar::Sonar(const SonarParams& params) : params_(params) {
  const Issues issues = validate(params);
  if (!issues.empty()) throw ConfigError("invalid sonar parameters:\n" + format_issues(issues));
}

SonarReading Sonar::measure(const Vec4& eta,
                            std::span<const ObstacleShape> obstacles) const noexcept {
  const double c = std::cos(eta(3)), s = std::sin(eta(3));
  const Vec3 apex(eta(0) + c * params_.mount_x, eta(1) + s * params_.mount_x, eta(2));
  SonarReading reading{params_.max_range, false, -1};
  double best = params_.max_range;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleShape& o = obstacles[i];
    // Skip solids whose bounding sphere is beyond the current best range.
    const bool sphere = o.kind == ShapeKind::sphere;
    const Vec3 centre = sphere ? o.center : Vec3(o.center + Vec3(0.0, 0.0, 0.5 * o.height));
    const double bound = sphere ? o.radius : std::hypot(o.radius, 0.5 * o.height);
    if ((centre - apex).norm() - bound > best) continue;
    const double r = cone_range(o, apex, eta(3), params_.half_angle);
    if (r < best || (!reading.hit && r <= best)) {
      best = r;
      reading = {r, true, static_cast<int>(i)};
    }
  }
  return reading;
}

}  // namespace auvplan::vision
