#include "auvplan/core/image.hpp"

#include <string>

#include "auvplan/core/error.hpp"

namespace auvplan {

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

std::uint16_t LabelImage::at(int x, int y) const {
  AUVPLAN_CHECK(
      x >= 0 && x < width && y >= 0 && y < height,
      "pixel (" << x << ", " << y << ") outside a " << width << " x " << height << " label image");
  return ids[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
             static_cast<std::size_t>(x)];
}

bool LabelImage::well_formed() const noexcept {
  return width >= 0 && height >= 0 &&
         ids.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

void require_nonempty(const Image& image, std::string_view who) {
  if (image.well_formed() && image.width > 0 && image.height > 0) return;
  throw ConfigError(std::string(who) +
                    ": the image must be non-empty with 3 * width * height bytes; got " +
                    std::to_string(image.width) + " x " + std::to_string(image.height) + " and " +
                    std::to_string(image.bgr.size()) + " bytes");
}

void require_nonempty(const LabelImage& labels, std::string_view who) {
  if (labels.well_formed() && labels.width > 0 && labels.height > 0) return;
  throw ConfigError(std::string(who) +
                    ": the label image must be non-empty with width * height labels; got " +
                    std::to_string(labels.width) + " x " + std::to_string(labels.height) + " and " +
                    std::to_string(labels.ids.size()) + " labels");
}

}  // namespace auvplan
