#include "auvplan/viz/image.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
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

std::vector<std::uint8_t> encode_png(const Image& image) {
  require_nonempty(image, "encode_png");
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

namespace {

std::int64_t big_endian(const std::vector<std::uint8_t>& b, std::size_t at, int bytes) {
  std::int64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | b[at + static_cast<std::size_t>(i)];
  return v;
}

/// CRC-32 (ISO 3309, as PNG chunks use it) of `n` bytes.
std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

/// Why a PNG's chunk structure is broken (a length past the end, a CRC that does not match,
/// no IDAT or no IEND), or "" when it is whole. libpng prints such errors to stderr itself
/// before OpenCV's decoder fails, so they are caught here first.
std::string png_structure_problem(const std::vector<std::uint8_t>& b) {
  bool idat = false;
  for (std::size_t at = 8; at + 12 <= b.size();) {
    const auto length = static_cast<std::size_t>(big_endian(b, at, 4));
    if (length > b.size() - at - 12) return "a chunk runs past the end of the file";
    const std::string type(b.begin() + static_cast<std::ptrdiff_t>(at + 4),
                           b.begin() + static_cast<std::ptrdiff_t>(at + 8));
    if (crc32(b.data() + at + 4, length + 4) !=
        static_cast<std::uint32_t>(big_endian(b, at + 8 + length, 4)))
      return "the CRC of its " + type + " chunk does not match (the file is damaged)";
    if (type == "IDAT") idat = true;
    if (type == "IEND") return idat ? "" : "it has no IDAT chunk (no pixels)";
    at += 12 + length;
  }
  return "it ends before its IEND chunk (the file is cut short)";
}

/// Width and height from a PNG's IHDR; false when the bytes are not a PNG or are cut short.
bool declared_size(const std::vector<std::uint8_t>& b, std::int64_t& w, std::int64_t& h) {
  static constexpr std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || !std::equal(kPng, kPng + 8, b.begin())) return false;
  w = big_endian(b, 16, 4), h = big_endian(b, 20, 4);
  return true;
}

}  // namespace

Image decode_image(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  std::int64_t w = 0, h = 0;
  if (!declared_size(bytes, w, h))
    throw IoError(name + ": not a PNG picture (or its header is cut short); expected PNG");
  if (w <= 0 || h <= 0 || w > kMaxImagePixels / h)
    throw IoError(name + ": the header declares " + std::to_string(w) + " x " + std::to_string(h) +
                  " pixels; expected at most " + std::to_string(kMaxImagePixels) + " in all");
  if (const std::string why = png_structure_problem(bytes); !why.empty())
    throw IoError(name + ": not a valid PNG: " + why);
  try {
    return decode_png(bytes);
  } catch (const IoError& e) {
    throw IoError(name + ": " + e.what());
  }
}

void write_png(const std::string& path, const Image& image) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  detail::write_bytes_atomic(path, bytes);
}

std::vector<std::uint8_t> encode_label_png(const LabelImage& labels) {
  require_nonempty(labels, "encode_label_png");
  const cv::Mat mat(labels.height, labels.width, CV_16UC1,
                    const_cast<std::uint16_t*>(labels.ids.data()));
  std::vector<std::uint8_t> out;
  if (!cv::imencode(".png", mat, out)) throw Error("encode_label_png: the PNG encoder failed");
  return out;
}

void write_label_png(const std::string& path, const LabelImage& labels) {
  detail::write_bytes_atomic(path, encode_label_png(labels));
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
