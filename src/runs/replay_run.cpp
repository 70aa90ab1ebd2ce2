#include "auvplan/runs/replay_run.hpp"

#include <filesystem>
#include <sstream>

#include "auvplan/channel/snr_map.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/viz/episode_adapter.hpp"
#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/scene_adapter.hpp"
#include "auvplan/viz/video.hpp"

namespace auvplan::runs {

namespace {
std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

ReplayRun replay_recording(const std::string& episode_csv, const std::string& meta_path,
                           double tolerance) {
  // Load everything before running anything.
  const std::string meta_file = meta_path.empty() ? io::episode_meta_path(episode_csv) : meta_path;
  if (!std::filesystem::exists(meta_file))
    throw ConfigError(meta_file +
                      ": no such file; replay needs the metadata that simulate and evaluate write "
                      "beside the episode CSV (or name it with --meta)");
  ReplayRun run;
  run.meta = io::load_episode_meta(meta_file);
  run.config = io::parse_config(run.meta.config_yaml, meta_file + ":config");
  run.scenario = io::parse_scenario(run.meta.scenario_yaml, meta_file + ":scenario");
  const Table recorded = io::read_csv(episode_csv, /*allow_infinite=*/true);
  run.recorded_rows = recorded.rows.size();

  // The environment as it was: the step limit in force is the recorded one.
  env::EnvParams params = run.config.env;
  params.max_steps = run.meta.max_steps;
  run.env =
      std::make_unique<env::AuvEnv>(run.config.vehicle, run.scenario.scenario, run.scenario.channel,
                                    params, run.scenario.water.value_or(perception::WaterParams{}));
  try {
    run.result = env::replay_episode(*run.env, recorded, run.meta.seed, run.scenario.buoy_names,
                                     run.meta.through_contact, tolerance);
  } catch (const ConfigError& e) {
    throw ConfigError(episode_csv + ": " + e.what());
  }
  return run;
}

viz::HeatMap replay_heat_map(const world::ScenarioParams& scenario,
                             const channel::MultiBuoyPredictor& predictor) {
  const auto& b = scenario.bounds;
  channel::GridSpec grid;
  grid.x_min = b.min.x(), grid.x_max = b.max.x(), grid.y_min = b.min.y(), grid.y_max = b.max.y();
  grid.z = scenario.target.position.z();
  grid.resolution = 0.1;
  return viz::heat_map(grid.x_min, grid.y_min, grid.resolution, channel::snr_map(grid, predictor),
                       "predicted SNR_max at z = " + num(grid.z) + " m [dB]");
}

std::vector<std::string> write_replay_figures(const ReplayRun& run, const std::string& name,
                                              const std::string& png, const std::string& video) {
  std::vector<std::string> wrote;
  if (png.empty() && video.empty()) return wrote;
  // The reproduced episode over the predictor's map at its end.
  const viz::SceneView scene = viz::scene_view(run.scenario.scenario, run.scenario.buoy_names);
  viz::EpisodeViewOptions view_options;
  view_options.snr_threshold_db = run.config.env.reward.snr_threshold_db;
  view_options.name = name;
  const viz::EpisodeView episode = viz::episode_view(run.result.log, view_options);
  const viz::HeatMap heat = replay_heat_map(run.scenario.scenario, run.env->predictor());
  if (!png.empty()) {
    io::make_parent_directories(png);
    viz::write_png(png, viz::render_episode(scene, episode, &heat).image);
    wrote.push_back(png);
  }
  if (!video.empty()) {
    io::make_parent_directories(video);
    wrote.push_back(viz::write_episode_video(video, scene, episode, &heat).path);
  }
  return wrote;
}

}  // namespace auvplan::runs
