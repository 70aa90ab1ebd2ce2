#pragma once
// Internal: pieces shared by the scene figures, the episode page and the video:
// panel specs for top and side views, the scene's objects in each, value
// ranges and input checks.

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/plot.hpp"
#include "auvplan/viz/views.hpp"

namespace auvplan::viz::detail {

/// Height of the band at the top of a figure that holds its title, px.
inline constexpr int kTitleBand = 44;
/// An episode's path in single-colour views, the vehicle, the SNR threshold line.
inline constexpr Color kPathColor{31, 119, 180};
inline constexpr Color kVehicleColor{255, 165, 0};
inline constexpr Color kThresholdColor{70, 70, 70};

/// Running minimum and maximum of the finite values seen.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();

  void add(double v) noexcept {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  void add(std::span<const double> v) noexcept {
    for (double x : v) add(x);
  }
  bool valid() const noexcept { return lo <= hi; }
  /// The range, or [fallback_lo, fallback_hi] when nothing finite was seen.
  double low(double fallback = 0.0) const noexcept { return valid() ? lo : fallback; }
  double high(double fallback = 1.0) const noexcept { return valid() ? hi : fallback; }
};

/// Throws ConfigError "<what>: <path>: <message>" (one line per issue) when issues is non-empty.
void throw_if(const Issues& issues, const std::string& what);
/// Throws ConfigError unless lo <= v <= hi.
void check_size(const std::string& what, const char* key, int v, int lo, int hi);

/// The colour-scale ends of a heat map: its lo/hi when set, else the finite range.
void heat_range(const HeatMap& heat, double& lo, double& hi);

/// Top view x-y over the scene bounds, equal aspect, axes "x [m]" and "y [m]".
PanelSpec top_view_spec(const SceneView& scene, const PixelRect& cell, const std::string& id,
                        const std::string& title, int colorbars);
/// Side view x-z from below the floor to above the surface (buoys show), equal aspect.
PanelSpec side_view_spec(const SceneView& scene, const PixelRect& cell, const std::string& id,
                         const std::string& title);

/// Labels of one panel that must not overlap: each new label moves up or
/// down by a line until it is clear of the boxes taken so far.
class Labels {
 public:
  /// Marks a box (px) that labels should avoid, e.g. a marker.
  void reserve(const PixelRect& box) { taken_.push_back(box); }
  void reserve_around(const Panel& panel, double x, double y, double half_px);
  /// Draws the text anchored at data (x, y) + (dx, dy) px, moved clear of the others.
  void put(Panel& panel, double x, double y, const std::string& text, const TextStyle& style,
           double dx = 0, double dy = 0);

 private:
  std::vector<PixelRect> taken_;
};

/// Obstacles from above: columns as opaque discs, spheres as translucent
/// circles, names centred. `on_dark` draws outlines and names light for a
/// saturated heat map underneath.
void draw_obstacles_top(Panel& panel, const SceneView& scene, bool on_dark, Labels& labels);
/// Buoys as triangles in categorical(j), labelled.
void draw_buoys_top(Panel& panel, const SceneView& scene, bool on_dark, Labels& labels);
/// Start circle, target star and dashed tolerance circle at (x, y).
void draw_start_target_top(Panel& panel, const SceneView& scene);
/// Reserves the start and target markers' boxes so labels keep off them.
void reserve_start_target_top(const Panel& panel, const SceneView& scene, Labels& labels);
/// Floor, surface, columns as rectangles (names inside at the foot),
/// spheres as circles, buoys on the surface, start and target, in the x-z plane.
void draw_scene_side(Panel& panel, const SceneView& scene);
/// Legend entries for the start and target markers.
std::vector<LegendEntry> start_target_legend();

/// The vehicle as a triangle pointing along heading psi (rad, from +x towards
/// +y) in a top view; `length` in px.
void draw_vehicle_top(Panel& panel, double x, double y, double psi, double length, Color fill);
/// The vehicle in a side view: a triangle pointing along +x or -x by the sign
/// of cos(psi), or a circle when the heading is across the view.
void draw_vehicle_side(Panel& panel, double x, double z, double psi, double length, Color fill);

}  // namespace auvplan::viz::detail
