// Learning curves and grouped bar charts.

#include <algorithm>
#include <cmath>

#include "auvplan/core/error.hpp"
#include "auvplan/viz/figures.hpp"
#include "viz/plot_impl.hpp"
#include "viz/scene_draw.hpp"

namespace auvplan::viz {

using detail::Range;

std::string tile_svg(const std::vector<std::string>& documents, int cell_width, int cell_height,
                     int cols) {
  AUVPLAN_CHECK(cols >= 1 && cell_width > 0 && cell_height > 0,
                "tile_svg: cols and cell sizes must be positive");
  const int n = static_cast<int>(documents.size());
  const int rows = (n + cols - 1) / cols;
  const std::string w = std::to_string(cell_width * cols), h = std::to_string(cell_height * rows);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  for (int i = 0; i < n; ++i) {
    // Each document nests as an <svg> placed in its cell; its clip ids get a prefix so
    // that the documents' ids stay apart.
    std::string doc = documents[static_cast<std::size_t>(i)];
    const std::size_t start = doc.find("<svg");
    AUVPLAN_CHECK(start != std::string::npos, "tile_svg: document " << i << " is not SVG");
    doc = doc.substr(start);
    const std::string prefix = "t" + std::to_string(i) + "_";
    for (const std::string key : {"id=\"clip", "url(#clip"}) {
      std::string replaced;
      std::size_t from = 0, at;
      const std::string with = key.substr(0, key.size() - 4) + prefix + "clip";
      while ((at = doc.find(key, from)) != std::string::npos) {
        replaced += doc.substr(from, at - from) + with;
        from = at + key.size();
      }
      doc = replaced + doc.substr(from);
    }
    const std::string pos = " x=\"" + std::to_string(i % cols * cell_width) + "\" y=\"" +
                            std::to_string(i / cols * cell_height) + "\"";
    out += doc.insert(4, pos);
  }
  return out + "</svg>\n";
}

std::vector<double> moving_average(const std::vector<double>& y, int window) {
  if (window <= 1) return y;
  std::vector<double> out(y.size(), std::numeric_limits<double>::quiet_NaN());
  // Running sum and count of the finite values in the trailing window.
  double sum = 0.0;
  long count = 0;
  const std::size_t w = static_cast<std::size_t>(window);
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::isfinite(y[i])) {
      sum += y[i];
      ++count;
    }
    if (i >= w && std::isfinite(y[i - w])) {
      sum -= y[i - w];
      --count;
    }
    if (count > 0) out[i] = sum / static_cast<double>(count);
  }
  return out;
}

