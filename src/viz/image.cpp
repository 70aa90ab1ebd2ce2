#include "auvplan/viz/image.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvplan/core/error.hpp"
#include "viz/cv_adapter.hpp"

namespace auvplan::viz {

Color Image::at(int x, int y) const {
  AUVPLAN_CHECK(
      x >= 0 && x < width && y >= 0 && y < height,
      "pixel (" << x << ", " << y << ") outside a " << width << " x " << height << " image");
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  return Color{bgr[i + 2], bgr[i + 1], bgr[i]};
}

bool Image::well_formed() const noexcept {
  return width >= 0 && height >= 0 &&
         bgr.size() == 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  if (!image.well_formed() || image.width == 0 || image.height == 0)
    throw ConfigError(
        "encode_png: the image must be non-empty with 3 * width * height bytes; got " +
        std::to_string(image.width) + " x " + std::to_string(image.height) + " and " +
        std::to_string(image.bgr.size()) + " bytes");
  // The Mat header shares the buffer; imencode only reads it.
  const cv::Mat mat(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.bgr.data()));
  std::vector<std::uint8_t> out;
  if (!cv::imencode(".png", mat, out)) throw Error("encode_png: the PNG encoder failed");
  return out;
}

Image decode_png(const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) throw IoError("decode_png: no bytes to decode");
  const cv::Mat mat = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (mat.empty())
    throw IoError("decode_png: the " + std::to_string(bytes.size()) +
                  " bytes are not an image OpenCV can decode");
  return detail::to_image(mat);
}

void write_png(const std::string& path, const Image& image) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  detail::write_bytes_atomic(path, bytes);
}

namespace detail {

Image to_image(const cv::Mat& mat) {
  AUVPLAN_CHECK(mat.type() == CV_8UC3,
                "expected an 8-bit 3-channel image, got type " << mat.type());
  Image img;
  img.width = mat.cols;
  img.height = mat.rows;
  img.bgr.resize(3 * static_cast<std::size_t>(mat.cols) * static_cast<std::size_t>(mat.rows));
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(mat.cols);
  for (int r = 0; r < mat.rows; ++r)
    std::memcpy(img.bgr.data() + row_bytes * static_cast<std::size_t>(r), mat.ptr(r), row_bytes);
  return img;
}

std::string temporary_path(const std::string& path, const std::string& suffix) {
  // The pid keeps two processes writing the same target from sharing a temporary.
  return path + ".tmp." + std::to_string(::getpid()) + suffix;
}

void commit_temporary(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot move the finished file into place (" + why + ")");
  }
}

void write_bytes_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const std::string tmp = temporary_path(path, "");
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(path + ": cannot create the file (" + std::strerror(errno) + ")");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (out.fail()) {
    std::remove(tmp.c_str());
    throw IoError(path + ": write failed (disk full or not writable?)");
  }
  commit_temporary(tmp, path);
}

}  // namespace detail

}  // namespace auvplan::viz
