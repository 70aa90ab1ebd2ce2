#pragma once
// The training loop of Algorithm 1 over any rl::Env: episodes, the memory pool,
// exploration, the update schedule, statistics, checkpoints and evaluation.
// It knows nothing about AUVs.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/rl/ddpg_agent.hpp"
#include "auvplan/rl/ddpg_params.hpp"
#include "auvplan/rl/env.hpp"
#include "auvplan/rl/replay_buffer.hpp"
#include "auvplan/rl/run_episode.hpp"

namespace auvplan::rl {

/// Budget and checkpoint cadence of a training run (Algorithm 1, Table II).
struct TrainerParams {
  std::int64_t max_episodes = 1500;  // T_m: the run ends after this many episodes, >= 1
  int max_episode_steps = 800;       // k_m: an episode is truncated after this many steps, >= 0;
                                     // 0 = only the environment's own limit
  std::int64_t max_env_steps = 0;    // the run also ends after this many env steps, >= 0; 0 = none
  // The checkpoint callback runs every checkpoint_every_steps env steps and after every
  // checkpoint_every_episodes episodes; 0 turns either off.
  std::int64_t checkpoint_every_steps = 0;     // env steps, >= 0
  std::int64_t checkpoint_every_episodes = 0;  // episodes, >= 0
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

/// Runs DDPG on one environment, following DdpgParams' schedule (see its comment):
/// per step (Algorithm 1 lines 5-19)
///   1. action: uniform in the box during a `uniform` warmup, else the agent's noisy
///      action (23);
///   2. env.step; the transition (s, a, r, s', done = terminated) goes into the memory
///      pool unless the env flagged it non-finite; s' is folded into the normaliser;
///   3. when gradient steps are allowed and t mod update_every == 0: gradient_steps
///      times, sample N transitions uniformly and run DdpgAgent::update;
///   4. an episode ends on terminated, truncated (env limit or max_episode_steps) or
///      non-finite; the episode callback gets its EpisodeStats.
/// Episode e starts from env.reset(episode_seed(e)).
///
/// The stop flag is read before every step. Checkpoints are taken through the
/// checkpoint callback at the configured cadence; mid-episode only when the env
/// supports state snapshots, otherwise at the next episode end. Before each callback
/// the agent's parameters are checked to be finite, so a checkpoint written from the
/// callback is always a good one.
///
/// Exact resume: save_checkpoint() writes the agent, the memory pool, every random
/// stream, the counters, the current observation and the env's mid-episode state; a
/// Trainer built from the same params and env and given load_checkpoint() continues
/// bit for bit as if it had never stopped.
class Trainer {
 public:
  using EpisodeCallback = std::function<void(const EpisodeStats&)>;
  /// Receives the trainer at a checkpoint point; typically calls save_checkpoint_file.
  using CheckpointCallback = std::function<void(const Trainer&)>;

  /// Builds the agent and the memory pool for `env` (which must outlive the trainer).
  /// Throws auvplan::ConfigError listing every problem of both params structs.
  Trainer(const DdpgParams& ddpg, const TrainerParams& train, Env& env);

  void set_episode_callback(EpisodeCallback cb) { on_episode_ = std::move(cb); }
  void set_checkpoint_callback(CheckpointCallback cb) { on_checkpoint_ = std::move(cb); }

  /// Trains until the budget is reached, the stop flag is set or a step goes non-finite.
  TrainResult run(const std::atomic<bool>* stop = nullptr);
  /// Like run() but also returns after `env_steps` more environment steps (>= 0).
  TrainResult advance(std::int64_t env_steps, const std::atomic<bool>* stop = nullptr);

  /// The reset seed of episode e: a function of DdpgParams::seed and e only.
  std::uint64_t episode_seed(std::int64_t episode) const noexcept;

  const DdpgAgent& agent() const noexcept { return agent_; }
  DdpgAgent& agent() noexcept { return agent_; }
  const ReplayBuffer& replay() const noexcept { return replay_; }
  const DdpgParams& ddpg_params() const noexcept { return ddpg_; }
  const TrainerParams& trainer_params() const noexcept { return train_; }
  Env& env() noexcept { return env_; }

  /// Completed episodes, env steps and gradient steps of the whole run.
  std::int64_t episodes() const noexcept { return episode_; }
  std::int64_t env_steps() const noexcept { return env_steps_; }
  std::int64_t updates() const noexcept { return updates_; }
  /// True between an episode's reset and its end.
  bool in_episode() const noexcept { return in_episode_; }
  /// True once max_episodes or max_env_steps is reached.
  bool budget_reached() const noexcept;
  /// True when gradient steps are allowed now (warmup over, pool holds a batch).
  bool updates_allowed() const noexcept;

  /// Writes the complete training state (see the class comment). Throws
  /// auvplan::IoError if the stream fails, or mid-episode when the env cannot snapshot
  /// its state (checkpoint at an episode end then).
  void save_checkpoint(std::ostream& out) const;
  /// Restores what save_checkpoint() wrote into a trainer built from the same params
  /// and an env of the same kind. Throws auvplan::IoError on any mismatch or a corrupt
  /// stream; the trainer must not be used after a failed load.
  void load_checkpoint(std::istream& in);

 private:
  enum class StepOutcomeKind { ok, non_finite };
  StepOutcomeKind step_once(std::string& message);
  void begin_episode();
  void end_episode(bool terminated, bool truncated, bool non_finite);
  bool checkpoint_now(std::string& message);
  bool checkpoint_safe() const noexcept { return !in_episode_ || env_.supports_state_io(); }
  double wall_seconds() const;

  DdpgParams ddpg_;
  TrainerParams train_;
  Env& env_;
  DdpgAgent agent_;
  ReplayBuffer replay_;
  Batch batch_;
  Rng sample_rng_;
  Rng warmup_rng_;

  EpisodeCallback on_episode_;
  CheckpointCallback on_checkpoint_;

  // Counters and the episode in progress.
  std::int64_t episode_ = 0;
  std::int64_t env_steps_ = 0;
  std::int64_t updates_ = 0;
  bool in_episode_ = false;
  int episode_step_ = 0;
  double episode_return_ = 0.0;
  std::int64_t episode_updates_ = 0;
  std::int64_t episode_actor_updates_ = 0;
  double sum_critic_ = 0.0, sum_actor_ = 0.0, sum_q_ = 0.0;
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
EvalSummary evaluate(DdpgPolicy& policy, Env& env, const std::vector<std::uint64_t>& seeds,
                     int max_steps = 1'000'000);

}  // namespace auvplan::rl
