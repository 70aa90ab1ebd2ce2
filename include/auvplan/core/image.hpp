#pragma once
// Raster images as plain data: an 8-bit colour image and a 16-bit label image. The
// renderer (perception) writes them, the figures (viz) draw into them, and viz/image.hpp
// encodes them as PNG; OpenCV stays behind those functions.

#include <cstdint>
#include <string_view>
#include <vector>

namespace auvplan {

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

/// A width x height image of 16-bit labels (0 = background, k + 1 = obstacle k of the
/// scenario), rows top to bottom. ids.size() == width * height.
struct LabelImage {
  int width = 0;                   // px, >= 0
  int height = 0;                  // px, >= 0
  std::vector<std::uint16_t> ids;  // width * height labels

  /// Label of pixel (x, y). Precondition as Image::at (checked).
  std::uint16_t at(int x, int y) const;
  /// True when the buffer matches the size.
  bool well_formed() const noexcept;
};

/// Throws ConfigError naming `who` unless the image is non-empty and well formed: the
/// one check every consumer of an image (encoders, detector) starts with.
void require_nonempty(const Image& image, std::string_view who);
/// As above for a label image.
void require_nonempty(const LabelImage& labels, std::string_view who);

}  // namespace auvplan
