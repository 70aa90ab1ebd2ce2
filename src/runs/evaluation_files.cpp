#include "auvplan/runs/evaluation_files.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

#include "auvplan/io/config.hpp"
#include "auvplan/io/episode_meta.hpp"
#include "auvplan/io/files.hpp"

namespace auvplan::runs {

std::string evaluation_episode_stem(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "episode_%03d", i);
  return buf;
}

std::vector<std::string> write_evaluation_episodes(const std::string& dir, const Evaluation& ev,
                                                   const LoadedPolicy& policy,
                                                   const env::ScenarioSource& source) {
  std::optional<perception::WaterParams> water;
  if (policy.config.env.camera_source == env::CameraSource::rendered) water = source.water;
  io::make_directories(dir);
  std::vector<std::string> written;
  for (std::size_t i = 0; i < ev.episodes.size(); ++i) {
    const EvaluatedEpisode& ep = ev.episodes[i];
    if (ep.log.rows.empty()) continue;
    const std::string csv =
        (std::filesystem::path(dir) / (evaluation_episode_stem(static_cast<int>(i)) + ".csv"))
            .string();
    io::write_csv(csv, ep.log);
    // What replay needs to re-run the episode from the CSV alone.
    io::EpisodeMeta meta;
    meta.source = "evaluate";
    meta.seed = ep.seed;
    meta.max_steps = policy.config.env.max_steps;
    meta.through_contact = false;
    meta.policy = policy.path;
    meta.config_yaml = io::to_yaml(policy.config);
    meta.scenario_yaml =
        io::to_yaml(io::ScenarioFile{"", ep.scenario, ep.buoy_names, source.channel, water});
    io::write_episode_meta(io::episode_meta_path(csv), meta);
    written.push_back(csv);
  }
  return written;
}

}  // namespace auvplan::runs
