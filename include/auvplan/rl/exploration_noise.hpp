#pragma once
// Exploration noise added to the actor's action, tau(k) = pi(s(k)) + N#
// (eq. (23) of the paper; Lillicrap et al. 2016, Sec. 3): the parameters, the
// per-episode sigma schedule, and the interface both noise processes share.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"

namespace auvplan::rl {

/// Which process makes the noise.
/// `ornstein_uhlenbeck`: temporally correlated (the paper's N#, Lillicrap et al.).
/// `gaussian`: independent N(mu, sigma^2) per step (cleanrl's DDPG, TD3).
enum class NoiseKind { ornstein_uhlenbeck, gaussian };
/// How sigma changes from episode to episode (see scheduled_sigma()).
enum class NoiseSchedule { constant, exponential, linear };

/// "ornstein_uhlenbeck" or "gaussian".
std::string to_string(NoiseKind kind);
/// "constant", "exponential" or "linear".
std::string to_string(NoiseSchedule schedule);
/// Parses to_string()'s words; returns false (and leaves `out` alone) otherwise.
bool parse_noise_kind(const std::string& text, NoiseKind& out);
bool parse_noise_schedule(const std::string& text, NoiseSchedule& out);

/// Noise parameters. Values are in normalised action units: the process x is
/// multiplied per dimension by a scale (typically the action half-range
/// (high - low) / 2) before it is added to the action. Defaults are Lillicrap
/// et al.'s OU (theta 0.15, sigma 0.2) with OpenAI baselines' dt = 1e-2.
/// cleanrl's Gaussian DDPG is kind = gaussian, sigma = 0.1, scale = half-range.
struct NoiseParams {
  NoiseKind kind = NoiseKind::ornstein_uhlenbeck;
  double theta = 0.15;  // 1/time unit, > 0 with theta * dt <= 1: OU mean-reversion rate (OU only)
  double sigma = 0.2;   // >= 0: OU diffusion (per sqrt time unit) or Gaussian std, at episode 0
  double mu = 0.0;      // finite: OU long-run mean, Gaussian mean
  double dt = 1e-2;     // time units, > 0: OU Euler-Maruyama step (OU only)
  NoiseSchedule schedule = NoiseSchedule::constant;
  double sigma_min = 0.0;    // >= 0 and <= sigma: floor that decaying schedules stop at
  double decay = 0.995;      // in (0, 1]: exponential factor per episode
  int decay_episodes = 500;  // >= 1: episodes over which `linear` goes from sigma to sigma_min
};

/// Checks every field; paths are "<prefix>.<field>", e.g. with prefix
/// "ddpg.noise": "ddpg.noise.theta: must be > 0, got -1". Returns all problems.
Issues validate(const NoiseParams& params, const std::string& prefix = "noise");

/// sigma for episode k >= 0 (negative k is read as 0):
///   constant:     sigma_k = sigma
///   exponential:  sigma_k = max(sigma_min, sigma * decay^k)
///   linear:       sigma_k = sigma - (sigma - sigma_min) * min(k, decay_episodes) / decay_episodes
double scheduled_sigma(const NoiseParams& params, std::int64_t episode) noexcept;

/// A noise process over `size()` action dimensions, owning its random stream
/// so that a checkpoint of the noise is complete by itself.
///
/// Usage per episode k: reset(k) once at the episode start, then sample() once
/// per step. sample() writes out_i = scale_i * x_i; the caller adds it to the
/// actor's action and clips to the action box.
class ExplorationNoise {
 public:
  virtual ~ExplorationNoise() = default;

  virtual NoiseKind kind() const noexcept = 0;
  /// Number of action dimensions.
  int size() const noexcept { return static_cast<int>(scale_.size()); }
  const NoiseParams& params() const noexcept { return params_; }
  /// Per-dimension multiplier applied to x (size()).
  const Eigen::VectorXd& scale() const noexcept { return scale_; }
  /// sigma in force, scheduled_sigma(params(), episode()).
  double sigma() const noexcept { return sigma_; }
  /// Episode index given to the last reset() (0 before any).
  std::int64_t episode() const noexcept { return episode_; }

  /// Starts episode `episode`: sets sigma from the schedule and restarts the
  /// process (OU: x = mu). The random stream continues; it is not reseeded.
  void reset(std::int64_t episode) noexcept;
  /// Draws one step of noise into `out` (size()), scaled. No heap allocation.
  virtual void sample(Eigen::Ref<Eigen::VectorXf> out) noexcept = 0;
  /// Restarts the random stream from `seed` (as at construction).
  void reseed(std::uint64_t seed) noexcept { rng_.reseed(seed); }

  /// Writes kind, size, episode, sigma, process state and the random stream's
  /// complete state (binary, bit-exact). Throws auvplan::IoError if the stream fails.
  void save(ByteWriter& out) const;
  /// Restores what save() wrote. Throws auvplan::IoError when the stream holds
  /// another kind or size, or is truncated or corrupt. Params are not part of
  /// the stream: build the noise from the same config before loading.
  void load(ByteReader& in);

 protected:
  /// Throws auvplan::ConfigError listing validate()'s issues, or when `scale`
  /// has fewer than 1 entries or an entry that is not finite and > 0.
  ExplorationNoise(const NoiseParams& params, const Eigen::VectorXd& scale, std::uint64_t seed);

  /// Restarts the process state x_ at an episode start.
  virtual void restart() noexcept = 0;

  NoiseParams params_;
  Eigen::VectorXd scale_;
  Eigen::VectorXd x_;  // process state carried between steps (OU: size(); memoryless: empty)
  Rng rng_;
  double sigma_ = 0.0;
  std::int64_t episode_ = 0;
};

/// Builds the process `params.kind` names. Throws auvplan::ConfigError as the
/// constructors do.
std::unique_ptr<ExplorationNoise> make_exploration_noise(const NoiseParams& params,
                                                         const Eigen::VectorXd& scale,
                                                         std::uint64_t seed);

}  // namespace auvplan::rl
