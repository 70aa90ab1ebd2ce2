#pragma once
// Config and scenario files: YAML -> validated parameter structs, and back.
//
// A *scenario file* describes the water: start, target, buoys, obstacles, floor,
// surface, bounds, sensing range and the acoustic channel (README, "Scenario
// files"). A *config file* describes the vehicle and the run: vehicle dynamics,
// hull, thrusters, sensors, reward, and which scenario to use (README, "Config
// files"). Problems throw ConfigError: what() is one line
// "file:line:col: key.path: what is wrong; expected ..." for the first problem,
// and ConfigError::issues() holds every problem found, each with its location.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/channel/channel_params.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/env/simulator.hpp"
#include "auvplan/perception/render.hpp"
#include "auvplan/reward/reward.hpp"
#include "auvplan/rl/ddpg_params.hpp"
#include "auvplan/rl/discrete_params.hpp"
#include "auvplan/rl/trainer.hpp"
#include "auvplan/world/scenario.hpp"
#include "auvplan/world/scenario_generator.hpp"
#include "auvplan/world/surface_grid.hpp"

namespace auvplan::io {

/// The content of a scenario file.
struct ScenarioFile {
  std::string path;  // where it was read from ("" when parsed from text)
  world::ScenarioParams scenario;
  std::vector<std::string> buoy_names;  // one per scenario.buoys entry, may be empty strings
  channel::ChannelParams channel;       // the simulated channel of eq. (2)
  /// `water`: what the rendered cameras see through (perception/render.hpp); absent = the
  /// WaterParams defaults, and then not written back either.
  std::optional<perception::WaterParams> water;
};

/// A distribution of random scenarios (the `generator` section): each training
/// episode, or each evaluation episode, draws its own water from it.
struct GeneratedScenarios {
  world::GeneratorParams params;   // obstacles, start/target boxes, buoys
  channel::ChannelParams channel;  // `generator.channel`: the true channel of every drawn scenario
};

/// The content of a config file.
struct RunConfig {
  std::string path;
  std::string scenario;        // scenario file as written in the config ("" when none)
  std::string scenario_path;   // the same, resolved against the config file's folder
  std::uint64_t seed = 1;      // master seed of the run (initialisation, noise, episodes)
  env::VehicleConfig vehicle;  // `vehicle` (with `vehicle.hull`) and `thrusters`
  env::EnvParams env;  // `env`, `cameras`, `sonar`, `surface_grid`, `predictor`, `survey`, `reward`
  rl::Method method = rl::Method::ddpg;  // `method`: which learner trains (ddpg, dqn, qlearning)
  rl::DdpgParams ddpg;  // `ddpg`: networks, optimiser, schedule, noise (seed comes from `seed`)
  rl::DqnParams dqn;    // `dqn`, read and written when method is dqn
  rl::QLearningParams qlearning;  // `qlearning`, read and written when method is qlearning
  // `train`: episode budget and checkpoint cadence. Its max_episode_steps is 0 (the
  // episode limit k_m is env.max_steps) unless a file written before says otherwise.
  rl::TrainerParams train = [] {
    rl::TrainerParams p;
    p.max_episode_steps = 0;
    return p;
  }();
  std::optional<GeneratedScenarios>
      generator;  // `generator`, when present: train on random scenarios
};

/// What kind of file a YAML document is: a scenario has a `start` key, an
/// experiment (experiment::load_experiment) a `methods` key.
enum class FileKind { config, scenario, experiment };

ScenarioFile load_scenario(const std::string& path);
ScenarioFile parse_scenario(const std::string& yaml, const std::string& name);
RunConfig load_config(const std::string& path);
RunConfig parse_config(const std::string& yaml, const std::string& name);
/// The config `yaml` (the text of the file `name`) with the mapping
/// `overrides_yaml` merged in (see merge_yaml), read and validated once. Issues at
/// keys the overrides set name `overrides_name` as their file, with lines of
/// `overrides_yaml`; the rest name `name` and its lines.
RunConfig parse_config(const std::string& yaml, const std::string& name,
                       const std::string& overrides_yaml, const std::string& overrides_name);
FileKind detect_file_kind(const std::string& path);

/// `base_yaml` with `overrides_yaml` merged in: mappings key by key (recursively),
/// anything else (scalars, lists) replaced. Both must be YAML mappings.
/// Returns the merged document as YAML text.
std::string merge_yaml(const std::string& base_yaml, const std::string& overrides_yaml);

/// The resolved values as YAML (what check-config prints and runs save).
std::string to_yaml(const ScenarioFile& file);
std::string to_yaml(const RunConfig& config);

}  // namespace auvplan::io
