#include "auvplan/viz/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace auvplan::viz {

namespace {

// OpenCV's 256-entry table of a scale (cv::applyColorMap on the ramp 0..255),
// converted from B, G, R once on first use.
using Table = std::array<Color, 256>;

Table opencv_table(int cv_map) {
  cv::Mat ramp(256, 1, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(i) = static_cast<std::uint8_t>(i);
  cv::Mat bgr;
  cv::applyColorMap(ramp, bgr, cv_map);
  Table table;
  for (int i = 0; i < 256; ++i) {
    const cv::Vec3b c = bgr.at<cv::Vec3b>(i);
    table[static_cast<std::size_t>(i)] = Color{c[2], c[1], c[0]};
  }
  return table;
}

const Table& table_of(Colormap map) {
  static const Table viridis = opencv_table(cv::COLORMAP_VIRIDIS);
  static const Table magma = opencv_table(cv::COLORMAP_MAGMA);
  return map == Colormap::viridis ? viridis : magma;
}

// matplotlib's "tab10" qualitative palette.
constexpr std::array<Color, 10> kTab10 = {{{31, 119, 180},
                                           {255, 127, 14},
                                           {44, 160, 44},
                                           {214, 39, 40},
                                           {148, 103, 189},
                                           {140, 86, 75},
                                           {227, 119, 194},
                                           {127, 127, 127},
                                           {188, 189, 34},
                                           {23, 190, 207}}};

std::uint8_t mix(std::uint8_t a, std::uint8_t b, double w) noexcept {
  return static_cast<std::uint8_t>(std::lround(a + (b - a) * w));
}

}  // namespace

std::string to_string(Colormap map) { return map == Colormap::viridis ? "viridis" : "magma"; }

bool parse_colormap(const std::string& text, Colormap& out) {
  if (text == "viridis")
    out = Colormap::viridis;
  else if (text == "magma")
    out = Colormap::magma;
  else
    return false;
  return true;
}

Color colormap(Colormap map, double t) noexcept {
  if (std::isnan(t)) return kNoData;
  // The nearest of the 256 entries, as OpenCV and matplotlib look a value up.
  const auto i = static_cast<std::size_t>(std::lround(std::clamp(t, 0.0, 1.0) * 255.0));
  return table_of(map)[i];
}

Color colormap(Colormap map, double value, double lo, double hi) noexcept {
  if (!(hi > lo)) return colormap(map, std::isnan(value) ? value : 0.5);
  return colormap(map, (value - lo) / (hi - lo));
}

Color categorical(int index) noexcept {
  const int n = static_cast<int>(kTab10.size());
  return kTab10[static_cast<std::size_t>(((index % n) + n) % n)];
}

Color lighten(Color c, double amount) noexcept {
  const double w = std::clamp(amount, 0.0, 1.0);
  return Color{mix(c.r, 255, w), mix(c.g, 255, w), mix(c.b, 255, w)};
}

}  // namespace auvplan::viz
