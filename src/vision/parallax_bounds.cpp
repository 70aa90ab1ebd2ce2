#include "auvplan/vision/parallax_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/core/angles.hpp"

namespace auvplan::vision {
namespace {

// Image extents of a pair in normalized units (see the header): t1 towards the
// second camera in the first camera's image, t2 towards the first in the second's,
// tp the largest extent across the baseline.
struct PairExtents {
  double t1, t2, tp;
};

PairExtents extents(const CameraIntrinsics& k, StereoPair pair) {
  if (pair == StereoPair::horizontal)
    return {(k.width - k.cx) / k.f_px, k.cx / k.f_px, std::max(k.cy, k.height - k.cy) / k.f_px};
  return {(k.height - k.cy) / k.f_px, k.cy / k.f_px, std::max(k.cx, k.width - k.cx) / k.f_px};
}

}  // namespace

std::string to_string(VisibleDistance v) { return v == VisibleDistance::range ? "range" : "depth"; }

bool parse_visible_distance(const std::string& text, VisibleDistance& out) {
  if (text == "range")
    out = VisibleDistance::range;
  else if (text == "depth")
    out = VisibleDistance::depth;
  else
    return false;
  return true;
}

PairBounds paper_bounds(const CameraIntrinsics& k, StereoPair pair, double baseline,
                        double upsilon) noexcept {
  const double f = k.f_px;
  const double o = pair == StereoPair::horizontal ? k.cx : k.cy;  // X_o or Y_o
  return {2.0 * std::atan(f / o),
          0.5 * kPi + std::atan(f / o) + std::atan((o * upsilon - f * baseline) / (f * upsilon))};
}

PairBounds exact_bounds(const CameraIntrinsics& k, StereoPair pair, double baseline, double upsilon,
                        VisibleDistance mode) noexcept {
  const PairExtents e = extents(k, pair);
  const double b = baseline, u = upsilon;
  // Infimum at the apex, where both cameras see the point on their inner image edge.
  const double p_min = std::atan2(1.0, e.t1) + std::atan2(1.0, e.t2);
  // Supremum: the smallest vergence angle over the far boundary of the visible set.
  double gamma_min = kPi;
  for (const double t : {e.t1, e.t2}) {
    if (mode == VisibleDistance::range) {
      // Point of the edge ray (on the pair's plane) at range u from the pair
      // centre: with the along-baseline offset x = t Z - b/2, x^2 + Z^2 = u^2.
      const double disc = b * b * t * t - 4.0 * (1.0 + t * t) * (0.25 * b * b - u * u);
      const double z = (b * t + std::sqrt(disc)) / (2.0 * (1.0 + t * t));
      // |PA x PB| = b * (distance to the baseline line) = b z and PA . PB = u^2 - b^2/4.
      gamma_min = std::min(gamma_min, std::atan2(b * z, u * u - 0.25 * b * b));
    } else {
      // At depth u on the image edge t, with s^2 = 1 + (offset across the baseline)^2:
      // |PA x PB| = b u s and PA . PB = u^2 (s^2 + t^2) - b u t (divided by u below).
      // As a function of s^2 this has no interior minimum, so the pair's plane
      // (s = 1) or an image corner (s^2 = 1 + tp^2) is the extreme.
      for (const double s2 : {1.0, 1.0 + e.tp * e.tp})
        gamma_min = std::min(gamma_min, std::atan2(b * std::sqrt(s2), u * (s2 + t * t) - b * t));
    }
  }
  return {p_min, kPi - gamma_min};
}

double common_fov_near_limit(const CameraIntrinsics& k, StereoPair pair, double baseline,
                             VisibleDistance mode) noexcept {
  const PairExtents e = extents(k, pair);
  // The inner edge rays of the two images meet at depth b / (t1 + t2), offset
  // t1 z - b/2 from the pair centre along the baseline.
  const double z = baseline / (e.t1 + e.t2);
  if (mode == VisibleDistance::depth) return z;
  return std::hypot(z, e.t1 * z - 0.5 * baseline);
}

}  // namespace auvplan::vision
