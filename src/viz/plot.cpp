#include "auvplan/viz/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/error.hpp"
#include "viz/cv_adapter.hpp"
#include "viz/plot_impl.hpp"

namespace auvplan::viz {

namespace {

using Eigen::Vector2d;

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickScale = 0.42;
constexpr double kAxisTitleScale = 0.46;
constexpr double kPanelTitleScale = 0.52;
constexpr double kFigureTitleScale = 0.7;
constexpr Color kFrame{90, 90, 90};
constexpr Color kGrid{229, 229, 229};
constexpr Color kText{35, 35, 35};
constexpr Color kNote{150, 150, 150};
constexpr int kTickLen = 4;

// The label of tick v: a category name on categorical axes, else the number.
std::string tick_label(const AxisSpec& a, double v, double step) {
  if (a.categories.empty()) return format_tick(v, step);
  const long i = std::lround(v);
  if (std::abs(v - static_cast<double>(i)) > 1e-9 || i < 0 ||
      i >= static_cast<long>(a.categories.size()))
    return {};
  return a.categories[static_cast<std::size_t>(i)];
}

// Widens a degenerate range around its value (one unit of its magnitude).
void widen(double& lo, double& hi) {
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo > 1e-12 * std::max(1.0, std::abs(lo))) return;
  const double u = lo != 0.0 ? std::pow(10.0, std::floor(std::log10(std::abs(lo)))) : 1.0;
  lo -= 0.5 * u;
  hi += 0.5 * u;
}

// Liang-Barsky clipping of segment a-b to [xmin, xmax] x [ymin, ymax].
bool clip_segment(Vector2d& a, Vector2d& b, double xmin, double ymin, double xmax, double ymax) {
  double t0 = 0.0, t1 = 1.0;
  const Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - xmin, xmax - a.x(), a.y() - ymin, ymax - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  const Vector2d a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

bool finite2(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

// Where a drawing goes: a region of the raster (local pixel coordinates) and the
// canvas's vector twin, which takes the same shapes in canvas coordinates.
struct Painter {
  cv::Mat roi;
  detail::SvgDoc* svg = nullptr;
  Vector2d origin = Vector2d::Zero();  // canvas pixel of the region's (0, 0)
  std::string clip;                    // the region's clip path, "" for the whole canvas

  // A raster coordinate is a pixel centre; in SVG that pixel spans [x, x + 1].
  Vector2d vec(const Vector2d& local) const { return local + origin + Vector2d(0.5, 0.5); }
  std::vector<Vector2d> vec(const std::vector<Vector2d>& local) const {
    std::vector<Vector2d> out;
    out.reserve(local.size());
    for (const Vector2d& p : local) out.push_back(vec(p));
    return out;
  }
};

Painter whole_canvas(Canvas::Impl* impl) { return Painter{impl->img, &impl->svg, {0, 0}, ""}; }

// One anti-aliased segment in local pixel coordinates of `roi`, clipped to it.
void raster_segment(cv::Mat& roi, Vector2d a, Vector2d b, Color color, int width) {
  const double m = 2.0 + width;
  if (!clip_segment(a, b, -m, -m, roi.cols - 1 + m, roi.rows - 1 + m)) return;
  cv::line(roi, detail::fixed(a.x(), a.y()), detail::fixed(b.x(), b.y()), detail::to_scalar(color),
           width, cv::LINE_AA, detail::kShift);
}

void draw_segment(Painter& p, const Vector2d& a, const Vector2d& b, Color color, int width) {
  raster_segment(p.roi, a, b, color, width);
  p.svg->polyline({p.vec(a), p.vec(b)}, LineStyle{color, width}, p.clip);
}

// A crisp one-pixel line between pixel centres (grid, frame, ticks).
void hairline(Painter& p, cv::Point a, cv::Point b, Color color) {
  cv::line(p.roi, a, b, detail::to_scalar(color), 1, cv::LINE_8);
  p.svg->polyline({p.vec(Vector2d(a.x, a.y)), p.vec(Vector2d(b.x, b.y))}, LineStyle{color, 1},
                  p.clip);
}

// Text on the raster and in the vector twin.
void paint_text(Painter& p, double x, double y, const std::string& text, const TextStyle& style) {
  if (text.empty() || !finite2(x, y)) return;
  detail::put_text(p.roi, x, y, text, style);
  const Vector2d v = p.vec(Vector2d(x, y));
  const cv::Size size = detail::text_size(text, style.scale, style.thickness);
  p.svg->text(v.x(), v.y(), text, style, size.height, size.width, false);
}

// A gap-free run of points with the style's dash pattern; the pattern runs on
// across vertices so dashes keep their length around bends.
void raster_run(cv::Mat& roi, const std::vector<Vector2d>& pts, const LineStyle& style) {
  if (style.width <= 0 || pts.empty()) return;
  if (pts.size() == 1) {
    cv::circle(roi, detail::fixed(pts[0].x(), pts[0].y()),
               static_cast<int>(std::lround((0.5 * style.width + 0.7) * detail::kScale)),
               detail::to_scalar(style.color), -1, cv::LINE_AA, detail::kShift);
    return;
  }
  if (style.dash == LineDash::solid) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      raster_segment(roi, pts[i], pts[i + 1], style.color, style.width);
    return;
  }
  const double w = std::max(1.0, 0.8 * style.width);
  const double on_len = style.dash == LineDash::dashed ? 8.0 * w : 1.5 * w;
  const double off_len = style.dash == LineDash::dashed ? 5.0 * w : 3.5 * w;
  bool on = true;
  double remaining = on_len;
  const double m = 4.0 + style.width;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Vector2d a = pts[i], b = pts[i + 1];
    if (!clip_segment(a, b, -m, -m, roi.cols - 1 + m, roi.rows - 1 + m)) continue;
    const Vector2d d = b - a;
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Vector2d u = d / len;
    double pos = 0.0;
    while (pos < len) {
      const double step = std::min(remaining, len - pos);
      if (on) raster_segment(roi, a + u * pos, a + u * (pos + step), style.color, style.width);
      pos += step;
      remaining -= step;
      if (remaining <= 1e-9) {
        on = !on;
        remaining = on ? on_len : off_len;
      }
    }
  }
}

void draw_run(Painter& p, const std::vector<Vector2d>& pts, const LineStyle& style) {
  raster_run(p.roi, pts, style);
  p.svg->polyline(p.vec(pts), style, p.clip);
}

// Mask-based fill for translucent shapes: `paint` draws the shape in 255 on a
// CV_8U mask covering `box` (local pixel coordinates, shifted by box.tl()).
template <class Paint>
void fill_alpha(cv::Mat& roi, cv::Rect box, Color color, double alpha, Paint paint) {
  box &= cv::Rect(0, 0, roi.cols, roi.rows);
  if (box.width <= 0 || box.height <= 0 || alpha <= 0.0) return;
  cv::Mat mask(box.size(), CV_8U, cv::Scalar(0));
  paint(mask, Vector2d(box.x, box.y));
  cv::Mat dst = roi(box);
  detail::blend_mask(dst, mask, color, std::min(alpha, 1.0));
}

cv::Rect bounding_box(const std::vector<Vector2d>& pts) {
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  for (const Vector2d& p : pts) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const auto lo = [](double v) {
    return static_cast<int>(std::floor(std::clamp(v, -1e6, 1e6))) - 2;
  };
  const auto hi = [](double v) {
    return static_cast<int>(std::ceil(std::clamp(v, -1e6, 1e6))) + 2;
  };
  return cv::Rect(cv::Point(lo(xmin), lo(ymin)), cv::Point(hi(xmax), hi(ymax)));
}

std::vector<cv::Point> to_fixed(const std::vector<Vector2d>& pts, const Vector2d& offset) {
  std::vector<cv::Point> out;
  out.reserve(pts.size());
  for (const Vector2d& p : pts)
    out.push_back(detail::fixed(p.x() - offset.x(), p.y() - offset.y()));
  return out;
}

// Fills a polygon (opaque directly, translucent through a mask) and strokes it.
void raster_polygon(cv::Mat& roi, const std::vector<Vector2d>& pts, const FillStyle& fill,
                    const LineStyle& edge) {
  if (pts.size() < 3) return;
  if (fill.alpha >= 1.0) {
    const std::vector<std::vector<cv::Point>> poly{to_fixed(pts, Vector2d::Zero())};
    cv::fillPoly(roi, poly, detail::to_scalar(fill.color), cv::LINE_AA, detail::kShift);
  } else if (fill.alpha > 0.0) {
    fill_alpha(roi, bounding_box(pts), fill.color, fill.alpha,
               [&](cv::Mat& mask, const Vector2d& off) {
                 const std::vector<std::vector<cv::Point>> poly{to_fixed(pts, off)};
                 cv::fillPoly(mask, poly, cv::Scalar(255), cv::LINE_AA, detail::kShift);
               });
  }
  if (edge.width > 0) {
    std::vector<Vector2d> closed = pts;
    closed.push_back(pts.front());
    raster_run(roi, closed, edge);
  }
}

void draw_polygon(Painter& p, const std::vector<Vector2d>& pts, const FillStyle& fill,
                  const LineStyle& edge) {
  raster_polygon(p.roi, pts, fill, edge);
  p.svg->polygon(p.vec(pts), fill, edge, p.clip);
}

// Marker outline points around the centre p (pixels), for the polygonal kinds.
std::vector<Vector2d> marker_shape(Marker marker, const Vector2d& p, double r) {
  std::vector<Vector2d> pts;
  const auto ring = [&](int n, double radius, double phase) {
    for (int i = 0; i < n; ++i) {
      const double a = phase + 2.0 * kPi * i / n;
      pts.emplace_back(p.x() + radius * std::cos(a), p.y() - radius * std::sin(a));
    }
  };
  switch (marker) {
    case Marker::square:
      ring(4, r * 1.2, kPi / 4);
      break;
    case Marker::triangle:
      ring(3, r * 1.25, kPi / 2);
      break;
    case Marker::diamond:
      ring(4, r * 1.25, kPi / 2);
      break;
    case Marker::star:
      for (int i = 0; i < 10; ++i) {
        const double a = kPi / 2 + kPi * i / 5;
        const double radius = (i % 2 == 0) ? r * 1.35 : r * 0.55;
        pts.emplace_back(p.x() + radius * std::cos(a), p.y() - radius * std::sin(a));
      }
      break;
    default:
      break;
  }
  return pts;
}

void draw_marker(Painter& pt, const Vector2d& p, Marker marker, double size, Color fill,
                 Color edge) {
  const double r = 0.5 * size;
  if (!(r > 0.0) || p.x() < -2 * r || p.y() < -2 * r || p.x() > pt.roi.cols + 2 * r ||
      p.y() > pt.roi.rows + 2 * r)
    return;
  const cv::Point c = detail::fixed(p.x(), p.y());
  switch (marker) {
    case Marker::circle: {
      const int rr = static_cast<int>(std::lround(r * detail::kScale));
      cv::circle(pt.roi, c, rr, detail::to_scalar(fill), -1, cv::LINE_AA, detail::kShift);
      cv::circle(pt.roi, c, rr, detail::to_scalar(edge), 1, cv::LINE_AA, detail::kShift);
      pt.svg->circle(pt.vec(p), r, FillStyle{fill, 1.0}, LineStyle{edge, 1}, pt.clip);
      return;
    }
    case Marker::cross: {
      const double d = r * 0.85;
      draw_segment(pt, p + Vector2d(-d, -d), p + Vector2d(d, d), fill, 2);
      draw_segment(pt, p + Vector2d(-d, d), p + Vector2d(d, -d), fill, 2);
      return;
    }
    default:
      draw_polygon(pt, marker_shape(marker, p, r), FillStyle{fill, 1.0}, LineStyle{edge, 1});
  }
}

}  // namespace

