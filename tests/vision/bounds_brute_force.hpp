#pragma once
// Brute-force extremes of P = theta_1 + theta_2 over the points a stereo pair
// sees (Corollary 2), for parallax_bounds tests.
//
// The closed common field of view is sampled densely: a grid over one camera's
// image (its edges, principal row and column included) and along each pixel's
// ray the visible segment, from where the ray enters the other camera's image
// (s = f B / g, g the pixel's distance to the image edge on the far side of the
// baseline) to the Upsilon limit, log-spaced with both ends. Each sample goes
// through point_parallax(), which applies the visibility rules on its own; both
// cameras of the pair take a turn as the gridded one.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/vision/parallax.hpp"

namespace auvplan::test {

struct PairExtremes {
  double p_min = std::numeric_limits<double>::infinity();
  double p_max = -std::numeric_limits<double>::infinity();
  long visible = 0;
};

// n >= 2 values from lo to hi, plus `extra`.
inline std::vector<double> grid_with(double lo, double hi, int n, double extra) {
  std::vector<double> g;
  for (int i = 0; i < n; ++i) g.push_back(lo + (hi - lo) * i / (n - 1));
  g.push_back(extra);
  return g;
}

/// `plane_only`: only the pair's own plane (row cy for the horizontal pair,
/// column cx for the vertical pair).
inline PairExtremes brute_force_extremes(const vision::StereoRig& rig, vision::StereoPair pair,
                                         int nu, int nv, int ns, bool plane_only = false) {
  using vision::Camera;
  const vision::CameraIntrinsics& k = rig.intrinsics();
  const vision::StereoRigParams& p = rig.params();
  const bool horizontal = pair == vision::StereoPair::horizontal;
  const double b = horizontal ? p.baseline_h : p.baseline_v, ups = p.max_visible_distance;
  const Vec4 eta = Vec4::Zero();
  // Pixel grid with the image borders (0 <= u < width) approached to 1e-9 px,
  // well above the rounding of a projected pixel.
  constexpr double kEdge = 1e-9;
  std::vector<double> us = plane_only && !horizontal
                               ? std::vector<double>{k.cx}
                               : grid_with(kEdge, k.width - kEdge, std::max(nu, 2), k.cx);
  std::vector<double> vs = plane_only && horizontal
                               ? std::vector<double>{k.cy}
                               : grid_with(kEdge, k.height - kEdge, std::max(nv, 2), k.cy);
  PairExtremes ex;
  for (const Camera cam : horizontal ? std::vector<Camera>{Camera::a, Camera::b}
                                     : std::vector<Camera>{Camera::c, Camera::d}) {
    // Camera centre in the rig frame, and whether it is the first of its pair.
    const Vec3 c = rig.camera_position_body(cam) - Vec3(p.mount_x, 0, 0);
    const bool first = cam == Camera::a || cam == Camera::c;
    for (const double u : us) {
      for (const double v : vs) {
        const double xc = (u - k.cx) / k.f_px, yc = (v - k.cy) / k.f_px;
        const Vec3 e(1.0, -xc, -yc);  // rig-frame ray direction, unit depth
        const double g = horizontal ? (first ? u : k.width - u) : (first ? v : k.height - v);
        if (g <= 0.0) continue;
        const double s_in = k.f_px * b / g;
        double s_far = ups;
        if (p.visible_distance == vision::VisibleDistance::range) {
          const double ce = c.dot(e), ee = e.squaredNorm();
          s_far = (-ce + std::sqrt(ce * ce - ee * (c.squaredNorm() - ups * ups))) / ee;
        }
        const double lo = s_in * (1.0 + 1e-12), hi = s_far * (1.0 - 1e-12);
        if (!(lo < hi)) continue;
        for (int i = 0; i < ns; ++i) {
          const double s = lo * std::pow(hi / lo, static_cast<double>(i) / (ns - 1));
          const Vec3 world = c + s * e + Vec3(p.mount_x, 0, 0);
          const vision::PointParallax pp = vision::point_parallax(rig, eta, world);
          if (!(horizontal ? pp.visible_h : pp.visible_v)) continue;
          const double pv = horizontal ? pp.p_h : pp.p_v;
          ++ex.visible;
          ex.p_min = std::min(ex.p_min, pv);
          ex.p_max = std::max(ex.p_max, pv);
        }
      }
    }
  }
  return ex;
}

}  // namespace auvplan::test
