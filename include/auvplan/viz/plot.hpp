#pragma once
// A small plotting layer: a white Canvas holding panels; each Panel maps data
// coordinates to pixels and draws axes, grid, ticks, lines, markers, shapes in
// data units, heat maps, contours and legends. All drawing is anti-aliased, and every
// shape is also kept as vector graphics (Canvas::svg).
// The raster lives behind a pimpl (OpenCV in src/viz), so this header is std
// and Eigen only.
//
// Pixel frame: x to the right, y down, origin at the top-left pixel centre.
// Data frame: x to the right, y up (the panel flips it).

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "auvplan/viz/colormap.hpp"
#include "auvplan/viz/image.hpp"

namespace auvplan::viz {

// ---- ticks ---------------------------------------------------------------

/// Tick positions at multiples of `step`.
struct Ticks {
  double step = 1.0;           // spacing, 1, 2 or 5 x 10^k, > 0
  std::vector<double> values;  // ascending multiples of step
};

/// "Nice" ticks enclosing [lo, hi]: the step is the smallest of 1, 2, 5 x 10^k
/// not below (hi - lo) / target_intervals, the first tick is the largest
/// multiple of step <= lo and the last the smallest multiple >= hi. For example
/// [0, 9.7] with 5 intervals gives 0, 2, 4, 6, 8, 10. A degenerate range
/// (lo == hi) is widened around its value; non-finite bounds give [0, 1].
/// target_intervals is clamped to [1, 50].
Ticks nice_ticks(double lo, double hi, int target_intervals = 5);

/// A tick label: as many decimals as the step needs ("0.25", "10", "-2"),
/// never "-0"; very large or small steps use 3 significant digits ("2e+05").
std::string format_tick(double value, double step);

// ---- layout --------------------------------------------------------------

/// An axis-aligned rectangle of pixels: columns [x, x + width), rows [y, y + height).
struct PixelRect {
  int x = 0;       // px, left column
  int y = 0;       // px, top row
  int width = 0;   // px, >= 0
  int height = 0;  // px, >= 0

  bool contains(int px, int py) const noexcept {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
};

/// Where a panel's plot area is and which data it shows. The data rectangle
/// [x0, x1] x [y0, y1] spans the plot area's pixel centres exactly: data x0
/// maps to column plot.x and x1 to column plot.x + plot.width - 1; y1 maps to
/// the top row and y0 to the bottom row.
struct PanelLayout {
  std::string id;             // key given in PanelSpec::id
  PixelRect plot;             // the plot area (inside the axes), px
  double x0 = 0.0, x1 = 1.0;  // data range on the horizontal axis, x0 < x1
  double y0 = 0.0, y1 = 1.0;  // data range on the vertical axis, y0 < y1

