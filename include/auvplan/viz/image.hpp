#pragma once
// Raster images as plain data, their PNG encoding and the one function that
// writes a PNG file. OpenCV stays behind these functions (src/viz).

#include <cstdint>
#include <string>
#include <vector>

namespace auvplan::viz {

/// An 8-bit sRGB colour.
struct Color {
  std::uint8_t r = 0;  // red, 0..255
  std::uint8_t g = 0;  // green, 0..255
  std::uint8_t b = 0;  // blue, 0..255

  friend constexpr bool operator==(const Color&, const Color&) = default;
};

inline constexpr Color kWhite{255, 255, 255};
inline constexpr Color kBlack{0, 0, 0};

/// A width x height 8-bit colour image, rows top to bottom, each row left to
/// right, three bytes per pixel in B, G, R order (OpenCV's layout, so no copy is
/// needed to encode it). bgr.size() == 3 * width * height.
struct Image {
  int width = 0;                  // px, >= 0
  int height = 0;                 // px, >= 0
  std::vector<std::uint8_t> bgr;  // 3 * width * height bytes

  /// Colour of pixel (x, y), x to the right and y down from the top-left corner.
  /// Precondition: 0 <= x < width, 0 <= y < height (checked, aborts otherwise).
  Color at(int x, int y) const;
  /// True when the image has the stated size and its buffer matches it.
  bool well_formed() const noexcept;
};

/// PNG bytes of an image (lossless, default compression). Throws ConfigError
/// when the image is empty or its buffer does not match its size, Error when
/// the encoder fails.
std::vector<std::uint8_t> encode_png(const Image& image);

/// The image held by PNG (or any format OpenCV reads) bytes, converted to 8-bit
/// BGR. Throws IoError when the bytes cannot be decoded.
Image decode_png(const std::vector<std::uint8_t>& bytes);

/// Writes the image as a PNG file at `path`, atomically: the bytes go to
/// "<path>.tmp.<pid>" first, which is renamed onto `path` once complete, so a
/// reader never sees a partial file. On any failure the temporary is removed
/// and IoError names `path` and the reason.
void write_png(const std::string& path, const Image& image);

}  // namespace auvplan::viz
