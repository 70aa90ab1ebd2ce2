#pragma once
// Episode metadata: the file beside an episode CSV that makes it replayable on
// its own (`auvplan replay --episode E.csv` reads "E.meta.yaml"). It records
// how the episode was made (seed, step limit, contact rule) and embeds the
// resolved config and scenario as complete YAML texts, so a replay needs
// neither the original files nor the folder they were in.
//
// Format (YAML, version 1):
//
//   format: auvplan-episode/1
//   source: simulate            # simulate | evaluate
//   seed: 1                     # AuvEnv::reset seed of the episode
//   max_steps: 800              # step limit in force, >= 1
//   through_contact: false      # the rollout ignored collisions and bounds
//   policy: ""                  # informational: policy file of the actions
//   config: |                   # io::to_yaml(RunConfig), verbatim
//     seed: 1
//     ...
//   scenario: |                 # io::to_yaml(ScenarioFile), verbatim
//     name: paper_sim
//     ...

#include <cstdint>
#include <string>

namespace auvplan::io {

/// What an episode CSV needs to be re-run step for step.
struct EpisodeMeta {
  std::string source;            // "simulate" | "evaluate": the command that wrote the episode
  std::uint64_t seed = 1;        // env reset seed of the episode
  int max_steps = 800;           // env step limit in force (EnvParams::max_steps), >= 1
  bool through_contact = false;  // the rollout ignored collisions and bounds (simulate's flag)
  std::string policy;            // informational: policy file of the actions ("" for simulate)
  std::string config_yaml;       // the resolved config, io::to_yaml(RunConfig), complete text;
                                 // its `scenario:` key is not used (scenario_yaml is the scenario)
  std::string scenario_yaml;     // the resolved scenario, io::to_yaml(ScenarioFile), complete text
};

/// The version tag of the format above.
inline constexpr const char* kEpisodeMetaFormat = "auvplan-episode/1";

/// Where the metadata of an episode CSV lives: "dir/ep.csv" -> "dir/ep.meta.yaml"
/// (the ".csv" extension, when present, is replaced; otherwise ".meta.yaml" is appended).
std::string episode_meta_path(const std::string& csv_path);

/// The file's text for `m` (what write_episode_meta writes). Throws ConfigError
/// when source is not simulate or evaluate, max_steps < 1 or an embedded text is empty.
std::string to_yaml(const EpisodeMeta& m);

/// Writes to_yaml(m) to `path` atomically (io::write_file_atomic). config_yaml and
/// scenario_yaml are written as literal block scalars, so the embedded texts
/// read back byte for byte. Throws as to_yaml does, and IoError when the file
/// cannot be written.
void write_episode_meta(const std::string& path, const EpisodeMeta& m);

/// Reads metadata written by write_episode_meta. Every key except `policy` is
/// required; a missing, unknown or mistyped key, a wrong `format` line or a bad
/// value throws ConfigError "path:line:col: key: what is wrong; expected ...".
/// The embedded texts are returned as they are; parse them with
/// io::parse_config(m.config_yaml, path + ":config") and
/// io::parse_scenario(m.scenario_yaml, path + ":scenario").
EpisodeMeta load_episode_meta(const std::string& path);

/// The same from text; `name` is used in messages in place of the path.
EpisodeMeta parse_episode_meta(const std::string& yaml, const std::string& name);

}  // namespace auvplan::io
