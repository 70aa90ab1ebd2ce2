// The plotting layer: ticks, tick labels, the data-to-pixel map and what the
// drawing primitives put where.

#include "auvplan/viz/plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"
#include "viz/synthetic.hpp"

namespace auvplan::viz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using test::channel_distance;
using test::kBlendRounding;
using test::pixel;

// A 400 x 300 canvas with one panel over [0, 10] x [0, 5], no titles.
struct OnePanel {
  Canvas canvas{400, 300};
  Panel panel;
  OnePanel(bool equal_aspect = false) : panel(add(canvas, equal_aspect)) {}
  static Panel add(Canvas& c, bool equal_aspect) {
    PanelSpec s;
    s.id = "p";
    s.cell = PixelRect{0, 0, 400, 300};
    s.x.lo = 0;
    s.x.hi = 10;
    s.y.lo = 0;
    s.y.hi = 5;
    s.x.nice = s.y.nice = false;
    s.x.grid = s.y.grid = false;
    s.equal_aspect = equal_aspect;
    return c.add_panel(s);
  }
};

TEST(NiceTicks, ZeroToNinePointSevenGivesEvenSteps) {
  const Ticks t = nice_ticks(0.0, 9.7, 5);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  ASSERT_EQ(t.values.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(t.values[i], 2.0 * static_cast<double>(i));
}

TEST(NiceTicks, HandDerivedCases) {
  // [-3.2, 7.1] / 5 = 2.06 -> step 5, from -5 to 10.
  Ticks t = nice_ticks(-3.2, 7.1, 5);
  EXPECT_DOUBLE_EQ(t.step, 5.0);
  EXPECT_EQ(t.values, (std::vector<double>{-5, 0, 5, 10}));
  // [0.012, 0.047] / 5 = 0.007 -> step 0.01, from 0.01 to 0.05.
  t = nice_ticks(0.012, 0.047, 5);
  EXPECT_NEAR(t.step, 0.01, test::tol::kRoundoff);
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_NEAR(t.values.front(), 0.01, test::tol::kRoundoff);
  EXPECT_NEAR(t.values.back(), 0.05, test::tol::kRoundoff);
  // A range that is already nice keeps its ends.
  t = nice_ticks(0.0, 1500.0, 3);
  EXPECT_DOUBLE_EQ(t.step, 500.0);
  EXPECT_EQ(t.values, (std::vector<double>{0, 500, 1000, 1500}));
}

TEST(NiceTicks, PropertiesOverRandomRanges) {
  Rng rng(42);
  for (int trial = 0; trial < 2000; ++trial) {
    const double centre = rng.uniform(-1e4, 1e4);
    const double width = std::pow(10.0, rng.uniform(-6.0, 6.0));
    const double lo = centre - width * rng.uniform(), hi = lo + width;
    const int n = 2 + static_cast<int>(rng.below(9));
    const Ticks t = nice_ticks(lo, hi, n);
    // The step is 1, 2 or 5 times a power of ten.
    const double mant = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-12));
    EXPECT_TRUE(std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 || std::abs(mant - 5) < 1e-9)
        << "step " << t.step;
    // The ticks enclose the range with at most n intervals inside it plus one per end.
    ASSERT_GE(t.values.size(), 2u);
    EXPECT_LE(t.values.front(), lo + 1e-9 * t.step);
    EXPECT_GE(t.values.back(), hi - 1e-9 * t.step);
    EXPECT_LE(static_cast<int>(t.values.size()) - 1, n + 2);
    EXPECT_GE(t.step, (hi - lo) / n * (1 - 1e-9));
    // Consecutive ticks are one step apart (up to rounding at the ticks' magnitude).
    for (std::size_t i = 1; i < t.values.size(); ++i)
      EXPECT_NEAR(t.values[i] - t.values[i - 1], t.step,
                  1e-6 * t.step + 1e-14 * std::abs(t.values[i]));
  }
}

TEST(NiceTicks, DegenerateAndNonFiniteRanges) {
  Ticks t = nice_ticks(3.0, 3.0, 5);
  EXPECT_LT(t.values.front(), 3.0);
  EXPECT_GT(t.values.back(), 3.0);
  t = nice_ticks(kNaN, 1.0, 5);
  EXPECT_DOUBLE_EQ(t.values.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.values.back(), 1.0);
  t = nice_ticks(5.0, 1.0, 4);  // reversed bounds are swapped
  EXPECT_LE(t.values.front(), 1.0);
  EXPECT_GE(t.values.back(), 5.0);
}

