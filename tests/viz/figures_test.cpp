// The figure functions on synthetic data: sizes, ink in every panel, the
// pixel of known data points, gaps for +inf clearances and input errors.

#include "auvplan/viz/figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/core/error.hpp"
#include "viz/synthetic.hpp"

namespace auvplan::viz {
namespace {

using test::channel_distance;
using test::kBlendRounding;
using test::kInf;
using test::pixel;

// Fraction of the plot area's pixels that are not white.
double ink(const Image& img, const PanelLayout& L) {
  long n = 0;
  for (int y = L.plot.y; y < L.plot.y + L.plot.height; ++y)
    for (int x = L.plot.x; x < L.plot.x + L.plot.width; ++x) n += img.at(x, y) != kWhite;
  return static_cast<double>(n) / (static_cast<double>(L.plot.width) * L.plot.height);
}

// Pixels of exactly colour c in the column of pixels at data x, over the plot.
int column_hits(const Image& img, const PanelLayout& L, double x, Color c) {
  const int col = static_cast<int>(std::lround(L.to_pixel(x, 0).x()));
  int n = 0;
  for (int y = L.plot.y; y < L.plot.y + L.plot.height; ++y) n += img.at(col, y) == c;
  return n;
}

Color blend_over_white(Color c, double alpha) {
  const auto ch = [&](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(255 + (v - 255) * alpha));
  };
  return Color{ch(c.r), ch(c.g), ch(c.b)};
}

// A bare scene: one unnamed column, one sphere, one buoy, all apart.
SceneView small_scene() {
  SceneView s;
  s.columns = {ColumnView{2, 2, -4, 1.0, 2.0, ""}};
  s.spheres = {SphereView{8, 8, -2, 1.0, ""}};
  s.buoys = {BuoyView{8, 2, 0, ""}};
  s.start = Vec3(0, 0, -3);
  s.target = Vec3(10, 9.5, -1);
  return s;
}

TEST(SceneTop, ImageSizeAndObjectsWhereTheMappingPutsThem) {
  const SceneView s = small_scene();
  PathView path{"straight", 2, {0, 10}, {5, 5}, {}};
  SceneTopOptions o;
  o.width = 700;
  o.height = 640;
  const Figure f = render_scene_top(s, nullptr, {path}, o);
  ASSERT_EQ(f.image.width, 700);
  ASSERT_EQ(f.image.height, 640);
  const PanelLayout& L = f.panel("top");
  EXPECT_NEAR(L.px_per_unit_x(), L.px_per_unit_y(), 0.01 * L.px_per_unit_x());
  // The column's centre has the column colour (it is unnamed, so no label covers it).
  EXPECT_EQ(pixel(f.image, L.to_pixel(2, 2)), kColumnFill);
  // The sphere's inside is its translucent fill over white (off the centre, where its name is).
  EXPECT_LE(channel_distance(pixel(f.image, L.to_pixel(8.5, 7.6)),
                             blend_over_white(kSphereFill, kSphereAlpha)),
            kBlendRounding);
  // The buoy triangle in buoy 0's colour, the path in categorical(2).
  EXPECT_EQ(pixel(f.image, L.to_pixel(8, 2)), categorical(0));
  EXPECT_EQ(pixel(f.image, L.to_pixel(5, 5)), categorical(2));
  // Start: a black dot inside a white ring.
  EXPECT_EQ(pixel(f.image, L.to_pixel(0, 0)), kStartColor);
  // Empty water stays white.
  EXPECT_EQ(pixel(f.image, L.to_pixel(5, 8.3)), kWhite);
  EXPECT_GT(ink(f.image, L), 0.05);
}

TEST(SceneTop, PathsWithValuesUseTheValueScaleAndAColourBar) {
  const SceneView s = small_scene();
  PathView path{"by value", 0, {0, 5, 10}, {5, 5, 5}, {10, 20, 30}};
  const Figure f = render_scene_top(s, nullptr, {path});
  const PanelLayout& L = f.panel("top");
  // The segment 0 -> 5 has the mean value 15: a quarter of the way up [10, 30].
  constexpr int kLineRounding = 1;  // the anti-aliased line is drawn with an 8-bit rounded colour
  EXPECT_LE(channel_distance(pixel(f.image, L.to_pixel(2.5, 5)), colormap(Colormap::magma, 0.25)),
            kLineRounding);
  // A colour bar right of the plot: the scale's top colour appears there.
  bool top_colour = false;
  for (int y = L.plot.y; y < L.plot.y + 4; ++y)
    for (int x = L.plot.x + L.plot.width; x < f.image.width; ++x)
      top_colour = top_colour || f.image.at(x, y) == colormap(Colormap::magma, 1.0);
  EXPECT_TRUE(top_colour);
}

TEST(SceneTop, HeatMapIsLightenedUnderTheScene) {
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s);
  SceneTopOptions o;
  o.heat_lighten = 0.35;
  const Figure f = render_scene_top(s, &h, {}, o);
  const PanelLayout& L = f.panel("top");
  // Node (i, j) = (10, 2): x = 1.4... read off the grid and mapped; open water there.
  const int i = 4, j = 50;
  const double x = h.x0 + j * (h.x1 - h.x0) / 60, y = h.y0 + i * (h.y1 - h.y0) / 60;
  double lo = h.values.minCoeff(), hi = h.values.maxCoeff();
  const Color want = lighten(colormap(Colormap::viridis, h.values(i, j), lo, hi), 0.35);
  // The heat map is drawn smoothly between nodes, so a pixel near a node is a few units off.
  constexpr int kHeatTol = 3;
  EXPECT_LE(channel_distance(pixel(f.image, L.to_pixel(x, y)), want), kHeatTol);
}

