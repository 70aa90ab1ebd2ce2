#pragma once
// The one face TrainingRun sees of whichever learner a config names: DDPG's Trainer
// or the value-based baselines' DiscreteTrainer, with their file formats.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "auvplan/io/config.hpp"
#include "auvplan/rl/trainer.hpp"

namespace auvplan::runs::detail {

class Learner {
 public:
  using EpisodeCallback = std::function<void(const rl::EpisodeStats&)>;
  using CheckpointCallback = std::function<void()>;
  virtual ~Learner() = default;

  virtual void set_episode_callback(EpisodeCallback cb) = 0;
  virtual void set_checkpoint_callback(CheckpointCallback cb) = 0;
  virtual rl::TrainResult run(const std::atomic<bool>* stop) = 0;
  virtual std::int64_t episodes() const noexcept = 0;
  virtual std::int64_t env_steps() const noexcept = 0;
  virtual std::int64_t updates() const noexcept = 0;
  /// The policy file and checkpoint file of rl/policy_file.hpp, written atomically.
  virtual void save_policy(const std::string& path, const std::string& preset, std::uint64_t hash,
                           const std::string& config_text) const = 0;
  virtual void save_checkpoint(const std::string& path, const std::string& preset, std::uint64_t hash,
                               const std::string& config_text) const = 0;
  /// `hash`: refuse a checkpoint whose header records another config hash (nullopt: the
  /// caller has checked the config another way).
  virtual void load_checkpoint(const std::string& path, const std::string& preset,
                               std::optional<std::uint64_t> hash) = 0;
};

/// The learner of config.method on `env` (which must outlive it), seeded by config.seed.
/// Throws ConfigError when the learner's params do not fit.
std::unique_ptr<Learner> make_learner(const io::RunConfig& config, rl::Env& env);

}  // namespace auvplan::runs::detail