// ---- ticks ---------------------------------------------------------------

Ticks nice_ticks(double lo, double hi, int target_intervals) {
  const int n = std::clamp(target_intervals, 1, 50);
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  widen(lo, hi);
  // Smallest of 1, 2, 5 x 10^k not below the raw step.
  const double raw = (hi - lo) / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double tol = 1e-9;
  const double mult = norm <= 1 + tol ? 1.0 : norm <= 2 + tol ? 2.0 : norm <= 5 + tol ? 5.0 : 10.0;
  Ticks t;
  t.step = mult * mag;
  // Outermost multiples enclosing [lo, hi].
  const double first = std::floor(lo / t.step + tol);
  const double last = std::ceil(hi / t.step - tol);
  for (double k = first; k <= last + 0.5; k += 1.0) {
    double v = k * t.step;
    if (std::abs(v) < 1e-9 * t.step) v = 0.0;
    t.values.push_back(v);
  }
  return t;
}

std::string format_tick(double value, double step) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : value < 0 ? "-inf" : "nan";
  const double s = std::abs(step);
  if (std::abs(value) < 1e-9 * std::max(s, 1e-300)) value = 0.0;
  char buf[64];
  if (!(s > 0.0) || s >= 1e5 || s < 1e-4) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
  } else {
    // Fewest decimals that write the step exactly.
    int dec = 0;
    while (dec < 10) {
      const double scaled = s * std::pow(10.0, dec);
      if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
      ++dec;
    }
    std::snprintf(buf, sizeof buf, "%.*f", dec, value);
  }
  std::string out(buf);
  if (out.find_first_not_of("-0.") == std::string::npos && out.front() == '-') out.erase(0, 1);
  return out;
}

