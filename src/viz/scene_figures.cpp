// Top views with trajectories and the predicted SNR map.

#include <cmath>
#include <filesystem>

#include "auvplan/core/error.hpp"
#include "auvplan/core/validate.hpp"
#include "auvplan/viz/figures.hpp"
#include "viz/cv_adapter.hpp"
#include "viz/scene_draw.hpp"

namespace auvplan::viz {

using detail::Range;

const PanelLayout& Figure::panel(std::string_view id) const {
  for (const PanelLayout& p : panels)
    if (p.id == id) return p;
  throw Error("figure has no panel '" + std::string(id) + "'");
}

std::string svg_twin(const std::string& png) {
  return std::filesystem::path(png).replace_extension(".svg").string();
}

void write_figure(const std::string& png, const Figure& figure) {
  write_png(png, figure.image);
  detail::write_bytes_atomic(svg_twin(png),
                             std::vector<std::uint8_t>(figure.svg.begin(), figure.svg.end()));
}

Figure render_scene_top(const SceneView& scene, const HeatMap* heat,
                        const std::vector<PathView>& paths, const SceneTopOptions& options) {
  const std::string what = "render_scene_top";
  // Inputs.
  Issues issues = validate(scene);
  if (heat) IssueSink(issues).include("heat", validate(*heat));
  Range values;
  for (std::size_t p = 0; p < paths.size(); ++p) {
    const PathView& path = paths[p];
    const std::string key = "paths[" + std::to_string(p) + "]";
    if (path.x.size() != path.y.size())
      issues.push_back({key + ".y", "must have as many points as x (" +
                                        std::to_string(path.x.size()) + "), got " +
                                        std::to_string(path.y.size())});
    if (!path.values.empty() && path.values.size() != path.x.size())
      issues.push_back({key + ".values", "must be empty or one per point (" +
                                             std::to_string(path.x.size()) + "), got " +
                                             std::to_string(path.values.size())});
    values.add(path.values);
  }
  if (!(options.heat_lighten >= 0.0 && options.heat_lighten <= 1.0))
    issues.push_back(
        {"options.heat_lighten", "must be in [0, 1], got " + std::to_string(options.heat_lighten)});
  detail::throw_if(issues, what);
  detail::check_size(what, "options.width", options.width, 300, 8000);
  detail::check_size(what, "options.height", options.height, 300, 8000);

  bool any_values = false;
  for (const PathView& path : paths) any_values = any_values || !path.values.empty();
  const int bars = (heat ? 1 : 0) + (any_values ? 1 : 0);

  // Layout: the title band, then one top-view panel with its colour bars.
  Canvas canvas(options.width, options.height);
  canvas.title(options.title);
  Panel top = canvas.add_panel(detail::top_view_spec(
      scene, PixelRect{0, detail::kTitleBand, options.width, options.height - detail::kTitleBand},
      "top", "", bars));
  int slot = 0;
  if (heat) {
    double lo = 0, hi = 1;
    detail::heat_range(*heat, lo, hi);
    top.heatmap(heat->x0, heat->x1, heat->y0, heat->y1, heat->values, options.heat_map, lo, hi,
                1.0 - options.heat_lighten);
    canvas.colorbar(top.colorbar_slot(slot++), options.heat_map, lo, hi, heat->label,
                    options.heat_lighten);
  }
  detail::Labels labels;
  detail::reserve_start_target_top(top, scene, labels);
  detail::draw_obstacles_top(top, scene, false, labels);
  detail::draw_buoys_top(top, scene, false, labels);

  // Paths: by value on the path scale, else in their categorical colours.
  std::vector<LegendEntry> legend;
  for (const PathView& path : paths) {
    const Color c = categorical(path.color_index);
    if (!path.values.empty()) {
      top.colored_polyline(path.x, path.y, path.values, options.value_map, values.low(0.0),
                           values.high(1.0), 3, true);
      legend.push_back(LegendEntry{path.name, Color{40, 40, 40}, LegendKind::line, LineDash::solid,
                                   Marker::circle, 3, 1.0});
    } else {
      top.polyline(path.x, path.y, LineStyle{c, 2});
      legend.push_back(
          LegendEntry{path.name, c, LegendKind::line, LineDash::solid, Marker::circle, 2, 1.0});
    }
    // End point, where the episode stopped.
    for (std::size_t k = path.x.size(); k-- > 0;)
      if (std::isfinite(path.x[k]) && std::isfinite(path.y[k])) {
        top.marker(path.x[k], path.y[k], Marker::square, 7,
                   path.values.empty() ? c : Color{40, 40, 40}, kBlack);
        break;
      }
  }
  if (any_values)
    canvas.colorbar(top.colorbar_slot(slot++), options.value_map, values.low(0.0), values.high(1.0),
                    options.value_label);
  detail::draw_start_target_top(top, scene);
  for (const LegendEntry& e : detail::start_target_legend()) legend.push_back(e);
  top.legend(legend, Corner::best);
  return Figure{canvas.image(), canvas.layouts(), canvas.svg()};
}

Figure render_snr_map(const SceneView& scene, const HeatMap& heat, const SnrMapOptions& options) {
  const std::string what = "render_snr_map";
  Issues issues = validate(scene);
  IssueSink(issues).include("heat", validate(heat));
  if (!std::isnan(options.threshold_db) && !std::isfinite(options.threshold_db))
    issues.push_back({"options.threshold_db", "must be finite or NaN (none)"});
  detail::throw_if(issues, what);
  detail::check_size(what, "options.width", options.width, 300, 8000);
  detail::check_size(what, "options.height", options.height, 300, 8000);

  Canvas canvas(options.width, options.height);
  canvas.title(options.title);
  Panel map = canvas.add_panel(detail::top_view_spec(
      scene, PixelRect{0, detail::kTitleBand, options.width, options.height - detail::kTitleBand},
      "map", "", 1));
  double lo = 0, hi = 1;
  detail::heat_range(heat, lo, hi);
  map.heatmap(heat.x0, heat.x1, heat.y0, heat.y1, heat.values, options.map, lo, hi, 1.0);
  canvas.colorbar(map.colorbar_slot(0), options.map, lo, hi, heat.label);
  std::vector<LegendEntry> legend;
  if (std::isfinite(options.threshold_db)) {
    // White under black reads on both ends of the scale.
    map.contour(heat.x0, heat.x1, heat.y0, heat.y1, heat.values, options.threshold_db,
                LineStyle{kWhite, 3});
    map.contour(heat.x0, heat.x1, heat.y0, heat.y1, heat.values, options.threshold_db,
                LineStyle{Color{30, 30, 30}, 1});
    legend.push_back(LegendEntry{"SNR_th = " + format_tick(options.threshold_db, 0.1) + " dB",
                                 Color{30, 30, 30}, LegendKind::line, LineDash::solid,
                                 Marker::circle, 2, 1.0});
  }
  detail::Labels labels;
  detail::reserve_start_target_top(map, scene, labels);
  detail::draw_obstacles_top(map, scene, true, labels);
  detail::draw_buoys_top(map, scene, true, labels);
  detail::draw_start_target_top(map, scene);
  for (const LegendEntry& e : detail::start_target_legend()) legend.push_back(e);
  legend.push_back(LegendEntry{"buoy", categorical(0), LegendKind::marker, LineDash::solid,
                               Marker::triangle, 2, 1.0});
  map.legend(legend, Corner::top_left);
  return Figure{canvas.image(), canvas.layouts(), canvas.svg()};
}

}  // namespace auvplan::viz
