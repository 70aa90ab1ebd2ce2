// auvplan snr-map: the predicted SNR over the scenario's region after the
// start-of-episode survey (the paper's Fig. 9(a)), as CSV and as a PNG heat map.

#include <iostream>
#include <sstream>

#include "auvplan/channel/snr_map.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/scene_adapter.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

struct SnrMapArgs {
  std::string scenario, config, out;
  std::uint64_t seed = 1;
  double z = -1.0, resolution = 0.1;
  bool truth = false;
};

int run_snr_map(const SnrMapArgs& a) {
  const io::ScenarioFile scenario = io::load_scenario(a.scenario);
  io::RunConfig config;
  if (!a.config.empty()) config = io::load_config(a.config);
  if (!(a.resolution > 0))
    throw ConfigError("--resolution: must be > 0, got " + std::to_string(a.resolution));
  env::AuvEnv environment(config.vehicle, scenario.scenario, scenario.channel, config.env);
  Eigen::VectorXf obs(environment.observation_size());
  environment.reset(a.seed, obs);

  const auto& b = scenario.scenario.bounds;
  channel::GridSpec grid;
  grid.x_min = b.min.x(), grid.x_max = b.max.x(), grid.y_min = b.min.y(), grid.y_max = b.max.y();
  grid.z = a.z;
  grid.resolution = a.resolution;
  const Eigen::MatrixXd map = a.truth ? channel::snr_map(grid, environment.channel())
                                      : channel::snr_map(grid, environment.predictor());
  io::make_directories(a.out);
  std::ostringstream csv;
  channel::write_snr_map_csv(csv, grid, map);
  io::write_file_atomic(a.out + "/snr_map.csv", csv.str());

  viz::SnrMapOptions options;
  options.threshold_db = config.env.reward.snr_threshold_db;
  if (a.truth) options.title = "True mean SNR over the region (eq. (2))";
  const viz::HeatMap heat = viz::heat_map(grid.x_min, grid.y_min, grid.resolution, map,
                                          a.truth ? "true mean SNR [dB]" : "predicted SNR [dB]");
  const viz::Figure fig =
      viz::render_snr_map(viz::scene_view(scenario.scenario, scenario.buoy_names), heat, options);
  viz::write_png(a.out + "/snr_map.png", fig.image);
  std::cout << "snr-map: " << map.rows() << " x " << map.cols() << " grid at z = " << a.z
            << ", SNR from " << map.minCoeff() << " to " << map.maxCoeff() << " dB; wrote " << a.out
            << "/snr_map.csv and " << a.out << "/snr_map.png\n";
  return kExitOk;
}

}  // namespace

Command add_snr_map(CLI::App& parent) {
  auto* app = parent.add_subcommand("snr-map",
                                    "Map the predicted (or true) SNR over a scenario (Fig. 9(a))");
  auto a = std::make_shared<SnrMapArgs>();
  app->add_option("--scenario", a->scenario, "Scenario YAML file")->required();
  app->add_option("--out", a->out, "Output folder for snr_map.csv and snr_map.png")->required();
  app->add_option("--config", a->config, "Config YAML (predictor, survey, SNR threshold)");
  app->add_option("--seed", a->seed, "Seed of the shadowing field and the survey (default 1)");
  app->add_option("--z", a->z, "Height of the map plane, m (default -1)");
  app->add_option("--resolution", a->resolution, "Grid spacing, m (default 0.1)");
  app->add_flag("--truth", a->truth, "Map the true channel's mean instead of the prediction");
  return {app, [a]() { return run_snr_map(*a); }};
}

}  // namespace auvplan::cli
