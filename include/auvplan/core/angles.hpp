#pragma once
// Angle helpers. All angles are radians.

#include <cmath>
#include <numbers>

namespace auvplan {

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to the half-open interval (-pi, pi].
inline double wrap_angle(double a) noexcept {
  double w = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

inline constexpr double deg_to_rad(double deg) noexcept { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) noexcept { return rad * 180.0 / kPi; }

}  // namespace auvplan