  /// Pixel coordinates (sub-pixel, x right, y down) of data point (x, y).
  Eigen::Vector2d to_pixel(double x, double y) const noexcept;
  /// Data coordinates of pixel (px, py): the inverse of to_pixel.
  Eigen::Vector2d to_data(double px, double py) const noexcept;
  /// Pixels per data unit along x and along y (both > 0).
  double px_per_unit_x() const noexcept;
  double px_per_unit_y() const noexcept;
};

/// One axis of a panel.
struct AxisSpec {
  std::string title;         // axis title with unit, e.g. "x [m]"; empty = none
  double lo = 0.0;           // lower end of the data shown, finite
  double hi = 1.0;           // upper end, finite; lo == hi is widened
  bool nice = true;          // widen [lo, hi] to the enclosing ticks
  int target_intervals = 5;  // about this many tick intervals, in [1, 50]
  bool tick_labels = true;   // print the tick values
  bool grid = true;          // light grid lines across the plot at the interior ticks
  // Non-empty: a categorical axis, the tick at integer i is labelled categories[i].
  // (The "= {}" keeps GCC's -Wmissing-field-initializers quiet for brace-built specs.)
  std::vector<std::string> categories = {};
};

/// A panel to add to a canvas.
struct PanelSpec {
  std::string id;             // name for look-ups in the returned layouts
  std::string title;          // drawn above the plot area; empty = none
  PixelRect cell;             // the part of the canvas the panel may use, px; margins are inside it
  AxisSpec x;                 // horizontal axis
  AxisSpec y;                 // vertical axis
  bool equal_aspect = false;  // equal px per unit on both axes (maps, side views); the plot
                              // area shrinks and centres in the cell to keep it
  int reserve_right = 0;      // px kept free right of the plot area (colour bars), >= 0
};

// ---- styles --------------------------------------------------------------

/// Dash pattern of a line: dashes 8 and gaps 5 px long (dotted: 1.5 and 3.5), scaled
/// with the width; the pattern runs on across the vertices of a polyline.
enum class LineDash { solid, dashed, dotted };

/// How a line or an outline is stroked (anti-aliased).
struct LineStyle {
  Color color = kBlack;
  int width = 1;  // px, >= 1; 0 draws nothing
  LineDash dash = LineDash::solid;
};

/// How a shape is filled; translucent fills blend over what is already drawn.
struct FillStyle {
  Color color = kBlack;
  double alpha = 1.0;  // opacity in [0, 1]; 0 draws nothing
};

/// Marker shapes, sized by their diameter in px; the triangle points up.
enum class Marker { circle, square, triangle, diamond, cross, star };

/// Text alignment relative to its anchor point.
enum class HAlign { left, center, right };
enum class VAlign { top, middle, bottom };

/// Font, colour and alignment of text (OpenCV's Hershey simplex font, anti-aliased).
struct TextStyle {
  Color color = kBlack;
  double scale = 0.45;        // cv::FONT_HERSHEY_SIMPLEX scale; 0.45 is ~10 px cap height
  int thickness = 1;          // stroke width, px
  HAlign h = HAlign::left;    // which side of the text the anchor is on
  VAlign v = VAlign::bottom;  // top, middle or baseline
};

/// What a legend entry shows as its sample.
enum class LegendKind { line, marker, patch };

/// One row of a legend: a sample and its label.
struct LegendEntry {
  std::string label;
  Color color = kBlack;
  LegendKind kind = LegendKind::line;
  LineDash dash = LineDash::solid;  // for lines
  Marker marker = Marker::circle;   // for markers
  int width = 2;                    // line width, px
  double alpha = 1.0;               // patch opacity
};

/// Where a legend goes inside the plot area; `best` picks the corner whose
/// box covers the fewest pixels drawn since the panel was added (a heat map
/// counts as background); ties go to top right, top left, bottom right, bottom left.
enum class Corner { best, top_left, top_right, bottom_left, bottom_right };

/// Height in px of the legend box Panel::legend draws for `entries` in a plot area
/// `plot_width` px wide (labels wider than the area wrap onto more rows).
int legend_height(const std::vector<LegendEntry>& entries, int plot_width);

// ---- canvas and panels ---------------------------------------------------

class Panel;
namespace detail {
struct CanvasAccess;  // src/viz: the raster behind a canvas, for the video writer
}  // namespace detail

/// A white raster of width x height px to draw figures on. Copying copies the
/// pixels (video frames start from a copy of a drawn background). A moved-from
/// canvas may only be assigned to or destroyed.
class Canvas {
 public:
  /// Throws ConfigError unless 16 <= width, height <= 16384.
  Canvas(int width, int height);
  Canvas(const Canvas& other);
  Canvas& operator=(const Canvas& other);
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;
  ~Canvas();

  int width() const noexcept;
  int height() const noexcept;

  /// Lays out the panel in spec.cell and draws its frame, grid, ticks, tick
  /// labels, axis titles and title. Throws ConfigError for a non-finite axis
  /// range or a cell too small for the margins.
  Panel add_panel(const PanelSpec& spec);
  /// The panel added index-th (0-based); checked.
  Panel panel(int index);
  int panel_count() const noexcept;
  std::vector<PanelLayout> layouts() const;

  /// The figure title, centred, its baseline 26 px from the top (the figure
  /// functions keep the top 44 px for it).
  void title(const std::string& text);
  /// Text anchored at pixel (px, py).
  void text(double px, double py, const std::string& text, const TextStyle& style);
  /// Text rotated 90 degrees counter-clockwise (reads bottom to top), centred at (px, py).
  void vertical_text(double px, double py, const std::string& text, const TextStyle& style);
  /// A vertical colour bar in `area` (a 14 px bar, low values at the bottom)
  /// with ticks, tick labels and a vertical label to its right. `lighten` in
  /// [0, 1] mixes the colours with white as a heat map drawn with alpha
  /// 1 - lighten over white shows them.
  void colorbar(const PixelRect& area, Colormap map, double lo, double hi, const std::string& label,
                double lighten = 0.0);
  /// Filled rectangle in pixels (e.g. a video's info box).
  void fill_rect(const PixelRect& rect, const FillStyle& fill, const LineStyle& edge);

