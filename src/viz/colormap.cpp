#include "auvplan/viz/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace auvplan::viz {

namespace {

using Table = std::array<Color, 11>;

// matplotlib's tables at t = 0, 0.1, ..., 1 (matplotlib/_cm_listed.py).
constexpr Table kViridis = {{{68, 1, 84},
                             {72, 36, 117},
                             {65, 68, 135},
                             {53, 95, 141},
                             {42, 120, 142},
                             {33, 145, 140},
                             {34, 168, 132},
                             {68, 191, 112},
                             {122, 209, 81},
                             {189, 223, 38},
                             {253, 231, 37}}};
constexpr Table kMagma = {{{0, 0, 4},
                           {20, 14, 54},
                           {59, 15, 112},
                           {100, 26, 128},
                           {140, 41, 129},
                           {183, 55, 121},
                           {222, 73, 104},
                           {247, 112, 92},
                           {254, 159, 109},
                           {254, 207, 146},
                           {252, 253, 191}}};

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
  const Table& table = map == Colormap::viridis ? kViridis : kMagma;
  // Linear interpolation between the two neighbouring table entries.
  const double s = std::clamp(t, 0.0, 1.0) * static_cast<double>(table.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(s), table.size() - 2);
  const double w = s - static_cast<double>(i);
  const Color a = table[i], b = table[i + 1];
  return Color{mix(a.r, b.r, w), mix(a.g, b.g, w), mix(a.b, b.b, w)};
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