TEST(SnrMap, HeatColoursColourBarAndBuoys) {
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s);
  SnrMapOptions o;
  o.threshold_db = 35.0;
  const Figure f = render_snr_map(s, h, o);
  ASSERT_EQ(f.image.width, o.width);
  ASSERT_EQ(f.image.height, o.height);
  const PanelLayout& L = f.panel("map");
  // At the node nearest (9.8, 0.2) (open water, no contour) the colour is the node value's.
  const int i = 6, j = 54;
  const double x = h.x0 + j * 0.2, y = h.y0 + i * 0.2;
  const Color want =
      colormap(Colormap::viridis, h.values(i, j), h.values.minCoeff(), h.values.maxCoeff());
  // The heat map is drawn smoothly between nodes, so a pixel near a node is a few units off.
  constexpr int kHeatTol = 3;
  EXPECT_LE(channel_distance(pixel(f.image, L.to_pixel(x, y)), want), kHeatTol);
  // Buoy B2 at (4, 7.5) in categorical(1).
  EXPECT_EQ(pixel(f.image, L.to_pixel(4, 7.5)), categorical(1));
  // The heat map covers the whole plot.
  EXPECT_GT(ink(f.image, L), 0.99);
}

TEST(Episode, SixPanelsOfTheStatedSizeAllWithInk) {
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s);
  const EpisodeView e = test::synthetic_episode(s);
  const Figure f = render_episode(s, e, &h);
  ASSERT_EQ(f.image.width, 1600);
  ASSERT_EQ(f.image.height, 1200);
  ASSERT_EQ(f.panels.size(), 6u);
  for (const char* id : {"top", "side", "state", "snr", "clearance", "tau"}) {
    const PanelLayout& L = f.panel(id);
    EXPECT_GT(ink(f.image, L), 0.02) << id;
    // Panels stay inside the image and do not overlap each other.
    EXPECT_GE(L.plot.x, 0);
    EXPECT_LE(L.plot.x + L.plot.width, 1600);
    EXPECT_LE(L.plot.y + L.plot.height, 1200);
    for (const PanelLayout& M : f.panels)
      if (M.id != L.id) {
        const bool apart =
            L.plot.x + L.plot.width <= M.plot.x || M.plot.x + M.plot.width <= L.plot.x ||
            L.plot.y + L.plot.height <= M.plot.y || M.plot.y + M.plot.height <= L.plot.y;
        EXPECT_TRUE(apart) << id << " overlaps " << M.id;
      }
  }
  EXPECT_THROW(f.panel("nope"), Error);
}

TEST(Episode, SideViewDrawsColumnsFromTheirBase) {
  SceneView s = small_scene();
  EpisodeView e = test::synthetic_episode(s, 50);
  e.clearance.resize(0, 0);
  const Figure f = render_episode(s, e, nullptr);
  const PanelLayout& L = f.panel("side");
  // Column at x = 2 spans z in [-4, -2]: its middle is column fill over white, above it water.
  EXPECT_LE(
      channel_distance(pixel(f.image, L.to_pixel(2.5, -3.0)), blend_over_white(kColumnFill, 0.85)),
      kBlendRounding);
  EXPECT_EQ(pixel(f.image, L.to_pixel(2.5, -1.7)), kWhite);
  // The clearance panel says it was not logged and has no data lines.
  EXPECT_EQ(column_hits(f.image, f.panel("clearance"), 5.0, categorical(0)), 0);
}

