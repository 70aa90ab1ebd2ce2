#pragma once
// An open-loop simulation as `auvplan simulate` runs it: the vehicle from a scenario's
// start under a list of commanded wrenches, logged step by step, with the metadata that
// lets `auvplan replay` run it again from the log alone. The CLI and the Python module
// both call this, so both give the same log for the same input.

#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/core/types.hpp"
#include "auvplan/env/episode_log.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/episode_meta.hpp"

namespace auvplan::runs {

struct SimulationRun {
  env::RolloutResult rollout;  // the step log, why it ended, how many actions were applied
  io::EpisodeMeta meta;        // what replays it: config and scenario as recorded, seed, limits
};

/// Rolls `scenario`'s vehicle under `actions` (>= 1) with `config`'s vehicle and sensors,
/// from env reset seed `seed`. The step limit is the larger of config.env.max_steps and the
/// number of actions (an open-loop run is not bound by a training episode's limit). The
/// run uses the config and scenario as their YAML text records them (the writer rounds
/// numbers), so a replay from `meta` reproduces it bit for bit; `meta_name` names that
/// text in error messages. Throws ConfigError for an empty action list.
SimulationRun simulate_actions(const io::RunConfig& config, const io::ScenarioFile& scenario,
                               const std::vector<Vec4>& actions, std::uint64_t seed,
                               bool through_contact, const std::string& meta_name);

}  // namespace auvplan::runs
