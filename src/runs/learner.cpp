#include "runs/learner.hpp"

#include "auvplan/rl/discrete_trainer.hpp"
#include "auvplan/rl/policy_file.hpp"

namespace auvplan::runs::detail {

namespace {

// Both trainers share their method names and have overloaded file functions, so one
// adapter serves both; only the policy each writes differs.
void write_policy(const std::string& path, const rl::Trainer& t, const std::string& preset, std::uint64_t hash,
                  const std::string& text) {
  rl::save_policy_file(path, t.agent().policy(), preset, hash, text);
}

void write_policy(const std::string& path, const rl::DiscreteTrainer& t, const std::string& preset,
                  std::uint64_t hash, const std::string& text) {
  rl::save_any_policy_file(path, *t.agent().make_policy(), preset, hash, text);
}

template <class TrainerT>
class LearnerOf final : public Learner {
 public:
  template <class... Args>
  explicit LearnerOf(Args&&... args) : trainer_(std::forward<Args>(args)...) {}

  void set_episode_callback(EpisodeCallback cb) override { trainer_.set_episode_callback(std::move(cb)); }
  void set_checkpoint_callback(CheckpointCallback cb) override {
    trainer_.set_checkpoint_callback([cb = std::move(cb)](const TrainerT&) { cb(); });
  }
  rl::TrainResult run(const std::atomic<bool>* stop) override { return trainer_.run(stop); }
  std::int64_t episodes() const noexcept override { return trainer_.episodes(); }
  std::int64_t env_steps() const noexcept override { return trainer_.env_steps(); }
  std::int64_t updates() const noexcept override { return trainer_.updates(); }
  void save_policy(const std::string& path, const std::string& preset, std::uint64_t hash,
                   const std::string& text) const override {
    write_policy(path, trainer_, preset, hash, text);
  }
  void save_checkpoint(const std::string& path, const std::string& preset, std::uint64_t hash,
                       const std::string& text) const override {
    rl::save_checkpoint_file(path, trainer_, preset, hash, text);
  }
  void load_checkpoint(const std::string& path, const std::string& preset,
                       std::optional<std::uint64_t> hash) override {
    rl::load_checkpoint_file(path, trainer_, preset, hash);
  }

 private:
  TrainerT trainer_;
};

rl::DdpgParams seeded_ddpg(const io::RunConfig& c) {
  rl::DdpgParams p = c.ddpg;
  p.seed = c.seed;
  return p;
}

rl::ActionMap action_box(const rl::Env& env) { return rl::ActionMap(env.action_low(), env.action_high()); }

}  // namespace

std::unique_ptr<Learner> make_learner(const io::RunConfig& c, rl::Env& env) {
  switch (c.method) {
    case rl::Method::dqn: {
      rl::DqnParams p = c.dqn;
      p.seed = c.seed;
      return std::make_unique<LearnerOf<rl::DiscreteTrainer>>(
          rl::make_dqn_agent(p, env.observation_size(), action_box(env)), p.epsilon, c.seed, c.train, env);
    }
    case rl::Method::qlearning: {
      rl::QLearningParams p = c.qlearning;
      p.seed = c.seed;
      return std::make_unique<LearnerOf<rl::DiscreteTrainer>>(
          rl::make_qlearning_agent(p, env.observation_size(), action_box(env)), p.epsilon, c.seed, c.train, env);
    }
    case rl::Method::ddpg:
      break;
  }
  return std::make_unique<LearnerOf<rl::Trainer>>(seeded_ddpg(c), c.train, env);
}

}  // namespace auvplan::runs::detail
