#include "viz/scene_draw.hpp"

#include <cmath>
#include <opencv2/core.hpp>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/error.hpp"
#include "viz/plot_impl.hpp"

namespace auvplan::viz::detail {

namespace {

constexpr Color kLabelDark{25, 25, 25};
constexpr Color kLabelLight{250, 250, 250};
constexpr Color kEdgeLight{235, 235, 235};

int label_width(const std::string& s, double scale) { return text_size(s, scale, 1).width; }

bool overlaps(const PixelRect& a, const PixelRect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

// A name centred on an obstacle when it fits inside, else just above it.
void obstacle_name(Panel& panel, Labels& labels, double x, double y, double r_px,
                   const std::string& name, Color inside, Color outside) {
  if (name.empty()) return;
  const double scale = 0.42;
  const PanelLayout& L = panel.layout();
  if (label_width(name, scale) < 1.7 * r_px)
    labels.put(panel, x, y, name, TextStyle{inside, scale, 1, HAlign::center, VAlign::middle});
  else
    labels.put(panel, x, y + r_px / L.px_per_unit_y(), name,
               TextStyle{outside, scale, 1, HAlign::center, VAlign::bottom}, 0, -3);
}

}  // namespace

void Labels::reserve_around(const Panel& panel, double x, double y, double half_px) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  const Eigen::Vector2d p = panel.layout().to_pixel(x, y);
  const int h = static_cast<int>(std::ceil(half_px));
  reserve(PixelRect{static_cast<int>(std::lround(p.x())) - h,
                    static_cast<int>(std::lround(p.y())) - h, 2 * h + 1, 2 * h + 1});
}

void Labels::put(Panel& panel, double x, double y, const std::string& text, const TextStyle& style,
                 double dx, double dy) {
  if (text.empty() || !std::isfinite(x) || !std::isfinite(y)) return;
  int base = 0;
  const cv::Size sz = text_size(text, style.scale, style.thickness, &base);
  const Eigen::Vector2d p = panel.layout().to_pixel(x, y) + Eigen::Vector2d(dx, dy);
  // The box put_text would fill, from the anchor and the alignment.
  double left = p.x(), baseline = p.y();
  if (style.h == HAlign::center)
    left -= 0.5 * sz.width;
  else if (style.h == HAlign::right)
    left -= sz.width;
  if (style.v == VAlign::top)
    baseline += sz.height;
  else if (style.v == VAlign::middle)
    baseline += 0.5 * sz.height;
  const int line = sz.height + base + 2;
  PixelRect box{static_cast<int>(std::lround(left)) - 1,
                static_cast<int>(std::lround(baseline)) - sz.height - 1, sz.width + 2,
                sz.height + base + 2};
  // First free slot of: in place, one line down, one up, two down, two up.
  double shift = 0.0;
  for (int k : {0, 1, -1, 2, -2}) {
    PixelRect trial = box;
    trial.y += k * line;
    bool clear = true;
    for (const PixelRect& t : taken_) clear = clear && !overlaps(trial, t);
    if (clear) {
      shift = k * line;
      break;
    }
  }
  box.y += static_cast<int>(shift);
  taken_.push_back(box);
  panel.text(x, y, text, style, dx, dy + shift);
}

void throw_if(const Issues& issues, const std::string& what) {
  if (issues.empty()) return;
  std::string msg = what + ": invalid input:";
  for (const Issue& i : issues) msg += "\n  " + i.path + ": " + i.message;
  throw ConfigError(msg);
}

void check_size(const std::string& what, const char* key, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw ConfigError(what + ": " + key + " must be in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "] px, got " + std::to_string(v));
}

void heat_range(const HeatMap& heat, double& lo, double& hi) {
  if (std::isfinite(heat.lo) && std::isfinite(heat.hi)) {
    lo = heat.lo;
    hi = heat.hi;
    return;
  }
  Range r;
  r.add(std::span<const double>(heat.values.data(), static_cast<std::size_t>(heat.values.size())));
  lo = r.low(0.0);
  hi = r.high(1.0);
}

PanelSpec top_view_spec(const SceneView& scene, const PixelRect& cell, const std::string& id,
                        const std::string& title, int colorbars) {
  PanelSpec s;
  s.id = id;
  s.title = title;
  s.cell = cell;
  s.x = AxisSpec{"x [m]", scene.bounds_min.x(), scene.bounds_max.x(), false, 6, true};
  s.y = AxisSpec{"y [m]", scene.bounds_min.y(), scene.bounds_max.y(), false, 6, true};
  s.equal_aspect = true;
  s.reserve_right = colorbars * Panel::kColorbarSlot;
  return s;
}

PanelSpec side_view_spec(const SceneView& scene, const PixelRect& cell, const std::string& id,
                         const std::string& title) {
  PanelSpec s;
  s.id = id;
  s.title = title;
  s.cell = cell;
  const double depth = scene.surface_z - scene.floor_z;
  const double zlo = std::min(scene.floor_z, scene.bounds_min.z()) - 0.06 * depth;
  const double zhi = std::max(scene.surface_z, scene.bounds_max.z()) + 0.12 * depth;
  s.x = AxisSpec{"x [m]", scene.bounds_min.x(), scene.bounds_max.x(), false, 6, true};
  s.y = AxisSpec{"z [m]", zlo, zhi, false, 4, true};
  s.equal_aspect = true;
  return s;
}

void draw_obstacles_top(Panel& panel, const SceneView& scene, bool on_dark, Labels& labels) {
  const PanelLayout& L = panel.layout();
  const std::vector<std::string> names = obstacle_labels(scene);
  // Columns first: spheres are often above them and stay see-through.
  for (std::size_t i = 0; i < scene.columns.size(); ++i) {
    const ColumnView& c = scene.columns[i];
    if (on_dark)
      panel.circle(c.x, c.y, c.r, FillStyle{kColumnFill, 0.55}, LineStyle{kEdgeLight, 1});
    else
      panel.circle(c.x, c.y, c.r, FillStyle{kColumnFill, 1.0}, LineStyle{kColumnEdge, 1});
    obstacle_name(panel, labels, c.x, c.y, c.r * L.px_per_unit_x(), names[scene.spheres.size() + i],
                  kLabelLight, on_dark ? kLabelLight : kLabelDark);
  }
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const SphereView& s = scene.spheres[i];
    if (on_dark)
      panel.circle(s.x, s.y, s.r, FillStyle{kSphereFill, 0.0},
                   LineStyle{kEdgeLight, 2, LineDash::solid});
    else
      panel.circle(s.x, s.y, s.r, FillStyle{kSphereFill, kSphereAlpha}, LineStyle{kSphereEdge, 2});
    obstacle_name(panel, labels, s.x, s.y, s.r * L.px_per_unit_x(), names[i],
                  on_dark ? kLabelLight : kLabelDark, on_dark ? kLabelLight : kLabelDark);
  }
}