// ---- layout --------------------------------------------------------------

Eigen::Vector2d PanelLayout::to_pixel(double x, double y) const noexcept {
  return {plot.x + (x - x0) * px_per_unit_x(), plot.y + (y1 - y) * px_per_unit_y()};
}

Eigen::Vector2d PanelLayout::to_data(double px, double py) const noexcept {
  return {x0 + (px - plot.x) / px_per_unit_x(), y1 - (py - plot.y) / px_per_unit_y()};
}

double PanelLayout::px_per_unit_x() const noexcept { return (plot.width - 1) / (x1 - x0); }
double PanelLayout::px_per_unit_y() const noexcept { return (plot.height - 1) / (y1 - y0); }

// ---- raster helpers ------------------------------------------------------

namespace detail {

cv::Size text_size(const std::string& text, double scale, int thickness, int* baseline) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(text, kFont, scale, thickness, &base);
  if (baseline) *baseline = base;
  return sz;
}

std::vector<std::string> wrap_text(const std::string& text, double scale, int thickness,
                                   int max_width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t space = text.find(' ', at);
    const std::size_t end = space == std::string::npos ? text.size() : space;
    const std::string word = text.substr(at, end - at);
    at = end + 1;
    if (word.empty()) continue;
    const std::string joined = line.empty() ? word : line + ' ' + word;
    if (line.empty() || text_size(joined, scale, thickness).width <= max_width) {
      line = joined;
    } else {
      lines.push_back(line);
      line = word;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

double fitting_scale(const std::string& text, double scale, int thickness, int max_width,
                     double min_fraction) {
  const int width = text_size(text, scale, thickness).width;
  if (width <= max_width || width <= 0) return scale;
  // Text width is close to proportional to the scale; step down until it fits.
  double s = scale * max_width / width;
  while (s > min_fraction * scale && text_size(text, s, thickness).width > max_width) s *= 0.97;
  return std::max(s, min_fraction * scale);
}

void blend_mask(cv::Mat& dst, const cv::Mat& mask, Color color, double alpha) {
  const double c[3] = {static_cast<double>(color.b), static_cast<double>(color.g),
                       static_cast<double>(color.r)};
  for (int r = 0; r < dst.rows; ++r) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(r);
    cv::Vec3b* d = dst.ptr<cv::Vec3b>(r);
    for (int k = 0; k < dst.cols; ++k) {
      if (m[k] == 0) continue;
      const double a = alpha * m[k] / 255.0;
      for (int ch = 0; ch < 3; ++ch)
        d[k][ch] = cv::saturate_cast<std::uint8_t>(d[k][ch] + (c[ch] - d[k][ch]) * a);
    }
  }
}

void put_text(cv::Mat& img, double px, double py, const std::string& text, const TextStyle& style) {
  if (text.empty() || !finite2(px, py)) return;
  const cv::Size sz = text_size(text, style.scale, style.thickness);
  double ox = px, oy = py;
  if (style.h == HAlign::center)
    ox -= 0.5 * sz.width;
  else if (style.h == HAlign::right)
    ox -= sz.width;
  if (style.v == VAlign::top)
    oy += sz.height;
  else if (style.v == VAlign::middle)
    oy += 0.5 * sz.height;
  if (std::abs(ox) > 1e6 || std::abs(oy) > 1e6) return;
  cv::putText(img, text,
              cv::Point(static_cast<int>(std::lround(ox)), static_cast<int>(std::lround(oy))),
              kFont, style.scale, to_scalar(style.color), style.thickness, cv::LINE_AA);
}

}  // namespace detail

// ---- canvas --------------------------------------------------------------

Canvas::Canvas(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 16 || width > 16384 || height < 16 || height > 16384)
    throw ConfigError("canvas size: width and height must be in [16, 16384] px, got " +
                      std::to_string(width) + " x " + std::to_string(height));
  impl_->img = cv::Mat(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
}

Canvas::Canvas(const Canvas& other) : impl_(std::make_unique<Impl>()) {
  impl_->img = other.impl_->img.clone();
  impl_->panels = other.impl_->panels;
  impl_->svg = other.impl_->svg;
}

Canvas& Canvas::operator=(const Canvas& other) {
  if (this != &other) {
    if (!impl_) impl_ = std::make_unique<Impl>();
    impl_->img = other.impl_->img.clone();
    impl_->panels = other.impl_->panels;
    impl_->svg = other.impl_->svg;
  }
  return *this;
}

Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;
Canvas::~Canvas() = default;

int Canvas::width() const noexcept { return impl_->img.cols; }
int Canvas::height() const noexcept { return impl_->img.rows; }
int Canvas::panel_count() const noexcept { return static_cast<int>(impl_->panels.size()); }

Panel Canvas::panel(int index) {
  AUVPLAN_CHECK(index >= 0 && index < panel_count(),
                "panel index " << index << " out of range; the canvas has " << panel_count());
  return Panel(impl_.get(), index);
}

std::vector<PanelLayout> Canvas::layouts() const {
  std::vector<PanelLayout> out;
  for (const PanelState& p : impl_->panels) out.push_back(p.layout);
  return out;
}

Image Canvas::image() const { return detail::to_image(impl_->img); }

std::string Canvas::svg() const { return impl_->svg.document(width(), height()); }

