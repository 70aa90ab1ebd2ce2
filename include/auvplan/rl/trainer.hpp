#pragma once
// The one training loop over any rl::Env and any Learner: episodes, truncation, the
// stop flag, statistics, checkpoints and exact resume; and the evaluation of a
// policy. It knows nothing about AUVs.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/rl/env.hpp"
#include "auvplan/rl/learner.hpp"
#include "auvplan/rl/policy.hpp"
#include "auvplan/rl/run_episode.hpp"

namespace auvplan::rl {

/// Budget and checkpoint cadence of a training run (Algorithm 1, Table II).
struct TrainerParams {
  std::int64_t max_episodes = 1500;  // T_m: the run ends after this many episodes, >= 1
  int max_episode_steps = 800;       // k_m of Table II as a time limit for envs without one of
                                     // their own, >= 0; 0 = only the environment's own limit.
                                     // Runs of the AUV env set it from env.max_steps, the one
                                     // k_m of a config.
  std::int64_t max_env_steps = 0;    // the run also ends after this many env steps, >= 0; 0 = none
  // The checkpoint callback runs every checkpoint_every_steps env steps and after every
  // checkpoint_every_episodes episodes; 0 turns either off.
  std::int64_t checkpoint_every_steps = 0;     // env steps, >= 0
  std::int64_t checkpoint_every_episodes = 0;  // episodes, >= 0
  // Validation (the evaluation callback of SB3 and the like): after every
  // eval_every_episodes-th episode the caller measures the deterministic policy on
  // eval_episodes validation episodes and keeps the best snapshot (runs::TrainingRun).
  // The trainer itself only carries the cadence.
  std::int64_t eval_every_episodes = 0;  // episodes, >= 0; 0 = no validation
  int eval_episodes = 10;                // validation episodes per check, in [1, 1000]
};

/// Checks every field; paths are "<prefix>.<field>". Returns all problems.
Issues validate(const TrainerParams& params, const std::string& prefix = "train");

/// What the episode callback receives when an episode ends.
struct EpisodeStats {
  std::int64_t episode = 0;             // 0-based index of the episode that ended
  double episode_return = 0.0;          // undiscounted sum of its rewards
  int length = 0;                       // its steps
  bool terminated = false;              // ended in a true terminal state
  bool truncated = false;               // cut by the env's limit or max_episode_steps
  bool non_finite = false;              // ended because the env state or reward became NaN/Inf
  std::int64_t updates_in_episode = 0;  // gradient steps taken during it
  double mean_critic_loss = 0.0;        // mean over those steps; NaN when there were none
  double mean_actor_loss = 0.0;         // mean over those steps; NaN when there were none
  double mean_q = 0.0;                  // mean Q(s, a) over those steps; NaN when there were none
  double noise_sigma = 0.0;             // exploration sigma in force during the episode
  std::int64_t env_steps = 0;           // env steps of the whole run so far (with resumed parts)
  std::int64_t updates = 0;             // gradient steps of the whole run so far
  double wall_seconds = 0.0;            // wall time of the run so far (with resumed parts), s
};

/// The env reset seed of training episode e of a run with master seed `seed`: the
/// same for every learner, so that two methods trained with one seed see the same
/// sequence of episodes (scenarios, starts).
std::uint64_t training_episode_seed(std::uint64_t seed, std::int64_t episode) noexcept;

/// Why run() / advance() returned.
enum class TrainStatus {
  budget_reached,  // max_episodes or max_env_steps is done (or advance()'s step count)
  stopped,         // the stop flag was set; the state is consistent, checkpoint it if wanted
  non_finite,      // a gradient step produced NaN/Inf; the agent is not trustworthy
};

/// "budget_reached", "stopped", "non_finite".
std::string to_string(TrainStatus status);

/// The outcome of run() / advance().
struct TrainResult {
  TrainStatus status = TrainStatus::budget_reached;
  std::string message;         // one line, e.g. why training stopped and what to do
  std::int64_t episodes = 0;   // completed episodes of the whole run
  std::int64_t env_steps = 0;  // env steps of the whole run
  std::int64_t updates = 0;    // gradient steps of the whole run
};

/// The one training loop, over any rl::Env and any Learner (the varying part). Per
/// step (Algorithm 1 lines 5-19 for DDPG):
///   1. the learner's exploring action for the current observation;
///   2. env.step;
///   3. the learner learns from the transition (it skips one the env flagged non-finite);
///   4. an episode ends on terminated, truncated (the env's own limit, or
///      max_episode_steps) or non-finite; the episode callback gets its EpisodeStats.
/// Episode e starts from env.reset(training_episode_seed(seed, e)).
///
/// The stop flag is read before every step. Checkpoints are taken through the
/// checkpoint callback at the configured cadence; mid-episode only when the env
/// supports state snapshots, otherwise at the next episode end. Before each callback
/// the learner's parameters are checked to be finite, so a checkpoint written from the
/// callback is always a good one.
///
/// Exact resume: save_checkpoint() writes the counters, the episode in progress, the
/// current observation, the env's mid-episode state and the learner's state; a Trainer
/// built from the same params and env and given load_checkpoint() continues bit for bit
/// as if it had never stopped.
class Trainer {
 public:
  using EpisodeCallback = std::function<void(const EpisodeStats&)>;
  /// Receives the trainer at a checkpoint point; typically calls io::save_checkpoint_file.
  using CheckpointCallback = std::function<void(const Trainer&)>;