TEST(FormatTick, DecimalsFollowTheStep) {
  EXPECT_EQ(format_tick(0.5, 0.5), "0.5");
  EXPECT_EQ(format_tick(10.0, 2.0), "10");
  EXPECT_EQ(format_tick(0.25, 0.05), "0.25");
  EXPECT_EQ(format_tick(0.3, 0.25), "0.30");
  EXPECT_EQ(format_tick(-0.0, 1.0), "0");
  EXPECT_EQ(format_tick(-1e-17, 0.2), "0.0");
  EXPECT_EQ(format_tick(-2.0, 1.0), "-2");
  EXPECT_EQ(format_tick(2e5, 1e5), "2e+05");
}

TEST(PanelLayout, CornersMapToThePlotAreaAndBack) {
  PanelLayout L;
  L.plot = PixelRect{50, 20, 301, 201};
  L.x0 = -1;
  L.x1 = 11;
  L.y0 = -4;
  L.y1 = 0;
  EXPECT_EQ(L.to_pixel(-1, 0), Eigen::Vector2d(50, 20));
  EXPECT_EQ(L.to_pixel(11, -4), Eigen::Vector2d(350, 220));
  EXPECT_DOUBLE_EQ(L.px_per_unit_x(), 25.0);
  EXPECT_DOUBLE_EQ(L.px_per_unit_y(), 50.0);
  Rng rng(1);
  for (int i = 0; i < 100; ++i) {
    const double x = rng.uniform(-5, 15), y = rng.uniform(-8, 3);
    const Eigen::Vector2d p = L.to_pixel(x, y), d = L.to_data(p.x(), p.y());
    EXPECT_NEAR(d.x(), x, test::tol::kDouble);
    EXPECT_NEAR(d.y(), y, test::tol::kDouble);
  }
}

TEST(Canvas, StartsWhiteAndRejectsBadSizes) {
  const Image img = Canvas(64, 32).image();
  ASSERT_EQ(img.width, 64);
  ASSERT_EQ(img.height, 32);
  for (std::uint8_t b : img.bgr) ASSERT_EQ(b, 255);
  EXPECT_THROW(Canvas(8, 100), ConfigError);
  EXPECT_THROW(Canvas(100, 20000), ConfigError);
}

TEST(Canvas, PanelTooSmallOrNonFiniteRangeIsAConfigError) {
  Canvas c(200, 200);
  PanelSpec s;
  s.cell = PixelRect{0, 0, 60, 60};
  s.x.title = "x";
  s.y.title = "y";
  s.title = "t";
  EXPECT_THROW(c.add_panel(s), ConfigError);
  s.cell = PixelRect{0, 0, 200, 200};
  s.x.hi = std::numeric_limits<double>::infinity();
  EXPECT_THROW(c.add_panel(s), ConfigError);
}

TEST(Canvas, EqualAspectGivesEqualScalesInsideTheCell) {
  Canvas c(600, 300);
  PanelSpec s;
  s.cell = PixelRect{0, 0, 600, 300};
  s.x = AxisSpec{"x [m]", -1, 11, false, 6, true};
  s.y = AxisSpec{"z [m]", -4.5, 0.6, false, 4, true};
  s.equal_aspect = true;
  const PanelLayout L = c.add_panel(s).layout();
  // The plot rectangle is whole pixels, so the two scales differ by up to 1 %.
  constexpr double kWholePixelTol = 0.01;
  EXPECT_NEAR(L.px_per_unit_x() / L.px_per_unit_y(), 1.0, kWholePixelTol);
  EXPECT_GE(L.plot.x, 0);
  EXPECT_GE(L.plot.y, 0);
  EXPECT_LE(L.plot.x + L.plot.width, 600);
  EXPECT_LE(L.plot.y + L.plot.height, 300);
}

TEST(Canvas, AxesDrawTickLabelsOutsideThePlot) {
  Canvas c(400, 300);
  PanelSpec s;
  s.cell = PixelRect{0, 0, 400, 300};
  s.x = AxisSpec{"x [m]", 0, 9.7, true, 5, true};
  s.y = AxisSpec{"y [m]", 0, 1, true, 5, true};
  s.title = "title";
  const PanelLayout L = c.add_panel(s).layout();
  EXPECT_DOUBLE_EQ(L.x1, 10.0);  // widened to the enclosing tick
  const Image img = c.image();
  // Ink below the plot (tick labels, axis title) and left of it (labels, title).
  int below = 0, left = 0, inside = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (img.at(x, y) == kWhite) continue;
      if (y > L.plot.y + L.plot.height + 1)
        ++below;
      else if (x < L.plot.x - 1)
        ++left;
      else if (L.plot.contains(x, y))
        ++inside;
    }
  EXPECT_GT(below, 100);
  EXPECT_GT(left, 100);
  EXPECT_GT(inside, 100);  // the grid
}

