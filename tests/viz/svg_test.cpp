// The vector twin of a canvas: the same shapes at the same places, a well-formed
// document, clipped panels, escaped text, and tiling that keeps ids apart.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <stack>
#include <string>

#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/plot.hpp"

namespace auvplan::viz {
namespace {

using ::testing::HasSubstr;

// Tags open and close in order (no XML parser in the dependencies; this is the part of
// well-formedness our writer could get wrong). A scan, not std::regex: libstdc++'s regex
// recurses once per character and overflows the stack on a tag that holds an embedded PNG
// (seen under ASan).
bool balanced(const std::string& doc) {
  std::stack<std::string> open;
  for (std::size_t at = doc.find('<'); at != std::string::npos; at = doc.find('<', at + 1)) {
    const std::size_t close = doc.find('>', at);
    if (close == std::string::npos) return false;
    const bool closing = doc[at + 1] == '/';
    const std::size_t name_at = at + (closing ? 2 : 1);
    std::size_t name_end = name_at;
    while (name_end < close && std::isalpha(static_cast<unsigned char>(doc[name_end]))) ++name_end;
    if (name_end == name_at || doc[close - 1] == '/') continue;  // <?xml, <!--, or self-closing
    const std::string name = doc.substr(name_at, name_end - name_at);
    if (!closing) {
      open.push(name);
    } else {
      if (open.empty() || open.top() != name) return false;
      open.pop();
    }
    at = close;
  }
  return open.empty();
}

TEST(Svg, TheBalanceCheckItselfRefusesMisnestedTags) {
  EXPECT_TRUE(balanced("<?xml v?><svg><g><rect x=\"1\"/></g><!-- c --></svg>"));
  EXPECT_FALSE(balanced("<svg><g></svg></g>"));
  EXPECT_FALSE(balanced("<svg><g>"));
  EXPECT_FALSE(balanced("<svg"));
}

int count(const std::string& doc, const std::string& what) {
  int n = 0;
  for (std::size_t at = doc.find(what); at != std::string::npos; at = doc.find(what, at + 1)) ++n;
  return n;
}

PanelSpec panel_spec() {
  PanelSpec s;
  s.id = "p";
  s.title = "a <panel> & its title";
  s.cell = PixelRect{0, 0, 400, 300};
  s.x = AxisSpec{"x [m]", 0, 10};
  s.y = AxisSpec{"y [m]", 0, 5};
  return s;
}

// The writer's number format: two decimals, trailing zeros dropped.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string t(buf);
  while (t.back() == '0') t.pop_back();
  if (t.back() == '.') t.pop_back();
  return t;
}

TEST(Svg, ShapesSitWhereTheirPixelsAre) {
  Canvas canvas(400, 300);
  Panel panel = canvas.add_panel(panel_spec());
  const std::vector<double> x = {1, 5, 9}, y = {1, 4, 2};
  panel.polyline(x, y, LineStyle{Color{10, 20, 30}, 2, LineDash::dashed});
  panel.marker(5, 2.5, Marker::circle, 8, Color{200, 0, 0}, kBlack);
  const std::string doc = canvas.svg();
  EXPECT_EQ(doc.rfind("<?xml", 0), 0u);
  EXPECT_THAT(doc, HasSubstr("width=\"400\" height=\"300\""));
  EXPECT_TRUE(balanced(doc));
  // The polyline's first vertex is the pixel centre of data (1, 1), +0.5 in SVG's frame.
  const Eigen::Vector2d p = panel.layout().to_pixel(1, 1);
  EXPECT_THAT(doc, HasSubstr("points=\"" + num(p.x() + 0.5) + "," + num(p.y() + 0.5) + " "));
  EXPECT_THAT(doc, HasSubstr("stroke=\"rgb(10,20,30)\" stroke-width=\"2\""));
  EXPECT_THAT(doc, HasSubstr("stroke-dasharray=\"12.8,8\""));  // dashes of 8 w, gaps of 5 w
  EXPECT_THAT(doc, HasSubstr("fill=\"rgb(200,0,0)\""));
  // Drawing in the panel is clipped to its plot area.
  EXPECT_THAT(doc, HasSubstr("<clipPath id=\"clip0\"><rect x=\"" +
                             std::to_string(panel.layout().plot.x) + "\""));
  EXPECT_GE(count(doc, "clip-path=\"url(#clip0)\""), 2);
  // Text is escaped and keeps its content.
  EXPECT_THAT(doc, HasSubstr("a &lt;panel&gt; &amp; its title</text>"));
  EXPECT_THAT(doc, HasSubstr(">x [m]</text>"));
  EXPECT_THAT(doc, HasSubstr("rotate(-90)"));  // the y title reads bottom to top
}

TEST(Svg, HeatMapsAreEmbeddedPixelsAndFiguresCarryTheirTwin) {
  Canvas canvas(400, 300);
  Panel panel = canvas.add_panel(panel_spec());
  Eigen::MatrixXd v(2, 2);
  v << 0, 1, 2, 3;
  panel.heatmap(0, 10, 0, 5, v, Colormap::viridis, 0, 3, 1.0);
  const std::string doc = canvas.svg();
  EXPECT_EQ(count(doc, "href=\"data:image/png;base64,iVBORw0KGgo"), 1);  // the PNG signature
  EXPECT_TRUE(balanced(doc));

  Series s;
  s.name = "run";
  s.x = {0, 1, 2};
  s.y = {0, 1, 4};
  const Figure f = render_learning_curve({s});
  EXPECT_TRUE(balanced(f.svg));
  EXPECT_GE(count(f.svg, "<polyline"), 2);       // the curve and its legend sample
  EXPECT_THAT(f.svg, HasSubstr(">run</text>"));  // the legend
}

TEST(Svg, TilingPlacesEachDocumentInItsCellAndKeepsClipIdsApart) {
  Series s;
  s.name = "a";
  s.x = {0, 1};
  s.y = {1, 2};
  LearningCurveOptions o;
  o.width = 300;
  o.height = 300;
  const std::string one = render_learning_curve({s}, o).svg;
  const std::string tiled = tile_svg({one, one, one}, 300, 300, 2);
  EXPECT_TRUE(balanced(tiled));
  EXPECT_THAT(tiled, HasSubstr("width=\"600\" height=\"600\""));
  EXPECT_THAT(tiled, HasSubstr("<svg x=\"300\" y=\"0\""));
  EXPECT_THAT(tiled, HasSubstr("<svg x=\"0\" y=\"300\""));
  EXPECT_THAT(tiled, HasSubstr("id=\"t2_clip0\""));
  EXPECT_THAT(tiled, HasSubstr("url(#t1_clip0)"));
  EXPECT_EQ(count(tiled, "id=\"clip0\""), 0);
  EXPECT_EQ(count(tiled, "<?xml"), 1);
}

}  // namespace
}  // namespace auvplan::viz