void draw_buoys_top(Panel& panel, const SceneView& scene, bool on_dark, Labels& labels) {
  const std::vector<std::string> names = buoy_labels(scene);
  for (const BuoyView& b : scene.buoys) labels.reserve_around(panel, b.x, b.y, 9);
  for (std::size_t j = 0; j < scene.buoys.size(); ++j) {
    const BuoyView& b = scene.buoys[j];
    panel.marker(b.x, b.y, Marker::triangle, 15, categorical(static_cast<int>(j)),
                 on_dark ? kWhite : kBlack);
    labels.put(panel, b.x, b.y, names[j],
               TextStyle{on_dark ? kLabelLight : kLabelDark, 0.42, 1, HAlign::left, VAlign::bottom},
               11, -5);
  }
}

void reserve_start_target_top(const Panel& panel, const SceneView& scene, Labels& labels) {
  labels.reserve_around(panel, scene.start.x(), scene.start.y(), 7);
  labels.reserve_around(panel, scene.target.x(), scene.target.y(), 11);
}

void draw_start_target_top(Panel& panel, const SceneView& scene) {
  if (scene.target_tolerance > 0)
    panel.circle(scene.target.x(), scene.target.y(), scene.target_tolerance,
                 FillStyle{kTargetColor, 0.0}, LineStyle{kTargetColor, 1, LineDash::dashed});
  panel.marker(scene.start.x(), scene.start.y(), Marker::circle, 12, kWhite, kStartColor);
  panel.marker(scene.start.x(), scene.start.y(), Marker::circle, 5, kStartColor, kStartColor);
  panel.marker(scene.target.x(), scene.target.y(), Marker::star, 16, kTargetColor, kBlack);
}

std::vector<LegendEntry> start_target_legend() {
  return {LegendEntry{"start", kWhite, LegendKind::marker, LineDash::solid, Marker::circle, 2, 1.0},
          LegendEntry{"target", kTargetColor, LegendKind::marker, LineDash::solid, Marker::star, 2,
                      1.0}};
}

