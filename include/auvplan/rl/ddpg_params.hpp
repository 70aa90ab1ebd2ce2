#pragma once
// Hyperparameters of DDPG (Lillicrap et al. 2016), Algorithm 1 and Table II of
// the paper (Sec. III-B, eqs. (23)-(33)).

#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/validate.hpp"
#include "auvplan/nn/activation.hpp"
#include "auvplan/rl/exploration_noise.hpp"
#include "auvplan/rl/potential_shaping.hpp"

namespace auvplan::rl {

/// Upper bounds of the sizes a config may ask for (each is checked before anything is
/// allocated): a replay pool of 10^7 transitions of the general observation is ~1.4 GB,
/// and a batch beyond 65,536 transitions is no longer a minibatch.
inline constexpr std::int64_t kMaxReplayCapacity = 10'000'000;
inline constexpr int kMaxBatchSize = 65'536;

/// What the agent does during the exploration phase (episodes < warmup_episodes or
/// env steps < warmup_steps), when no gradient step is taken yet.
/// `policy`:  tau(k) = pi(s(k)) + N#, the paper's eq. (23) from the first step on
///            (Algorithm 1 only switches the updates on after T_e episodes).
/// `uniform`: actions drawn uniformly from the action box, as cleanrl and SB3 do
///            before `learning_starts`; fills the memory pool with broader data.
enum class WarmupAction { policy, uniform };

/// "policy" or "uniform".
std::string to_string(WarmupAction action);
/// Parses to_string()'s words; returns false (and leaves `out` alone) otherwise.
bool parse_warmup_action(const std::string& text, WarmupAction& out);

/// DDPG settings. Defaults are the paper's preset (Table II) where it prints a value,
/// otherwise the common choice named in the comment.
///
/// Update schedule (Algorithm 1, lines 9-18). Let t be the number of environment steps
/// taken so far (all episodes, counted after the step) and e the 0-based episode index.
/// Gradient steps are allowed once e >= warmup_episodes, t > warmup_steps and the
/// memory pool holds at least batch_size transitions; then, after every step with
/// t mod update_every == 0, the trainer runs `gradient_steps` gradient steps, each one
/// full DDPG update: critic step (25)-(28), actor step (29)-(31), soft target updates
/// (32)-(33). The paper's "if MOD(k, N_p) = 0" with N_p = 50 is read as
/// update_every = gradient_steps = 50 (one gradient step per environment step on
/// average, in blocks); cleanrl's loop is update_every = gradient_steps = 1.
struct DdpgParams {
  // ---- networks (the paper does not print sizes) ----
  // 256-256 is the DDPG/TD3 default of SB3 and cleanrl and the torch reference: ample
  // for an 11-D observation and a 4-D action, and a step still costs about 1.5 ms.
  std::vector<int> actor_hidden = {256, 256};   // widths of the actor's hidden layers, each >= 1
  std::vector<int> critic_hidden = {256, 256};  // widths of the critic's hidden layers, each >= 1
  nn::Activation hidden_activation = nn::Activation::relu;  // activation of every hidden layer
  double final_layer_init = 3e-3;  // last-layer weights ~ U(-v, v) (Lillicrap Sec. 7), in (0, 1]

  // ---- against overestimation (TD3, Fujimoto et al. 2018; off = the paper's DDPG) ----
  // twin_critics: a second critic and its target; both regress to
  // y = r + gamma (1 - d) min(Q1', Q2')(s', pi'(s')), the actor ascends Q1.
  bool twin_critics = false;
  int policy_delay =
      1;  // >= 1: the actor step and its soft update run every policy_delay-th gradient step
  // Target policy smoothing (TD3's third part): the target action is
  // clip(pi'(s') + clip(N(0, target_noise^2), -target_noise_clip, target_noise_clip), -1, 1)
  // in actor units, the same draw for both critics, so that Q cannot exploit a narrow
  // peak of its own error. 0 = off (the paper's DDPG).
  double target_noise = 0.0;       // >= 0
  double target_noise_clip = 0.5;  // > 0

  // ---- optimisation (Table II) ----
  int batch_size = 128;     // N, transitions per gradient step, in [1, kMaxBatchSize]
  double gamma = 0.99;      // discount gamma in (21) and (26), in [0, 1]
  double tau = 0.005;       // rho of (32)-(33), soft-update rate, in [0, 1] (0 freezes the targets)
  double actor_lr = 1e-3;   // gamma_2 of (31), Adam step size, in (0, 1]
  double critic_lr = 1e-3;  // gamma_1 of (28), Adam step size, in (0, 1]
  // The memory pool stores reward_scale * r. Scaling every reward by one positive
  // constant leaves the optimal policy unchanged and keeps Q in a range where Adam's
  // default step sizes work (the AUV's returns run to -10^3). Logs show unscaled returns.
  double reward_scale = 1.0;  // > 0
  double max_grad_norm = 0;   // clip each network's gradient to this global L2 norm, >= 0; 0 = off
  std::int64_t replay_capacity = 1'000'000;  // memory-pool size in transitions,
                                             // in [1, kMaxReplayCapacity]

  // ---- schedule (Algorithm 1; see the struct comment) ----
  int warmup_episodes = 10;  // T_e, exploration-only episodes before any update, >= 0 (not printed)
  std::int64_t warmup_steps = 0;  // env steps before any update (cleanrl learning_starts), >= 0
  WarmupAction warmup_action = WarmupAction::policy;  // actions during the exploration phase
  int update_every = 50;    // N_p: env steps between blocks of gradient steps, >= 1
  int gradient_steps = 50;  // gradient steps per block, >= 1

  // ---- exploration, eq. (23): OU noise in the actor's [-1, 1] action units ----
  NoiseParams noise;  // process and schedule; scale 1 per dimension (= half-range in env units)

  // ---- observation normalisation ----
  // Running mean and variance (Welford) of every observation the trainer collects;
  // the networks see clip((s - mean) / sqrt(var + eps), +-obs_clip). Frozen into a
  // saved policy. On by default because the AUV observation mixes metres, radians
  // and dB with very different spreads.
  bool normalize_observations = true;
  double obs_clip = 10.0;  // clip of the normalised observation, > 0
  double obs_eps = 1e-8;   // variance floor under the square root, > 0

  // ---- potential-based shaping of what is learned from (off by default) ----
  ShapingParams shaping;  // see potential_shaping.hpp; its gamma is `gamma` above

  std::uint64_t seed = 0;  // seeds init, noise, replay sampling, warmup actions, episode starts
};

/// Hidden layer widths of a network: at least one layer, each in [1, nn::kMaxLayerWidth],
/// and at most 2^26 weights between two adjacent layers (issues under `key`).
void check_hidden_widths(const IssueSink& s, const std::string& key,
                         const std::vector<int>& widths);

/// Checks every field; paths are "<prefix>.<field>", e.g. "ddpg.batch_size: must be
/// >= 1, got 0", "ddpg.actor_hidden[1]: must be >= 1, got 0", "ddpg.noise.theta: ...".
/// Returns all problems.
Issues validate(const DdpgParams& params, const std::string& prefix = "ddpg");

}  // namespace auvplan::rl
