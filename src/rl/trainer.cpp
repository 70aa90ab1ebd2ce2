#include "auvplan/rl/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "auvplan/core/validate.hpp"
#include "rl/binary_stream.hpp"
#include "rl/episode_state_io.hpp"

namespace auvplan::rl {

namespace {

constexpr const char* kOwner = "trainer";
constexpr const char* kTag = "AUVTR001";
constexpr const char* kEndTag = "AUVTREND";

// Random streams derived from DdpgParams::seed; 1-3 belong to the agent.
constexpr std::uint64_t kSampleStream = 4;
constexpr std::uint64_t kWarmupStream = 5;
constexpr std::uint64_t kEpisodeStream = 6;

void at_least(const IssueSink& s, const std::string& key, std::int64_t v, std::int64_t lo) {
  if (v < lo) s.add(key, "must be >= " + std::to_string(lo) + ", got " + std::to_string(v));
}

// Validates both structs before any member is built, so a bad config is one exception.
const DdpgParams& checked(const DdpgParams& ddpg, const TrainerParams& train) {
  Issues issues = validate(ddpg);
  for (const Issue& issue : validate(train)) issues.push_back(issue);
  if (!issues.empty())
    throw ConfigError("invalid training configuration:\n" + format_issues(issues));
  return ddpg;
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

Trainer::Trainer(const DdpgParams& ddpg, const TrainerParams& train, Env& env)
    : ddpg_(checked(ddpg, train)),
      train_(train),
      env_(env),
      agent_(ddpg, env.observation_size(), env.action_low(), env.action_high()),
      replay_(env.observation_size(), env.action_size(), ddpg.replay_capacity),
      sample_rng_(Rng::derived(ddpg.seed, kSampleStream)),
      warmup_rng_(Rng::derived(ddpg.seed, kWarmupStream)),
      wall_start_ns_(detail::now_ns()) {
  batch_.resize(env.observation_size(), env.action_size(), ddpg.batch_size);
  obs_.resize(env.observation_size());
  next_obs_.resize(env.observation_size());
  action_.resize(env.action_size());
}

std::uint64_t training_episode_seed(std::uint64_t seed, std::int64_t episode) noexcept {
  const std::uint64_t base = Rng::derived(seed, kEpisodeStream).next_u64();
  return Rng::derived(base, static_cast<std::uint64_t>(episode)).next_u64();
}

std::uint64_t Trainer::episode_seed(std::int64_t episode) const noexcept {
  return training_episode_seed(ddpg_.seed, episode);
}

double Trainer::wall_seconds() const {
  return wall_before_ + 1e-9 * static_cast<double>(detail::now_ns() - wall_start_ns_);
}

bool Trainer::budget_reached() const noexcept {
  if (!in_episode_ && episode_ >= train_.max_episodes) return true;
  return train_.max_env_steps > 0 && env_steps_ >= train_.max_env_steps;
}

bool Trainer::updates_allowed() const noexcept {
  return episode_ >= ddpg_.warmup_episodes && env_steps_ > ddpg_.warmup_steps &&
         replay_.size() >= ddpg_.batch_size;
}

// ---- the loop ------------------------------------------------------------------------

TrainResult Trainer::run(const std::atomic<bool>* stop) { return advance(-1, stop); }

TrainResult Trainer::advance(std::int64_t env_steps, const std::atomic<bool>* stop) {
  const std::int64_t target =
      env_steps < 0 ? std::numeric_limits<std::int64_t>::max() : env_steps_ + env_steps;
  TrainResult result;
  auto finish = [&](TrainStatus status, std::string message) {
    // A run that ends normally still must not hand back a poisoned agent.
    if (status != TrainStatus::non_finite && !agent_.parameters_finite()) {
      status = TrainStatus::non_finite;
      message =
          "ddpg: non-finite network parameters at env step " + std::to_string(env_steps_) +
          "; do not use this agent, resume from the last checkpoint with a smaller learning rate";
    }
    result.status = status;
    result.message = std::move(message);
    result.episodes = episode_;
    result.env_steps = env_steps_;
    result.updates = updates_;
    return result;
  };
  std::string message;
  for (;;) {
    if (budget_reached())
      return finish(TrainStatus::budget_reached, "training budget reached after " +
                                                     std::to_string(episode_) + " episodes, " +
                                                     std::to_string(env_steps_) + " env steps");
    if (env_steps_ >= target)
      return finish(TrainStatus::budget_reached,
                    "advanced to env step " + std::to_string(env_steps_));
    if (stop != nullptr && stop->load(std::memory_order_relaxed))
      return finish(TrainStatus::stopped, "training stopped on request at env step " +
                                              std::to_string(env_steps_) + " (episode " +
                                              std::to_string(episode_) + ")");
    if (step_once(message) == StepOutcomeKind::non_finite)
      return finish(TrainStatus::non_finite, message);
    // Checkpoint cadence: by steps here, by episodes in end_episode(); mid-episode only
    // when the env can snapshot itself, otherwise at the episode's end.
    if (train_.checkpoint_every_steps > 0 && env_steps_ % train_.checkpoint_every_steps == 0)
      checkpoint_pending_ = true;
    if (checkpoint_pending_ && checkpoint_safe() && !checkpoint_now(message))
      return finish(TrainStatus::non_finite, message);
  }
}

void Trainer::begin_episode() {
  env_.reset(episode_seed(episode_), obs_);
  agent_.begin_episode(episode_);
  agent_.observe(obs_);
  in_episode_ = true;
  episode_step_ = 0;
  episode_return_ = 0.0;
  episode_updates_ = 0;
  sum_critic_ = sum_actor_ = sum_q_ = 0.0;
  episode_actor_updates_ = 0;
}

Trainer::StepOutcomeKind Trainer::step_once(std::string& message) {
  if (!in_episode_) begin_episode();
  // 1. Action: uniform in the box during a uniform warmup, else pi(s) + N (23).
  const bool warmup = episode_ < ddpg_.warmup_episodes || env_steps_ < ddpg_.warmup_steps;
  if (warmup && ddpg_.warmup_action == WarmupAction::uniform) {
    const ActionMap& box = agent_.actions();
    for (Eigen::Index i = 0; i < action_.size(); ++i)
      action_[i] = static_cast<float>(warmup_rng_.uniform(box.low[i], box.high[i]));
  } else {
    agent_.act(obs_, true, action_);
  }
  // 2. Environment step; store (24) with done = terminated, unless non-finite.
  const StepOutcome o = env_.step(action_, next_obs_);
  ++env_steps_;
  ++episode_step_;
  episode_return_ += o.reward;
  const bool truncated =
      o.truncated || (train_.max_episode_steps > 0 && episode_step_ >= train_.max_episode_steps);
  if (!o.non_finite) {
    replay_.add(obs_, action_, ddpg_.reward_scale * o.reward, next_obs_, o.terminated);
    agent_.observe(next_obs_);
  }
  // 3. A block of gradient steps every update_every env steps (Algorithm 1 line 10).
  if (updates_allowed() && env_steps_ % ddpg_.update_every == 0) {
    for (int g = 0; g < ddpg_.gradient_steps; ++g) {
      replay_.sample(ddpg_.batch_size, sample_rng_, batch_);
      const DdpgUpdateResult r = agent_.update(batch_);
      ++updates_;
      ++episode_updates_;
      if (r.status != UpdateStatus::ok) {
        message =
            "ddpg: non-finite loss at gradient step " + std::to_string(updates_) + " (env step " +
            std::to_string(env_steps_) + ", episode " + std::to_string(episode_) +
            "; critic loss " + IssueSink::num(r.critic_loss) + ", actor loss " +
            IssueSink::num(r.actor_loss) +
            "); training stopped, the last checkpoint written is the last good one; try smaller "
            "learning rates or ddpg.max_grad_norm";
        return StepOutcomeKind::non_finite;
      }
      sum_critic_ += r.critic_loss;
      // With ddpg.policy_delay > 1 some steps run no actor step (actor loss NaN).
      if (!std::isnan(r.actor_loss)) {
        sum_actor_ += r.actor_loss;
        ++episode_actor_updates_;
      }
      sum_q_ += r.q_mean;
    }
  }
  obs_.swap(next_obs_);
  // 4. Episode end.
  if (o.terminated || truncated || o.non_finite) end_episode(o.terminated, truncated, o.non_finite);
  return StepOutcomeKind::ok;
}

void Trainer::end_episode(bool terminated, bool truncated, bool non_finite) {
  EpisodeStats st;
  st.episode = episode_;
  st.episode_return = episode_return_;
  st.length = episode_step_;
  st.terminated = terminated;
  st.truncated = truncated;
  st.non_finite = non_finite;
  st.updates_in_episode = episode_updates_;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(episode_updates_);
  st.mean_critic_loss = episode_updates_ > 0 ? sum_critic_ / n : nan;
  st.mean_actor_loss =
      episode_actor_updates_ > 0 ? sum_actor_ / static_cast<double>(episode_actor_updates_) : nan;
  st.mean_q = episode_updates_ > 0 ? sum_q_ / n : nan;
  st.noise_sigma = agent_.noise().sigma();
  st.env_steps = env_steps_;
  st.updates = updates_;
  st.wall_seconds = wall_seconds();
  ++episode_;
  in_episode_ = false;
  if (train_.checkpoint_every_episodes > 0 && episode_ % train_.checkpoint_every_episodes == 0)
    checkpoint_pending_ = true;
  if (on_episode_) on_episode_(st);
}

bool Trainer::checkpoint_now(std::string& message) {
  checkpoint_pending_ = false;
  if (!agent_.parameters_finite()) {
    message = "ddpg: non-finite network parameters at env step " + std::to_string(env_steps_) +
              "; no checkpoint written, the last one is the last good one";
    return false;
  }
  if (on_checkpoint_) on_checkpoint_(*this);
  return true;
}

// ---- checkpoints ---------------------------------------------------------------------

void Trainer::save_checkpoint(std::ostream& out) const {
  if (!checkpoint_safe())
    throw IoError(
        std::string(kOwner) + ": cannot checkpoint in the middle of episode " +
        std::to_string(episode_) + " (step " + std::to_string(episode_step_) +
        "): the environment does not support state snapshots; checkpoint at an episode end");
  // Header, counters and the episode in progress.
  detail::write_tag(out, kTag);
  detail::write_pod<std::int32_t>(out, env_.observation_size());
  detail::write_pod<std::int32_t>(out, env_.action_size());
  detail::write_pod<std::int64_t>(out, episode_);
  detail::write_pod<std::int64_t>(out, env_steps_);
  detail::write_pod<std::int64_t>(out, updates_);
  detail::write_pod<std::uint8_t>(out, in_episode_ ? 1 : 0);
  detail::write_pod<std::int32_t>(out, episode_step_);
  detail::write_pod<double>(out, episode_return_);
  detail::write_pod<std::int64_t>(out, episode_updates_);
  detail::write_pod<double>(out, sum_critic_);
  detail::write_pod<double>(out, sum_actor_);
  detail::write_pod<double>(out, sum_q_);
  detail::write_pod<std::int64_t>(out, episode_actor_updates_);
  detail::write_pod<std::uint8_t>(out, checkpoint_pending_ ? 1 : 0);
  detail::write_pod<double>(out, wall_seconds());
  // Random streams and the current observation.
  detail::write_rng(out, sample_rng_);
  detail::write_rng(out, warmup_rng_);
  detail::write_bytes(out, obs_.data(), static_cast<std::size_t>(obs_.size()) * sizeof(float));
  detail::write_env_state(out, env_, in_episode_);
  // The agent and the memory pool.
  agent_.save(out);
  replay_.save(out);
  detail::write_tag(out, kEndTag);
  detail::check_written(out, kOwner);
}

void Trainer::load_checkpoint(std::istream& in) {
  detail::expect_tag(in, kTag, kOwner);
  const auto obs_dim = detail::read_pod<std::int32_t>(in, kOwner, "observation size");
  const auto act_dim = detail::read_pod<std::int32_t>(in, kOwner, "action size");
  if (obs_dim != env_.observation_size() || act_dim != env_.action_size())
    throw IoError(std::string(kOwner) + ": checkpoint is for an env with " +
                  std::to_string(obs_dim) + " observations and " + std::to_string(act_dim) +
                  " actions; this one has " + std::to_string(env_.observation_size()) + " and " +
                  std::to_string(env_.action_size()));
  episode_ = detail::read_pod<std::int64_t>(in, kOwner, "episode counter");
  env_steps_ = detail::read_pod<std::int64_t>(in, kOwner, "env step counter");
  updates_ = detail::read_pod<std::int64_t>(in, kOwner, "update counter");
  in_episode_ = detail::read_pod<std::uint8_t>(in, kOwner, "episode flag") != 0;
  episode_step_ = detail::read_pod<std::int32_t>(in, kOwner, "episode step");
  episode_return_ = detail::read_pod<double>(in, kOwner, "episode return");
  episode_updates_ = detail::read_pod<std::int64_t>(in, kOwner, "episode updates");
  sum_critic_ = detail::read_pod<double>(in, kOwner, "loss sums");
  sum_actor_ = detail::read_pod<double>(in, kOwner, "loss sums");
  sum_q_ = detail::read_pod<double>(in, kOwner, "loss sums");
  episode_actor_updates_ = detail::read_pod<std::int64_t>(in, kOwner, "episode actor updates");
  checkpoint_pending_ = detail::read_pod<std::uint8_t>(in, kOwner, "checkpoint flag") != 0;
  wall_before_ = detail::read_pod<double>(in, kOwner, "wall time");
  wall_start_ns_ = detail::now_ns();
  if (episode_ < 0 || env_steps_ < 0 || updates_ < 0 || episode_step_ < 0 || episode_updates_ < 0)
    throw IoError(std::string(kOwner) + ": negative counters in checkpoint; the file is corrupt");
  sample_rng_.restore(detail::read_rng(in, kOwner, "replay sampling stream"));
  warmup_rng_.restore(detail::read_rng(in, kOwner, "warmup action stream"));
  detail::read_bytes(in, obs_.data(), static_cast<std::size_t>(obs_.size()) * sizeof(float), kOwner,
                     "current observation");
  detail::read_env_state(in, env_, in_episode_, kOwner);
  agent_.load(in);
  replay_.load(in);
  detail::expect_tag(in, kEndTag, kOwner);
}

// ---- evaluation ----------------------------------------------------------------------

EvalSummary evaluate(DdpgPolicy& policy, Env& env, const std::vector<std::uint64_t>& seeds,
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