Panel Canvas::add_panel(const PanelSpec& spec) {
  cv::Mat& img = impl_->img;
  const std::string who = "panel '" + spec.id + "'";
  PanelState st;
  st.spec = spec;
  st.layout.id = spec.id;

  // Data ranges and ticks per axis.
  const auto axis = [&](const AxisSpec& a, const char* key, double& lo, double& hi, Ticks& ticks) {
    if (!std::isfinite(a.lo) || !std::isfinite(a.hi))
      throw ConfigError(who + ": " + key + " range [" + std::to_string(a.lo) + ", " +
                        std::to_string(a.hi) + "] must be finite");
    lo = a.lo;
    hi = a.hi;
    widen(lo, hi);
    const Ticks all = nice_ticks(lo, hi, a.target_intervals);
    ticks.step = all.step;
    if (a.nice) {
      lo = all.values.front();
      hi = all.values.back();
      ticks = all;
    } else {
      const double eps = 1e-9 * all.step;
      for (double v : all.values)
        if (v >= lo - eps && v <= hi + eps) ticks.values.push_back(v);
    }
  };
  PanelLayout& L = st.layout;
  axis(spec.x, "x", L.x0, L.x1, st.xticks);
  axis(spec.y, "y", L.y0, L.y1, st.yticks);

  // Margins from the label sizes.
  int ytick_w = 0;
  if (spec.y.tick_labels)
    for (double v : st.yticks.values)
      ytick_w = std::max(
          ytick_w, detail::text_size(tick_label(spec.y, v, st.yticks.step), kTickScale, 1).width);
  int last_xtick_w = 0;
  if (spec.x.tick_labels && !st.xticks.values.empty())
    last_xtick_w = detail::text_size(tick_label(spec.x, st.xticks.values.back(), st.xticks.step),
                                     kTickScale, 1)
                       .width;
  const int ytitle_w = spec.y.title.empty() ? 0 : 22;
  const int left = 6 + ytitle_w + ytick_w + kTickLen + 5;
  const int bottom = kTickLen + (spec.x.tick_labels ? 18 : 0) + (spec.x.title.empty() ? 0 : 22) + 6;
  const int top = spec.title.empty() ? 10 : 32;
  const int right = std::max(14, last_xtick_w / 2 + 6) + std::max(0, spec.reserve_right);
  PixelRect plot{spec.cell.x + left, spec.cell.y + top, spec.cell.width - left - right,
                 spec.cell.height - top - bottom};
  if (plot.width < 24 || plot.height < 24)
    throw ConfigError(who + ": the cell of " + std::to_string(spec.cell.width) + " x " +
                      std::to_string(spec.cell.height) +
                      " px leaves no room for the plot after the axis margins; make it larger");

  // Equal aspect: shrink the longer side and centre the plot in its room.
  if (spec.equal_aspect) {
    const double ppu =
        std::min((plot.width - 1) / (L.x1 - L.x0), (plot.height - 1) / (L.y1 - L.y0));
    const int w = static_cast<int>(std::lround(ppu * (L.x1 - L.x0))) + 1;
    const int h = static_cast<int>(std::lround(ppu * (L.y1 - L.y0))) + 1;
    plot.x += (plot.width - w) / 2;
    plot.y += (plot.height - h) / 2;
    plot.width = w;
    plot.height = h;
  }
  L.plot = plot;
  st.clip = impl_->svg.clip_rect(plot.x, plot.y, plot.width, plot.height);
  Painter whole = whole_canvas(impl_.get());
  const cv::Rect clip(0, 0, img.cols, img.rows);
  AUVPLAN_CHECK(
      (cv::Rect(plot.x, plot.y, plot.width, plot.height) & clip).area() == plot.width * plot.height,
      who << ": the plot area lies outside the canvas; check the cell");

  // Grid at the interior ticks.
  const int xr = plot.x + plot.width - 1, yb = plot.y + plot.height - 1;
  const auto col = [&](double v) { return static_cast<int>(std::lround(L.to_pixel(v, L.y0).x())); };
  const auto row = [&](double v) { return static_cast<int>(std::lround(L.to_pixel(L.x0, v).y())); };
  if (spec.x.grid)
    for (double v : st.xticks.values) {
      const int c = col(v);
      if (c > plot.x && c < xr) hairline(whole, {c, plot.y}, {c, yb}, kGrid);
    }
  if (spec.y.grid)
    for (double v : st.yticks.values) {
      const int r = row(v);
      if (r > plot.y && r < yb) hairline(whole, {plot.x, r}, {xr, r}, kGrid);
    }
  cv::rectangle(img, {plot.x - 1, plot.y - 1}, {xr + 1, yb + 1}, detail::to_scalar(kFrame), 1,
                cv::LINE_8);
  impl_->svg.polygon(
      whole.vec(std::vector<Vector2d>{
          {plot.x - 1, plot.y - 1}, {xr + 1, plot.y - 1}, {xr + 1, yb + 1}, {plot.x - 1, yb + 1}}),
      FillStyle{kWhite, 0.0}, LineStyle{kFrame, 1}, "");

  // Ticks and tick labels; labels thin out when they would touch.
  const TextStyle tick_text{kText, kTickScale, 1, HAlign::center, VAlign::top};
  if (!st.xticks.values.empty()) {
    int widest = 0;
    for (double v : st.xticks.values)
      widest = std::max(
          widest, detail::text_size(tick_label(spec.x, v, st.xticks.step), kTickScale, 1).width);
    const double spacing = st.xticks.step * L.px_per_unit_x();
    const int every =
        std::max(1, static_cast<int>(std::ceil((widest + 10) / std::max(spacing, 1.0))));
    for (std::size_t i = 0; i < st.xticks.values.size(); ++i) {
      const double v = st.xticks.values[i];
      const int c = col(v);
      hairline(whole, {c, yb + 1}, {c, yb + 1 + kTickLen}, kFrame);
      // Labels on multiples of `every` steps so that 0 keeps its label.
      const long k = std::lround(v / st.xticks.step);
      if (spec.x.tick_labels && k % every == 0)
        paint_text(whole, c, yb + kTickLen + 5, tick_label(spec.x, v, st.xticks.step), tick_text);
    }
  }
  {
    const double spacing = st.yticks.step * L.px_per_unit_y();
    const int every = std::max(1, static_cast<int>(std::ceil(20.0 / std::max(spacing, 1.0))));
    TextStyle ys = tick_text;
    ys.h = HAlign::right;
    ys.v = VAlign::middle;
    for (double v : st.yticks.values) {
      const int r = row(v);
      hairline(whole, {plot.x - 1 - kTickLen, r}, {plot.x - 1, r}, kFrame);
      const long k = std::lround(v / st.yticks.step);
      if (spec.y.tick_labels && k % every == 0)
        paint_text(whole, plot.x - kTickLen - 5, r, tick_label(spec.y, v, st.yticks.step), ys);
    }
  }

  // Axis titles and the panel title.
  const double cx = plot.x + 0.5 * (plot.width - 1);
  if (!spec.x.title.empty()) {
    const int base = yb + kTickLen + (spec.x.tick_labels ? 18 : 0) + 20;
    paint_text(whole, cx, base, spec.x.title,
               TextStyle{kText, kAxisTitleScale, 1, HAlign::center, VAlign::bottom});
  }
  st.base = img(cv::Rect(plot.x, plot.y, plot.width, plot.height)).clone();
  impl_->panels.push_back(st);
  if (!spec.y.title.empty()) {
    const double x = plot.x - kTickLen - 5 - ytick_w - 13;
    vertical_text(x, plot.y + 0.5 * (plot.height - 1), spec.y.title,
                  TextStyle{kText, kAxisTitleScale, 1, HAlign::center, VAlign::middle});
  }
  if (!spec.title.empty()) {
    // Centred on the plot, so it fits twice the plot's narrower distance to a cell edge.
    const double room = 2.0 * std::min(cx - spec.cell.x, spec.cell.x + spec.cell.width - cx) - 8;
    const double scale =
        detail::fitting_scale(spec.title, kPanelTitleScale, 1, static_cast<int>(room));
    paint_text(whole, cx, plot.y - 11, spec.title,
               TextStyle{kText, scale, 1, HAlign::center, VAlign::bottom});
  }
  return Panel(impl_.get(), panel_count() - 1);
}