TEST(Panel, OpaqueCircleCoversItsCentreAndNotBeyondItsRadius) {
  OnePanel p;
  const Color fill{10, 200, 30};
  p.panel.circle(5, 2.5, 1.0, FillStyle{fill, 1.0}, LineStyle{fill, 0});
  const Image img = p.canvas.image();
  const PanelLayout& L = p.panel.layout();
  EXPECT_EQ(pixel(img, L.to_pixel(5, 2.5)), fill);
  EXPECT_EQ(pixel(img, L.to_pixel(5.9, 2.5)), fill);
  EXPECT_EQ(pixel(img, L.to_pixel(6.2, 2.5)), kWhite);
  EXPECT_EQ(pixel(img, L.to_pixel(5, 3.7)), kWhite);
}

TEST(Panel, TranslucentFillBlendsWithWhite) {
  OnePanel p;
  const Color fill{100, 0, 200};
  p.panel.rect(2, 1, 8, 4, FillStyle{fill, 0.25}, LineStyle{kBlack, 0});
  const Color got = pixel(p.canvas.image(), p.panel.layout().to_pixel(5, 2.5));
  const Color want{static_cast<std::uint8_t>(std::lround(255 + (100 - 255) * 0.25)),
                   static_cast<std::uint8_t>(std::lround(255 * 0.75)),
                   static_cast<std::uint8_t>(std::lround(255 + (200 - 255) * 0.25))};
  EXPECT_LE(channel_distance(got, want), kBlendRounding);
}

TEST(Panel, PolylineBreaksAtNonFinitePoints) {
  OnePanel p;
  const Color c{200, 0, 0};
  const std::vector<double> x{0, 2, 4, 6, 8, 10};
  const std::vector<double> y{2.5, 2.5, 2.5, kNaN, 2.5, 2.5};
  p.panel.polyline(x, y, LineStyle{c, 2});
  const Image img = p.canvas.image();
  const PanelLayout& L = p.panel.layout();
  EXPECT_EQ(pixel(img, L.to_pixel(1, 2.5)), c);
  EXPECT_EQ(pixel(img, L.to_pixel(9, 2.5)), c);
  // The segments to and from the NaN point (4 -> 8) are not drawn.
  EXPECT_EQ(pixel(img, L.to_pixel(6, 2.5)), kWhite);
  EXPECT_EQ(pixel(img, L.to_pixel(5, 2.5)), kWhite);
}

TEST(Panel, DashedLineAlternatesInkAndGaps) {
  OnePanel solid, dashed;
  solid.panel.hline(2.5, LineStyle{kBlack, 1, LineDash::solid});
  dashed.panel.hline(2.5, LineStyle{kBlack, 1, LineDash::dashed});
  const auto count_white = [](const Image& img, const PanelLayout& L) {
    const int row = static_cast<int>(std::lround(L.to_pixel(0, 2.5).y()));
    int white = 0, runs = 0;
    bool prev_white = false;
    for (int x = L.plot.x + 2; x < L.plot.x + L.plot.width - 2; ++x) {
      const bool w = img.at(x, row) == kWhite;
      white += w;
      runs += (w && !prev_white);
      prev_white = w;
    }
    return std::pair<int, int>(white, runs);
  };
  EXPECT_EQ(count_white(solid.canvas.image(), solid.panel.layout()).first, 0);
  const auto [white, gaps] = count_white(dashed.canvas.image(), dashed.panel.layout());
  // About 5 px off per 13 px period along ~360 px: dozens of gaps, about 40 % white.
  EXPECT_GT(gaps, 20);
  EXPECT_GT(white, 80);
  EXPECT_LT(white, 200);
}

