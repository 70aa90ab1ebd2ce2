#include "auvplan/rl/discrete_trainer.hpp"

#include <limits>

#include "auvplan/core/validate.hpp"
#include "rl/binary_stream.hpp"
#include "rl/episode_state_io.hpp"

namespace auvplan::rl {

namespace {

constexpr const char* kOwner = "discrete trainer";
constexpr const char* kTag = "AUVDT001";
constexpr const char* kEndTag = "AUVDTEND";
constexpr std::uint64_t kExploreStream = 0xD0E;

const TrainerParams& checked(const TrainerParams& train, const EpsilonParams& eps) {
  Issues issues = validate(train);
  const Issues e = validate(eps, "epsilon");
  issues.insert(issues.end(), e.begin(), e.end());
  if (!issues.empty()) throw ConfigError("invalid training configuration:\n" + format_issues(issues));
  return train;
}

}  // namespace

DiscreteTrainer::DiscreteTrainer(std::unique_ptr<DiscreteAgent> agent, const EpsilonParams& epsilon,
                                 std::uint64_t seed, const TrainerParams& train, Env& env)
    : agent_(std::move(agent)),
      epsilon_(epsilon),
      seed_(seed),
      train_(checked(train, epsilon)),
      env_(env),
      explore_rng_(Rng::derived(seed, kExploreStream)),
      wall_start_ns_(detail::now_ns()),
      obs_(env.observation_size()),
      next_obs_(env.observation_size()),
      action_(env.action_size()) {
  AUVPLAN_CHECK(agent_ && agent_->actions().map().size() == env.action_size(),
                "DiscreteTrainer: the agent is not built for this env's actions");
}

double DiscreteTrainer::wall_seconds() const {
  return wall_before_ + 1e-9 * static_cast<double>(detail::now_ns() - wall_start_ns_);
}

bool DiscreteTrainer::budget_reached() const noexcept {
  if (!in_episode_ && episode_ >= train_.max_episodes) return true;
  return train_.max_env_steps > 0 && env_steps_ >= train_.max_env_steps;
}

TrainResult DiscreteTrainer::run(const std::atomic<bool>* stop) { return advance(-1, stop); }

TrainResult DiscreteTrainer::advance(std::int64_t env_steps, const std::atomic<bool>* stop) {
  const std::int64_t target = env_steps < 0 ? std::numeric_limits<std::int64_t>::max() : env_steps_ + env_steps;
  auto finish = [&](TrainStatus status, std::string message) {
    return TrainResult{status, std::move(message), episode_, env_steps_, updates_};
  };
  std::string message;
  for (;;) {
    if (budget_reached())
      return finish(TrainStatus::budget_reached, "training budget reached after " + std::to_string(episode_) +
                                                     " episodes, " + std::to_string(env_steps_) + " env steps");
    if (env_steps_ >= target)
      return finish(TrainStatus::budget_reached, "advanced to env step " + std::to_string(env_steps_));
    if (stop != nullptr && stop->load(std::memory_order_relaxed))
      return finish(TrainStatus::stopped, "training stopped on request at env step " + std::to_string(env_steps_) +
                                              " (episode " + std::to_string(episode_) + ")");
    if (!step_once(message)) return finish(TrainStatus::non_finite, message);
    if (train_.checkpoint_every_steps > 0 && env_steps_ % train_.checkpoint_every_steps == 0)
      checkpoint_pending_ = true;
    if (checkpoint_pending_ && checkpoint_safe()) {
      checkpoint_pending_ = false;
      if (on_checkpoint_) on_checkpoint_(*this);
    }
  }
}

void DiscreteTrainer::begin_episode() {
  env_.reset(training_episode_seed(seed_, episode_), obs_);
  in_episode_ = true;
  episode_step_ = 0;
  episode_return_ = 0.0;
  episode_learn_ = LearnStats{};
}

int DiscreteTrainer::choose_action() {
  // Both draws happen every step, so the exploration stream's position depends only
  // on the step count (and resume stays exact whatever the agent answers).
  const double u = explore_rng_.uniform();
  const auto random = static_cast<int>(explore_rng_.below(static_cast<std::uint64_t>(agent_->actions().size())));
  if (agent_->warming_up(env_steps_) || u < epsilon()) return random;
  return agent_->greedy(obs_);
}

bool DiscreteTrainer::step_once(std::string& message) {
  if (!in_episode_) begin_episode();
  const int a = choose_action();
  agent_->actions().to_env(a, action_);
  const StepOutcome o = env_.step(action_, next_obs_);
  ++env_steps_;
  ++episode_step_;
  episode_return_ += o.reward;
  const bool truncated = o.truncated || (train_.max_episode_steps > 0 && episode_step_ >= train_.max_episode_steps);
  if (!o.non_finite) {
    const std::int64_t before = episode_learn_.updates;
    const bool ok = agent_->learn(obs_, a, o.reward, next_obs_, o.terminated, env_steps_, episode_learn_);
    updates_ += episode_learn_.updates - before;
    if (!ok) {
      message = to_string(agent_->method()) + ": non-finite value at env step " + std::to_string(env_steps_) +
                " (episode " + std::to_string(episode_) +
                "); training stopped, the last checkpoint written is the last good one; try a smaller "
                "learning rate or reward_scale";
      return false;
    }
  }
  obs_.swap(next_obs_);
  if (o.terminated || truncated || o.non_finite) end_episode(o.terminated, truncated, o.non_finite);
  return true;
}

void DiscreteTrainer::end_episode(bool terminated, bool truncated, bool non_finite) {
  EpisodeStats st;
  st.episode = episode_;
  st.episode_return = episode_return_;
  st.length = episode_step_;
  st.terminated = terminated;
  st.truncated = truncated;
  st.non_finite = non_finite;
  st.updates_in_episode = episode_learn_.updates;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(episode_learn_.updates);
  st.mean_critic_loss = n > 0 ? episode_learn_.loss_sum / n : nan;
  st.mean_actor_loss = nan;  // no actor
  st.mean_q = n > 0 ? episode_learn_.q_sum / n : nan;
  st.noise_sigma = epsilon();
  st.env_steps = env_steps_;
  st.updates = updates_;
  st.wall_seconds = wall_seconds();
  ++episode_;
  in_episode_ = false;
  if (train_.checkpoint_every_episodes > 0 && episode_ % train_.checkpoint_every_episodes == 0)
    checkpoint_pending_ = true;
  if (on_episode_) on_episode_(st);
}

void DiscreteTrainer::save_checkpoint(std::ostream& out) const {
  if (!checkpoint_safe())
    throw IoError(std::string(kOwner) + ": cannot checkpoint in the middle of episode " + std::to_string(episode_) +
                  ": the environment does not support state snapshots; checkpoint at an episode end");
  detail::write_tag(out, kTag);
  detail::write_pod<std::int32_t>(out, env_.observation_size());
  detail::write_pod<std::int32_t>(out, agent_->actions().size());
  detail::write_pod<std::int64_t>(out, episode_);
  detail::write_pod<std::int64_t>(out, env_steps_);
  detail::write_pod<std::int64_t>(out, updates_);
  detail::write_pod<std::uint8_t>(out, in_episode_ ? 1 : 0);
  detail::write_pod<std::int32_t>(out, episode_step_);
  detail::write_pod<double>(out, episode_return_);
  detail::write_pod<LearnStats>(out, episode_learn_);
  detail::write_pod<std::uint8_t>(out, checkpoint_pending_ ? 1 : 0);
  detail::write_pod<double>(out, wall_seconds());
  detail::write_rng(out, explore_rng_);
  detail::write_bytes(out, obs_.data(), static_cast<std::size_t>(obs_.size()) * sizeof(float));
  detail::write_env_state(out, env_, in_episode_);
  agent_->save(out);
  detail::write_tag(out, kEndTag);
  detail::check_written(out, kOwner);
}

void DiscreteTrainer::load_checkpoint(std::istream& in) {
  detail::expect_tag(in, kTag, kOwner);
  const auto obs_dim = detail::read_pod<std::int32_t>(in, kOwner, "observation size");
  const auto actions = detail::read_pod<std::int32_t>(in, kOwner, "action count");
  if (obs_dim != env_.observation_size() || actions != agent_->actions().size())
    throw IoError(std::string(kOwner) + ": checkpoint is for " + std::to_string(obs_dim) + " observations and " +
                  std::to_string(actions) + " discrete actions; this run has " +
                  std::to_string(env_.observation_size()) + " and " + std::to_string(agent_->actions().size()));
  episode_ = detail::read_pod<std::int64_t>(in, kOwner, "episode counter");
  env_steps_ = detail::read_pod<std::int64_t>(in, kOwner, "env step counter");
  updates_ = detail::read_pod<std::int64_t>(in, kOwner, "update counter");
  in_episode_ = detail::read_pod<std::uint8_t>(in, kOwner, "episode flag") != 0;
  episode_step_ = detail::read_pod<std::int32_t>(in, kOwner, "episode step");
  episode_return_ = detail::read_pod<double>(in, kOwner, "episode return");
  episode_learn_ = detail::read_pod<LearnStats>(in, kOwner, "episode statistics");
  checkpoint_pending_ = detail::read_pod<std::uint8_t>(in, kOwner, "checkpoint flag") != 0;
  wall_before_ = detail::read_pod<double>(in, kOwner, "wall time");
  wall_start_ns_ = detail::now_ns();
  if (episode_ < 0 || env_steps_ < 0 || updates_ < 0 || episode_step_ < 0)
    throw IoError(std::string(kOwner) + ": negative counters in checkpoint; the file is corrupt");
  explore_rng_.restore(detail::read_rng(in, kOwner, "exploration stream"));
  detail::read_bytes(in, obs_.data(), static_cast<std::size_t>(obs_.size()) * sizeof(float), kOwner,
                     "current observation");
  detail::read_env_state(in, env_, in_episode_, kOwner);
  agent_->load(in);
  detail::expect_tag(in, kEndTag, kOwner);
}

}  // namespace auvplan::rl
