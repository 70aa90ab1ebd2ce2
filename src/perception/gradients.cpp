#include "perception/gradients.hpp"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace auvplan::perception::detail {

namespace {

/// i within [0, n) as OpenCV's default border (BORDER_REFLECT_101) takes it: -1 is 1, n is n - 2.
int reflect_101(int i, int n) {
  if (n == 1) return 0;
  return i < 0 ? -i : i >= n ? 2 * n - 2 - i : i;
}

}  // namespace

/// One pass over the three rows instead of two filters and a pass over their outputs; the
/// inner pixels' channels take one loop the compiler vectorises, the picture's edge pixels
/// their own with the border reflected.
void largest_sobel_row(const cv::Mat& smooth, const cv::Rect& window, const cv::Size& picture,
                       const cv::Rect& area, int row, std::int16_t* __restrict largest) {
  const int y = area.y + row;
  const std::uint8_t* __restrict up =
      smooth.ptr<std::uint8_t>(reflect_101(y - 1, picture.height) - window.y);
  const std::uint8_t* __restrict mid = smooth.ptr<std::uint8_t>(y - window.y);
  const std::uint8_t* __restrict down =
      smooth.ptr<std::uint8_t>(reflect_101(y + 1, picture.height) - window.y);
  thread_local std::vector<std::int16_t> per_channel;
  per_channel.resize(3 * static_cast<std::size_t>(area.width));
  std::int16_t* __restrict g = per_channel.data();
  const auto channel = [&](int x, int ch) {  // any pixel, the border reflected
    const int l = 3 * (reflect_101(x - 1, picture.width) - window.x) + ch;
    const int c = 3 * (x - window.x) + ch;
    const int r = 3 * (reflect_101(x + 1, picture.width) - window.x) + ch;
    const int dx = (up[r] - up[l]) + 2 * (mid[r] - mid[l]) + (down[r] - down[l]);
    const int dy = (down[l] + 2 * down[c] + down[r]) - (up[l] + 2 * up[c] + up[r]);
    return static_cast<std::int16_t>(std::abs(dx) + std::abs(dy));
  };
  const int first = std::max(area.x, 1), last = std::min(area.x + area.width, picture.width - 1);
  for (int x = area.x; x < first; ++x)
    for (int ch = 0; ch < 3; ++ch) g[3 * (x - area.x) + ch] = channel(x, ch);
  const int k0 = 3 * (first - window.x), k1 = 3 * (last - window.x),
            shift = 3 * (area.x - window.x);
  for (int k = k0; k < k1; ++k) {
    const int dx =
        (up[k + 3] - up[k - 3]) + 2 * (mid[k + 3] - mid[k - 3]) + (down[k + 3] - down[k - 3]);
    const int dy = (down[k - 3] + 2 * down[k] + down[k + 3]) - (up[k - 3] + 2 * up[k] + up[k + 3]);
    g[k - shift] = static_cast<std::int16_t>(std::abs(dx) + std::abs(dy));
  }
  for (int x = std::max(last, area.x); x < area.x + area.width; ++x)
    for (int ch = 0; ch < 3; ++ch) g[3 * (x - area.x) + ch] = channel(x, ch);
  for (int c = 0; c < area.width; ++c)
    largest[c] = std::max(std::max(g[3 * c], g[3 * c + 1]), g[3 * c + 2]);
}

}  // namespace auvplan::perception::detail