TEST(Panel, ClipsToThePlotArea) {
  OnePanel p;
  p.panel.circle(0, 0, 3.0, FillStyle{Color{0, 0, 255}, 1.0}, LineStyle{kBlack, 0});
  p.panel.polyline(std::vector<double>{-100, 100}, std::vector<double>{-1e9, 1e9},
                   LineStyle{kBlack, 3});
  const Image img = p.canvas.image();
  const PanelLayout& L = p.panel.layout();
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (!(x >= L.plot.x - 1 && x <= L.plot.x + L.plot.width && y >= L.plot.y - 1 &&
            y <= L.plot.y + L.plot.height)) {
        ASSERT_NE(img.at(x, y), (Color{0, 0, 255}))
            << "blue outside the plot at " << x << ", " << y;
      }
}

TEST(Panel, HeatMapShowsTheColourOfTheInterpolatedValue) {
  OnePanel p;
  // v = x over [0, 10]: bilinear interpolation is exact for it.
  Eigen::MatrixXd v(3, 6);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j) v(i, j) = 2.0 * j;
  p.panel.heatmap(0, 10, 0, 5, v, Colormap::viridis, 0, 10, 1.0);
  const Image img = p.canvas.image();
  const PanelLayout& L = p.panel.layout();
  for (double x : {0.0, 2.5, 5.0, 7.3, 10.0}) {
    const Eigen::Vector2d px = L.to_pixel(x, 2.0);
    const double xs = L.to_data(std::lround(px.x()), 0).x();  // the data x of that pixel's centre
    // The heat map is interpolated between the columns and then rounded.
    constexpr int kHeatTol = 2;
    EXPECT_LE(channel_distance(pixel(img, px), colormap(Colormap::viridis, xs / 10.0)), kHeatTol)
        << "x = " << x;
  }
}

TEST(Panel, NaNHeatMapNodesShowTheNoDataGrey) {
  OnePanel p;
  Eigen::MatrixXd v = Eigen::MatrixXd::Constant(2, 2, kNaN);
  p.panel.heatmap(0, 10, 0, 5, v, Colormap::viridis, 0, 1, 1.0);
  EXPECT_EQ(pixel(p.canvas.image(), p.panel.layout().to_pixel(5, 2.5)), kNoData);
}

TEST(Panel, ContourOfALinearFieldIsAVerticalLineAtTheLevel) {
  OnePanel p;
  Eigen::MatrixXd v(4, 11);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 11; ++j) v(i, j) = j;  // v = x
  p.panel.contour(0, 10, 0, 5, v, 3.5, LineStyle{kBlack, 1});
  const Image img = p.canvas.image();
  const PanelLayout& L = p.panel.layout();
  const int col = static_cast<int>(std::lround(L.to_pixel(3.5, 0).x()));
  for (double y : {0.5, 2.5, 4.5}) {
    const int row = static_cast<int>(std::lround(L.to_pixel(0, y).y()));
    const int darkest =
        std::min({img.at(col - 1, row).r, img.at(col, row).r, img.at(col + 1, row).r});
    EXPECT_LT(darkest, 100) << "contour missing at y = " << y;
    EXPECT_EQ(img.at(col + 4, row), kWhite);
    EXPECT_EQ(img.at(col - 4, row), kWhite);
  }
}

TEST(Panel, BestLegendCornerAvoidsDrawnData) {
  OnePanel p;
  const Color fill{0, 0, 255};
  // Data fills the top-right quarter.
  p.panel.rect(5, 2.5, 10, 5, FillStyle{fill, 1.0}, LineStyle{fill, 0});
  LegendEntry e;
  e.label = "series";
  e.color = Color{255, 0, 0};
  p.panel.legend({e});
  const Image img = p.canvas.image();
  const PanelLayout& L = p.panel.layout();
  // The quarter keeps its colour; the legend's red sample went to the top left.
  for (double x = 5.2; x < 9.9; x += 0.2)
    for (double y = 2.7; y < 4.9; y += 0.2) ASSERT_EQ(pixel(img, L.to_pixel(x, y)), fill);
  int red = 0;
  for (int y = L.plot.y; y < L.plot.y + 40; ++y)
    for (int x = L.plot.x; x < L.plot.x + 60; ++x) red += img.at(x, y) == e.color;
  EXPECT_GT(red, 20);
}

