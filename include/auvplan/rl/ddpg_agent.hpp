#pragma once
// The DDPG learner of the paper's Sec. III-B (Algorithm 1, Step 2): actor pi(s | theta^pi),
// critic Q(s, tau | w^Q), their target copies, Adam for each, and one gradient step.

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/nn/adam.hpp"
#include "auvplan/nn/mlp.hpp"
#include "auvplan/rl/ddpg_params.hpp"
#include "auvplan/rl/ddpg_policy.hpp"
#include "auvplan/rl/exploration_noise.hpp"
#include "auvplan/rl/obs_normalizer.hpp"
#include "auvplan/rl/replay_buffer.hpp"

namespace auvplan::rl {

/// Outcome of one gradient step.
enum class UpdateStatus {
  ok,          // the step was taken
  non_finite,  // a loss, Q value or gradient norm was NaN/Inf: no parameter was changed
               // by this call; the networks are not trustworthy, stop training
};

/// Losses of one gradient step, in double.
struct DdpgUpdateResult {
  UpdateStatus status = UpdateStatus::ok;
  double critic_loss = 0.0;  // eq. (25): mean over the batch of (y - Q(s, a))^2, before the step
  double actor_loss = 0.0;   // -(29): -mean Q(s, pi(s)), critic stepped, actor not yet
  double q_mean = 0.0;       // mean Q(s, a) over the batch, before the critic step
};

/// DDPG on MlpT<T> networks. T = float trains; T = double exists for gradient checks.
///
/// Networks (batch as columns, see nn::MlpT):
///  - actor  pi: n(s) (S) -> hidden (ReLU) -> u (A, tanh), u in the actor's [-1, 1] units;
///    the environment gets a = c + h .* u (ActionMap);
///  - critic Q: [n(s); u] (S + A) -> hidden (ReLU) -> Q (1, linear);
///  - targets pi', Q': copies made at construction (Algorithm 1, line 2).
/// n(s) is the observation normaliser's map (identity when disabled). Stored actions
/// are in env units and are mapped to u = (a - c) ./ h on the way into the critic.
///
/// One gradient step on a batch (s, a, r, s', d) of B transitions:
///   y   = r + gamma (1 - d) Q'(s', pi'(s'))                                   (26)
///   L_Q = (1/B) sum (y - Q(s, u))^2,  dL_Q/dQ = 2 (Q - y) / B                  (25), (27)
///   w^Q <- Adam(w^Q, dL_Q/dw^Q)                                                 (28)
///   L_pi = -(1/B) sum Q(s, pi(s)),  dL_pi/dtheta = (dQ/du)^T (du/dtheta) (-1/B)  (29), (30)
///   theta^pi <- Adam(theta^pi, dL_pi/dtheta)  (gradient ascent on (29))          (31)
///   w^Q' <- rho w^Q + (1 - rho) w^Q',  theta^pi' <- rho theta^pi + (1 - rho) theta^pi'  (32), (33)
/// dQ/du is taken through the critic's input rows only (MlpT::backward_input_rows):
/// the actor step computes no critic weight gradient. d = 1 only for a true terminal
/// state (StepOutcome::terminated); a truncated transition bootstraps.
///
/// Every buffer is allocated at construction or on the first update(); afterwards
/// act() and update() do no heap allocation.
template <class T>
class DdpgAgentT {
 public:
  using Scalar = T;
  using Net = nn::MlpT<T>;
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

  /// Builds the four networks and two optimisers from `params` for an environment with
  /// `observation_size` (>= 1) entries and the action box [action_low, action_high]
  /// (same size >= 1, low < high, finite). Networks are initialised from params.seed.
  /// Throws auvplan::ConfigError listing every problem (validate() and the sizes).
  DdpgAgentT(const DdpgParams& params, int observation_size, const Eigen::VectorXd& action_low,
             const Eigen::VectorXd& action_high);

  DdpgAgentT(const DdpgAgentT&) = delete;
  DdpgAgentT& operator=(const DdpgAgentT&) = delete;
  DdpgAgentT(DdpgAgentT&&) noexcept = default;
  DdpgAgentT& operator=(DdpgAgentT&&) noexcept = default;
  ~DdpgAgentT() = default;

  const DdpgParams& params() const noexcept { return params_; }
  int observation_size() const noexcept { return obs_dim_; }
  int action_size() const noexcept { return act_dim_; }
  const ActionMap& actions() const noexcept { return actions_; }

  // ---- acting (Algorithm 1 line 6, eq. (23); eq. (34)) ----

  /// Starts episode `episode` (>= 0) for the exploration noise: sigma from its schedule,
  /// OU state back to mu.
  void begin_episode(std::int64_t episode) noexcept;

  /// One action for one state: obs (S) -> action (A, env units, inside the box).
  /// explore = false: tau = c + h .* pi(n(s)) (eq. (34)). explore = true: the noise is
  /// added in actor units and the sum clipped to [-1, 1] before the map (eq. (23)).
  /// Uses MlpT::infer; no heap allocation.
  void act(const Eigen::Ref<const Eigen::VectorXf>& obs, bool explore,
           Eigen::Ref<Eigen::VectorXf> action) noexcept;