TEST(Episode, InfiniteClearancesAreGaps) {
  const SceneView s = small_scene();
  EpisodeView e = test::synthetic_episode(s, 100);
  // Obstacle 0 is in range only for t in [3, 6); obstacle 1 never is.
  e.clearance = Eigen::MatrixXd::Constant(100, 2, kInf);
  for (int k = 30; k < 60; ++k) e.clearance(k, 0) = 1.0 + 0.01 * k;
  const Figure f = render_episode(s, e, nullptr);
  const PanelLayout& L = f.panel("clearance");
  const Color c0 = categorical(0), c1 = categorical(1);
  EXPECT_GT(column_hits(f.image, L, 4.5, c0), 0);
  // (The legend, with both colours, sits in the top-right corner over t > 8.)
  for (double t : {1.0, 2.0, 7.0}) EXPECT_EQ(column_hits(f.image, L, t, c0), 0) << "t = " << t;
  for (double t : {1.0, 4.5, 7.0}) EXPECT_EQ(column_hits(f.image, L, t, c1), 0) << "t = " << t;
}

TEST(Episode, AllInfiniteOrNaNDataDoesNotCrash) {
  const SceneView s = small_scene();
  EpisodeView e = test::synthetic_episode(s, 20);
  e.clearance = Eigen::MatrixXd::Constant(20, 2, kInf);
  e.snr_db = Eigen::MatrixXd::Constant(20, 1, std::numeric_limits<double>::quiet_NaN());
  e.x[5] = std::numeric_limits<double>::quiet_NaN();
  const Figure f = render_episode(s, e, nullptr);
  EXPECT_EQ(f.image.width, 1600);
}

TEST(Episode, OneStepEpisodeRenders) {
  const SceneView s = small_scene();
  const EpisodeView e = test::synthetic_episode(s, 2);
  EpisodeView one = e;
  one.t.resize(1);
  one.x.resize(1);
  one.y.resize(1);
  one.z.resize(1);
  one.psi.resize(1);
  one.snr_db.conservativeResize(1, Eigen::NoChange);
  one.clearance.conservativeResize(1, Eigen::NoChange);
  one.tau.conservativeResize(1, Eigen::NoChange);
  EXPECT_NO_THROW(render_episode(s, one, nullptr));
}

TEST(Episode, EmptyEpisodeIsAClearConfigError) {
  const SceneView s = small_scene();
  EpisodeView e;
  try {
    render_episode(s, e, nullptr);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("episode.t: the episode is empty"), std::string::npos)
        << err.what();
  }
}

TEST(Episode, MismatchedSizesNameEveryField) {
  const SceneView s = small_scene();
  EpisodeView e = test::synthetic_episode(s, 30);
  e.x.pop_back();
  e.tau.resize(30, 3);
  e.buoy_names = {"a", "b"};
  try {
    render_episode(s, e, nullptr);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("episode.x: must have one entry per step (30), got 29"), std::string::npos)
        << what;
    EXPECT_NE(what.find("episode.tau: must have 4 columns"), std::string::npos) << what;
    EXPECT_NE(what.find("episode.buoy_names"), std::string::npos) << what;
  }
}

TEST(Views, ValidateCollectsSceneAndHeatMapProblems) {
  SceneView s = small_scene();
  s.spheres[0].r = -1;
  s.bounds_max.x() = -5;
  s.floor_z = 1;
  const Issues issues = validate(s);
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].path, "spheres[0].r");
  EXPECT_EQ(issues[0].message, "must be > 0, got -1");
  EXPECT_EQ(issues[1].path, "bounds_max[0]");
  EXPECT_EQ(issues[2].path, "floor_z");
  HeatMap h;
  h.values = Eigen::MatrixXd::Zero(1, 5);
  h.x1 = 0;
  const Issues hi = validate(h);
  ASSERT_EQ(hi.size(), 2u);
  EXPECT_EQ(hi[0].path, "x1");
  EXPECT_EQ(hi[1].message, "must have at least 2 x 2 nodes (ny x nx), got 1 x 5");
  EXPECT_THROW(render_snr_map(small_scene(), h), ConfigError);
}

