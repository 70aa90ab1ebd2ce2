#pragma once
// The files an evaluation leaves behind: each kept episode's step log and the
// metadata that makes it replayable (`auvplan replay`), as `auvplan evaluate`
// and the experiment runner both write them.

#include <string>
#include <vector>

#include "auvplan/env/training_env.hpp"
#include "auvplan/runs/evaluation.hpp"

namespace auvplan::runs {

/// "episode_NNN" (three digits or more): the file stem of evaluation episode `i`.
std::string evaluation_episode_stem(int i);

/// Writes every episode of `ev` whose log was kept (EvaluatedEpisode::log has
/// rows) as DIR/episode_NNN.csv (NNN = its index in ev.episodes, io::write_csv)
/// and DIR/episode_NNN.meta.yaml (io::EpisodeMeta: source evaluate, the
/// episode's reset seed, the policy's env.max_steps, no through-contact, the
/// policy path, the config it ran with (policy.config, so an override such as
/// evaluate --cameras replays as it ran), and the episode's scenario with the
/// source's channel, and its water when the cameras are rendered). Creates DIR.
/// Returns the CSV paths written, in episode order. Throws IoError when a file
/// cannot be written.
std::vector<std::string> write_evaluation_episodes(const std::string& dir, const Evaluation& ev,
                                                   const LoadedPolicy& policy,
                                                   const env::ScenarioSource& source);

}  // namespace auvplan::runs
