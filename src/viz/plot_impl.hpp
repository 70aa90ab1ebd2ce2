#pragma once
// Internal: the state behind Canvas and Panel, and the raster helpers shared by
// the figure and video code.

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "auvplan/viz/plot.hpp"
#include "viz/svg_doc.hpp"

namespace auvplan::viz {

struct PanelState {
  PanelSpec spec;
  PanelLayout layout;
  Ticks xticks, yticks;
  // The plot area as it was before any data was drawn (white and grid, or a
  // heat map): legends placed at Corner::best avoid pixels that differ from it.
  // Replaced, never written in place, so canvas copies may share it.
  cv::Mat base;
  std::string clip;  // id of the plot area's clip path in the vector twin
};

struct Canvas::Impl {
  cv::Mat img;  // CV_8UC3, BGR
  std::vector<PanelState> panels;
  detail::SvgDoc svg;  // the same drawing as vector shapes
};

namespace detail {

struct CanvasAccess {
  static const cv::Mat& mat(const Canvas& canvas) { return canvas.impl_->img; }
};

/// Fractional bits of the fixed-point coordinates given to OpenCV's drawing.
inline constexpr int kShift = 4;
inline constexpr double kScale = 1 << kShift;

/// Fixed-point pixel coordinates; clamped to +-1e6 px so that fills of shapes
/// reaching far outside the image cannot overflow (lines are clipped before).
inline cv::Point fixed(double px, double py) {
  const auto f = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, -1e6, 1e6) * kScale));
  };
  return {f(px), f(py)};
}

/// Width and height (above the baseline) of text, and the descent below it.
cv::Size text_size(const std::string& text, double scale, int thickness, int* baseline = nullptr);

/// `text` broken at spaces into lines no wider than max_width px (greedy); a word wider
/// than max_width stays whole on its own line.
std::vector<std::string> wrap_text(const std::string& text, double scale, int thickness,
                                   int max_width);

/// The largest scale <= `scale` at which `text` is at most max_width px wide, but no less
/// than min_fraction * scale (below that it would be unreadable; it overflows instead).
double fitting_scale(const std::string& text, double scale, int thickness, int max_width,
                     double min_fraction = 0.55);

/// Blends `color` into dst with opacity alpha * mask / 255 per pixel.
/// dst is CV_8UC3, mask CV_8U of the same size.
void blend_mask(cv::Mat& dst, const cv::Mat& mask, Color color, double alpha);

/// Text anchored at (px, py) on img, per the style's alignment.
void put_text(cv::Mat& img, double px, double py, const std::string& text, const TextStyle& style);

}  // namespace detail
}  // namespace auvplan::viz
