// auvplan render: the four cameras' pictures of a scenario at one pose, and their label images
// (perception/render.hpp), as PNG files.

#include <array>
#include <cmath>
#include <iostream>
#include <numbers>

#include "auvplan/io/camera_file.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/perception/render.hpp"
#include "auvplan/viz/image.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

struct RenderArgs {
  std::string scenario, config, camera, out;
  std::vector<double> pose;  // x, y, z (m), psi (deg)
  std::uint64_t seed = 1;
};

int run_render(const RenderArgs& a) {
  const io::ScenarioFile scenario = io::load_scenario(a.scenario);
  vision::StereoRigParams rig =
      a.config.empty() ? io::RunConfig().env.cameras : io::load_config(a.config).env.cameras;
  if (!a.camera.empty()) rig = io::load_camera_file(a.camera, rig);
  const perception::Renderer renderer{vision::StereoRig(rig),
                                      scenario.water.value_or(perception::WaterParams{})};
  const Vec4 eta(a.pose[0], a.pose[1], a.pose[2], a.pose[3] * std::numbers::pi / 180.0);
  const std::array<perception::RenderedView, 4> views =
      perception::render_rig(renderer, scenario.scenario, eta, a.seed);
  io::make_directories(a.out);
  const char* names[] = {"A", "B", "C", "D"};
  for (std::size_t i = 0; i < 4; ++i) {
    viz::write_png(a.out + "/" + names[i] + ".png", views[i].image);
    viz::write_label_png(a.out + "/" + names[i] + "_labels.png", views[i].labels);
  }
  std::cout << "render: " << rig.intrinsics.width << " x " << rig.intrinsics.height
            << " px pictures of cameras A, B, C, D at (" << eta(0) << ", " << eta(1) << ", "
            << eta(2) << ") m, heading " << a.pose[3] << " deg; wrote " << a.out
            << "/{A,B,C,D}.png and *_labels.png\n";
  return kExitOk;
}

}  // namespace

Command add_render(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "render", "Render the four cameras' pictures and label images of a scenario at one pose");
  auto a = std::make_shared<RenderArgs>();
  app->add_option("--scenario", a->scenario, "Scenario YAML file (its `water` section, if any)")
      ->required();
  app->add_option("--pose", a->pose, "Vehicle pose x,y,z,psi (m, m, m, degrees)")
      ->required()
      ->expected(4)
      ->delimiter(',');
  app->add_option("--out", a->out, "Output folder for A.png ... D.png and A_labels.png ...")
      ->required();
  app->add_option("--config", a->config, "Config YAML whose env.cameras rig to use");
  app->add_option("--camera", a->camera,
                  "OpenCV calibration file (intrinsics, distortion, baselines) over the rig");
  app->add_option("--seed", a->seed, "Seed of the sensor noise (default 1)");
  return {app, [a]() { return run_render(*a); }};
}

}  // namespace auvplan::cli
