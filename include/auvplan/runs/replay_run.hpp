#pragma once
// `auvplan replay` as a library call: re-run a recorded episode from its CSV and
// metadata (io/episode_meta.hpp), and draw the reproduced episode over the
// predictor's SNR map.

#include <memory>
#include <string>

#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/env/replay.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/episode_meta.hpp"
#include "auvplan/viz/views.hpp"
#include "auvplan/world/scenario.hpp"

namespace auvplan::runs {

/// A recording and its re-run.
struct ReplayRun {
  io::EpisodeMeta meta;
  io::RunConfig config;              // parsed from meta.config_yaml
  io::ScenarioFile scenario;         // parsed from meta.scenario_yaml
  std::size_t recorded_rows = 0;     // rows of the recorded CSV
  std::unique_ptr<env::AuvEnv> env;  // the environment as recorded, after the re-run
  env::ReplayResult result;          // env::replay_episode against the recording
};

/// Loads `episode_csv` and its metadata (`meta_path`, or io::episode_meta_path of
/// the CSV when empty), builds the environment as it was recorded (the config's
/// vehicle and env, with the recorded step limit meta.max_steps) and re-runs the
/// episode with `tolerance` (>= 0). Throws ConfigError for a missing metadata
/// file ("...: no such file; replay needs the metadata ..."), bad metadata,
/// config or scenario text, and, prefixed with the CSV path, what
/// env::replay_episode refuses (a CSV that is not an episode log of that
/// scenario, a negative or NaN tolerance); IoError when the CSV cannot be read.
ReplayRun replay_recording(const std::string& episode_csv, const std::string& meta_path,
                           double tolerance);

/// The predictor's SNR_max (eq. (3), dB) over the scenario's x-y bounds on the
/// plane z = target depth (the depth the vehicle travels to), in 0.1 m cells
/// (channel::snr_map), labelled "predicted SNR_max at z = <z> m [dB]". Pass the
/// predictor of the environment at the episode's end, which has learned from
/// every measurement along the path. Throws ConfigError for bounds too small
/// for a grid of at least 2 x 2 cells.
viz::HeatMap replay_heat_map(const world::ScenarioParams& scenario,
                             const channel::MultiBuoyPredictor& predictor);

/// Draws a reproduced episode over replay_heat_map: the Fig. 9 page to `png`
/// and a video to `video` (viz::write_episode_video), each skipped when its
/// path is empty; parent folders are created. `name` titles the episode (the
/// CSV's stem). Returns the files written, png first (the video's path is the
/// one viz wrote, e.g. .avi for a fallback). Throws ConfigError / IoError from viz.
std::vector<std::string> write_replay_figures(const ReplayRun& run, const std::string& name,
                                              const std::string& png, const std::string& video);

}  // namespace auvplan::runs
