// auvplan parallax: obstacles detected in real (or rendered) stereo pictures, matched across
// each pair, with their parallax angles in degrees (paper Sec. IV-B, Fig. 16).

#include <iomanip>
#include <iostream>
#include <numbers>

#include "auvplan/io/camera_file.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/perception/detect.hpp"
#include "auvplan/viz/image.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

struct ParallaxArgs {
  std::string left, right, up, down, camera;
  bool rectified = false;
  int min_area = perception::DetectorParams{}.min_area_px;
};

/// The largest picture file read: a 8192 x 8192 PNG of noise is about 200 MB.
constexpr std::uintmax_t kMaxPictureFileBytes = std::uintmax_t{256} << 20;

Image read_picture(const std::string& path) {
  const std::string bytes = io::read_file_bytes(path, kMaxPictureFileBytes);
  return viz::decode_image(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), path);
}

std::string px(const Vec2& p) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

void print_pair(const vision::StereoRig& rig, vision::StereoPair pair, const Image& first,
                const Image& second, const perception::DetectorParams& detector,
                const perception::MatchParams& match) {
  const bool h = pair == vision::StereoPair::horizontal;
  const char *c1 = h ? "A" : "C", *c2 = h ? "B" : "D", *t = h ? "H" : "V";
  const perception::PairMeasurement m =
      perception::measure_pair(rig, pair, first, second, detector, match);
  constexpr double kDeg = 180.0 / std::numbers::pi;
  std::cout << (h ? "horizontal" : "vertical") << " pair: " << m.first.size() << " obstacle(s) in "
            << c1 << ", " << m.second.size() << " in " << c2 << ", " << m.matches.size()
            << " matched\n"
            << std::fixed << std::setprecision(2);
  for (std::size_t i = 0; i < m.matches.size(); ++i) {
    const perception::MatchedObstacle& o = m.matches[i];
    const perception::Detection &a = m.first[static_cast<std::size_t>(o.first)],
                                &b = m.second[static_cast<std::size_t>(o.second)];
    std::cout << "  obstacle " << i + 1 << ": " << c1 << " centre " << px(a.centre) << " px ("
              << a.area_px << " px), " << c2 << " centre " << px(b.centre) << " px (" << b.area_px
              << " px); theta_" << c1 << " = " << o.angles.first * kDeg << " deg, theta_" << c2
              << " = " << o.angles.second * kDeg << " deg, theta_" << t << " = " << o.theta * kDeg
              << " deg (eq. (17) window: " << o.theta_windowed * kDeg << " deg), triangulated "
              << o.centre_rig.norm() << " m from the rig\n";
  }
}

int run_parallax(const ParallaxArgs& a) {
  const vision::StereoRig rig(io::load_camera_file(a.camera));
  perception::DetectorParams detector;
  detector.min_area_px = a.min_area;
  perception::MatchParams match;
  match.rectified = a.rectified;
  print_pair(rig, vision::StereoPair::horizontal, read_picture(a.left), read_picture(a.right),
             detector, match);
  if (!a.up.empty())
    print_pair(rig, vision::StereoPair::vertical, read_picture(a.up), read_picture(a.down),
               detector, match);
  return kExitOk;
}

}  // namespace

Command add_parallax(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "parallax", "Detect obstacles in stereo pictures and print their parallax (Fig. 16)");
  auto a = std::make_shared<ParallaxArgs>();
  app->add_option("--left", a->left, "Picture of camera A (left), PNG")->required();
  app->add_option("--right", a->right, "Picture of camera B (right)")->required();
  auto* up = app->add_option("--up", a->up, "Picture of camera C (upper)");
  auto* down = app->add_option("--down", a->down, "Picture of camera D (lower)");
  up->needs(down);
  down->needs(up);
  app->add_option("--camera", a->camera,
                  "OpenCV calibration file: image size, camera_matrix, distortion, baselines")
      ->required();
  app->add_flag("--rectified", a->rectified,
                "The pairs are rectified: a match must lie on one epipolar line (default: not, "
                "matching by order and colour; one obstacle per picture always matches)");
  app->add_option("--min-area", a->min_area, "Smallest obstacle in pixels (default 50)")
      ->check(count_in(1, 100000000));
  return {app, [a]() { return run_parallax(*a); }};
}

}  // namespace auvplan::cli
