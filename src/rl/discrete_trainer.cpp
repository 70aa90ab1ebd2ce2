#include "auvplan/rl/discrete_trainer.hpp"

#include <string>

#include "auvplan/core/validate.hpp"

namespace auvplan::rl {

namespace {

constexpr std::uint64_t kExploreStream = 0xD0E;

const EpsilonParams& checked(const EpsilonParams& eps, const TrainerParams* train) {
  Issues issues = train != nullptr ? validate(*train) : Issues{};
  const Issues e = validate(eps, "epsilon");
  issues.insert(issues.end(), e.begin(), e.end());
  if (!issues.empty())
    throw ConfigError("invalid training configuration:\n" + format_issues(issues));
  return eps;
}

std::unique_ptr<DiscreteAgent> fitted(std::unique_ptr<DiscreteAgent> agent, const Env& env) {
  AUVPLAN_CHECK(agent && agent->actions().map().size() == env.action_size(),
                "DiscreteTrainer: the agent is not built for this env's actions");
  return agent;
}

}  // namespace

DiscreteLearner::DiscreteLearner(std::unique_ptr<DiscreteAgent> agent, const EpsilonParams& epsilon,
                                 std::uint64_t seed, const ShapingParams& shaping, double gamma)
    : agent_(std::move(agent)),
      epsilon_(checked(epsilon, nullptr)),
      explore_rng_(Rng::derived(seed, kExploreStream)),
      shaping_(shaping),
      gamma_(gamma) {
  AUVPLAN_CHECK(agent_ != nullptr, "DiscreteLearner: no agent");
}

void DiscreteLearner::explore(const Eigen::VectorXf& obs, const TrainClock& clock,
                              Eigen::VectorXf& action) {
  // Both draws happen every step, so the exploration stream's position depends only
  // on the step count (and resume stays exact whatever the agent answers).
  const double u = explore_rng_.uniform();
  const auto random =
      static_cast<int>(explore_rng_.below(static_cast<std::uint64_t>(agent_->actions().size())));
  const bool uniform = agent_->warming_up(clock.env_steps) || u < exploration(clock.env_steps);
  chosen_ = uniform ? random : agent_->greedy(obs);
  agent_->actions().to_env(chosen_, action);
}

bool DiscreteLearner::learn(const Transition& step, const TrainClock& clock, LearnStats& stats,
                            std::string& message) {
  if (step.non_finite) return true;
  const double shaped =
      step.reward + shaping_bonus(shaping_, gamma_, step.obs, step.next_obs, step.terminated);
  if (agent_->learn(step.obs, chosen_, shaped, step.next_obs, step.terminated, clock.env_steps,
                    stats))
    return true;
  message = to_string(agent_->method()) + ": non-finite value at env step " +
            std::to_string(clock.env_steps) + " (episode " + std::to_string(clock.episode) +
            "); training stopped, the last checkpoint written is the last good one; try a smaller "
            "learning rate or reward_scale";
  return false;
}

// ---- checkpoint pieces (the layout of the AUVDT001 record) ---------------------------

Learner::CheckpointLayout DiscreteLearner::checkpoint_layout() const noexcept {
  return {"AUVDT001", "AUVDTEND", agent_->actions().size()};
}

void DiscreteLearner::save_episode_stats(ByteWriter& out, const LearnStats& s) const {
  out.pod<std::int64_t>(s.updates);
  out.pod<double>(s.loss_sum);
  out.pod<double>(s.q_sum);
}

LearnStats DiscreteLearner::load_episode_stats(ByteReader& in) const {
  LearnStats s;
  s.updates = in.pod<std::int64_t>("episode statistics");
  s.loss_sum = in.pod<double>("episode statistics");
  s.q_sum = in.pod<double>("episode statistics");
  return s;
}

DiscreteTrainer::DiscreteTrainer(std::unique_ptr<DiscreteAgent> agent, const EpsilonParams& epsilon,
                                 std::uint64_t seed, const TrainerParams& train, Env& env,
                                 const ShapingParams& shaping, double gamma)
    : Trainer(std::make_unique<DiscreteLearner>(fitted(std::move(agent), env),
                                                checked(epsilon, &train), seed, shaping, gamma),
              seed, train, env) {}

}  // namespace auvplan::rl
