#pragma once
// Colour scales for values (heat maps, paths coloured by a value) and a
// qualitative palette for categories (buoys, obstacles, methods, seeds).

#include <string>

#include "auvplan/viz/image.hpp"

namespace auvplan::viz {

/// Sequential, perceptually uniform colour scales of matplotlib (van der Walt
/// and Smith, 2015), as OpenCV's 256-entry tables (cv::COLORMAP_VIRIDIS,
/// cv::COLORMAP_MAGMA) in 8-bit sRGB.
enum class Colormap { viridis, magma };

std::string to_string(Colormap map);
/// Parses "viridis" or "magma"; returns false on anything else.
bool parse_colormap(const std::string& text, Colormap& out);

/// Colour of the scale at t, clamped to [0, 1] (0 = low end): the table entry
/// nearest to t * 255, so t = i / 255 gives OpenCV's colour for the 8-bit
/// input i. A NaN maps to the no-data grey kNoData.
Color colormap(Colormap map, double t) noexcept;

/// Colour of `value` on the scale spanning [lo, hi]; lo == hi maps to the middle.
Color colormap(Colormap map, double value, double lo, double hi) noexcept;

/// Grey used where a value is missing (NaN) in a heat map.
inline constexpr Color kNoData{200, 200, 200};

/// The i-th colour of a 10-colour qualitative palette (matplotlib's "tab10"),
/// repeating after 10; negative i are taken modulo 10. Buoy j, obstacle k and
/// series n use entry j, k and n, so a category keeps its colour in every panel.
Color categorical(int index) noexcept;

/// `c` mixed with white: amount 0 gives c, 1 gives white.
Color lighten(Color c, double amount) noexcept;

}  // namespace auvplan::viz
