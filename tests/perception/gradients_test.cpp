// The detector's depth-edge gradient (src/perception/gradients.hpp) against cv::Sobel on the
// whole picture: the same integers at every pixel of any rectangle, the picture's edges included.
#include "perception/gradients.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "auvplan/core/rng.hpp"

namespace auvplan::perception {
namespace {

/// The largest channel's |dx| + |dy| of cv::Sobel on the whole picture, at (x, y).
int sobel_largest(const cv::Mat& dx, const cv::Mat& dy, int x, int y) {
  int largest = 0;
  for (int ch = 0; ch < 3; ++ch)
    largest = std::max(largest,
                       std::abs(dx.at<cv::Vec3s>(y, x)[ch]) + std::abs(dy.at<cv::Vec3s>(y, x)[ch]));
  return largest;
}

/// Every row of `area` from a window of the picture one pixel round it (clipped to the
/// picture), against cv::Sobel; the number of pixels that differ.
int differing(const cv::Mat& picture, const cv::Rect& area) {
  cv::Mat dx, dy;
  cv::Sobel(picture, dx, CV_16S, 1, 0);
  cv::Sobel(picture, dy, CV_16S, 0, 1);
  const cv::Rect window = cv::Rect(area.x - 1, area.y - 1, area.width + 2, area.height + 2) &
                          cv::Rect(0, 0, picture.cols, picture.rows);
  const cv::Mat smooth = picture(window).clone();  // the window alone, as the detector has it
  std::vector<std::int16_t> largest(static_cast<std::size_t>(area.width));
  int bad = 0;
  for (int r = 0; r < area.height; ++r) {
    detail::largest_sobel_row(smooth, window, picture.size(), area, r, largest.data());
    for (int c = 0; c < area.width; ++c)
      bad += largest[static_cast<std::size_t>(c)] != sobel_largest(dx, dy, area.x + c, area.y + r);
  }
  return bad;
}

cv::Mat random_picture(int width, int height, Rng& rng) {
  cv::Mat picture(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width * 3; ++x)
      picture.ptr<std::uint8_t>(y)[x] = static_cast<std::uint8_t>(rng.below(256));
  return picture;
}

TEST(LargestSobelRow, EqualsOpenCvsSobelOverTheWholePictureAndInnerRectangles) {
  Rng rng(11);
  const cv::Mat picture = random_picture(37, 29, rng);  // odd sides, and a vector's tail
  EXPECT_EQ(differing(picture, {0, 0, 37, 29}), 0);
  EXPECT_EQ(differing(picture, {5, 7, 20, 9}), 0);
}

TEST(LargestSobelRow, EqualsOpenCvsSobelInRectanglesOnEachEdgeAndCorner) {
  Rng rng(12);
  const cv::Mat picture = random_picture(40, 30, rng);
  for (const cv::Rect area : {cv::Rect(0, 4, 6, 10), cv::Rect(34, 4, 6, 10), cv::Rect(8, 0, 10, 3),
                              cv::Rect(8, 27, 10, 3), cv::Rect(0, 0, 1, 1), cv::Rect(39, 29, 1, 1),
                              cv::Rect(0, 0, 40, 1), cv::Rect(39, 0, 1, 30)})
    EXPECT_EQ(differing(picture, area), 0) << area;
}

TEST(LargestSobelRow, EqualsOpenCvsSobelInRandomRectangles) {
  Rng rng(13);
  const cv::Mat picture = random_picture(64, 48, rng);
  for (int trial = 0; trial < 50; ++trial) {
    const int x = static_cast<int>(rng.below(64)), y = static_cast<int>(rng.below(48));
    const int w = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(64 - x)));
    const int h = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(48 - y)));
    EXPECT_EQ(differing(picture, {x, y, w, h}), 0) << cv::Rect(x, y, w, h);
  }
}

TEST(LargestSobelRow, AStepOfOneGreyLevelReadsFourAcrossItAndZeroAlongIt) {
  cv::Mat picture(6, 8, CV_8UC3, cv::Scalar(10, 10, 10));
  picture(cv::Rect(4, 0, 4, 6)).setTo(cv::Scalar(10, 11, 10));  // green steps at x = 4
  const cv::Rect area(0, 0, 8, 6);
  std::vector<std::int16_t> largest(8);
  detail::largest_sobel_row(picture, area, picture.size(), area, 2, largest.data());
  // 1 + 2 + 1 across the step, on both pixels beside it; nothing along the rows.
  EXPECT_EQ(largest, (std::vector<std::int16_t>{0, 0, 0, 4, 4, 0, 0, 0}));
}

}  // namespace
}  // namespace auvplan::perception
