#pragma once
// Synthetic inputs for the viz tests: the paper's Section IV scene, a made-up
// SNR field and an episode that winds from the start to the target. None of it
// comes from the other modules; the numbers only need to look plausible. Plus the
// pixel probes the image tests share.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/viz/image.hpp"
#include "auvplan/viz/views.hpp"

// This namespace shadows auvplan::test inside auvplan::viz; the using-directive keeps the
// shared support (test::tol, test::AllocationCounter, ...) reachable as test:: from there,
// also when the module's test files are compiled as one unity translation unit.
namespace auvplan::test {}
namespace auvplan::viz::test {
using namespace auvplan::test;

/// Scene of Section IV: buoys B1..B3, spheres S1, S2 and columns C1..C5 ([x, y,
/// rho, h], standing on the floor at z = -4).
inline SceneView paper_scene() {
  SceneView s;
  s.buoys = {{5, 2, 0, "B1"}, {4, 7.5, 0, "B2"}, {10, 9.5, 0, "B3"}};
  s.spheres = {{3, 7, -1.3, 1.0, "S1"}, {8, 3, -0.3, 1.2, "S2"}};
  s.columns = {{1, 3, -4, 1.0, 2.0, "C1"},
               {3, 0.5, -4, 0.7, 2.7, "C2"},
               {5, 5, -4, 1.0, 1.7, "C3"},
               {8, 3, -4, 1.2, 1.5, "C4"},
               {8.5, 6, -4, 1.0, 2.5, "C5"}};
  s.start = Vec3(0, 0, -3);
  s.target = Vec3(10, 9.5, -1);
  s.target_tolerance = 0.5;
  s.bounds_min = Vec3(-1, -1, -4);
  s.bounds_max = Vec3(11, 11, 0);
  s.floor_z = -4;
  s.surface_z = 0;
  return s;
}

/// A made-up SNR (dB) to buoy b from point p: spherical spreading plus a linear
/// absorption term, the shape of eq. (2) without the noise terms.
inline double synthetic_snr(const BuoyView& b, double x, double y, double z) {
  const double d = std::max(
      0.3, std::sqrt((x - b.x) * (x - b.x) + (y - b.y) * (y - b.y) + (z - b.z) * (z - b.z)));
  return 52.0 - 20.0 * std::log10(d) - 0.9 * d;
}

/// SNR_max over the buoys on an nx x ny node grid over the scene bounds at depth z.
inline HeatMap synthetic_heat(const SceneView& s, int nx = 61, int ny = 61, double z = -1.5) {
  HeatMap h;
  h.x0 = s.bounds_min.x();
  h.x1 = s.bounds_max.x();
  h.y0 = s.bounds_min.y();
  h.y1 = s.bounds_max.y();
  h.values.resize(ny, nx);
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < nx; ++j) {
      const double x = h.x0 + j * (h.x1 - h.x0) / (nx - 1), y = h.y0 + i * (h.y1 - h.y0) / (ny - 1);
      double best = -1e9;
      for (const BuoyView& b : s.buoys) best = std::max(best, synthetic_snr(b, x, y, z));
      h.values(i, j) = best;
    }
  h.label = "predicted SNR_max [dB]";
  return h;
}

/// Distance from p to the surface of every obstacle (spheres first), +inf when
/// farther than `range` (out of sensing range).
inline std::vector<double> clearances(const SceneView& s, double x, double y, double z,
                                      double range) {
  std::vector<double> out;
  const auto gate = [&](double d) {
    return d > range ? std::numeric_limits<double>::infinity() : d;
  };
  for (const SphereView& o : s.spheres)
    out.push_back(gate(
        std::sqrt((x - o.x) * (x - o.x) + (y - o.y) * (y - o.y) + (z - o.z) * (z - o.z)) - o.r));
  for (const ColumnView& c : s.columns) {
    const double radial = std::hypot(x - c.x, y - c.y) - c.r;
    const double axial = std::max(c.base_z - z, z - (c.base_z + c.h));
    out.push_back(gate(std::hypot(std::max(radial, 0.0), std::max(axial, 0.0))));
  }
  return out;
}

/// An episode of n steps (dt = 0.1 s) along a smooth path through waypoints
/// that clear the obstacles of paper_scene(), with SNR, clearance and tau logs.
inline EpisodeView synthetic_episode(const SceneView& s, int n = 300, double range = 3.0) {
  const double wp[7][3] = {{0, 0, -3},       {2.2, 1.8, -2.7}, {4.0, 3.4, -2.0}, {6.3, 4.3, -1.6},
                           {6.8, 6.4, -1.3}, {8.2, 8.3, -1.1}, {10, 9.5, -1}};
  EpisodeView e;
  e.name = "synthetic";
  e.snr_threshold_db = 25.0;
  e.snr_db.resize(n, static_cast<Eigen::Index>(s.buoys.size()));
  const int no = static_cast<int>(s.spheres.size() + s.columns.size());
  e.clearance.resize(n, no);
  e.tau.resize(n, 4);
  for (int k = 0; k < n; ++k) {
    // Catmull-Rom through the waypoints, parameter u in [0, 6].
    const double u = 6.0 * k / (n - 1);
    const int seg = std::min(5, static_cast<int>(u));
    const double t = u - seg;
    double p[3];
    for (int a = 0; a < 3; ++a) {
      const double p0 = wp[std::max(seg - 1, 0)][a], p1 = wp[seg][a], p2 = wp[seg + 1][a],
                   p3 = wp[std::min(seg + 2, 6)][a];
      p[a] = 0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t +
                    (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
    }
    e.t.push_back(0.1 * k);
    e.x.push_back(p[0]);
    e.y.push_back(p[1]);
    e.z.push_back(p[2]);
    for (std::size_t j = 0; j < s.buoys.size(); ++j)
      e.snr_db(k, static_cast<Eigen::Index>(j)) = synthetic_snr(s.buoys[j], p[0], p[1], p[2]);
    const std::vector<double> c = clearances(s, p[0], p[1], p[2], range);
    for (int o = 0; o < no; ++o) e.clearance(k, o) = c[static_cast<std::size_t>(o)];
    const double tk = 0.1 * k;
    e.tau(k, 0) = 8.0 * std::exp(-tk / 8.0) + 2.0;
    e.tau(k, 1) = 1.5 * std::sin(0.4 * tk);
    e.tau(k, 2) = 3.0 * std::exp(-tk / 5.0) - 0.5;
    e.tau(k, 3) = 0.8 * std::cos(0.3 * tk) * std::exp(-tk / 20.0);
  }
  // Heading along the path.
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    e.psi.push_back(
        std::atan2(e.y[static_cast<std::size_t>(b)] - e.y[static_cast<std::size_t>(a)],
                   e.x[static_cast<std::size_t>(b)] - e.x[static_cast<std::size_t>(a)]));
  }
  return e;
}

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// A colour blended over white is one 8-bit rounding off the exact mix.
inline constexpr int kBlendRounding = 1;

inline int channel_distance(Color a, Color b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

/// The pixel nearest to image point p.
inline Color pixel(const Image& img, const Eigen::Vector2d& p) {
  return img.at(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

}  // namespace auvplan::viz::test