  /// A copy of the pixels.
  Image image() const;
  /// The same drawing as an SVG document (vector shapes; heat maps and colour bars as
  /// embedded PNG patches), for papers.
  std::string svg() const;

  /// The raster and layouts (src/viz/plot_impl.hpp).
  struct Impl;

 private:
  friend class Panel;
  friend struct detail::CanvasAccess;
  std::unique_ptr<Impl> impl_;
};

/// A handle to one panel of a Canvas, valid while that canvas (or the canvas it
/// was moved into) lives; a copy of the canvas has its own panels (Canvas::panel).
/// Drawing is clipped to the plot area. Non-finite coordinates are gaps:
/// polylines break there and markers are skipped.
class Panel {
 public:
  const PanelLayout& layout() const;

  /// Connected line through (x[i], y[i]); x and y have equal length.
  void polyline(std::span<const double> x, std::span<const double> y, const LineStyle& style);
  /// Line whose segment i -> i+1 takes the colour of (v[i] + v[i+1]) / 2 on
  /// `map` over [lo, hi]. With `outline`, a dark line 2 px wider goes under it
  /// so the line stays visible on any background.
  void colored_polyline(std::span<const double> x, std::span<const double> y,
                        std::span<const double> v, Colormap map, double lo, double hi, int width,
                        bool outline);
  /// One marker per point; size is the marker's diameter in px.
  void scatter(std::span<const double> x, std::span<const double> y, Marker marker, double size,
               Color fill, Color edge);
  void marker(double x, double y, Marker marker, double size, Color fill, Color edge);
  /// Circle of radius r in data units (an ellipse unless equal_aspect).
  void circle(double cx, double cy, double r, const FillStyle& fill, const LineStyle& edge);
  /// Rectangle with corners (x0, y0) and (x1, y1) in data units.
  void rect(double x0, double y0, double x1, double y1, const FillStyle& fill,
            const LineStyle& edge);
  /// Closed polygon through the data points (x[i], y[i]).
  void polygon(std::span<const double> x, std::span<const double> y, const FillStyle& fill,
               const LineStyle& edge);
  /// Region between lo[i] and hi[i] over x[i] (translucent seed bands).
  void band(std::span<const double> x, std::span<const double> lo, std::span<const double> hi,
            const FillStyle& fill);
  /// Full-width horizontal line at y, full-height vertical line at x.
  void hline(double y, const LineStyle& style);
  void vline(double x, const LineStyle& style);
  /// Text anchored at data point (x, y), shifted by (dx, dy) px.
  void text(double x, double y, const std::string& text, const TextStyle& style, double dx = 0,
            double dy = 0);
  /// A grid of values over [x0, x1] x [y0, y1]: values(i, j) is the value at
  /// node (x0 + j (x1 - x0) / (nx - 1), y0 + i (y1 - y0) / (ny - 1)) of an
  /// ny x nx node grid (row 0 at y0), interpolated bilinearly per pixel and
  /// coloured on `map` over [lo, hi]. NaN nodes show kNoData. alpha in [0, 1]
  /// blends it over what is there. Precondition: nx, ny >= 2, x0 < x1, y0 < y1.
  void heatmap(double x0, double x1, double y0, double y1, const Eigen::MatrixXd& values,
               Colormap map, double lo, double hi, double alpha);
  /// The level set {value == level} of the same node grid, traced by
  /// marching squares (linear along cell edges; saddles split by the cell mean)
  /// and drawn solid in style.color and style.width; cells with a NaN node are skipped.
  void contour(double x0, double x1, double y0, double y1, const Eigen::MatrixXd& values,
               double level, const LineStyle& style);
  /// A centred grey note such as "no data".
  void note(const std::string& text);
  /// A legend box in a corner of the plot area; nothing for an empty list.
  void legend(const std::vector<LegendEntry>& entries, Corner corner = Corner::best);
  /// The i-th colour-bar slot in the reserve right of the plot area (each
  /// slot is kColorbarSlot px wide), for Canvas::colorbar.
  PixelRect colorbar_slot(int index) const;

  static constexpr int kColorbarSlot = 82;  // px per colour bar, including its labels

 private:
  friend class Canvas;
  Panel(Canvas::Impl* impl, int index) : impl_(impl), index_(index) {}
  Canvas::Impl* impl_;
  int index_;
};

}  // namespace auvplan::viz
