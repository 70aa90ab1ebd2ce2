#pragma once
// The detector's depth-edge gradient, apart so that a test can hold it to cv::Sobel.

#include <cstdint>
#include <opencv2/core.hpp>

namespace auvplan::perception::detail {

/// Per pixel of row `row` of `area`, the largest channel's |dx| + |dy| of the 3 x 3 Sobel pair
/// of the 8-bit, 3-channel picture `smooth`, as cv::Sobel into 16-bit integers gives it on the
/// whole picture (exact integers; BORDER_REFLECT_101 at the picture's edges). `smooth` holds
/// the rectangle `window` of a `picture`-sized picture; `window` holds `area` and a pixel round
/// it except where the picture ends. `largest` takes area.width values.
void largest_sobel_row(const cv::Mat& smooth, const cv::Rect& window, const cv::Size& picture,
                       const cv::Rect& area, int row, std::int16_t* largest);

}  // namespace auvplan::perception::detail
