#pragma once
// Evaluation of a saved policy as `auvplan evaluate` does it: the deterministic
// policy (eq. (34), no exploration noise) for N episodes on a scenario or on N
// generated scenarios, each logged step by step and measured (eval::EpisodeMetrics).

#include <cstdint>
#include <string>
#include <vector>

#include <memory>
#include "auvplan/core/table.hpp"
#include "auvplan/env/training_env.hpp"
#include "auvplan/eval/metrics.hpp"
#include "auvplan/io/config.hpp"

#include "auvplan/rl/policy.hpp"

namespace auvplan::runs {

/// A policy file with the config it was trained with.
struct LoadedPolicy {
  std::string path;
  std::unique_ptr<rl::Policy> policy;  // DDPG's actor, or a DQN / Q-learning greedy policy
  io::RunConfig config;                // parsed from the config text inside the file
  std::string config_text;
};

/// Reads `path` (io::read_rl_file), parses its config text and loads the policy (of
/// whichever method made it) for the environment that config describes. Throws IoError /
/// ConfigError naming the file.
LoadedPolicy load_policy(const std::string& path);

/// The water `evaluate` runs a policy on: exactly one of a scenario file and a config file
/// with a generator section (whose drawn scenarios get the policy's own hull). Throws
/// ConfigError when both or neither are given, or the config has no generator.
env::ScenarioSource evaluation_source(const LoadedPolicy& policy, const std::string& scenario_path,
                                      const std::string& generator_config_path);

/// One evaluated episode.
struct EvaluatedEpisode {
  std::uint64_t seed = 0;  // the env reset seed
  eval::EpisodeMetrics metrics;
  Table log;  // env::EpisodeLog rows plus the policy's outputs u_1..u_4 in [-1, 1]; empty past
              // keep_logs
  world::ScenarioParams scenario;  // the water of this episode
  std::vector<std::string> buoy_names;
};

struct Evaluation {
  std::vector<EvaluatedEpisode> episodes;
  eval::AggregateMetrics aggregate;
};

/// The reset seed of evaluation (test) episode i under master seed `seed`.
std::uint64_t evaluation_seed(std::uint64_t seed, int episode) noexcept;

/// The reset seed of validation episode i of a run with master seed `seed`: a stream of
/// its own, so that the validation set shares no episode with the run's training
/// episodes (rl::training_episode_seed) nor with any test set (evaluation_seed).
std::uint64_t validation_seed(std::uint64_t seed, int episode) noexcept;

/// One deterministic episode of `policy` on `env` from reset seed `seed`, logged and
/// measured.
EvaluatedEpisode evaluate_episode(rl::Policy& policy, env::TrainingEnv& env, std::uint64_t seed);

/// Runs `episodes` (>= 1) deterministic episodes of `policy` on `source` with the
/// policy's own vehicle and environment settings. Each episode is capped by the
/// config's env.max_steps. The step logs of the first `keep_logs` episodes are kept
/// (a 200-scenario sweep would otherwise hold ~100 MB). Throws ConfigError for
/// invalid arguments.
Evaluation evaluate_policy(LoadedPolicy& policy, const env::ScenarioSource& source, int episodes,
                           std::uint64_t seed, int keep_logs);

}  // namespace auvplan::runs