TEST(Panel, ALegendLabelWiderThanThePlotWrapsInsideIt) {
  LegendEntry e;
  e.label = "a label of many words that cannot fit on one line of a four hundred pixel panel";
  e.color = Color{255, 0, 0};
  // One row of 18 px plus 8 px of frame when there is room, more rows when there is not.
  EXPECT_EQ(legend_height({e}, 4000), 6 + 18 + 2);
  const int rows = (legend_height({e}, 340) - 8) / 18;
  EXPECT_GE(rows, 2);
  EXPECT_EQ(legend_height({e}, 340), 6 + 18 * rows + 2);
  OnePanel p;
  const Image before = p.canvas.image();
  p.panel.legend({e}, Corner::top_left);
  const Image after = p.canvas.image();
  const PanelLayout& L = p.panel.layout();
  // Ink only inside the plot area: nothing spills over the axes or off the canvas.
  int changed = 0;
  for (int y = 0; y < after.height; ++y)
    for (int x = 0; x < after.width; ++x) {
      if (after.at(x, y) == before.at(x, y)) continue;
      ++changed;
      ASSERT_GE(x, L.plot.x);
      ASSERT_LT(x, L.plot.x + L.plot.width);
      ASSERT_GE(y, L.plot.y);
      ASSERT_LT(y, L.plot.y + L.plot.height);
    }
  EXPECT_GT(changed, 500);
}

TEST(Canvas, ATitleWiderThanTheCanvasIsShrunkToFit) {
  Canvas c(400, 100);
  const Image blank = c.image();
  c.title("a title too long for this canvas at full size");
  const Image img = c.image();
  int left = img.width, right = -1;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) != blank.at(x, y)) {
        left = std::min(left, x);
        right = std::max(right, x);
      }
  EXPECT_GE(left, 4);
  EXPECT_LE(right, img.width - 5);
  EXPECT_GT(right - left, 300);  // it still spans most of the width
}

TEST(Canvas, ATitleTooLongEvenWhenShrunkGoesOnTwoLinesInsideTheBand) {
  Canvas c(400, 100);
  const Image blank = c.image();
  c.title("a figure title far too long to be drawn on one line of a canvas this narrow at all");
  const Image img = c.image();
  int left = img.width, right = -1, rows_inked = 0, bottom = -1;
  bool gap = false, second = false;
  for (int y = 0; y < img.height; ++y) {
    bool inked = false;
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) != blank.at(x, y)) {
        inked = true;
        left = std::min(left, x);
        right = std::max(right, x);
      }
    if (inked) {
      ++rows_inked;
      bottom = y;
      if (gap) second = true;
    } else if (rows_inked > 0) {
      gap = true;
    }
  }
  EXPECT_GE(left, 4);
  EXPECT_LE(right, img.width - 5);
  EXPECT_TRUE(second);    // two lines, a blank row between them
  EXPECT_LT(bottom, 44);  // inside the figures' title band
}

TEST(Panel, MarkersAndSkippedNonFinitePoints) {
  OnePanel p(true);
  const Color c{20, 160, 20};
  p.panel.scatter(std::vector<double>{2, kNaN, 8},
                  std::vector<double>{1, 1, std::numeric_limits<double>::infinity()},
                  Marker::square, 10, c, c);
  const Image img = p.canvas.image();
  EXPECT_EQ(pixel(img, p.panel.layout().to_pixel(2, 1)), c);
  // Only the one finite marker: about 12 x 12 px of colour.
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) == c;
  EXPECT_GT(n, 30);
  EXPECT_LT(n, 250);
}

TEST(Canvas, CopiesAreIndependent) {
  OnePanel p;
  Canvas copy = p.canvas;
  Panel q = copy.panel(0);
  q.rect(0, 0, 10, 5, FillStyle{kBlack, 1.0}, LineStyle{kBlack, 0});
  const Eigen::Vector2d centre = p.panel.layout().to_pixel(5, 2.5);
  EXPECT_EQ(pixel(copy.image(), centre), kBlack);
  EXPECT_EQ(pixel(p.canvas.image(), centre), kWhite);
}

TEST(Canvas, ColorBarRunsFromLowAtTheBottomToHighAtTheTop) {
  Canvas c(200, 300);
  c.colorbar(PixelRect{10, 20, 80, 250}, Colormap::viridis, -3, 7, "SNR [dB]");
  const Image img = c.image();
  // The bar is 14 px wide starting 6 px into the area.
  EXPECT_EQ(img.at(23, 20), colormap(Colormap::viridis, 1.0));
  EXPECT_EQ(img.at(23, 269), colormap(Colormap::viridis, 0.0));
  // Tick labels to the right of the bar.
  int ink = 0;
  for (int y = 20; y < 270; ++y)
    for (int x = 34; x < 70; ++x) ink += img.at(x, y) != kWhite;
  EXPECT_GT(ink, 100);
}

}  // namespace
}  // namespace auvplan::viz