  /// `env` must outlive the trainer and fit the learner. Throws auvplan::ConfigError
  /// when `train` is invalid.
  Trainer(std::unique_ptr<Learner> learner, std::uint64_t seed, const TrainerParams& train,
          Env& env);
  virtual ~Trainer() = default;
  Trainer(Trainer&&) = default;

  void set_episode_callback(EpisodeCallback cb) { on_episode_ = std::move(cb); }
  void set_checkpoint_callback(CheckpointCallback cb) { on_checkpoint_ = std::move(cb); }

  /// Trains until the budget is reached, the stop flag is set or a step goes non-finite.
  TrainResult run(const std::atomic<bool>* stop = nullptr);
  /// Like run() but also returns after `env_steps` more environment steps (>= 0).
  TrainResult advance(std::int64_t env_steps, const std::atomic<bool>* stop = nullptr);

  /// The reset seed of episode e: a function of the run's seed and e only.
  std::uint64_t episode_seed(std::int64_t episode) const noexcept;

  const Learner& learner() const noexcept { return *learner_; }
  Learner& learner() noexcept { return *learner_; }
  const TrainerParams& trainer_params() const noexcept { return train_; }
  Env& env() noexcept { return env_; }
  const Env& env() const noexcept { return env_; }

  /// Completed episodes, env steps and gradient steps of the whole run.
  std::int64_t episodes() const noexcept { return clock_.episode; }
  std::int64_t env_steps() const noexcept { return clock_.env_steps; }
  std::int64_t updates() const noexcept { return clock_.updates; }
  /// True between an episode's reset and its end.
  bool in_episode() const noexcept { return in_episode_; }
  /// True once max_episodes or max_env_steps is reached.
  bool budget_reached() const noexcept;

  /// Writes the complete training state (see the class comment). Throws
  /// auvplan::IoError mid-episode when the env cannot snapshot its state (checkpoint at
  /// an episode end then).
  void save_checkpoint(ByteWriter& out) const;
  /// Restores what save_checkpoint() wrote into a trainer built from the same params
  /// and an env of the same kind. Throws auvplan::IoError on any mismatch or corrupt
  /// data; the trainer must not be used after a failed load.
  void load_checkpoint(ByteReader& in);

 private:
  bool step_once(std::string& message);
  void begin_episode();
  void end_episode(bool terminated, bool truncated, bool non_finite);
  bool checkpoint_now(std::string& message);
  bool checkpoint_safe() const noexcept { return !in_episode_ || env_.supports_state_io(); }
  double wall_seconds() const;

  std::unique_ptr<Learner> learner_;
  std::uint64_t seed_;
  TrainerParams train_;
  Env& env_;
  EpisodeCallback on_episode_;
  CheckpointCallback on_checkpoint_;

  // Counters and the episode in progress.
  TrainClock clock_;
  bool in_episode_ = false;
  int episode_step_ = 0;
  double episode_return_ = 0.0;
  LearnStats episode_learn_;
  bool checkpoint_pending_ = false;
  double wall_before_ = 0.0;        // wall seconds of earlier (resumed) parts of the run
  std::int64_t wall_start_ns_ = 0;  // steady-clock start of this process's part

  Eigen::VectorXf obs_, next_obs_, action_;
};

/// Mean, spread and per-episode outcomes of an evaluation.
struct EvalSummary {
  double mean_return = 0.0;
  double std_return = 0.0;  // population standard deviation
  double min_return = 0.0;
  double max_return = 0.0;
  std::vector<EpisodeResult> episodes;  // one per seed, in order
};

/// Runs the deterministic policy (no noise, eq. (34)) for one episode per seed
/// (run_episode with max_steps, >= 1) and summarises the returns. `seeds` must not be
/// empty.
EvalSummary evaluate(Policy& policy, Env& env, const std::vector<std::uint64_t>& seeds,
                     int max_steps = 1'000'000);

}  // namespace auvplan::rl