void Canvas::title(const std::string& text) {
  Painter whole = whole_canvas(impl_.get());
  const int room = width() - 16;
  // Shrunk to fit, a bold stroke fills the letters in, so a long title is drawn thin; one too
  // long even at the smallest readable size goes on two lines (the title band holds two).
  const bool fits = detail::text_size(text, kFigureTitleScale, 2).width <= room;
  const int thickness = fits ? 2 : 1;
  const double scale = detail::fitting_scale(text, kFigureTitleScale, thickness, room);
  if (detail::text_size(text, scale, thickness).width <= room) {
    paint_text(whole, 0.5 * width(), 26, text,
               TextStyle{kText, scale, thickness, HAlign::center, VAlign::bottom});
    return;
  }
  constexpr double kTwoLineScale = 0.5;
  std::vector<std::string> lines = detail::wrap_text(text, kTwoLineScale, 1, room);
  if (lines.size() > 2) {  // the rest runs on in the second line, past the edge if need be
    for (std::size_t i = 2; i < lines.size(); ++i) lines[1] += ' ' + lines[i];
    lines.resize(2);
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
    paint_text(whole, 0.5 * width(), 19 + 19 * static_cast<double>(i), lines[i],
               TextStyle{kText, kTwoLineScale, 1, HAlign::center, VAlign::bottom});
}

void Canvas::text(double px, double py, const std::string& text, const TextStyle& style) {
  Painter whole = whole_canvas(impl_.get());
  paint_text(whole, px, py, text, style);
}

void Canvas::vertical_text(double px, double py, const std::string& text, const TextStyle& style) {
  if (text.empty() || !finite2(px, py)) return;
  int base = 0;
  const cv::Size sz = detail::text_size(text, style.scale, style.thickness, &base);
  // Render upright into a mask, rotate it, then blend it in.
  cv::Mat mask(sz.height + base + 4, sz.width + 4, CV_8U, cv::Scalar(0));
  cv::putText(mask, text, cv::Point(2, sz.height + 2), kFont, style.scale, cv::Scalar(255),
              style.thickness, cv::LINE_AA);
  cv::Mat rot;
  cv::rotate(mask, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect dst(static_cast<int>(std::lround(px - 0.5 * rot.cols)),
                     static_cast<int>(std::lround(py - 0.5 * rot.rows)), rot.cols, rot.rows);
  const cv::Rect vis = dst & cv::Rect(0, 0, width(), height());
  if (vis.area() == 0) return;
  cv::Mat d = impl_->img(vis);
  const cv::Mat m = rot(cv::Rect(vis.x - dst.x, vis.y - dst.y, vis.width, vis.height));
  detail::blend_mask(d, m, style.color, 1.0);
  impl_->svg.text(
      px + 0.5, py + 0.5, text,
      TextStyle{style.color, style.scale, style.thickness, HAlign::center, VAlign::middle},
      sz.height, sz.width, true);
}

void Canvas::colorbar(const PixelRect& area, Colormap map, double lo, double hi,
                      const std::string& label, double lighten) {
  cv::Mat& img = impl_->img;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  widen(lo, hi);
  const cv::Rect bar =
      cv::Rect(area.x + 6, area.y, 14, area.height) & cv::Rect(0, 0, img.cols, img.rows);
  if (bar.height < 8 || bar.width < 4) return;
  // Gradient, high values on top.
  for (int r = 0; r < bar.height; ++r) {
    const double t = 1.0 - static_cast<double>(r) / (bar.height - 1);
    const cv::Vec3b c = detail::to_vec3b(viz::lighten(colormap(map, t), lighten));
    for (int k = 0; k < bar.width; ++k) img.at<cv::Vec3b>(bar.y + r, bar.x + k) = c;
  }
  impl_->svg.image(bar.x, bar.y, bar.width, bar.height,
                   encode_png(detail::to_image(img(bar).clone())), "");
  cv::rectangle(img, {bar.x - 1, bar.y - 1}, {bar.x + bar.width, bar.y + bar.height},
                detail::to_scalar(kFrame), 1, cv::LINE_8);
  Painter whole = whole_canvas(impl_.get());
  impl_->svg.polygon(whole.vec(std::vector<Vector2d>{{bar.x - 1, bar.y - 1},
                                                     {bar.x + bar.width, bar.y - 1},
                                                     {bar.x + bar.width, bar.y + bar.height},
                                                     {bar.x - 1, bar.y + bar.height}}),
                     FillStyle{kWhite, 0.0}, LineStyle{kFrame, 1}, "");
  // Ticks inside the range only.
  const Ticks all = nice_ticks(lo, hi, std::clamp(bar.height / 50, 2, 10));
  const TextStyle ts{kText, kTickScale, 1, HAlign::left, VAlign::middle};
  int widest = 0;
  const int xr = bar.x + bar.width;
  for (double v : all.values) {
    if (v < lo - 1e-9 * all.step || v > hi + 1e-9 * all.step) continue;
    const int r = bar.y + static_cast<int>(std::lround((hi - v) / (hi - lo) * (bar.height - 1)));
    hairline(whole, {xr, r}, {xr + kTickLen, r}, kFrame);
    const std::string s = format_tick(v, all.step);
    widest = std::max(widest, detail::text_size(s, kTickScale, 1).width);
    paint_text(whole, xr + kTickLen + 3, r, s, ts);
  }
  vertical_text(xr + kTickLen + 3 + widest + 13, bar.y + 0.5 * bar.height, label,
                TextStyle{kText, kAxisTitleScale, 1, HAlign::center, VAlign::middle});
}

void Canvas::fill_rect(const PixelRect& rect, const FillStyle& fill, const LineStyle& edge) {
  Painter whole = whole_canvas(impl_.get());
  const std::vector<Vector2d> pts{{rect.x, rect.y},
                                  {rect.x + rect.width - 1, rect.y},
                                  {rect.x + rect.width - 1, rect.y + rect.height - 1},
                                  {rect.x, rect.y + rect.height - 1}};
  draw_polygon(whole, pts, fill, edge);
}

// ---- panel ---------------------------------------------------------------

namespace {

struct Local {
  Painter p;  // the plot area, clipped to it in both the raster and the vector twin
  PanelLayout L;
  Vector2d px(double x, double y) const {
    const Vector2d q = L.to_pixel(x, y);
    return {q.x() - L.plot.x, q.y() - L.plot.y};
  }
};

Local local(Canvas::Impl* impl, int index) {
  const PanelState& st = impl->panels[static_cast<std::size_t>(index)];
  const PanelLayout& L = st.layout;
  return Local{Painter{impl->img(cv::Rect(L.plot.x, L.plot.y, L.plot.width, L.plot.height)),
                       &impl->svg, Vector2d(L.plot.x, L.plot.y), st.clip},
               L};
}

// Splits the points into gap-free runs (in local pixels) at non-finite entries.
std::vector<std::vector<Vector2d>> runs(const Local& lc, std::span<const double> x,
                                        std::span<const double> y) {
  AUVPLAN_CHECK(x.size() == y.size(),
                "x and y differ in length: " << x.size() << " vs " << y.size());
  std::vector<std::vector<Vector2d>> out(1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (finite2(x[i], y[i])) {
      out.back().push_back(lc.px(x[i], y[i]));
    } else if (!out.back().empty()) {
      out.emplace_back();
    }
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

}  // namespace

const PanelLayout& Panel::layout() const {
  return impl_->panels[static_cast<std::size_t>(index_)].layout;
}

void Panel::polyline(std::span<const double> x, std::span<const double> y, const LineStyle& style) {
  Local lc = local(impl_, index_);
  for (const auto& run : runs(lc, x, y)) draw_run(lc.p, run, style);
}

void Panel::colored_polyline(std::span<const double> x, std::span<const double> y,
                             std::span<const double> v, Colormap map, double lo, double hi,
                             int width, bool outline) {
  AUVPLAN_CHECK(v.size() == x.size(),
                "values differ in length from the points: " << v.size() << " vs " << x.size());
  Local lc = local(impl_, index_);
  if (outline)
    for (const auto& run : runs(lc, x, y))
      draw_run(lc.p, run, LineStyle{Color{40, 40, 40}, width + 2});
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    if (!finite2(x[i], y[i]) || !finite2(x[i + 1], y[i + 1])) continue;
    const double mid = 0.5 * (v[i] + v[i + 1]);
    const Color c = std::isfinite(mid) ? colormap(map, mid, lo, hi) : kNoData;
    draw_segment(lc.p, lc.px(x[i], y[i]), lc.px(x[i + 1], y[i + 1]), c, width);
  }
}

void Panel::scatter(std::span<const double> x, std::span<const double> y, Marker m, double size,
                    Color fill, Color edge) {
  AUVPLAN_CHECK(x.size() == y.size(),
                "x and y differ in length: " << x.size() << " vs " << y.size());
  Local lc = local(impl_, index_);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (finite2(x[i], y[i])) draw_marker(lc.p, lc.px(x[i], y[i]), m, size, fill, edge);
}

void Panel::marker(double x, double y, Marker m, double size, Color fill, Color edge) {
  if (!finite2(x, y)) return;
  Local lc = local(impl_, index_);
  draw_marker(lc.p, lc.px(x, y), m, size, fill, edge);
}

void Panel::circle(double cx, double cy, double r, const FillStyle& fill, const LineStyle& edge) {
  if (!finite2(cx, cy) || !(r > 0.0) || !std::isfinite(r)) return;
  Local lc = local(impl_, index_);
  const double rx = r * lc.L.px_per_unit_x(), ry = r * lc.L.px_per_unit_y();
  // A polygon fine enough that its chords stay under a quarter pixel off the ellipse.
  const int n =
      std::clamp(static_cast<int>(std::ceil(kPi * std::sqrt(std::max(rx, ry) / 0.5))) * 4, 24, 720);
  const Vector2d c = lc.px(cx, cy);
  std::vector<Vector2d> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    pts.emplace_back(c.x() + rx * std::cos(a), c.y() - ry * std::sin(a));
  }
  draw_polygon(lc.p, pts, fill, edge);
}

void Panel::rect(double x0, double y0, double x1, double y1, const FillStyle& fill,
                 const LineStyle& edge) {
  if (!finite2(x0, y0) || !finite2(x1, y1)) return;
  Local lc = local(impl_, index_);
  draw_polygon(lc.p, {lc.px(x0, y0), lc.px(x1, y0), lc.px(x1, y1), lc.px(x0, y1)}, fill, edge);
}

void Panel::polygon(std::span<const double> x, std::span<const double> y, const FillStyle& fill,
                    const LineStyle& edge) {
  AUVPLAN_CHECK(x.size() == y.size(),
                "x and y differ in length: " << x.size() << " vs " << y.size());
  Local lc = local(impl_, index_);
  std::vector<Vector2d> pts;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (finite2(x[i], y[i])) pts.push_back(lc.px(x[i], y[i]));
  draw_polygon(lc.p, pts, fill, edge);
}

void Panel::band(std::span<const double> x, std::span<const double> lo, std::span<const double> hi,
                 const FillStyle& fill) {
  AUVPLAN_CHECK(lo.size() == x.size() && hi.size() == x.size(),
                "band bounds differ in length from x: " << lo.size() << ", " << hi.size() << " vs "
                                                        << x.size());
  Local lc = local(impl_, index_);
  // One polygon per gap-free run: along the upper edge, back along the lower.
  std::size_t i = 0;
  while (i < x.size()) {
    while (i < x.size() && !(std::isfinite(x[i]) && finite2(lo[i], hi[i]))) ++i;
    std::size_t j = i;
    while (j < x.size() && std::isfinite(x[j]) && finite2(lo[j], hi[j])) ++j;
    if (j - i >= 2) {
      std::vector<Vector2d> pts;
      for (std::size_t k = i; k < j; ++k) pts.push_back(lc.px(x[k], hi[k]));
      for (std::size_t k = j; k-- > i;) pts.push_back(lc.px(x[k], lo[k]));
      draw_polygon(lc.p, pts, fill, LineStyle{kBlack, 0});
    }
    i = j;
  }
}

void Panel::hline(double y, const LineStyle& style) {
  if (!std::isfinite(y)) return;
  Local lc = local(impl_, index_);
  draw_run(lc.p, {lc.px(lc.L.x0, y), lc.px(lc.L.x1, y)}, style);
}

void Panel::vline(double x, const LineStyle& style) {
  if (!std::isfinite(x)) return;
  Local lc = local(impl_, index_);
  draw_run(lc.p, {lc.px(x, lc.L.y0), lc.px(x, lc.L.y1)}, style);
}

void Panel::text(double x, double y, const std::string& s, const TextStyle& style, double dx,
                 double dy) {
  if (!finite2(x, y)) return;
  const Vector2d p = layout().to_pixel(x, y);
  Painter whole = whole_canvas(impl_);
  paint_text(whole, p.x() + dx, p.y() + dy, s, style);
}

void Panel::heatmap(double x0, double x1, double y0, double y1, const Eigen::MatrixXd& values,
                    Colormap map, double lo, double hi, double alpha) {
  AUVPLAN_CHECK(values.rows() >= 2 && values.cols() >= 2 && x1 > x0 && y1 > y0,
                "heat map needs >= 2 x 2 nodes over a non-empty rectangle, got "
                    << values.rows() << " x " << values.cols());
  if (alpha <= 0.0) return;
  Local lc = local(impl_, index_);
  cv::Mat& roi = lc.p.roi;
  widen(lo, hi);
  const double a = std::min(alpha, 1.0);
  std::array<cv::Vec3b, 256> lut;
  for (int i = 0; i < 256; ++i)
    lut[static_cast<std::size_t>(i)] = detail::to_vec3b(colormap(map, i / 255.0));
  const cv::Vec3b nodata = detail::to_vec3b(kNoData);
  const Eigen::Index nx = values.cols(), ny = values.rows();
  // Per pixel: data point, fractional node index, bilinear value, colour.
  for (int r = 0; r < roi.rows; ++r) {
    const double y = lc.L.to_data(0, lc.L.plot.y + r).y();
    const double fy = (y - y0) / (y1 - y0) * static_cast<double>(ny - 1);
    if (fy < -1e-9 || fy > static_cast<double>(ny - 1) + 1e-9) continue;
    const Eigen::Index i = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(fy), 0, ny - 2);
    const double wy = std::clamp(fy - static_cast<double>(i), 0.0, 1.0);
    cv::Vec3b* row = roi.ptr<cv::Vec3b>(r);
    for (int k = 0; k < roi.cols; ++k) {
      const double x = lc.L.to_data(lc.L.plot.x + k, 0).x();
      const double fx = (x - x0) / (x1 - x0) * static_cast<double>(nx - 1);
      if (fx < -1e-9 || fx > static_cast<double>(nx - 1) + 1e-9) continue;
      const Eigen::Index j = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(fx), 0, nx - 2);
      const double wx = std::clamp(fx - static_cast<double>(j), 0.0, 1.0);
      const double v = (1 - wy) * ((1 - wx) * values(i, j) + wx * values(i, j + 1)) +
                       wy * ((1 - wx) * values(i + 1, j) + wx * values(i + 1, j + 1));
      cv::Vec3b c = nodata;
      if (std::isfinite(v)) {
        const double t = std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
        c = lut[static_cast<std::size_t>(std::lround(t * 255.0))];
      }
      for (int ch = 0; ch < 3; ++ch)
        row[k][ch] = cv::saturate_cast<std::uint8_t>(row[k][ch] + (c[ch] - row[k][ch]) * a);
    }
  }
  // A heat map is background for legend placement; the vector twin embeds its pixels.
  impl_->panels[static_cast<std::size_t>(index_)].base = roi.clone();
  impl_->svg.image(lc.L.plot.x, lc.L.plot.y, roi.cols, roi.rows,
                   encode_png(detail::to_image(roi.clone())), lc.p.clip);
}

