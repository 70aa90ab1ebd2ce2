#pragma once
// The PNG encoding of the plain images of core/image.hpp and the functions that write
// PNG files. OpenCV stays behind these functions (src/viz).

#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/core/image.hpp"

namespace auvplan::viz {

/// PNG bytes of an image (lossless, default compression). Throws ConfigError
/// when the image is empty or its buffer does not match its size, Error when
/// the encoder fails.
std::vector<std::uint8_t> encode_png(const Image& image);

/// The image held by PNG (or any format OpenCV reads) bytes, converted to 8-bit
/// BGR. Throws IoError when the bytes cannot be decoded.
Image decode_png(const std::vector<std::uint8_t>& bytes);

/// The largest picture decode_image accepts: 8192 x 8192 (a 67-megapixel camera; 201 MB
/// decoded).
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{8192} * 8192;

/// A camera picture from PNG bytes (`name` for messages), as 8-bit BGR. The size its header
/// declares is checked against kMaxImagePixels before anything is decoded, so a hostile header
/// cannot make the decoder allocate, and the chunk structure and every chunk's CRC are checked
/// first too, since libpng prints its own complaints to stderr. (JPEG is not read: libjpeg
/// prints warnings about damaged files to stderr that no caller can suppress.) Throws IoError
/// naming `name` for other formats, damaged files, sizes above the bound and undecodable bytes.
Image decode_image(const std::vector<std::uint8_t>& bytes, const std::string& name);

/// Writes the image as a PNG file at `path`, atomically: the bytes go to
/// "<path>.tmp.<pid>" first, which is renamed onto `path` once complete, so a
/// reader never sees a partial file. On any failure the temporary is removed
/// and IoError names `path` and the reason.
void write_png(const std::string& path, const Image& image);

/// PNG bytes of a label image: 16-bit grey, one label per pixel. Throws ConfigError when the
/// image is empty or its buffer does not match its size, Error when the encoder fails.
std::vector<std::uint8_t> encode_label_png(const LabelImage& labels);

/// Writes a label image as a 16-bit PNG, atomically as write_png.
void write_label_png(const std::string& path, const LabelImage& labels);

}  // namespace auvplan::viz
