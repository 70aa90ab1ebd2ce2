// The one-page episode summary with the panels of Fig. 9.

#include <algorithm>
#include <cmath>

#include "auvplan/core/error.hpp"
#include "auvplan/core/validate.hpp"
#include "auvplan/viz/figures.hpp"
#include "viz/episode_data.hpp"
#include "viz/scene_draw.hpp"

namespace auvplan::viz {

using detail::Range;

namespace {

std::span<const double> column(const Eigen::MatrixXd& m, Eigen::Index j) {
  return {m.col(j).data(), static_cast<std::size_t>(m.rows())};
}

// A time-series panel over the episode's time span with the given value range.
PanelSpec series_spec(const std::string& id, const std::string& title, const PixelRect& cell,
                      const std::vector<double>& t, const std::string& time_title, Range values,
                      const std::string& y_title) {
  PanelSpec s;
  s.id = id;
  s.title = title;
  s.cell = cell;
  s.x = AxisSpec{time_title, t.front(), t.back(), false, 6, true};
  s.y = AxisSpec{y_title, values.low(0.0), values.high(1.0), true, 5, true};
  return s;
}

}  // namespace

Figure render_episode(const SceneView& scene, const EpisodeView& ep, const HeatMap* heat,
                      const EpisodeOptions& options) {
  const std::string what = "render_episode";
  // Inputs.
  Issues issues;
  const IssueSink sink(issues);
  sink.include("scene", validate(scene));
  sink.include("episode", validate(ep));
  if (heat) sink.include("heat", validate(*heat));
  if (!(options.heat_lighten >= 0.0 && options.heat_lighten <= 1.0))
    issues.push_back(
        {"options.heat_lighten", "must be in [0, 1], got " + std::to_string(options.heat_lighten)});
  detail::throw_if(issues, what);
  detail::check_size(what, "options.width", options.width, 800, 8000);
  detail::check_size(what, "options.height", options.height, 600, 8000);
  const detail::EpisodeData d = detail::episode_data(scene, ep);

  // Layout: title band; top row (a) | (b) over (c); bottom row (d) (e) (f).
  const int W = options.width, H = options.height, band = detail::kTitleBand;
  const int row_a = static_cast<int>(std::lround((H - band) * 0.6));
  const int row_b = H - band - row_a;
  const int wa = static_cast<int>(std::lround(W * 0.47));
  const int w3 = W / 3;
  Canvas canvas(W, H);
  canvas.title(options.title.empty() ? (ep.name.empty() ? "Episode" : "Episode - " + ep.name)
                                     : options.title);

  // (a) Top view over the SNR map, path coloured by SNR_max.
  const bool coloured = !d.snr_max.empty();
  Panel top = canvas.add_panel(
      detail::top_view_spec(scene, PixelRect{0, band, wa, row_a}, "top",
                            heat ? "(a) top view over the predicted SNR" : "(a) top view",
                            (heat ? 1 : 0) + (coloured ? 1 : 0)));
  int slot = 0;
  if (heat) {
    double lo = 0, hi = 1;
    detail::heat_range(*heat, lo, hi);
    top.heatmap(heat->x0, heat->x1, heat->y0, heat->y1, heat->values, options.heat_map, lo, hi,
                1.0 - options.heat_lighten);
    if (std::isfinite(ep.snr_threshold_db))
      top.contour(heat->x0, heat->x1, heat->y0, heat->y1, heat->values, ep.snr_threshold_db,
                  LineStyle{kWhite, 2});
    canvas.colorbar(top.colorbar_slot(slot++), options.heat_map, lo, hi, heat->label,
                    options.heat_lighten);
  }
  detail::Labels labels;
  detail::reserve_start_target_top(top, scene, labels);
  detail::draw_obstacles_top(top, scene, false, labels);
  detail::draw_buoys_top(top, scene, false, labels);
  std::vector<LegendEntry> top_legend;
  const std::string path_name = ep.name.empty() ? "path" : ep.name;
  if (coloured) {
    Range r;
    r.add(d.snr_max);
    top.colored_polyline(ep.x, ep.y, d.snr_max, options.value_map, r.low(0.0), r.high(1.0), 3,
                         true);
    canvas.colorbar(top.colorbar_slot(slot++), options.value_map, r.low(0.0), r.high(1.0),
                    "SNR_max [dB]");
    top_legend.push_back(LegendEntry{path_name + " (colour: SNR_max)", Color{40, 40, 40},
                                     LegendKind::line, LineDash::solid, Marker::circle, 3, 1.0});
  } else {
    top.polyline(ep.x, ep.y, LineStyle{detail::kPathColor, 2});
    top_legend.push_back(LegendEntry{path_name, detail::kPathColor, LegendKind::line,
                                     LineDash::solid, Marker::circle, 2, 1.0});
  }
  detail::draw_start_target_top(top, scene);
  if (d.last >= 0)
    detail::draw_vehicle_top(top, ep.x[d.last_u()], ep.y[d.last_u()], ep.psi[d.last_u()], 18,
                             detail::kVehicleColor);
  for (const LegendEntry& e : detail::start_target_legend()) top_legend.push_back(e);
  top.legend(top_legend, Corner::best);

  // (b) Side view.
  Panel side = canvas.add_panel(detail::side_view_spec(
      scene, PixelRect{wa, band, W - wa, row_a / 2}, "side", "(b) side view (x-z)"));
  detail::draw_scene_side(side, scene);
  side.polyline(ep.x, ep.z, LineStyle{detail::kPathColor, 2});
  if (d.last >= 0)
    detail::draw_vehicle_side(side, ep.x[d.last_u()], ep.z[d.last_u()], ep.psi[d.last_u()], 16,
                              detail::kVehicleColor);

  // (c) Pose against time.
  {
    Range r;
    r.add(ep.x);
    r.add(ep.y);
    r.add(ep.z);
    r.add(ep.psi);
    Panel p = canvas.add_panel(series_spec(
        "state", "(c) position and yaw", PixelRect{wa, band + row_a / 2, W - wa, row_a - row_a / 2},
        ep.t, options.time_title, r, "x, y, z [m]; psi [rad]"));
    const char* names[4] = {"x", "y", "z", "psi"};
    const std::vector<double>* series[4] = {&ep.x, &ep.y, &ep.z, &ep.psi};
    std::vector<LegendEntry> legend;
    for (int k = 0; k < 4; ++k) {
      const LineStyle style{categorical(k), 2, k == 3 ? LineDash::dashed : LineDash::solid};
      p.polyline(ep.t, *series[k], style);
      legend.push_back(
          LegendEntry{names[k], style.color, LegendKind::line, style.dash, Marker::circle, 2, 1.0});
    }
    p.legend(legend, Corner::best);
  }

  // (d) SNR per buoy and the threshold.
  {
    Range r;
    for (Eigen::Index j = 0; j < ep.snr_db.cols(); ++j) r.add(column(ep.snr_db, j));
    const bool logged = r.valid();
    r.add(ep.snr_threshold_db);
    Panel p = canvas.add_panel(series_spec("snr", "(d) SNR per buoy",
                                           PixelRect{0, band + row_a, w3, row_b}, ep.t,
                                           options.time_title, r, "SNR [dB]"));
    std::vector<LegendEntry> legend;
    for (Eigen::Index j = 0; j < ep.snr_db.cols(); ++j) {
      const Color c = categorical(static_cast<int>(j));
      p.polyline(ep.t, column(ep.snr_db, j), LineStyle{c, 2});
      legend.push_back(LegendEntry{d.buoy_names[static_cast<std::size_t>(j)], c, LegendKind::line,
                                   LineDash::solid, Marker::circle, 2, 1.0});
    }
    if (std::isfinite(ep.snr_threshold_db)) {
      p.hline(ep.snr_threshold_db, LineStyle{detail::kThresholdColor, 2, LineDash::dashed});
      legend.push_back(LegendEntry{"SNR_th", detail::kThresholdColor, LegendKind::line,
                                   LineDash::dashed, Marker::circle, 2, 1.0});
    }
    if (!logged) p.note(ep.snr_db.size() == 0 ? "not logged" : "no finite values");
    p.legend(legend, Corner::best);
  }

  // (e) Clearance per obstacle; +inf (out of range) leaves gaps.
  {
    Range r;
    for (Eigen::Index k = 0; k < ep.clearance.cols(); ++k) r.add(column(ep.clearance, k));
    const bool any = r.valid();
    // Zero (contact) a little above the bottom so its line shows.
    r.add(0.0);
    const double pad = 0.04 * (r.high(1.0) - r.low(0.0));
    PanelSpec spec = series_spec("clearance", "(e) clearance to obstacles",
                                 PixelRect{w3, band + row_a, w3, row_b}, ep.t, options.time_title,
                                 r, "distance [m]");
    spec.y.lo -= pad;
    spec.y.hi += pad;
    spec.y.nice = false;
    Panel p = canvas.add_panel(spec);
    p.hline(0.0, LineStyle{kTargetColor, 1});
    std::vector<LegendEntry> legend;
    for (Eigen::Index k = 0; k < ep.clearance.cols(); ++k) {
      const Color c = categorical(static_cast<int>(k));
      p.polyline(ep.t, column(ep.clearance, k), LineStyle{c, 2});
      legend.push_back(LegendEntry{d.obstacle_names[static_cast<std::size_t>(k)], c,
                                   LegendKind::line, LineDash::solid, Marker::circle, 2, 1.0});
    }
    if (!any) p.note(ep.clearance.size() == 0 ? "not logged" : "no obstacle in range");
    p.legend(legend, Corner::best);
  }

  // (f) Control input tau of eq. (1).
  {
    Range r;
    for (Eigen::Index k = 0; k < ep.tau.cols(); ++k) r.add(column(ep.tau, k));
    const bool any = r.valid();
    Panel p = canvas.add_panel(series_spec("tau", "(f) control input",
                                           PixelRect{2 * w3, band + row_a, W - 2 * w3, row_b}, ep.t,
                                           options.time_title, r, "tau [N], tau_r [N m]"));
    const char* names[4] = {"tau_u", "tau_v", "tau_w", "tau_r"};
    std::vector<LegendEntry> legend;
    for (Eigen::Index k = 0; k < ep.tau.cols(); ++k) {
      const Color c = categorical(static_cast<int>(k));
      p.polyline(ep.t, column(ep.tau, k), LineStyle{c, 2});
      legend.push_back(
          LegendEntry{names[k], c, LegendKind::line, LineDash::solid, Marker::circle, 2, 1.0});
    }
    if (!any) p.note(ep.tau.size() == 0 ? "not logged" : "no finite values");
    p.legend(legend, Corner::best);
  }
  return Figure{canvas.image(), canvas.layouts(), canvas.svg()};
}

}  // namespace auvplan::viz