void Panel::contour(double x0, double x1, double y0, double y1, const Eigen::MatrixXd& values,
                    double level, const LineStyle& style) {
  AUVPLAN_CHECK(values.rows() >= 2 && values.cols() >= 2 && x1 > x0 && y1 > y0,
                "contour needs >= 2 x 2 nodes over a non-empty rectangle, got "
                    << values.rows() << " x " << values.cols());
  if (!std::isfinite(level) || style.width <= 0) return;
  Local lc = local(impl_, index_);
  const Eigen::Index nx = values.cols(), ny = values.rows();
  const double dx = (x1 - x0) / static_cast<double>(nx - 1),
               dy = (y1 - y0) / static_cast<double>(ny - 1);
  // Crossing on the edge between nodes (xa, ya, va) and (xb, yb, vb).
  const auto cross = [&](double xa, double ya, double va, double xb, double yb, double vb) {
    const double s = (level - va) / (vb - va);
    return lc.px(xa + s * (xb - xa), ya + s * (yb - ya));
  };
  for (Eigen::Index i = 0; i + 1 < ny; ++i) {
    for (Eigen::Index j = 0; j + 1 < nx; ++j) {
      const double v00 = values(i, j), v10 = values(i, j + 1), v01 = values(i + 1, j),
                   v11 = values(i + 1, j + 1);
      if (!(std::isfinite(v00) && std::isfinite(v10) && std::isfinite(v01) && std::isfinite(v11)))
        continue;
      const bool a00 = v00 >= level, a10 = v10 >= level, a01 = v01 >= level, a11 = v11 >= level;
      if (a00 == a10 && a10 == a01 && a01 == a11) continue;
      const double xa = x0 + j * dx, xb = xa + dx, ya = y0 + i * dy, yb = ya + dy;
      // Edges: 0 bottom (00-10), 1 right (10-11), 2 top (01-11), 3 left (00-01).
      std::array<Vector2d, 4> e;
      std::array<bool, 4> has{a00 != a10, a10 != a11, a01 != a11, a00 != a01};
      if (has[0]) e[0] = cross(xa, ya, v00, xb, ya, v10);
      if (has[1]) e[1] = cross(xb, ya, v10, xb, yb, v11);
      if (has[2]) e[2] = cross(xa, yb, v01, xb, yb, v11);
      if (has[3]) e[3] = cross(xa, ya, v00, xa, yb, v01);
      const int count = has[0] + has[1] + has[2] + has[3];
      if (count == 2) {
        int k0 = -1, k1 = -1;
        for (int k = 0; k < 4; ++k)
          if (has[static_cast<std::size_t>(k)]) (k0 < 0 ? k0 : k1) = k;
        draw_segment(lc.p, e[static_cast<std::size_t>(k0)], e[static_cast<std::size_t>(k1)],
                     style.color, style.width);
      } else if (count == 4) {
        // Saddle: cut off the corners lying on the other side from the cell mean.
        const bool centre = 0.25 * (v00 + v10 + v01 + v11) >= level;
        if (a00 != centre) draw_segment(lc.p, e[3], e[0], style.color, style.width);
        if (a10 != centre) draw_segment(lc.p, e[0], e[1], style.color, style.width);
        if (a11 != centre) draw_segment(lc.p, e[1], e[2], style.color, style.width);
        if (a01 != centre) draw_segment(lc.p, e[2], e[3], style.color, style.width);
      }
    }
  }
}

