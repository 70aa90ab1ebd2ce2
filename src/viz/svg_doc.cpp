#include "viz/svg_doc.hpp"

#include <cmath>
#include <cstdio>

namespace auvplan::viz::detail {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
  std::string s(buf);
  // Trailing zeros carry nothing: "12.50" -> "12.5", "3.00" -> "3".
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string rgb(Color c) {
  return "rgb(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string points(const std::vector<Eigen::Vector2d>& pts) {
  std::string s;
  for (const Eigen::Vector2d& p : pts) s += (s.empty() ? "" : " ") + num(p.x()) + "," + num(p.y());
  return s;
}

// The raster's dash lengths (src/viz/plot.cpp, draw_run).
std::string stroke(const LineStyle& style) {
  if (style.width <= 0) return " stroke=\"none\"";
  std::string s = " stroke=\"" + rgb(style.color) + "\" stroke-width=\"" + num(style.width) +
                  "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  const double w = std::max(1.0, 0.8 * style.width);
  if (style.dash == LineDash::dashed)
    s += " stroke-dasharray=\"" + num(8.0 * w) + "," + num(5.0 * w) + "\"";
  else if (style.dash == LineDash::dotted)
    s += " stroke-dasharray=\"" + num(1.5 * w) + "," + num(3.5 * w) + "\"";
  return s;
}

std::string fill_attr(const FillStyle& fill) {
  if (fill.alpha <= 0.0) return " fill=\"none\"";
  std::string s = " fill=\"" + rgb(fill.color) + "\"";
  if (fill.alpha < 1.0) s += " fill-opacity=\"" + num(fill.alpha) + "\"";
  return s;
}

std::string clip_attr(const std::string& clip) {
  return clip.empty() ? "" : " clip-path=\"url(#" + clip + ")\"";
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n =
        (static_cast<std::uint32_t>(bytes[i]) << 16) |
        (i + 1 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 1]) << 8 : 0) |
        (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

}  // namespace

std::string SvgDoc::clip_rect(double x, double y, double w, double h) {
  const std::string id = "clip" + std::to_string(clips_++);
  body_ += "<clipPath id=\"" + id + "\"><rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" +
           num(w) + "\" height=\"" + num(h) + "\"/></clipPath>\n";
  return id;
}

void SvgDoc::polyline(const std::vector<Eigen::Vector2d>& pts, const LineStyle& style,
                      const std::string& clip) {
  if (style.width <= 0 || pts.empty()) return;
  if (pts.size() == 1) {
    circle(pts[0], 0.5 * style.width + 0.7, FillStyle{style.color, 1.0}, LineStyle{kBlack, 0},
           clip);
    return;
  }
  body_ += "<polyline points=\"" + points(pts) + "\" fill=\"none\"" + stroke(style) +
           clip_attr(clip) + "/>\n";
}

void SvgDoc::polygon(const std::vector<Eigen::Vector2d>& pts, const FillStyle& fill,
                     const LineStyle& edge, const std::string& clip) {
  if (pts.size() < 3 || (fill.alpha <= 0.0 && edge.width <= 0)) return;
  body_ += "<polygon points=\"" + points(pts) + "\"" + fill_attr(fill) + stroke(edge) +
           clip_attr(clip) + "/>\n";
}

void SvgDoc::circle(const Eigen::Vector2d& c, double r, const FillStyle& fill,
                    const LineStyle& edge, const std::string& clip) {
  if (!(r > 0.0) || (fill.alpha <= 0.0 && edge.width <= 0)) return;
  body_ += "<circle cx=\"" + num(c.x()) + "\" cy=\"" + num(c.y()) + "\" r=\"" + num(r) + "\"" +
           fill_attr(fill) + stroke(edge) + clip_attr(clip) + "/>\n";
}

void SvgDoc::text(double x, double y, const std::string& text, const TextStyle& style,
                  double cap_height, double width, bool rotate) {
  if (text.empty()) return;
  const char* anchor = style.h == HAlign::left     ? "start"
                       : style.h == HAlign::center ? "middle"
                                                   : "end";
  // The raster anchors on the cap height: top puts the caps' top at y, middle centres them.
  const double shift = style.v == VAlign::top      ? cap_height
                       : style.v == VAlign::middle ? 0.5 * cap_height
                                                   : 0.0;
  std::string where = " x=\"" + num(x) + "\" y=\"" + num(y + shift) + "\"";
  if (rotate)
    where = " x=\"0\" y=\"" + num(shift) + "\" transform=\"translate(" + num(x) + "," + num(y) +
            ") rotate(-90)\"";
  // A sans-serif face whose caps are ~0.72 of its size matches the raster's cap height.
  body_ += "<text" + where + " font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\"" +
           " font-size=\"" + num(cap_height / 0.72) + "\" textLength=\"" + num(width) +
           "\" lengthAdjust=\"spacingAndGlyphs\" text-anchor=\"" + anchor + "\"" +
           (style.thickness >= 2 ? " font-weight=\"bold\"" : "") + " fill=\"" + rgb(style.color) +
           "\">" + escape(text) + "</text>\n";
}

void SvgDoc::image(double x, double y, int w, int h, const std::vector<std::uint8_t>& png,
                   const std::string& clip) {
  body_ += "<image x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + std::to_string(w) +
           "\" height=\"" + std::to_string(h) + "\" preserveAspectRatio=\"none\"" +
           clip_attr(clip) + " href=\"data:image/png;base64," + base64(png) + "\"/>\n";
}

std::string SvgDoc::document(int width, int height) const {
  const std::string w = std::to_string(width), h = std::to_string(height);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n" + "<rect width=\"" +
         w + "\" height=\"" + h + "\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

}  // namespace auvplan::viz::detail
