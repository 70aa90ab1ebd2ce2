#pragma once
// Experiment files (configs/experiments/*.yaml): which methods, scenarios and
// seeds make up one of the paper's comparisons (Figs. 9-13) and how each run is
// evaluated. A method is the base config with YAML overrides merged into it, so
// every run config goes through io::parse_config and all of its validation.
// Problems throw ConfigError, whose issues() hold every problem found, each placed
// in its file: the experiment file, or a scenario or config file it names.
//
//   name: fig11
//   title: "Fig. 11: three columns blocking the way"
//   base_config: ../paper.yaml          # paths are relative to the experiment file
//   seeds: 5                            # 1..5, or a list [1, 2, 3]: the config's `seed`
//   train_episodes: 1500                # optional: overrides train.max_episodes
//   scenarios:                          # each: `file` (a scenario) or `generator` (a config
//     - {name: columns, file: ../scenarios/fig11_columns.yaml}   # with a generator section)
//   evaluation: {episodes: 20, seed: 1, keep_episodes: 1}
//   generalisation: {generator: ../general.yaml, episodes: 200, seed: 778}   # optional
//   methods:
//     - name: ddpg_hv
//       label: "DDPG, parallax H+V (paper)"
//       overrides: {reward: {avoidance: parallax_hv}}   # maps merged key by key, the rest replaced
//       paper: {success_steps_mean: 285}                # the paper's printed figures (summary.md)
//   claims:                             # the paper's comparisons, checked in summary.md
//     - {metric: success_steps_mean, lower: ddpg_hv, than: ddpg_h, source: "Fig. 11(d)"}
//   notes: "free text for summary.md"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/io/config.hpp"
#include "auvplan/runs/policy_choice.hpp"

namespace auvplan::experiment {

/// Upper bound of an experiment's training seeds (a count or a list).
inline constexpr int kMaxSeeds = 1000;

/// The water runs train and are evaluated on: a scenario file or a generator.
struct ScenarioSpec {
  std::string name;       // folder name of its runs, [A-Za-z0-9_-]+
  std::string file;       // resolved path of a scenario file, or ""
  std::string generator;  // resolved path of a config with a `generator` section, or ""
};

/// How each trained policy is measured (runs::evaluate_policy).
struct EvaluationSpec {
  int episodes = 20;       // deterministic episodes on the run's scenario, >= 1
  std::uint64_t seed = 1;  // master seed of their channels (and drawn scenarios)
  int keep_episodes = 1;   // step logs written per run (eval/episode_NNN.csv), >= 0
  // The policy measured: the final one, or the best on the run's validation set (needs
  // train.eval_every_episodes > 0 in every method's config).
  runs::PolicyChoice which = runs::PolicyChoice::final;
};

/// The held-out check: the policy on scenarios drawn from a generator it never saw.
struct GeneralisationSpec {
  std::string generator;     // resolved path of a config with a `generator` section
  int episodes = 200;        // >= 1
  std::uint64_t seed = 778;  // evaluation seed (other streams than any training episode)
};

/// A metric value the paper prints, or a number to compare with.
using MetricValues = std::vector<std::pair<std::string, double>>;

/// One method: the base config plus overrides.
struct MethodSpec {
  std::string name;            // folder name of its runs, [A-Za-z0-9_-]+
  std::string label;           // legend and table text; defaults to name
  std::string overrides_yaml;  // the overrides mapping as YAML text ("{}" when none)
  // `base_config` of this method alone (resolved path and text; empty = the experiment's),
  // e.g. configs/paper_dqn.yaml for a baseline whose learner section the base lacks.
  std::string base_config;
  std::string base_config_text;
  MetricValues paper;  // results.csv column (is_metric_key) -> the paper's figure
};

/// "The paper finds `metric` of `method` lower (or higher) than that of `than`".
struct ClaimSpec {
  std::string metric;  // a key of summary_metrics()
  std::string method;  // name of a method
  std::string than;    // name of another method
  bool lower = true;   // true: method < than; false: method > than
  std::string source;  // e.g. "Fig. 11(d)"
};

struct ExperimentConfig {
  std::string path;  // the experiment file
  std::string name;
  std::string title;
  std::string base_config;       // resolved path
  std::string base_config_text;  // its text, read once
  std::vector<std::uint64_t> seeds;
  std::int64_t train_episodes = 0;  // > 0 overrides train.max_episodes; 0 = the config's
  std::vector<ScenarioSpec> scenarios;
  EvaluationSpec evaluation;
  bool has_generalisation = false;
  GeneralisationSpec generalisation;
  std::vector<MethodSpec> methods;
  std::vector<ClaimSpec> claims;
  std::string notes;
};

/// Reads and validates an experiment file: every method's merged config parses
/// (io::parse_config), every scenario and generator file loads, names are unique
/// and claims and paper figures name known metrics and methods. A malformed file
/// fails at its first problem; otherwise every problem found is in the ConfigError,
/// those in a method's overrides placed at their key in the experiment file.
ExperimentConfig load_experiment(const std::string& path);
/// The same from text; relative paths resolve against `name`'s folder.
ExperimentConfig parse_experiment(const std::string& yaml, const std::string& name);

/// The config of `method` (base config + overrides, merged as io::merge_yaml does and
/// parsed by io::parse_config with relative paths against the base config) before the
/// run's scenario and seed are set. An issue at a key the overrides set names the
/// experiment file and "overrides of method 'NAME'", with lines of overrides_yaml.
io::RunConfig method_config(const ExperimentConfig& exp, const MethodSpec& method);

/// The config one run trains with: method_config with `seed`, the experiment's
/// train_episodes and the scenario (a file: `scenario` set and no generator; a
/// generator: the generator config's section, collision-checked with this hull).
io::RunConfig run_config(const ExperimentConfig& exp, const MethodSpec& method,
                         const ScenarioSpec& scenario, std::uint64_t seed);

}  // namespace auvplan::experiment
