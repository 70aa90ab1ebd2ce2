#pragma once
// The figures of the paper's Section IV-A drawn from plain views: top views
// with trajectories (Figs. 9(b), 10(a), 11(a), 12(a), 13(a)), the predicted SNR
// map (Fig. 9(a)), a one-page episode summary (Fig. 9(b)-(f), (h)), learning
// curves (Figs. 9(g), 10(b), 12(f), 13(d)-(e)) and grouped bars (Figs. 11(d),
// 13(b), 13(c), 13(f)). Every function returns the image and its panel layouts
// and throws ConfigError (listing every issue) on invalid input.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "auvplan/viz/colormap.hpp"
#include "auvplan/viz/image.hpp"
#include "auvplan/viz/plot.hpp"
#include "auvplan/viz/views.hpp"

namespace auvplan::viz {

/// A rendered figure: the pixels and where each panel's data went, so callers
/// (and tests) can find the pixel of a data point.
struct Figure {
  Image image;
  std::vector<PanelLayout> panels;
  std::string svg;  // the same figure as an SVG document (Canvas::svg)

  /// The panel with this id; throws Error when there is none.
  const PanelLayout& panel(std::string_view id) const;
};

/// Where a figure's vector twin goes: beside its PNG, the same path with extension .svg.
std::string svg_twin(const std::string& png);

/// Writes `figure` twice, pixels for a screen and vector shapes for a paper: the PNG `png` and
/// its svg_twin, each to a temporary name and renamed.
void write_figure(const std::string& png, const Figure& figure);

// Scene colours, shared by every figure and the video so a kind of object
// looks the same everywhere.
inline constexpr Color kColumnFill{112, 122, 138};  // columns: opaque slate discs / rectangles
inline constexpr Color kColumnEdge{60, 66, 78};
inline constexpr Color kSphereFill{150, 160, 175};  // spheres: translucent discs, dark outline
inline constexpr double kSphereAlpha = 0.45;
inline constexpr Color kSphereEdge{60, 66, 78};
inline constexpr Color kStartColor{30, 30, 30};      // start: black-edged white circle
inline constexpr Color kTargetColor{214, 39, 40};    // target: red star and tolerance circle
inline constexpr Color kFloorColor{140, 110, 80};    // sea floor line in side views
inline constexpr Color kSurfaceColor{40, 120, 200};  // water surface line in side views

/// Options of render_scene_top.
struct SceneTopOptions {
  int width = 900;                           // px, in [300, 8000]
  int height = 820;                          // px, in [300, 8000]
  std::string title = "Top view";            // figure title
  std::string value_label = "SNR_max [dB]";  // colour-bar label for paths with values
  Colormap value_map = Colormap::magma;      // scale for path values
  Colormap heat_map = Colormap::viridis;     // scale for the heat map
  double heat_lighten = 0.35;  // in [0, 1]: mix the heat map with white so paths stand out
};

/// Top view (x right, y up, equal aspect) of the scene: the optional heat map
/// with its colour bar, spheres as translucent circles of radius r, columns as
/// filled discs, names, buoys as triangles in their categorical colours, the
/// start (circle), the target (star) with its tolerance circle, and the paths
/// (categorical colours, or coloured by their values with a second colour
/// bar). `heat` may be null. The panel id is "top".
Figure render_scene_top(const SceneView& scene, const HeatMap* heat,
                        const std::vector<PathView>& paths, const SceneTopOptions& options = {});

/// Options of render_snr_map.
struct SnrMapOptions {
  int width = 900;   // px, in [300, 8000]
  int height = 820;  // px
  std::string title = "Predicted SNR over the region (eq. (3))";
  Colormap map = Colormap::viridis;
  double threshold_db = std::numeric_limits<double>::quiet_NaN();  // dB; finite = draw the
                                                                   // SNR_th contour
};

/// Fig. 9(a): the heat map of `heat` over the region with a colour bar in dB,
/// the buoys marked and labelled, obstacles outlined for orientation. Panel id "map".
Figure render_snr_map(const SceneView& scene, const HeatMap& heat,
                      const SnrMapOptions& options = {});

/// Options of render_episode.
struct EpisodeOptions {
  int width = 1600;   // px, in [800, 8000]
  int height = 1200;  // px, in [600, 8000]
  std::string title;  // empty = "Episode" + " - " + episode.name when named
  Colormap heat_map = Colormap::viridis;
  Colormap value_map = Colormap::magma;  // path colour by SNR_max
  double heat_lighten = 0.35;            // in [0, 1]
  std::string time_title = "t [s]";      // title of the time axes
};

/// One page with the panels of Fig. 9: "top" (a) top view over the optional SNR
/// heat map, path coloured by SNR_max with its colour bar; "side" (b) x-z side
/// view with obstacles, floor and surface; "state" (c) x, y, z, psi against t;
/// "snr" (d) SNR per buoy with the threshold; "clearance" (e) clearance per
/// obstacle with a zero line (+inf entries are gaps); "tau" (f) tau_u, tau_v,
/// tau_w, tau_r. Panels whose data were not logged show "not logged".
/// Throws ConfigError for an empty episode or mismatched sizes.
Figure render_episode(const SceneView& scene, const EpisodeView& episode, const HeatMap* heat,
                      const EpisodeOptions& options = {});

/// Options of render_learning_curve.
struct LearningCurveOptions {
  int width = 900;   // px, in [300, 8000]
  int height = 560;  // px
  std::string title = "Learning curve";
  std::string x_title = "episode";
  std::string y_title = "episode return";
  int moving_average = 0;   // window in points, >= 0; > 1 draws the trailing mean
                            // bold and the raw curve light behind it
  double band_alpha = 0.2;  // opacity of bands, in [0, 1]
};

/// Return (or any value) against episode, one colour per series, translucent
/// bands between band_lo and band_hi, optional moving average. Panel id "curve".
Figure render_learning_curve(const std::vector<Series>& series,
                             const LearningCurveOptions& options = {});

/// Options of render_bars.
struct BarOptions {
  int width = 900;           // px, in [300, 8000]
  int height = 560;          // px
  std::string y_title;       // value axis title with unit
  bool value_labels = true;  // print each value above its bar when it fits
};

/// Grouped bars: one group per category, one bar per series in its
/// categorical colour, error bars where given, value axis from 0 (or below
/// for negative values). Panel id "bars".
Figure render_bars(const std::string& title, const std::vector<std::string>& categories,
                   const std::vector<BarSeries>& series, const BarOptions& options = {});

/// SVG documents of equal size (cell_width x cell_height px) side by side, `cols` per
/// row, in one document: the vector form of tiling their images.
std::string tile_svg(const std::vector<std::string>& documents, int cell_width, int cell_height,
                     int cols);

/// Trailing moving average of y over `window` points (the first points average
/// what is there); window <= 1 returns y. Non-finite values are skipped.
std::vector<double> moving_average(const std::vector<double>& y, int window);

}  // namespace auvplan::viz