void draw_scene_side(Panel& panel, const SceneView& scene) {
  const PanelLayout& L = panel.layout();
  // Water: surface and floor lines, the ground below the floor shaded.
  panel.rect(L.x0, L.y0, L.x1, scene.floor_z, FillStyle{lighten(kFloorColor, 0.7), 1.0},
             LineStyle{kBlack, 0});
  panel.hline(scene.floor_z, LineStyle{kFloorColor, 2});
  panel.hline(scene.surface_z, LineStyle{kSurfaceColor, 1, LineDash::dashed});
  panel.text(L.x1, scene.surface_z, "surface",
             TextStyle{kSurfaceColor, 0.38, 1, HAlign::right, VAlign::bottom}, -4, -3);
  panel.text(L.x1, scene.floor_z, "floor",
             TextStyle{kFloorColor, 0.38, 1, HAlign::right, VAlign::top}, -4, 4);
  const std::vector<std::string> names = obstacle_labels(scene);
  for (std::size_t i = 0; i < scene.columns.size(); ++i) {
    const ColumnView& c = scene.columns[i];
    panel.rect(c.x - c.r, c.base_z, c.x + c.r, c.base_z + c.h, FillStyle{kColumnFill, 0.85},
               LineStyle{kColumnEdge, 1});
  }
  // Names after all shapes so none is hidden; columns' at their foot, where
  // the floor keeps them apart from the spheres.
  Labels labels;
  for (std::size_t i = 0; i < scene.columns.size(); ++i) {
    const ColumnView& c = scene.columns[i];
    labels.put(panel, c.x, c.base_z, names[scene.spheres.size() + i],
               TextStyle{kLabelLight, 0.38, 1, HAlign::center, VAlign::bottom}, 0, -5);
  }
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const SphereView& s = scene.spheres[i];
    panel.circle(s.x, s.z, s.r, FillStyle{kSphereFill, kSphereAlpha}, LineStyle{kSphereEdge, 2});
  }
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const SphereView& s = scene.spheres[i];
    obstacle_name(panel, labels, s.x, s.z, s.r * L.px_per_unit_x(), names[i], kLabelDark,
                  kLabelDark);
  }
  for (std::size_t j = 0; j < scene.buoys.size(); ++j)
    panel.marker(scene.buoys[j].x, scene.buoys[j].z, Marker::triangle, 13,
                 categorical(static_cast<int>(j)), kBlack);
  if (scene.target_tolerance > 0)
    panel.circle(scene.target.x(), scene.target.z(), scene.target_tolerance,
                 FillStyle{kTargetColor, 0.0}, LineStyle{kTargetColor, 1, LineDash::dashed});
  panel.marker(scene.start.x(), scene.start.z(), Marker::circle, 12, kWhite, kStartColor);
  panel.marker(scene.start.x(), scene.start.z(), Marker::circle, 5, kStartColor, kStartColor);
  panel.marker(scene.target.x(), scene.target.z(), Marker::star, 16, kTargetColor, kBlack);
}

void draw_vehicle_top(Panel& panel, double x, double y, double psi, double length, Color fill) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  const double h = std::isfinite(psi) ? psi : 0.0;
  const PanelLayout& L = panel.layout();
  // Offsets in px turned into data units (equal aspect or not).
  const double ux = 1.0 / L.px_per_unit_x(), uy = 1.0 / L.px_per_unit_y();
  const double c = std::cos(h), s = std::sin(h);
  const double nose = 0.62 * length, tail = 0.38 * length, half = 0.32 * length;
  const double xs[3] = {x + nose * c * ux, x + (-tail * c - half * s) * ux,
                        x + (-tail * c + half * s) * ux};
  const double ys[3] = {y + nose * s * uy, y + (-tail * s + half * c) * uy,
                        y + (-tail * s - half * c) * uy};
  panel.polygon(xs, ys, FillStyle{fill, 1.0}, LineStyle{kBlack, 1});
}

void draw_vehicle_side(Panel& panel, double x, double z, double psi, double length, Color fill) {
  if (!std::isfinite(x) || !std::isfinite(z)) return;
  const double c = std::isfinite(psi) ? std::cos(psi) : 1.0;
  if (std::abs(c) < 0.3) {
    panel.marker(x, z, Marker::circle, 0.6 * length, fill, kBlack);
    return;
  }
  draw_vehicle_top(panel, x, z, c > 0 ? 0.0 : kPi, length, fill);
}

}  // namespace auvplan::viz::detail