Figure render_learning_curve(const std::vector<Series>& series,
                             const LearningCurveOptions& options) {
  const std::string what = "render_learning_curve";
  Issues issues;
  Range xr, yr;
  std::size_t points = 0;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Series& c = series[s];
    const std::string key = "series[" + std::to_string(s) + "]";
    if (c.y.size() != c.x.size())
      issues.push_back({key + ".y", "must have as many points as x (" + std::to_string(c.x.size()) +
                                        "), got " + std::to_string(c.y.size())});
    const bool band = !c.band_lo.empty() || !c.band_hi.empty();
    if (band && (c.band_lo.size() != c.x.size() || c.band_hi.size() != c.x.size()))
      issues.push_back({key + ".band_lo",
                        "band_lo and band_hi must both be empty or have one entry per point (" +
                            std::to_string(c.x.size()) + "), got " +
                            std::to_string(c.band_lo.size()) + " and " +
                            std::to_string(c.band_hi.size())});
    xr.add(c.x);
    yr.add(c.y);
    if (band) {
      yr.add(c.band_lo);
      yr.add(c.band_hi);
    }
    points += c.x.size();
  }
  if (points == 0) issues.push_back({"series", "nothing to draw: no series has any point"});
  if (options.moving_average < 0)
    issues.push_back(
        {"options.moving_average", "must be >= 0, got " + std::to_string(options.moving_average)});
  if (!(options.band_alpha >= 0.0 && options.band_alpha <= 1.0))
    issues.push_back(
        {"options.band_alpha", "must be in [0, 1], got " + std::to_string(options.band_alpha)});
  detail::throw_if(issues, what);
  detail::check_size(what, "options.width", options.width, 300, 8000);
  detail::check_size(what, "options.height", options.height, 300, 8000);

  Canvas canvas(options.width, options.height);
  canvas.title(options.title);
  PanelSpec spec;
  spec.id = "curve";
  spec.cell = PixelRect{0, detail::kTitleBand, options.width, options.height - detail::kTitleBand};
  spec.x.title = options.x_title;
  spec.x.lo = xr.low(0.0);
  spec.x.hi = xr.high(1.0);
  spec.x.nice = false;
  spec.x.target_intervals = 6;
  spec.y.title = options.y_title;
  spec.y.lo = yr.low(0.0);
  spec.y.hi = yr.high(1.0);
  Panel p = canvas.add_panel(spec);

  // Bands under every line, then raw curves (light when smoothed), then means.
  const bool smooth = options.moving_average > 1;
  for (std::size_t s = 0; s < series.size(); ++s)
    if (!series[s].band_lo.empty())
      p.band(series[s].x, series[s].band_lo, series[s].band_hi,
             FillStyle{categorical(static_cast<int>(s)), options.band_alpha});
  std::vector<LegendEntry> legend;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Color c = categorical(static_cast<int>(s));
    LineStyle raw;
    raw.color = smooth ? lighten(c, 0.55) : c;
    raw.width = smooth ? 1 : 2;
    p.polyline(series[s].x, series[s].y, raw);
    LegendEntry e;
    e.label = series[s].name;
    e.color = c;
    legend.push_back(e);
  }
  if (smooth)
    for (std::size_t s = 0; s < series.size(); ++s) {
      LineStyle mean;
      mean.color = categorical(static_cast<int>(s));
      mean.width = 2;
      p.polyline(series[s].x, moving_average(series[s].y, options.moving_average), mean);
    }
  if (smooth) {
    LegendEntry e;
    e.label = "moving average (" + std::to_string(options.moving_average) + ")";
    e.color = Color{60, 60, 60};
    legend.push_back(e);
  }
  p.legend(legend, Corner::best);
  return Figure{canvas.image(), canvas.layouts(), canvas.svg()};
}