void Panel::note(const std::string& s) {
  const PanelLayout& L = layout();
  Painter whole = whole_canvas(impl_);
  paint_text(whole, L.plot.x + 0.5 * L.plot.width, L.plot.y + 0.5 * L.plot.height, s,
             TextStyle{kNote, 0.55, 1, HAlign::center, VAlign::middle});
}

namespace {

constexpr int kLegendRow = 18, kLegendPad = 6, kLegendSample = 26, kLegendInset = 6;
constexpr int kLegendFrame = kLegendPad + kLegendSample + 6 + kLegendPad + 2;  // less the text

/// A legend's labels broken into lines that fit a plot area, and its box size.
struct LegendLayout {
  std::vector<std::vector<std::string>> lines;  // per entry
  int width = 0, height = 0;
};

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, int plot_width) {
  const int max_text = std::max(40, plot_width - 2 * kLegendInset - kLegendFrame);
  LegendLayout out;
  int widest = 0, rows = 0;
  for (const LegendEntry& e : entries) {
    out.lines.push_back(detail::wrap_text(e.label, kTickScale, 1, max_text));
    for (const std::string& l : out.lines.back())
      widest = std::max(widest, detail::text_size(l, kTickScale, 1).width);
    rows += static_cast<int>(out.lines.back().size());
  }
  out.width = kLegendFrame + widest;
  out.height = kLegendPad + kLegendRow * rows + 2;
  return out;
}

}  // namespace