TEST(Labels, DefaultNamesNumberSpheresThenColumns) {
  const SceneView s = small_scene();
  EXPECT_EQ(obstacle_labels(s), (std::vector<std::string>{"S1", "C1"}));
  EXPECT_EQ(buoy_labels(s), (std::vector<std::string>{"B1"}));
}

TEST(LearningCurve, BandsLinesAndSize) {
  Series a;
  a.name = "seed mean";
  for (int k = 0; k <= 100; ++k) {
    a.x.push_back(k);
    a.y.push_back(-100.0 + k);
    a.band_lo.push_back(-110.0 + k);
    a.band_hi.push_back(-90.0 + k);
  }
  LearningCurveOptions o;
  o.band_alpha = 0.2;
  const Figure f = render_learning_curve({a}, o);
  ASSERT_EQ(f.image.width, o.width);
  ASSERT_EQ(f.image.height, o.height);
  const PanelLayout& L = f.panel("curve");
  // On the line: the series colour; inside the band off the line: 20 % of it over white.
  EXPECT_EQ(pixel(f.image, L.to_pixel(50, -50)), categorical(0));
  EXPECT_LE(
      channel_distance(pixel(f.image, L.to_pixel(50, -44)), blend_over_white(categorical(0), 0.2)),
      kBlendRounding);
  EXPECT_EQ(pixel(f.image, L.to_pixel(50, -20)), kWhite);
}

TEST(LearningCurve, NothingToDrawIsAConfigError) {
  EXPECT_THROW(render_learning_curve({}), ConfigError);
  Series bad;
  bad.x = {1, 2};
  bad.y = {1};
  EXPECT_THROW(render_learning_curve({bad}), ConfigError);
}

TEST(MovingAverage, TrailingMeansByHand) {
  EXPECT_EQ(moving_average({1, 2, 3, 4, 5}, 3), (std::vector<double>{1, 1.5, 2, 3, 4}));
  EXPECT_EQ(moving_average({1, 2, 3}, 1), (std::vector<double>{1, 2, 3}));
  const std::vector<double> m = moving_average({2, std::nan(""), 4, 6}, 2);
  EXPECT_EQ(m[0], 2);
  EXPECT_EQ(m[1], 2);  // the NaN is skipped: mean of {2}
  EXPECT_EQ(m[2], 4);  // window {NaN, 4}
  EXPECT_EQ(m[3], 5);
  // A constant series is its own average for any window.
  for (double v : moving_average(std::vector<double>(50, 3.25), 7)) EXPECT_DOUBLE_EQ(v, 3.25);
}

TEST(Bars, GroupedBarsWithErrorBars) {
  const std::vector<BarSeries> series{{"A", {10, 20}, {1, 2}}, {"B", {15, 5}, {}}};
  BarOptions o;
  o.y_title = "length [m]";
  const Figure f = render_bars("bars", {"one", "two"}, series, o);
  const PanelLayout& L = f.panel("bars");
  // Group 0 spans [-0.4, 0.4]: series A in the left half, B in the right.
  EXPECT_EQ(pixel(f.image, L.to_pixel(-0.2, 5)), categorical(0));
  EXPECT_EQ(pixel(f.image, L.to_pixel(0.2, 7)), categorical(1));
  const Color above_b = pixel(f.image, L.to_pixel(0.2, 16));    // above B's 15: background
  EXPECT_GT(std::min({above_b.r, above_b.g, above_b.b}), 240);  // (white or a grid line)
  // A's error bar in group 1 reaches 22: a dark whisker above the bar top at 20.
  const Color w = pixel(f.image, L.to_pixel(0.8, 21.2));
  EXPECT_LT(w.r + w.g + w.b, 200);
  EXPECT_EQ(pixel(f.image, L.to_pixel(0.8, 23.5)).r > 200, true);
  // Every corner holds a bar, so the legend gets room above the tallest whisker (22): both
  // its colour samples lie above it.
  const double above_data = L.to_pixel(0, 22.5).y();
  for (const Color c : {categorical(0), categorical(1)}) {
    int samples = 0;
    for (int y = L.plot.y; y < above_data; ++y)
      for (int x = L.plot.x; x < L.plot.x + L.plot.width; ++x) samples += f.image.at(x, y) == c;
    EXPECT_GT(samples, 50);
  }
  EXPECT_THROW(render_bars("x", {}, series), ConfigError);
  EXPECT_THROW(render_bars("x", {"one"}, series), ConfigError);
}

}  // namespace
}  // namespace auvplan::viz
