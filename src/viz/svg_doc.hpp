#pragma once
// Internal: the vector twin of a Canvas. Every drawing call of the plotting layer that
// paints pixels also appends the same shape here, in canvas pixel coordinates, so each
// figure can be written as SVG (for papers) beside its PNG. Numbers are printed with two
// decimals, so the text is deterministic and a hundredth of a pixel exact.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/viz/plot.hpp"

namespace auvplan::viz::detail {

class SvgDoc {
 public:
  /// A clip rectangle (a panel's plot area); returns its id for the calls below.
  std::string clip_rect(double x, double y, double w, double h);

  /// Stroked open polyline (one point: a dot of the line's width).
  void polyline(const std::vector<Eigen::Vector2d>& pts, const LineStyle& style,
                const std::string& clip);
  /// Filled and/or stroked closed polygon.
  void polygon(const std::vector<Eigen::Vector2d>& pts, const FillStyle& fill,
               const LineStyle& edge, const std::string& clip);
  void circle(const Eigen::Vector2d& c, double r, const FillStyle& fill, const LineStyle& edge,
              const std::string& clip);
  /// Text with the raster's anchor rules, `cap_height` and `width` its size in the raster
  /// font (px), so the vector text takes the place the pixels took; `rotate` draws it
  /// reading bottom to top.
  void text(double x, double y, const std::string& text, const TextStyle& style, double cap_height,
            double width, bool rotate);
  /// A raster patch (heat maps, colour bars) as an embedded PNG.
  void image(double x, double y, int w, int h, const std::vector<std::uint8_t>& png,
             const std::string& clip);

  /// The whole document.
  std::string document(int width, int height) const;

 private:
  std::string body_;
  int clips_ = 0;
};

}  // namespace auvplan::viz::detail