Figure render_bars(const std::string& title, const std::vector<std::string>& categories,
                   const std::vector<BarSeries>& series, const BarOptions& options) {
  const std::string what = "render_bars";
  Issues issues;
  const std::size_t nc = categories.size();
  if (nc == 0) issues.push_back({"categories", "must not be empty"});
  if (nc > 50) issues.push_back({"categories", "must be at most 50, got " + std::to_string(nc)});
  if (series.empty()) issues.push_back({"series", "must not be empty"});
  Range yr;
  yr.add(0.0);
  for (std::size_t s = 0; s < series.size(); ++s) {
    const BarSeries& b = series[s];
    const std::string key = "series[" + std::to_string(s) + "]";
    if (b.values.size() != nc)
      issues.push_back({key + ".values", "must have one value per category (" + std::to_string(nc) +
                                             "), got " + std::to_string(b.values.size())});
    if (!b.errors.empty() && b.errors.size() != nc)
      issues.push_back({key + ".errors", "must be empty or one per category (" +
                                             std::to_string(nc) + "), got " +
                                             std::to_string(b.errors.size())});
    for (std::size_t k = 0; k < b.errors.size(); ++k)
      if (!(b.errors[k] >= 0.0) && !std::isnan(b.errors[k]))
        issues.push_back({key + ".errors[" + std::to_string(k) + "]",
                          "must be >= 0, got " + std::to_string(b.errors[k])});
    for (std::size_t k = 0; k < b.values.size(); ++k) {
      const double e = k < b.errors.size() && std::isfinite(b.errors[k]) ? b.errors[k] : 0.0;
      yr.add(b.values[k] + e);
      yr.add(b.values[k] - e);
    }
  }
  detail::throw_if(issues, what);
  detail::check_size(what, "options.width", options.width, 300, 8000);
  detail::check_size(what, "options.height", options.height, 300, 8000);

  Canvas canvas(options.width, options.height);
  canvas.title(title);
  PanelSpec spec;
  spec.id = "bars";
  spec.cell = PixelRect{0, detail::kTitleBand, options.width, options.height - detail::kTitleBand};
  spec.x.lo = -0.5;
  spec.x.hi = static_cast<double>(nc) - 0.5;
  spec.x.nice = false;
  spec.x.target_intervals = static_cast<int>(nc);
  spec.x.grid = false;
  spec.x.categories = categories;
  spec.y.title = options.y_title;
  // Headroom above the tallest bar for its value label, and above that for the legend:
  // every corner of a bar chart holds a bar, so the legend needs room of its own.
  std::vector<LegendEntry> legend;
  for (std::size_t s = 0; s < series.size(); ++s) {
    LegendEntry e;
    e.label = series[s].name;
    e.color = categorical(static_cast<int>(s));
    e.kind = LegendKind::patch;
    legend.push_back(e);
  }
  // About what the panel's margins take, px: the plot area is this much smaller than the cell
  // (its labels wrap at the plot's width, so a low estimate of it errs towards more room).
  constexpr int kAxisMargins = 90;
  const int plot_w = options.width - kAxisMargins, plot_h = spec.cell.height - kAxisMargins;
  const double legend_share =
      std::min(0.6, (legend_height(legend, plot_w) + 14.0) / std::max(1, plot_h));
  const double span = yr.hi - yr.lo;
  spec.y.lo = yr.lo < 0.0 ? yr.lo - 0.08 * span : 0.0;
  spec.y.hi = yr.hi > 0.0 ? yr.hi + 0.08 * span : 0.0;
  if (yr.hi > 0.0) spec.y.hi += (spec.y.hi - spec.y.lo) * legend_share / (1.0 - legend_share);
  Panel p = canvas.add_panel(spec);
  const PanelLayout& L = p.layout();

  // Bars of group c fill 80 % of the unit around c.
  const double group = 0.8, bw = group / static_cast<double>(series.size());
  for (std::size_t s = 0; s < series.size(); ++s) {
    const BarSeries& b = series[s];
    const Color c = categorical(static_cast<int>(s));
    for (std::size_t k = 0; k < nc; ++k) {
      const double v = b.values[k];
      if (!std::isfinite(v)) continue;
      const double x0 = static_cast<double>(k) - 0.5 * group + static_cast<double>(s) * bw;
      const double xc = x0 + 0.5 * bw;
      LineStyle edge;
      edge.color = Color{40, 40, 40};
      p.rect(x0 + 0.04 * bw, 0.0, x0 + 0.96 * bw, v, FillStyle{c, 1.0}, edge);
      double top = v;
      if (k < b.errors.size() && std::isfinite(b.errors[k]) && b.errors[k] > 0.0) {
        const double e = b.errors[k];
        LineStyle whisker;
        whisker.color = Color{25, 25, 25};
        whisker.width = 2;
        const double xs[2] = {xc, xc}, ys[2] = {v - e, v + e};
        p.polyline(xs, ys, whisker);
        for (double y : {v - e, v + e}) {
          const double cx[2] = {xc - 0.22 * bw, xc + 0.22 * bw}, cy[2] = {y, y};
          p.polyline(cx, cy, whisker);
        }
        top = v >= 0 ? v + e : v - e;
      }
      if (options.value_labels) {
        const std::string label = format_tick(
            v, std::pow(10.0, std::floor(std::log10(std::max(std::abs(v), 1e-12)))) / 100.0);
        const double bar_px = 0.92 * bw * L.px_per_unit_x();
        if (detail::text_size(label, 0.38, 1).width <= bar_px + 8)
          p.text(xc, top, label,
                 TextStyle{Color{25, 25, 25}, 0.38, 1, HAlign::center,
                           v >= 0 ? VAlign::bottom : VAlign::top},
                 0, v >= 0 ? -7 : 7);
      }
    }
  }
  if (yr.lo < 0.0) {
    LineStyle zero;
    zero.color = Color{40, 40, 40};
    p.hline(0.0, zero);
  }
  p.legend(legend, Corner::top_right);
  return Figure{canvas.image(), canvas.layouts(), canvas.svg()};
}

}  // namespace auvplan::viz
