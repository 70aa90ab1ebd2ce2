// The camera calibration reader (io::parse_camera_file, OpenCV's FileStorage underneath); an
// accepted rig must build.
#include "auvplan/io/camera_file.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  fuzz::expect_accept_or_refuse([&] {
    const vision::StereoRigParams p = io::parse_camera_file(fuzz::as_text(data, size), "fuzz.yaml");
    (void)vision::StereoRig(p);
  });
  return 0;
}
