// The camera picture reader (viz::decode_image: the declared size is checked before OpenCV
// decodes), then detection in what it decoded.
#include "auvplan/perception/detect.hpp"
#include "auvplan/viz/image.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  fuzz::expect_accept_or_refuse([&] {
    const Image image = viz::decode_image(std::vector<std::uint8_t>(data, data + size), "fuzz.png");
    if (!image.well_formed()) fuzz::finding("a decoded picture whose buffer is not its size");
    (void)perception::detect_obstacles(image);
  });
  return 0;
}