int legend_height(const std::vector<LegendEntry>& entries, int plot_width) {
  return entries.empty() ? 0 : layout_legend(entries, plot_width).height;
}

void Panel::legend(const std::vector<LegendEntry>& entries, Corner corner) {
  if (entries.empty()) return;
  Local lc = local(impl_, index_);
  const cv::Mat& roi = lc.p.roi;
  constexpr int kRow = kLegendRow, kPad = kLegendPad, kSample = kLegendSample,
                kInset = kLegendInset;
  // Labels wider than the panel allows wrap at spaces, one row per line.
  const LegendLayout legend = layout_legend(entries, roi.cols);
  const std::vector<std::vector<std::string>>& lines = legend.lines;
  const int w = legend.width, h = legend.height;
  const auto place = [&](Corner c) {
    const bool right = c == Corner::top_right || c == Corner::bottom_right;
    const bool bottom = c == Corner::bottom_left || c == Corner::bottom_right;
    return cv::Rect(right ? roi.cols - kInset - w : kInset, bottom ? roi.rows - kInset - h : kInset,
                    w, h);
  };
  // `best`: the corner whose box hides the fewest pixels drawn since the panel's base.
  if (corner == Corner::best) {
    const cv::Mat& base = impl_->panels[static_cast<std::size_t>(index_)].base;
    long best_ink = std::numeric_limits<long>::max();
    for (Corner c :
         {Corner::top_right, Corner::top_left, Corner::bottom_right, Corner::bottom_left}) {
      const cv::Rect box = place(c) & cv::Rect(0, 0, roi.cols, roi.rows);
      long ink = 0;
      for (int r = box.y; r < box.y + box.height; ++r)
        for (int k = box.x; k < box.x + box.width; ++k)
          if (roi.at<cv::Vec3b>(r, k) != base.at<cv::Vec3b>(r, k)) ++ink;
      if (ink < best_ink) {
        best_ink = ink;
        corner = c;
      }
    }
  }
  const cv::Rect box = place(corner);
  const std::vector<Vector2d> frame{{box.x, box.y},
                                    {box.x + box.width - 1, box.y},
                                    {box.x + box.width - 1, box.y + box.height - 1},
                                    {box.x, box.y + box.height - 1}};
  draw_polygon(lc.p, frame, FillStyle{kWhite, 0.88}, LineStyle{Color{190, 190, 190}, 1});
  const auto row_y = [&](int r) { return box.y + kPad + kRow * (r + 0.5) - 2; };
  int row = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cy = row_y(row);  // the sample sits on the label's first line
    const double sx = box.x + kPad;
    switch (e.kind) {
      case LegendKind::line:
        draw_run(lc.p, {{sx, cy}, {sx + kSample, cy}},
                 LineStyle{e.color, std::max(1, e.width), e.dash});
        break;
      case LegendKind::marker:
        draw_marker(lc.p, {sx + 0.5 * kSample, cy}, e.marker, 10, e.color, Color{40, 40, 40});
        break;
      case LegendKind::patch:
        draw_polygon(lc.p,
                     {{sx + 3, cy - 5},
                      {sx + kSample - 3, cy - 5},
                      {sx + kSample - 3, cy + 5},
                      {sx + 3, cy + 5}},
                     FillStyle{e.color, e.alpha}, LineStyle{e.color, 1});
        break;
    }
    for (const std::string& l : lines[i])
      paint_text(lc.p, sx + kSample + 6, row_y(row++), l,
                 TextStyle{kText, kTickScale, 1, HAlign::left, VAlign::middle});
  }
}

PixelRect Panel::colorbar_slot(int index) const {
  const PanelLayout& L = layout();
  return PixelRect{L.plot.x + L.plot.width + 12 + index * kColorbarSlot, L.plot.y,
                   kColorbarSlot - 12, L.plot.height};
}

}  // namespace auvplan::viz
