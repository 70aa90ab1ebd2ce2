// Colour scales and the categorical palette.

#include "auvplan/viz/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace auvplan::viz {
namespace {

// Relative luminance (Rec. 709 weights on sRGB values; enough for ordering).
double luma(Color c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(Colormap, EndpointsAreMatplotlibs) {
  EXPECT_EQ(colormap(Colormap::viridis, 0.0), (Color{68, 1, 84}));     // #440154
  EXPECT_EQ(colormap(Colormap::viridis, 1.0), (Color{253, 231, 37}));  // #fde725
  EXPECT_EQ(colormap(Colormap::magma, 0.0), (Color{0, 0, 4}));         // #000004
  EXPECT_EQ(colormap(Colormap::magma, 1.0), (Color{252, 253, 191}));   // #fcfdbf
  EXPECT_EQ(colormap(Colormap::viridis, 0.5), (Color{33, 145, 140}));  // #21918c
}

TEST(Colormap, ClampsOutOfRangeAndGreysNaN) {
  EXPECT_EQ(colormap(Colormap::viridis, -3.0), colormap(Colormap::viridis, 0.0));
  EXPECT_EQ(colormap(Colormap::viridis, 7.0), colormap(Colormap::viridis, 1.0));
  EXPECT_EQ(colormap(Colormap::magma, std::numeric_limits<double>::quiet_NaN()), kNoData);
}

TEST(Colormap, ValueOverloadMapsTheRange) {
  EXPECT_EQ(colormap(Colormap::viridis, 30.0, 20.0, 40.0), colormap(Colormap::viridis, 0.5));
  EXPECT_EQ(colormap(Colormap::viridis, 20.0, 20.0, 40.0), colormap(Colormap::viridis, 0.0));
  // A degenerate range maps everything to the middle.
  EXPECT_EQ(colormap(Colormap::viridis, 5.0, 3.0, 3.0), colormap(Colormap::viridis, 0.5));
}

TEST(Colormap, EqualsOpenCvsTablesForEvery8BitInput) {
  cv::Mat ramp(256, 1, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(i) = static_cast<std::uint8_t>(i);
  for (const auto& [m, cv_map] : {std::pair{Colormap::viridis, cv::COLORMAP_VIRIDIS},
                                  std::pair{Colormap::magma, cv::COLORMAP_MAGMA}}) {
    cv::Mat bgr;
    cv::applyColorMap(ramp, bgr, cv_map);
    for (int i = 0; i < 256; ++i) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(i);
      EXPECT_EQ(colormap(m, i / 255.0), (Color{c[2], c[1], c[0]})) << to_string(m) << " " << i;
    }
  }
}

TEST(Colormap, PicksTheNearestTableEntry) {
  // 0.05 * 255 = 12.75, so entry 13 of OpenCV's viridis.
  EXPECT_EQ(colormap(Colormap::viridis, 0.05), (Color{72, 20, 103}));
}

TEST(Colormap, LuminanceRisesMonotonically) {
  // Both scales are sequential: a larger value is never darker.
  for (Colormap m : {Colormap::viridis, Colormap::magma}) {
    double prev = -1;
    for (int i = 0; i <= 200; ++i) {
      const double l = luma(colormap(m, i / 200.0));
      EXPECT_GE(l, prev - 0.5) << to_string(m) << " at " << i / 200.0;
      prev = l;
    }
  }
}

TEST(Colormap, NamesRoundTrip) {
  for (Colormap m : {Colormap::viridis, Colormap::magma}) {
    Colormap out = Colormap::viridis;
    ASSERT_TRUE(parse_colormap(to_string(m), out));
    EXPECT_EQ(out, m);
  }
  Colormap out = Colormap::magma;
  EXPECT_FALSE(parse_colormap("jet", out));
  EXPECT_EQ(out, Colormap::magma);
}

TEST(Categorical, Tab10WrapsBothWays) {
  EXPECT_EQ(categorical(0), (Color{31, 119, 180}));
  EXPECT_EQ(categorical(3), (Color{214, 39, 40}));
  EXPECT_EQ(categorical(10), categorical(0));
  EXPECT_EQ(categorical(-1), categorical(9));
  for (int i = 0; i < 10; ++i)
    for (int j = i + 1; j < 10; ++j) EXPECT_NE(categorical(i), categorical(j));
}

TEST(Lighten, MixesWithWhite) {
  const Color c{100, 0, 200};
  EXPECT_EQ(lighten(c, 0.0), c);
  EXPECT_EQ(lighten(c, 1.0), kWhite);
  EXPECT_EQ(lighten(c, 0.5), (Color{178, 128, 228}));
  EXPECT_EQ(lighten(c, 2.0), kWhite);  // clamped
}

}  // namespace
}  // namespace auvplan::viz
