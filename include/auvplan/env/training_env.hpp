#pragma once
// The environment a trainer or an evaluation runs on: an AuvEnv over one fixed
// scenario or over a fresh random scenario per episode, plus a running summary of
// the episode in progress (reward terms, clearance, SNR) for training logs.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/world/scenario_generator.hpp"

namespace auvplan::env {

/// Where each episode's water comes from: one scenario, or a generator that draws
/// a new one from every episode's reset seed.
struct ScenarioSource {
  std::optional<world::ScenarioParams> fixed;       // set: every episode uses it
  std::optional<world::GeneratorParams> generator;  // set (and `fixed` not): drawn per episode
  channel::ChannelParams channel;                   // the true channel of eq. (2)
  perception::WaterParams water;        // what rendered cameras see through (the scenario's water)
  std::vector<std::string> buoy_names;  // for logs, fixed scenarios only
};

/// The scenario seed of an episode started with reset seed `seed`: a stream of its
/// own, so the scenario and the channel's shadowing are independent draws.
std::uint64_t scenario_seed(std::uint64_t reset_seed) noexcept;

/// Totals of the episode in progress, updated by every step.
struct EpisodeSummary {
  int steps = 0;
  double episode_return = 0.0;
  reward::RewardBreakdown reward_sum;  // each term of (20) summed over the steps
  EpisodeEnd end = EpisodeEnd::running;
  double min_clearance = 0.0;   // m, minimum over the steps (+inf when nothing was in range)
  double snr_sum_db = 0.0;      // sum of SNR_max over the steps
  double snr_final_db = 0.0;    // SNR_max after the last step
  double final_distance = 0.0;  // m, to the target after the last step
  double snr_mean_db() const noexcept;  // NaN when no step was taken
};

class TrainingEnv final : public rl::Env {
 public:
  /// Throws ConfigError when the source holds neither or both kinds, or any model is
  /// invalid (for a generator, checked on a first drawn scenario).
  TrainingEnv(const VehicleConfig& vehicle, const EnvParams& params, ScenarioSource source);

  int observation_size() const noexcept override { return env_->observation_size(); }
  int action_size() const noexcept override { return env_->action_size(); }
  Eigen::VectorXd action_low() const override { return env_->action_low(); }
  Eigen::VectorXd action_high() const override { return env_->action_high(); }
  std::vector<std::string> observation_names() const override { return env_->observation_names(); }
  /// A generated source draws scenario_seed(seed)'s scenario and rebuilds the AuvEnv
  /// (this allocates); a fixed one only resets it.
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) override;
  rl::StepOutcome step(const Eigen::Ref<const Eigen::VectorXf>& action,
                       Eigen::Ref<Eigen::VectorXf> next_obs) noexcept override;
  bool supports_state_io() const noexcept override { return true; }
  void save_state(ByteWriter& out) const override;
  void load_state(ByteReader& in) override;

  bool generated() const noexcept { return !source_.fixed.has_value(); }
  /// The environment of the current episode (rebuilt at each reset when generated).
  AuvEnv& current() noexcept { return *env_; }
  const AuvEnv& current() const noexcept { return *env_; }
  const world::ScenarioParams& scenario() const noexcept { return env_->simulator().scenario(); }
  /// Buoy names for the current scenario's logs (empty strings when unnamed).
  std::vector<std::string> buoy_names() const;
  const EpisodeSummary& summary() const noexcept { return summary_; }

 private:
  void build(const world::ScenarioParams& scenario);

  VehicleConfig vehicle_;
  EnvParams params_;
  ScenarioSource source_;
  std::unique_ptr<AuvEnv> env_;
  std::uint64_t reset_seed_ = 0;
  EpisodeSummary summary_;
};

}  // namespace auvplan::env