  /// Folds a collected observation into the normaliser (no-op when disabled or frozen).
  void observe(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept { normalizer_.update(obs); }

  // ---- learning (Algorithm 1 lines 11-18) ----

  /// One gradient step on `batch` (B = batch.size() >= 1 columns; buffers are resized
  /// when B changes, so keep it fixed): critic step, actor step, both soft updates, as
  /// in the class comment. Returns the losses. A non-finite critic loss or Q mean stops
  /// the step before any parameter changes; a non-finite actor loss (or clipped gradient
  /// norm) stops it after the critic step. Either way the result is non_finite and the
  /// agent must not be trained further (the trainer stops, keeping its last checkpoint).
  DdpgUpdateResult update(const Batch& batch) noexcept;

  /// The TD targets y (1 x B) of eq. (26) for `batch` with the current target networks.
  void compute_targets(const Batch& batch, Eigen::Ref<Mat> y) noexcept;

  /// Critic loss (25) at the current parameters, with targets from compute_targets();
  /// writes dL_Q/dw^Q (critic().num_parameters()) into `grad` unless null. No step.
  double critic_loss_and_gradient(const Batch& batch, Vec* grad) noexcept;

  /// Actor loss -(29) at the current parameters; writes dL_pi/dtheta^pi
  /// (actor().num_parameters()) into `grad` unless null. No step.
  double actor_loss_and_gradient(const Batch& batch, Vec* grad) noexcept;

  // ---- state ----

  const Net& actor() const noexcept { return actor_; }
  const Net& critic() const noexcept { return critic_; }
  const Net& actor_target() const noexcept { return actor_target_; }
  const Net& critic_target() const noexcept { return critic_target_; }
  /// The second critic and its target (twin_critics); empty networks otherwise.
  const Net& critic2() const noexcept { return critic2_; }
  const Net& critic2_target() const noexcept { return critic2_target_; }
  /// Writable networks, for tests and for loading weights; shapes are fixed.
  Net& mutable_actor() noexcept { return actor_; }
  Net& mutable_critic() noexcept { return critic_; }
  Net& mutable_actor_target() noexcept { return actor_target_; }
  Net& mutable_critic_target() noexcept { return critic_target_; }
  const nn::AdamT<T>& actor_optimizer() const noexcept { return actor_opt_; }
  const nn::AdamT<T>& critic_optimizer() const noexcept { return critic_opt_; }
  const ObsNormalizer& normalizer() const noexcept { return normalizer_; }
  ObsNormalizer& normalizer() noexcept { return normalizer_; }
  const ExplorationNoise& noise() const noexcept { return *noise_; }
  ExplorationNoise& noise() noexcept { return *noise_; }

  /// True when every parameter of the four networks is finite (one pass over them all:
  /// the trainer calls it before a checkpoint, not every step).
  bool parameters_finite() const noexcept;

  /// The current deterministic policy: a float copy of the actor, the normaliser frozen
  /// at its current statistics, the action map.
  DdpgPolicy policy() const;

  /// Writes everything a bit-exact resume needs: the four networks, both optimisers'
  /// moments and step counts, the normaliser, the noise process and its random stream.
  /// Throws auvplan::IoError if the stream fails.
  void save(ByteWriter& out) const;
  /// Restores what save() wrote into an agent built from the same params and sizes.
  /// Throws auvplan::IoError on a shape or scalar-type mismatch or a corrupt stream.
  void load(ByteReader& in);

 private:
  void bind_batch(const Batch& batch) noexcept;
  void ensure_batch(Eigen::Index b);
  double critic_pass(const Net& critic, Vec* grad) noexcept;
  void target_q(const Net& critic_target) noexcept;
  double actor_pass(Vec* grad) noexcept;
  void targets_pass() noexcept;
  void draw_target_noise() noexcept;

  DdpgParams params_;
  int obs_dim_ = 0;
  int act_dim_ = 0;
  ActionMap actions_;
  ObsNormalizer normalizer_;
  std::unique_ptr<ExplorationNoise> noise_;

  Net actor_, critic_, actor_target_, critic_target_;
  Net critic2_, critic2_target_;  // twin_critics only
  nn::AdamT<T> actor_opt_, critic_opt_, critic2_opt_;
  std::int64_t gradient_steps_ = 0;  // for policy_delay (checkpointed)

  // Scratch for update(): one workspace per network shape (the target and online
  // networks of a kind share one, their passes never overlap), the gradients and the
  // per-batch matrices, all sized on the first update.
  nn::MlpWorkspaceT<T> wa_, wc_;
  Vec g_actor_, g_critic_;
  Mat y_, q_next_, dq_, da_, dq_actor_;
  Mat target_noise_;  // act_dim x B, this update's target-smoothing draw (target_noise > 0)
  Rng target_noise_rng_;
  // Converted batch for T = double (float batches are read in place).
  Mat s_d_, a_d_, r_d_, s2_d_, d_d_;
  const T* s_ = nullptr;
  const T* a_ = nullptr;
  const T* r_ = nullptr;
  const T* s2_ = nullptr;
  const T* d_ = nullptr;
  Eigen::Index batch_ = 0;
  double q_mean_ = 0.0;
  Vec center_t_, inv_half_t_;  // the action map in T

  // Scratch for act().
  nn::MlpWorkspaceT<T> wi_;
  Vec obs_raw_, obs_in_, u_;
  Eigen::VectorXf noise_buf_;
};

using DdpgAgent = DdpgAgentT<float>;
using DdpgAgentD = DdpgAgentT<double>;

extern template class DdpgAgentT<float>;
extern template class DdpgAgentT<double>;

}  // namespace auvplan::rl
