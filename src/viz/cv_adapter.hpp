#pragma once
// Internal: the seam between the viz module's plain types and OpenCV.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "auvplan/viz/image.hpp"

namespace auvplan::viz::detail {

/// OpenCV colour (B, G, R order) of a Color.
inline cv::Scalar to_scalar(Color c) { return cv::Scalar(c.b, c.g, c.r); }
inline cv::Vec3b to_vec3b(Color c) { return cv::Vec3b(c.b, c.g, c.r); }

/// Copies an 8-bit 3-channel Mat into an Image.
Image to_image(const cv::Mat& mat);

/// "<path>.tmp.<pid><suffix>" beside the target.
std::string temporary_path(const std::string& path, const std::string& suffix);
/// Renames tmp onto path; on failure removes tmp and throws IoError naming path.
void commit_temporary(const std::string& tmp, const std::string& path);
/// Writes bytes to path through a temporary and a rename; IoError on failure.
void write_bytes_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace auvplan::viz::detail
