#include "auvplan/rl/ddpg_trainer.hpp"

#include <cmath>
#include <string>

#include "auvplan/core/validate.hpp"

namespace auvplan::rl {

namespace {

// Random streams derived from DdpgParams::seed; 1-3 belong to the agent, 6 to the
// episode seeds (trainer.cpp).
constexpr std::uint64_t kSampleStream = 4;
constexpr std::uint64_t kWarmupStream = 5;

// Validates both structs before anything is built, so a bad config is one exception.
const DdpgParams& checked(const DdpgParams& ddpg, const TrainerParams& train) {
  Issues issues = validate(ddpg);
  for (const Issue& issue : validate(train)) issues.push_back(issue);
  if (!issues.empty())
    throw ConfigError("invalid training configuration:\n" + format_issues(issues));
  return ddpg;
}

}  // namespace

DdpgLearner::DdpgLearner(const DdpgParams& ddpg, const Env& env)
    : ddpg_(ddpg),
      agent_(ddpg, env.observation_size(), env.action_low(), env.action_high()),
      replay_(env.observation_size(), env.action_size(), ddpg.replay_capacity),
      sample_rng_(Rng::derived(ddpg.seed, kSampleStream)),
      warmup_rng_(Rng::derived(ddpg.seed, kWarmupStream)) {
  batch_.resize(env.observation_size(), env.action_size(), ddpg.batch_size);
  const Issues issues = validate(ddpg.shaping, env.observation_size(), "ddpg.shaping");
  if (!issues.empty()) throw ConfigError(format_issues(issues));
}

bool DdpgLearner::updates_allowed(const TrainClock& clock) const noexcept {
  return clock.episode >= ddpg_.warmup_episodes && clock.env_steps > ddpg_.warmup_steps &&
         replay_.size() >= ddpg_.batch_size;
}

void DdpgLearner::begin_episode(const TrainClock& clock, const Eigen::VectorXf& obs) {
  agent_.begin_episode(clock.episode);
  agent_.observe(obs);
}

void DdpgLearner::explore(const Eigen::VectorXf& obs, const TrainClock& clock,
                          Eigen::VectorXf& action) {
  // Uniform in the box during a uniform warmup, else pi(s) + N (23).
  const bool warmup = clock.episode < ddpg_.warmup_episodes || clock.env_steps < ddpg_.warmup_steps;
  if (warmup && ddpg_.warmup_action == WarmupAction::uniform) {
    const ActionMap& box = agent_.actions();
    for (Eigen::Index i = 0; i < action.size(); ++i)
      action[i] = static_cast<float>(warmup_rng_.uniform(box.low[i], box.high[i]));
  } else {
    agent_.act(obs, true, action);
  }
}

bool DdpgLearner::learn(const Transition& step, const TrainClock& clock, LearnStats& stats,
                        std::string& message) {
  // Store (24) with done = terminated, unless non-finite.
  if (!step.non_finite) {
    const double shaped = step.reward + shaping_bonus(ddpg_.shaping, ddpg_.gamma, step.obs,
                                                      step.next_obs, step.terminated);
    replay_.add(step.obs, step.action, ddpg_.reward_scale * shaped, step.next_obs, step.terminated);
    agent_.observe(step.next_obs);
  }
  // A block of gradient steps every update_every env steps (Algorithm 1 line 10).
  if (!updates_allowed(clock) || clock.env_steps % ddpg_.update_every != 0) return true;
  for (int g = 0; g < ddpg_.gradient_steps; ++g) {
    replay_.sample(ddpg_.batch_size, sample_rng_, batch_);
    const DdpgUpdateResult r = agent_.update(batch_);
    ++stats.updates;
    if (r.status != UpdateStatus::ok) {
      message =
          "ddpg: non-finite loss at gradient step " + std::to_string(clock.updates + g + 1) +
          " (env step " + std::to_string(clock.env_steps) + ", episode " +
          std::to_string(clock.episode) + "; critic loss " + IssueSink::num(r.critic_loss) +
          ", actor loss " + IssueSink::num(r.actor_loss) +
          "); training stopped, the last checkpoint written is the last good one; try smaller "
          "learning rates or ddpg.max_grad_norm";
      return false;
    }
    stats.loss_sum += r.critic_loss;
    // With ddpg.policy_delay > 1 some steps run no actor step (actor loss NaN).
    if (!std::isnan(r.actor_loss)) {
      stats.actor_loss_sum += r.actor_loss;
      ++stats.actor_updates;
    }
    stats.q_sum += r.q_mean;
  }
  return true;
}

std::unique_ptr<Policy> DdpgLearner::make_policy() const {
  return std::make_unique<DdpgPolicy>(agent_.policy());
}

// ---- checkpoint pieces (the layout of the AUVTR001 record) ---------------------------

Learner::CheckpointLayout DdpgLearner::checkpoint_layout() const noexcept {
  return {"AUVTR001", "AUVTREND", agent_.actions().size()};
}

void DdpgLearner::save_episode_stats(ByteWriter& out, const LearnStats& s) const {
  out.pod<std::int64_t>(s.updates);
  out.pod<double>(s.loss_sum);
  out.pod<double>(s.actor_loss_sum);
  out.pod<double>(s.q_sum);
  out.pod<std::int64_t>(s.actor_updates);
}

LearnStats DdpgLearner::load_episode_stats(ByteReader& in) const {
  LearnStats s;
  s.updates = in.pod<std::int64_t>("episode updates");
  s.loss_sum = in.pod<double>("loss sums");
  s.actor_loss_sum = in.pod<double>("loss sums");
  s.q_sum = in.pod<double>("loss sums");
  s.actor_updates = in.pod<std::int64_t>("episode actor updates");
  if (s.actor_updates < 0)
    in.fail("negative actor update count in the checkpoint; the file is corrupt");
  return s;
}

void DdpgLearner::save_streams(ByteWriter& out) const {
  out.rng(sample_rng_);
  out.rng(warmup_rng_);
}

void DdpgLearner::load_streams(ByteReader& in) {
  sample_rng_.restore(in.rng("replay sampling stream"));
  warmup_rng_.restore(in.rng("warmup action stream"));
}

void DdpgLearner::save(ByteWriter& out) const {
  agent_.save(out);
  replay_.save(out);
}

void DdpgLearner::load(ByteReader& in) {
  agent_.load(in);
  replay_.load(in);
}

DdpgTrainer::DdpgTrainer(const DdpgParams& ddpg, const TrainerParams& train, Env& env)
    : Trainer(std::make_unique<DdpgLearner>(checked(ddpg, train), env), ddpg.seed, train, env) {}

}  // namespace auvplan::rl
