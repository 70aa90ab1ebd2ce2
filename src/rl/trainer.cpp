#include "auvplan/rl/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "auvplan/core/validate.hpp"

namespace auvplan::rl {

namespace {

// The stream of episode reset seeds, derived from the run's seed (DDPG's agent owns
// streams 1-5 of the same seed).
constexpr std::uint64_t kEpisodeStream = 6;
// Validation runs eval_episodes full episodes at each check; beyond this it would
// cost more than the training it checks.
constexpr int kMaxEvalEpisodes = 1000;

void at_least(const IssueSink& s, const std::string& key, std::int64_t v, std::int64_t lo) {
  if (v < lo) s.add(key, "must be >= " + std::to_string(lo) + ", got " + std::to_string(v));
}

const TrainerParams& checked(const TrainerParams& train) {
  const Issues issues = validate(train);
  if (!issues.empty())
    throw ConfigError("invalid training configuration:\n" + format_issues(issues));
  return train;
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A flag, then (mid-episode) the env's state as a nested record, so a foreign env is caught.
void write_env_state(ByteWriter& out, const Env& env, bool in_episode) {
  out.boolean(in_episode);
  if (!in_episode) return;
  ByteWriter state;
  env.save_state(state);
  out.blob(state.bytes());
}

void read_env_state(ByteReader& in, Env& env, bool in_episode) {
  if (in.boolean("env state flag") != in_episode)
    in.fail("the checkpoint's env state does not match its episode flag; corrupt file");
  if (!in_episode) return;
  ByteReader state(in.blob("env state"), in.owner() + ": env state");
  if (!env.supports_state_io())
    in.fail(
        "the checkpoint was taken mid-episode but this environment cannot restore a state "
        "snapshot");
  env.load_state(state);
}

}  // namespace

Issues validate(const TrainerParams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  at_least(s, "max_episodes", p.max_episodes, 1);
  at_least(s, "max_episode_steps", p.max_episode_steps, 0);
  at_least(s, "max_env_steps", p.max_env_steps, 0);
  at_least(s, "checkpoint_every_steps", p.checkpoint_every_steps, 0);
  at_least(s, "checkpoint_every_episodes", p.checkpoint_every_episodes, 0);
  at_least(s, "eval_every_episodes", p.eval_every_episodes, 0);
  s.in_range("eval_episodes", p.eval_episodes, 1, kMaxEvalEpisodes);
  return issues;
}

std::string to_string(TrainStatus status) {
  switch (status) {
    case TrainStatus::budget_reached:
      return "budget_reached";
    case TrainStatus::stopped:
      return "stopped";
    case TrainStatus::non_finite:
      return "non_finite";
  }
  return "?";
}

// ---- construction --------------------------------------------------------------------

Trainer::Trainer(std::unique_ptr<Learner> learner, std::uint64_t seed, const TrainerParams& train,
                 Env& env)
    : learner_(std::move(learner)),
      seed_(seed),
      train_(checked(train)),
      env_(env),
      wall_start_ns_(now_ns()),
      obs_(env.observation_size()),
      next_obs_(env.observation_size()),
      action_(env.action_size()) {
  AUVPLAN_CHECK(learner_ != nullptr, "Trainer: no learner");
}

std::uint64_t training_episode_seed(std::uint64_t seed, std::int64_t episode) noexcept {
  const std::uint64_t base = Rng::derived(seed, kEpisodeStream).next_u64();
  return Rng::derived(base, static_cast<std::uint64_t>(episode)).next_u64();
}

std::uint64_t Trainer::episode_seed(std::int64_t episode) const noexcept {
  return training_episode_seed(seed_, episode);
}

double Trainer::wall_seconds() const {
  return wall_before_ + 1e-9 * static_cast<double>(now_ns() - wall_start_ns_);
}

bool Trainer::budget_reached() const noexcept {
  if (!in_episode_ && clock_.episode >= train_.max_episodes) return true;
  return train_.max_env_steps > 0 && clock_.env_steps >= train_.max_env_steps;
}

// ---- the loop ------------------------------------------------------------------------

TrainResult Trainer::run(const std::atomic<bool>* stop) { return advance(-1, stop); }

TrainResult Trainer::advance(std::int64_t env_steps, const std::atomic<bool>* stop) {
  const std::int64_t target =
      env_steps < 0 ? std::numeric_limits<std::int64_t>::max() : clock_.env_steps + env_steps;
  auto finish = [&](TrainStatus status, std::string message) {
    // A run that ends normally still must not hand back a poisoned learner.
    if (status != TrainStatus::non_finite && !learner_->parameters_finite()) {
      status = TrainStatus::non_finite;
      message =
          to_string(learner_->method()) + ": non-finite network parameters at env step " +
          std::to_string(clock_.env_steps) +
          "; do not use this agent, resume from the last checkpoint with a smaller learning rate";
    }
    return TrainResult{status, std::move(message), clock_.episode, clock_.env_steps,
                       clock_.updates};
  };
  std::string message;
  for (;;) {
    if (budget_reached())
      return finish(TrainStatus::budget_reached,
                    "training budget reached after " + std::to_string(clock_.episode) +
                        " episodes, " + std::to_string(clock_.env_steps) + " env steps");
    if (clock_.env_steps >= target)
      return finish(TrainStatus::budget_reached,
                    "advanced to env step " + std::to_string(clock_.env_steps));
    if (stop != nullptr && stop->load(std::memory_order_relaxed))
      return finish(TrainStatus::stopped, "training stopped on request at env step " +
                                              std::to_string(clock_.env_steps) + " (episode " +
                                              std::to_string(clock_.episode) + ")");
    if (!step_once(message)) return finish(TrainStatus::non_finite, message);
    // Checkpoint cadence: by steps here, by episodes in end_episode(); mid-episode only
    // when the env can snapshot itself, otherwise at the episode's end.
    if (train_.checkpoint_every_steps > 0 && clock_.env_steps % train_.checkpoint_every_steps == 0)
      checkpoint_pending_ = true;
    if (checkpoint_pending_ && checkpoint_safe() && !checkpoint_now(message))
      return finish(TrainStatus::non_finite, message);
  }
}

void Trainer::begin_episode() {
  env_.reset(episode_seed(clock_.episode), obs_);
  learner_->begin_episode(clock_, obs_);
  in_episode_ = true;
  episode_step_ = 0;
  episode_return_ = 0.0;
  episode_learn_ = LearnStats{};
}

bool Trainer::step_once(std::string& message) {
  if (!in_episode_) begin_episode();
  learner_->explore(obs_, clock_, action_);
  const StepOutcome o = env_.step(action_, next_obs_);
  ++clock_.env_steps;
  ++episode_step_;
  episode_return_ += o.reward;
  const bool truncated =
      o.truncated || (train_.max_episode_steps > 0 && episode_step_ >= train_.max_episode_steps);
  const std::int64_t before = episode_learn_.updates;
  const bool ok = learner_->learn({obs_, action_, o.reward, next_obs_, o.terminated, o.non_finite},
                                  clock_, episode_learn_, message);
  clock_.updates += episode_learn_.updates - before;
  if (!ok) return false;
  obs_.swap(next_obs_);
  if (o.terminated || truncated || o.non_finite) end_episode(o.terminated, truncated, o.non_finite);
  return true;
}

void Trainer::end_episode(bool terminated, bool truncated, bool non_finite) {
  const LearnStats& l = episode_learn_;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(l.updates);
  EpisodeStats st;
  st.episode = clock_.episode;
  st.episode_return = episode_return_;
  st.length = episode_step_;
  st.terminated = terminated;
  st.truncated = truncated;
  st.non_finite = non_finite;
  st.updates_in_episode = l.updates;
  st.mean_critic_loss = l.updates > 0 ? l.loss_sum / n : nan;
  st.mean_actor_loss =
      l.actor_updates > 0 ? l.actor_loss_sum / static_cast<double>(l.actor_updates) : nan;
  st.mean_q = l.updates > 0 ? l.q_sum / n : nan;
  st.noise_sigma = learner_->exploration(clock_.env_steps);
  st.env_steps = clock_.env_steps;
  st.updates = clock_.updates;
  st.wall_seconds = wall_seconds();
  ++clock_.episode;
  in_episode_ = false;
  if (train_.checkpoint_every_episodes > 0 &&
      clock_.episode % train_.checkpoint_every_episodes == 0)
    checkpoint_pending_ = true;
  if (on_episode_) on_episode_(st);
}

bool Trainer::checkpoint_now(std::string& message) {
  checkpoint_pending_ = false;
  if (!learner_->parameters_finite()) {
    message = to_string(learner_->method()) + ": non-finite network parameters at env step " +
              std::to_string(clock_.env_steps) +
              "; no checkpoint written, the last one is the last good one";
    return false;
  }
  if (on_checkpoint_) on_checkpoint_(*this);
  return true;
}

// ---- checkpoints ---------------------------------------------------------------------

void Trainer::save_checkpoint(ByteWriter& out) const {
  if (!checkpoint_safe())
    throw IoError(
        "trainer: cannot checkpoint in the middle of episode " + std::to_string(clock_.episode) +
        " (step " + std::to_string(episode_step_) +
        "): the environment does not support state snapshots; checkpoint at an episode end");
  const Learner::CheckpointLayout layout = learner_->checkpoint_layout();
  // Header, counters and the episode in progress.
  out.tag(layout.open_tag);
  out.pod<std::int32_t>(env_.observation_size());
  out.pod<std::int32_t>(layout.action_count);
  out.pod<std::int64_t>(clock_.episode);
  out.pod<std::int64_t>(clock_.env_steps);
  out.pod<std::int64_t>(clock_.updates);
  out.boolean(in_episode_);
  out.pod<std::int32_t>(episode_step_);
  out.pod<double>(episode_return_);
  learner_->save_episode_stats(out, episode_learn_);
  out.boolean(checkpoint_pending_);
  out.pod<double>(wall_seconds());
  // Random streams, the current observation, the env, then the learned state.
  learner_->save_streams(out);
  out.values(obs_);
  write_env_state(out, env_, in_episode_);
  learner_->save(out);
  out.tag(layout.close_tag);
}

void Trainer::load_checkpoint(ByteReader& in) {
  const Learner::CheckpointLayout layout = learner_->checkpoint_layout();
  in.expect_tag(layout.open_tag);
  const auto obs_dim = in.pod<std::int32_t>("observation size");
  const auto act_dim = in.pod<std::int32_t>("action count");
  if (obs_dim != env_.observation_size() || act_dim != layout.action_count)
    in.fail("the checkpoint is for " + std::to_string(obs_dim) + " observations and " +
            std::to_string(act_dim) + " actions; this run has " +
            std::to_string(env_.observation_size()) + " and " +
            std::to_string(layout.action_count));
  clock_.episode = in.pod<std::int64_t>("episode counter");
  clock_.env_steps = in.pod<std::int64_t>("env step counter");
  clock_.updates = in.pod<std::int64_t>("update counter");
  in_episode_ = in.boolean("episode flag");
  episode_step_ = in.pod<std::int32_t>("episode step");
  episode_return_ = in.pod<double>("episode return");
  episode_learn_ = learner_->load_episode_stats(in);
  checkpoint_pending_ = in.boolean("checkpoint flag");
  wall_before_ = in.pod<double>("wall time");
  wall_start_ns_ = now_ns();
  if (clock_.episode < 0 || clock_.env_steps < 0 || clock_.updates < 0 || episode_step_ < 0 ||
      episode_learn_.updates < 0)
    in.fail("negative counters in the checkpoint; the file is corrupt");
  learner_->load_streams(in);
  in.values(obs_, "current observation");
  read_env_state(in, env_, in_episode_);
  learner_->load(in);
  in.expect_tag(layout.close_tag);
}

// ---- evaluation ----------------------------------------------------------------------

EvalSummary evaluate(Policy& policy, Env& env, const std::vector<std::uint64_t>& seeds,
                     int max_steps) {
  AUVPLAN_CHECK(!seeds.empty(), "evaluate: give at least one episode seed");
  AUVPLAN_CHECK(policy.observation_size() == env.observation_size() &&
                    policy.action_size() == env.action_size(),
                "evaluate: the policy maps "
                    << policy.observation_size() << " -> " << policy.action_size()
                    << ", the env has " << env.observation_size() << " -> " << env.action_size());
  const PolicyFn fn = [&policy](const Eigen::Ref<const Eigen::VectorXf>& obs,
                                Eigen::Ref<Eigen::VectorXf> action) { policy.act(obs, action); };
  EvalSummary summary;
  summary.min_return = std::numeric_limits<double>::infinity();
  summary.max_return = -std::numeric_limits<double>::infinity();
  double sum = 0.0, sum_sq = 0.0;
  for (std::uint64_t seed : seeds) {
    const EpisodeResult r = run_episode(env, fn, seed, max_steps);
    summary.episodes.push_back(r);
    sum += r.episode_return;
    sum_sq += r.episode_return * r.episode_return;
    summary.min_return = std::min(summary.min_return, r.episode_return);
    summary.max_return = std::max(summary.max_return, r.episode_return);
  }
  const double n = static_cast<double>(seeds.size());
  summary.mean_return = sum / n;
  summary.std_return =
      std::sqrt(std::max(0.0, sum_sq / n - summary.mean_return * summary.mean_return));
  return summary;
}

}  // namespace auvplan::rl
