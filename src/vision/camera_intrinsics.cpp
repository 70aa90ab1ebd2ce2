#include "auvplan/vision/camera_intrinsics.hpp"

#include <cmath>
#include <limits>

#include "auvplan/core/validate.hpp"

namespace auvplan::vision {

Issues validate(const CameraIntrinsics& k) {
  Issues issues;
  IssueSink sink(issues);
  sink.positive("f_px", k.f_px);
  if (k.width <= 0) sink.add("width", "must be > 0, got " + std::to_string(k.width));
  if (k.height <= 0) sink.add("height", "must be > 0, got " + std::to_string(k.height));
  // The principal point must be strictly inside the image: every formula of
  // Corollary 2 divides by its distance to an image edge.
  if (!(std::isfinite(k.cx) && k.cx > 0.0 && k.cx < k.width))
    sink.add("cx", "must be inside the image, in (0, " + std::to_string(k.width) + "), got " +
                       IssueSink::num(k.cx));
  if (!(std::isfinite(k.cy) && k.cy > 0.0 && k.cy < k.height))
    sink.add("cy", "must be inside the image, in (0, " + std::to_string(k.height) + "), got " +
                       IssueSink::num(k.cy));
  sink.finite("k1", k.k1);
  sink.finite("k2", k.k2);
  sink.finite("p1", k.p1);
  sink.finite("p2", k.p2);
  return issues;
}

Vec2 distort_normalized(const CameraIntrinsics& k, const Vec2& xn) noexcept {
  const double x = xn.x(), y = xn.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k.k1 + r2 * k.k2);
  return {x * radial + 2.0 * k.p1 * x * y + k.p2 * (r2 + 2.0 * x * x),
          y * radial + k.p1 * (r2 + 2.0 * y * y) + 2.0 * k.p2 * x * y};
}

Vec2 normalized_to_pixel(const CameraIntrinsics& k, const Vec2& xn) noexcept {
  const Vec2 d = k.has_distortion() ? distort_normalized(k, xn) : xn;
  return {k.f_px * d.x() + k.cx, k.f_px * d.y() + k.cy};
}

Vec2 pixel_to_normalized(const CameraIntrinsics& k, const Vec2& px) noexcept {
  const Vec2 target((px.x() - k.cx) / k.f_px, (px.y() - k.cy) / k.f_px);
  if (!k.has_distortion()) return target;
  // Newton on D(x) = target, starting from the distorted point itself. The
  // Jacobian of D, with rad = 1 + k1 r^2 + k2 r^4 and g = d rad / d(r^2):
  //   dDx/dx = rad + 2 g x^2 + 2 p1 y + 6 p2 x,  dDx/dy = 2 g x y + 2 p1 x + 2 p2 y,
  //   dDy/dx = 2 g x y + 2 p1 x + 2 p2 y,        dDy/dy = rad + 2 g y^2 + 6 p1 y + 2 p2 x.
  Vec2 x = target;
  for (int it = 0; it < 50; ++it) {
    const double u = x.x(), v = x.y(), r2 = u * u + v * v;
    const double rad = 1.0 + r2 * (k.k1 + r2 * k.k2);
    const double g = k.k1 + 2.0 * k.k2 * r2;
    const double j11 = rad + 2.0 * g * u * u + 2.0 * k.p1 * v + 6.0 * k.p2 * u;
    const double j12 = 2.0 * g * u * v + 2.0 * k.p1 * u + 2.0 * k.p2 * v;
    const double j22 = rad + 2.0 * g * v * v + 6.0 * k.p1 * v + 2.0 * k.p2 * u;
    const Vec2 residual = distort_normalized(k, x) - target;
    const double det = j11 * j22 - j12 * j12;
    const Vec2 step((j22 * residual.x() - j12 * residual.y()) / det,
                    (j11 * residual.y() - j12 * residual.x()) / det);
    x -= step;
    if (step.squaredNorm() <= 1e-32 * (1.0 + x.squaredNorm())) break;
  }
  return x;
}

double monotone_radius_sq(const CameraIntrinsics& k) noexcept {
  // d/dr [r (1 + k1 r^2 + k2 r^4)] = 1 + 3 k1 s + 5 k2 s^2 with s = r^2: the
  // smallest positive root s, if any.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double a = 5.0 * k.k2, b = 3.0 * k.k1;
  if (a == 0.0) return b < 0.0 ? -1.0 / b : kInf;
  const double disc = b * b - 4.0 * a;
  if (disc < 0.0) return kInf;  // no real root: 1 + b s + a s^2 > 0 for all s (a > 0)
  const double sq = std::sqrt(disc);
  // Roots (-b -/+ sq) / (2a) in the cancellation-free form.
  const double q = -0.5 * (b + std::copysign(sq, b));
  const double r1 = q / a, r2 = 1.0 / q;  // r1 * r2 = 1/a
  double best = kInf;
  for (const double r : {r1, r2})
    if (r > 0.0 && r < best) best = r;
  return best;
}

}  // namespace auvplan::vision
