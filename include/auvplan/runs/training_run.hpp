#pragma once
// A training run as `auvplan train` does it: the config's learner (DDPG, Algorithm 1,
// or a value-based baseline, `method`) on the environment a config describes, with a run folder
// holding the resolved config, the per-episode log, checkpoints, the final policy and its learning
// curve. Files are written only into the folder the caller names, each atomically.
//
// Run folder:
//   config.yaml       the resolved config (every key; `scenario: scenario.yaml`)
//   scenario.yaml     the resolved scenario (fixed-scenario runs)
//   train_log.csv     one row per episode (train_log_header())
//   checkpoint.ckpt   the complete training state (io::save_checkpoint_file)
//   policy.auvpol     the final deterministic policy, with the config text inside
//   policy_best.auvpol   with train.eval_every_episodes > 0: the policy that scored best on
//                        the validation set so far (validation_seed; never a test episode)
//   policies/policy_eNNNNNN.auvpol   the policy at each periodic checkpoint (after NNNNNN episodes)
//   learning_curve.png

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/core/table.hpp"
#include "auvplan/env/training_env.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/rl/trainer.hpp"
#include "auvplan/runs/policy_choice.hpp"

namespace auvplan::io {
struct RlFileHeader;
}  // namespace auvplan::io

namespace auvplan::runs {

/// The observation preset name a policy file records: "auv_paper" or "auv_general", with
/// the sensor suite when it is not the preset's own, e.g. "auv_general[cameras_h,sonar]".
std::string policy_preset_name(const env::EnvParams& env);

/// Every episode on this scenario file's water.
env::ScenarioSource fixed_source(const io::ScenarioFile& scenario);
/// Every episode on a new scenario drawn from this distribution.
env::ScenarioSource generated_source(const io::GeneratedScenarios& generator);

/// The water a config trains on: its generator when it has one, else `scenario`
/// (throws ConfigError when neither is there).
env::ScenarioSource scenario_source(const io::RunConfig& config,
                                    const std::optional<io::ScenarioFile>& scenario);

/// The training loop of the learner `config.method` names, seeded by config.seed, on `env`:
/// what TrainingRun trains with, for a caller that drives (or restores) one itself.
std::unique_ptr<rl::Trainer> make_trainer(const io::RunConfig& config, rl::Env& env);

/// The text a run stores as its config (in config.yaml and in policy files): the
/// resolved config with `scenario: scenario.yaml` when there is a scenario file.
std::string resolved_config_text(const io::RunConfig& config, bool has_scenario);

/// The hash a run of `config` on `scenario` (none with a generator) records: FNV-1a of the
/// resolved config without its budget (so a larger budget continues a run) and of the
/// resolved scenario.
std::uint64_t run_config_hash(const io::RunConfig& config,
                              const std::optional<io::ScenarioFile>& scenario);

/// run_config_hash of the config.yaml (and scenario.yaml) a run folder holds, read by this
/// version of the library: a folder written before a release added keys with defaults gets
/// the hash that version would give it now. nullopt when the folder holds no config.yaml.
std::optional<std::uint64_t> folder_config_hash(const std::string& run_dir);

/// Columns of train_log.csv: episode, return, reward_track, reward_avoid,
/// reward_comm, reward_terminal, steps, end (env::EpisodeEnd as in episode logs),
/// success, min_clearance, snr_mean, snr_final, final_distance, critic_loss,
/// actor_loss, mean_q, noise_sigma, env_steps, updates, wall_s, val_success, val_return.
/// The last two are NaN except after a validation: the share of validation episodes that
/// reached the target without touching an obstacle, and their mean return.
std::vector<std::string> train_log_header();

struct TrainPaths {
  std::string dir, config, scenario, log, checkpoint, policy, best_policy, curve;
};
TrainPaths train_paths(const std::string& out_dir);

/// The policy file of a run folder for `choice`. Throws IoError naming the file when it
/// is not there (for `best`: the run had no validation, train.eval_every_episodes: 0).
std::string run_policy_path(const std::string& run_dir, PolicyChoice choice);
/// What a `--policy PATH [--which W]` pair names: PATH itself when it is a file (a choice is
/// then refused: ConfigError), else run_policy_path(PATH, choice, final by default).
std::string policy_path(const std::string& file_or_run_dir, std::optional<PolicyChoice> choice);

/// A validation score: ordered by clean success, then by mean return.
struct ValidationScore {
  double success = 0.0;
  double mean_return = 0.0;
  bool better_than(const ValidationScore& other) const noexcept;
};

/// What the progress callback receives after every episode.
struct TrainProgress {
  rl::EpisodeStats stats;
  env::EpisodeSummary episode;
  std::int64_t max_episodes = 0;
  double success_rate = 0.0;  // over the last `success_window` episodes (fewer at the start)
  int success_window = 50;
  double env_steps_per_s = 0.0;  // of this process's part of the run
  double updates_per_s = 0.0;
  double eta_s = 0.0;  // to max_episodes at this process's pace
};

struct TrainOutcome {
  rl::TrainResult result;
  TrainPaths paths;
  bool policy_written = false;          // the final policy (budget reached)
  bool checkpoint_written = false;      // a checkpoint of the state at return
  std::optional<ValidationScore> best;  // the best validation score, when validated
};

class TrainingRun {
 public:
  using ProgressCallback = std::function<void(const TrainProgress&)>;

  /// `scenario` is the file the config's `scenario` key names (empty with a generator).
  /// Throws ConfigError when the config and scenario do not make an environment.
  TrainingRun(io::RunConfig config, std::optional<io::ScenarioFile> scenario, std::string out_dir);
  ~TrainingRun();

  void set_progress_callback(ProgressCallback cb) { on_progress_ = std::move(cb); }

  /// Trains until the budget, the stop flag or a non-finite step. Fresh runs refuse a
  /// folder that already holds a checkpoint (ConfigError: use resume or another
  /// folder); `resume` continues the folder's checkpoint exactly (IoError when it is
  /// missing, damaged or from another config). On a stop a checkpoint is written; on
  /// a non-finite step the last good checkpoint is kept and nothing else is written
  /// over it.
  TrainOutcome run(bool resume, const std::atomic<bool>* stop = nullptr);

  const std::string& config_text() const noexcept { return config_text_; }
  std::uint64_t config_hash() const noexcept { return config_hash_; }
  const Table& log() const noexcept { return log_; }

 private:
  void on_episode(const rl::EpisodeStats& stats);
  void write_checkpoint();
  void write_policy(const std::string& path) const;
  void write_snapshot() const;
  void write_log() const;
  void write_curve() const;
  void restore_log();
  void check_checkpoint_config(const io::RlFileHeader& header) const;
  void validate_policy(std::vector<double>& row);

  io::RunConfig config_;
  std::optional<io::ScenarioFile> scenario_;
  TrainPaths paths_;
  std::string config_text_, scenario_text_;
  std::uint64_t config_hash_ = 0;
  std::unique_ptr<env::TrainingEnv> env_;
  std::unique_ptr<rl::Trainer> trainer_;
  std::unique_ptr<env::TrainingEnv> validation_env_;  // a second env: training's is untouched
  std::optional<ValidationScore> best_;
  ProgressCallback on_progress_;
  Table log_;
  std::int64_t start_env_steps_ = 0, start_updates_ = 0, start_episodes_ = 0;
  double start_wall_ = 0.0;
  int log_every_ = 10;
};

}  // namespace auvplan::runs
