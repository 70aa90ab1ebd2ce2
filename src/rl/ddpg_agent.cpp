#include "auvplan/rl/ddpg_agent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/validate.hpp"
#include "auvplan/nn/loss.hpp"

namespace auvplan::rl {

namespace {

using Eigen::Index;

constexpr const char* kOwner = "ddpg agent";
constexpr const char* kTag = "AUVDG001";
constexpr const char* kEndTag = "AUVDGEND";

// Independent random streams derived from DdpgParams::seed (Rng::derived tags).
constexpr std::uint64_t kActorInitStream = 1;
constexpr std::uint64_t kCriticInitStream = 2;
constexpr std::uint64_t kNoiseStream = 3;
constexpr std::uint64_t kCritic2InitStream = 4;
constexpr std::uint64_t kTargetNoiseStream = 7;

nn::MlpSpec make_spec(int input, const std::vector<int>& hidden, int output,
                      nn::Activation hidden_act, nn::Activation output_act, double final_init) {
  nn::MlpSpec s;
  s.input = input;
  s.hidden = hidden;
  s.output = output;
  s.hidden_act = hidden_act;
  s.output_act = output_act;
  s.final_layer_init = final_init;
  return s;
}

nn::AdamParams adam_params(double lr, double max_grad_norm) {
  nn::AdamParams p;
  p.lr = lr;
  p.max_grad_norm = max_grad_norm;
  return p;
}

// Checks params and sizes before any member is built, so a bad config is one exception.
const DdpgParams& checked(const DdpgParams& params, int obs_dim, const Eigen::VectorXd& low,
                          const Eigen::VectorXd& high) {
  Issues issues = validate(params);
  const IssueSink s(issues, "ddpg");
  if (obs_dim < 1) s.add("observation_size", "must be >= 1, got " + std::to_string(obs_dim));
  if (low.size() < 1 || low.size() != high.size())
    s.add("action_size", "action_low and action_high must have the same size >= 1, got " +
                             std::to_string(low.size()) + " and " + std::to_string(high.size()));
  else
    for (Index i = 0; i < low.size(); ++i)
      if (!(std::isfinite(low[i]) && std::isfinite(high[i]) && low[i] < high[i]))
        s.add("action_box[" + std::to_string(i) + "]", "must be finite with low < high, got [" +
                                                           IssueSink::num(low[i]) + ", " +
                                                           IssueSink::num(high[i]) + "]");
  if (!issues.empty()) throw ConfigError("invalid DDPG configuration:\n" + format_issues(issues));
  return params;
}

template <class T>
void save_adam(ByteWriter& out, const nn::AdamT<T>& opt) {
  out.pod<std::int64_t>(opt.step_count());
  out.pod<std::int64_t>(opt.num_parameters());
  out.raw(opt.first_moment().data(), static_cast<std::size_t>(opt.num_parameters()) * sizeof(T));
  out.raw(opt.second_moment().data(), static_cast<std::size_t>(opt.num_parameters()) * sizeof(T));
}

template <class T>
void load_adam(ByteReader& in, nn::AdamT<T>& opt, const char* which) {
  const auto t = in.pod<std::int64_t>("optimiser step count");
  const auto n = in.pod<std::int64_t>("optimiser size");
  if (n != opt.num_parameters() || t < 0)
    throw IoError(std::string(kOwner) + ": checkpoint's " + which + " optimiser has " +
                  std::to_string(n) + " moments (step " + std::to_string(t) +
                  "), this network has " + std::to_string(opt.num_parameters()));
  typename nn::AdamT<T>::Vec m(n), v(n);
  in.raw(m.data(), static_cast<std::size_t>(n) * sizeof(T), "optimiser first moment");
  in.raw(v.data(), static_cast<std::size_t>(n) * sizeof(T), "optimiser second moment");
  opt.set_state(m, v, t);
}

template <class T>
void load_net(ByteReader& in, nn::MlpT<T>& net, const char* which) {
  nn::MlpT<T> loaded = nn::MlpT<T>::load(in);
  if (!(loaded.spec() == net.spec()))
    throw IoError(std::string(kOwner) + ": checkpoint's " + which +
                  " network has another architecture than the config's; build the agent from the "
                  "checkpoint's config");
  net.set_parameters(loaded.parameters());
}

}  // namespace

// ---- construction --------------------------------------------------------------------

template <class T>
DdpgAgentT<T>::DdpgAgentT(const DdpgParams& params, int observation_size,
                          const Eigen::VectorXd& action_low, const Eigen::VectorXd& action_high)
    : params_(checked(params, observation_size, action_low, action_high)),
      obs_dim_(observation_size),
      act_dim_(static_cast<int>(action_low.size())),
      actions_(action_low, action_high),
      normalizer_(observation_size, params.normalize_observations, params.obs_clip,
                  params.obs_eps) {
  // Actor n(s) -> u in [-1, 1]^A (tanh); critic [n(s); u] -> Q (linear).
  const nn::MlpSpec actor_spec =
      make_spec(obs_dim_, params_.actor_hidden, act_dim_, params_.hidden_activation,
                nn::Activation::tanh, params_.final_layer_init);
  const nn::MlpSpec critic_spec =
      make_spec(obs_dim_ + act_dim_, params_.critic_hidden, 1, params_.hidden_activation,
                nn::Activation::linear, params_.final_layer_init);
  Rng actor_rng = Rng::derived(params_.seed, kActorInitStream);
  Rng critic_rng = Rng::derived(params_.seed, kCriticInitStream);
  actor_ = Net(actor_spec, actor_rng);
  critic_ = Net(critic_spec, critic_rng);
  // Algorithm 1, line 2: the targets start as exact copies.
  actor_target_ = actor_;
  critic_target_ = critic_;
  actor_opt_ =
      nn::AdamT<T>(adam_params(params_.actor_lr, params_.max_grad_norm), actor_.num_parameters());
  critic_opt_ =
      nn::AdamT<T>(adam_params(params_.critic_lr, params_.max_grad_norm), critic_.num_parameters());
  if (params_.twin_critics) {
    Rng critic2_rng = Rng::derived(params_.seed, kCritic2InitStream);
    critic2_ = Net(critic_spec, critic2_rng);
    critic2_target_ = critic2_;
    critic2_opt_ = nn::AdamT<T>(adam_params(params_.critic_lr, params_.max_grad_norm),
                                critic2_.num_parameters());
  }
  target_noise_rng_ = Rng::derived(params_.seed, kTargetNoiseStream);
  if (params_.target_noise > 0) target_noise_ = Mat::Zero(act_dim_, params_.batch_size);
  // Noise lives in actor units, where the box is [-1, 1] in every dimension.
  noise_ = make_exploration_noise(params_.noise, Eigen::VectorXd::Ones(act_dim_),
                                  Rng::derived(params_.seed, kNoiseStream).next_u64());

  center_t_ = actions_.center.template cast<T>();
  inv_half_t_ = actions_.inv_half_range.template cast<T>();
  g_actor_ = actor_.zero_gradient();
  g_critic_ = critic_.zero_gradient();
  wi_.prepare(actor_, 1);
  obs_raw_.resize(obs_dim_);
  obs_in_.resize(obs_dim_);
  u_.resize(act_dim_);
  noise_buf_.resize(act_dim_);
  ensure_batch(params_.batch_size);
}

template <class T>
void DdpgAgentT<T>::ensure_batch(Index b) {
  if (b == batch_) return;
  y_.resize(1, b);
  q_next_.resize(1, b);
  dq_.resize(1, b);
  da_.resize(act_dim_, b);
  // dL_pi/dQ_j = -1/B for every column: the gradient of -mean Q.
  dq_actor_ = Mat::Constant(1, b, T(-1) / static_cast<T>(b));
  wa_.prepare(actor_, b);
  wc_.prepare(critic_, b);
  if constexpr (!std::is_same_v<T, float>) {
    s_d_.resize(obs_dim_, b);
    a_d_.resize(act_dim_, b);
    r_d_.resize(1, b);
    s2_d_.resize(obs_dim_, b);
    d_d_.resize(1, b);
  }
  batch_ = b;
}

// ---- acting --------------------------------------------------------------------------

template <class T>
void DdpgAgentT<T>::begin_episode(std::int64_t episode) noexcept {
  noise_->reset(std::max<std::int64_t>(episode, 0));
}

template <class T>
void DdpgAgentT<T>::act(const Eigen::Ref<const Eigen::VectorXf>& obs, bool explore,
                        Eigen::Ref<Eigen::VectorXf> action) noexcept {
  AUVPLAN_CHECK(obs.size() == obs_dim_ && action.size() == act_dim_,
                "DdpgAgent::act: expected obs of " << obs_dim_ << " and action of " << act_dim_
                                                   << ", got " << obs.size() << " and "
                                                   << action.size());
  // n(s) in T, then u = pi(n(s)) by matrix-vector products.
  if constexpr (std::is_same_v<T, float>) {
    normalizer_.normalize(Eigen::Map<const Eigen::MatrixXf>(obs.data(), obs_dim_, 1),
                          Eigen::Map<Eigen::MatrixXf>(obs_in_.data(), obs_dim_, 1));
  } else {
    obs_raw_ = obs.template cast<T>();
    normalizer_.normalize(Eigen::Map<const Mat>(obs_raw_.data(), obs_dim_, 1),
                          Eigen::Map<Mat>(obs_in_.data(), obs_dim_, 1));
  }
  actor_.infer(obs_in_, u_, wi_);
  // Eq. (23): noise in actor units, then back into the box before the affine map.
  if (explore) {
    noise_->sample(noise_buf_);
    for (Index i = 0; i < act_dim_; ++i) u_[i] += static_cast<T>(noise_buf_[i]);
  }
  if constexpr (std::is_same_v<T, float>) {
    actions_.to_env(u_, action);
  } else {
    for (Index i = 0; i < act_dim_; ++i) noise_buf_[i] = static_cast<float>(u_[i]);
    actions_.to_env(noise_buf_, action);
  }
}

// ---- one gradient step ---------------------------------------------------------------

template <class T>
void DdpgAgentT<T>::bind_batch(const Batch& batch) noexcept {
  const Index b = batch.size();
  AUVPLAN_CHECK(b >= 1 && batch.obs.rows() == obs_dim_ && batch.next_obs.rows() == obs_dim_ &&
                    batch.action.rows() == act_dim_ && batch.action.cols() == b &&
                    batch.next_obs.cols() == b && batch.reward.size() == b &&
                    batch.done.size() == b,
                "DdpgAgent: batch must hold " << obs_dim_ << "-D observations and " << act_dim_
                                              << "-D actions in every column, got obs "
                                              << batch.obs.rows() << "x" << b << ", action "
                                              << batch.action.rows() << "x" << batch.action.cols());
  ensure_batch(b);
  // Float batches are read in place; the double instance (gradient checks) converts.
  if constexpr (std::is_same_v<T, float>) {
    s_ = batch.obs.data();
    a_ = batch.action.data();
    r_ = batch.reward.data();
    s2_ = batch.next_obs.data();
    d_ = batch.done.data();
  } else {
    s_d_ = batch.obs.cast<T>();
    a_d_ = batch.action.cast<T>();
    r_d_ = batch.reward.cast<T>();
    s2_d_ = batch.next_obs.cast<T>();
    d_d_ = batch.done.cast<T>();
    s_ = s_d_.data();
    a_ = a_d_.data();
    r_ = r_d_.data();
    s2_ = s2_d_.data();
    d_ = d_d_.data();
  }
}

template <class T>
void DdpgAgentT<T>::targets_pass() noexcept {
  const Index B = batch_;
  // a' = pi'(n(s')) on the actor workspace.
  wa_.prepare(actor_target_, B);
  normalizer_.normalize(Eigen::Map<const Mat>(s2_, obs_dim_, B), wa_.input());
  actor_target_.forward(wa_);
  draw_target_noise();
  // q' = Q'([n(s'); a']), with twin critics the smaller of the two targets' values.
  target_q(critic_target_);
  q_next_ = wc_.output();
  if (params_.twin_critics) {
    target_q(critic2_target_);
    q_next_ = q_next_.cwiseMin(wc_.output());
  }
  // y = r + gamma (1 - d) q'   (26); d = 1 only for terminated transitions.
  const T gamma = static_cast<T>(params_.gamma);
  for (Index j = 0; j < B; ++j) y_(0, j) = r_[j] + gamma * (T(1) - d_[j]) * q_next_(0, j);
}

template <class T>
void DdpgAgentT<T>::draw_target_noise() noexcept {
  if (!(params_.target_noise > 0)) return;
  const double clip = params_.target_noise_clip;
  for (Index j = 0; j < batch_; ++j)
    for (Index i = 0; i < act_dim_; ++i)
      target_noise_(i, j) = static_cast<T>(
          std::clamp(params_.target_noise * target_noise_rng_.normal(), -clip, clip));
}

template <class T>
void DdpgAgentT<T>::target_q(const Net& critic_target) noexcept {
  // n(s') is copied from the actor workspace's input, not recomputed.
  wc_.prepare(critic_target, batch_);
  typename Net::MatMap in = wc_.input();
  in.topRows(obs_dim_) = wa_.input();
  if (params_.target_noise > 0)
    in.bottomRows(act_dim_) =
        (wa_.output() + target_noise_.leftCols(batch_)).cwiseMax(T(-1)).cwiseMin(T(1));
  else
    in.bottomRows(act_dim_) = wa_.output();
  critic_target.forward(wc_);
}

template <class T>
double DdpgAgentT<T>::critic_pass(const Net& critic, Vec* grad) noexcept {
  const Index B = batch_;
  // Q(n(s), u) with u = (a - c) ./ h, the stored env-unit action in actor units.
  wc_.prepare(critic, B);
  typename Net::MatMap in = wc_.input();
  normalizer_.normalize(Eigen::Map<const Mat>(s_, obs_dim_, B), in.topRows(obs_dim_));
  for (Index j = 0; j < B; ++j)
    for (Index i = 0; i < act_dim_; ++i)
      in(obs_dim_ + i, j) = (a_[j * act_dim_ + i] - center_t_[i]) * inv_half_t_[i];
  critic.forward(wc_);
  q_mean_ = static_cast<double>(wc_.output().sum()) / static_cast<double>(B);
  // L_Q = mean (Q - y)^2 and dL_Q/dQ = 2 (Q - y) / B   (25), (27).
  const double loss = nn::mse_loss(wc_.output(), y_, &dq_);
  if (grad != nullptr) critic.backward(dq_, wc_, grad, nullptr);
  return loss;
}

template <class T>
double DdpgAgentT<T>::actor_pass(Vec* grad) noexcept {
  const Index B = batch_;
  // u = pi(n(s)).
  wa_.prepare(actor_, B);
  normalizer_.normalize(Eigen::Map<const Mat>(s_, obs_dim_, B), wa_.input());
  actor_.forward(wa_);
  // Q(n(s), u) with the critic as it is now (after its step, as in Algorithm 1).
  wc_.prepare(critic_, B);
  typename Net::MatMap in = wc_.input();
  in.topRows(obs_dim_) = wa_.input();
  in.bottomRows(act_dim_) = wa_.output();
  critic_.forward(wc_);
  const double loss = -static_cast<double>(wc_.output().sum()) / static_cast<double>(B);
  if (grad != nullptr) {
    // dL_pi/du = (dQ/du)(-1/B) through the critic's action rows only (no critic
    // weight gradient), then through tanh and the actor: dL_pi/dtheta   (30).
    critic_.backward_input_rows(dq_actor_, wc_, obs_dim_, act_dim_, &da_, nullptr);
    actor_.backward(da_, wa_, grad, nullptr);
  }
  return loss;
}

template <class T>
DdpgUpdateResult DdpgAgentT<T>::update(const Batch& batch) noexcept {
  DdpgUpdateResult result;
  bind_batch(batch);
  const double rho = params_.tau;
  // Critic: targets (26), loss and gradient (25)-(27), Adam (28) fused with (32).
  targets_pass();
  result.critic_loss = critic_pass(critic_, &g_critic_);
  result.q_mean = q_mean_;
  if (!std::isfinite(result.critic_loss) || !std::isfinite(result.q_mean)) {
    result.status = UpdateStatus::non_finite;
    return result;
  }
  if (params_.twin_critics) {
    // The second critic regresses to the same y; its gradient reuses g_critic_ after
    // the first critic's step has consumed it.
    const nn::AdamStepResult cs1 = critic_opt_.step_and_soft_update(
        critic_.mutable_parameters(), g_critic_, critic_target_.mutable_parameters(), rho);
    const double loss2 = critic_pass(critic2_, &g_critic_);
    if (!std::isfinite(loss2) || !std::isfinite(cs1.grad_norm)) {
      result.status = UpdateStatus::non_finite;
      return result;
    }
  }
  nn::AdamT<T>& last_opt = params_.twin_critics ? critic2_opt_ : critic_opt_;
  Net& last_critic = params_.twin_critics ? critic2_ : critic_;
  Net& last_target = params_.twin_critics ? critic2_target_ : critic_target_;
  const nn::AdamStepResult cs = last_opt.step_and_soft_update(
      last_critic.mutable_parameters(), g_critic_, last_target.mutable_parameters(), rho);
  ++gradient_steps_;
  if (gradient_steps_ % params_.policy_delay != 0) {
    if (!std::isfinite(cs.grad_norm)) result.status = UpdateStatus::non_finite;
    result.actor_loss = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  // Actor: loss and gradient (29)-(30) on the updated critic, Adam (31) fused with (33).
  result.actor_loss = actor_pass(&g_actor_);
  if (!std::isfinite(result.actor_loss) || !std::isfinite(cs.grad_norm)) {
    result.status = UpdateStatus::non_finite;
    return result;
  }
  const nn::AdamStepResult as = actor_opt_.step_and_soft_update(
      actor_.mutable_parameters(), g_actor_, actor_target_.mutable_parameters(), rho);
  // Adam reports the gradient norm only when clipping; then an overflow is caught here.
  if (!std::isfinite(as.grad_norm)) result.status = UpdateStatus::non_finite;
  return result;
}

template <class T>
void DdpgAgentT<T>::compute_targets(const Batch& batch, Eigen::Ref<Mat> y) noexcept {
  bind_batch(batch);
  AUVPLAN_CHECK(y.rows() == 1 && y.cols() == batch_,
                "DdpgAgent::compute_targets: y must be 1 x " << batch_);
  targets_pass();
  y = y_;
}

template <class T>
double DdpgAgentT<T>::critic_loss_and_gradient(const Batch& batch, Vec* grad) noexcept {
  bind_batch(batch);
  targets_pass();
  return critic_pass(critic_, grad);
}

template <class T>
double DdpgAgentT<T>::actor_loss_and_gradient(const Batch& batch, Vec* grad) noexcept {
  bind_batch(batch);
  return actor_pass(grad);
}

// ---- state ---------------------------------------------------------------------------

template <class T>
bool DdpgAgentT<T>::parameters_finite() const noexcept {
  return actor_.parameters().allFinite() && critic_.parameters().allFinite() &&
         actor_target_.parameters().allFinite() && critic_target_.parameters().allFinite() &&
         critic2_.parameters().allFinite() && critic2_target_.parameters().allFinite();
}

template <class T>
DdpgPolicy DdpgAgentT<T>::policy() const {
  ObsNormalizer frozen = normalizer_;
  frozen.set_frozen(true);
  if constexpr (std::is_same_v<T, float>)
    return DdpgPolicy(actor_, frozen, actions_);
  else
    return DdpgPolicy(actor_.template cast<float>(), frozen, actions_);
}

template <class T>
void DdpgAgentT<T>::save(ByteWriter& out) const {
  // Tag and shapes, the four networks, the optimisers, normaliser and noise.
  out.tag(kTag);
  out.pod<std::uint32_t>(static_cast<std::uint32_t>(sizeof(T)));
  out.pod<std::int32_t>(obs_dim_);
  out.pod<std::int32_t>(act_dim_);
  actor_.save(out);
  critic_.save(out);
  actor_target_.save(out);
  critic_target_.save(out);
  save_adam(out, actor_opt_);
  save_adam(out, critic_opt_);
  if (params_.twin_critics) {
    critic2_.save(out);
    critic2_target_.save(out);
    save_adam(out, critic2_opt_);
  }
  out.pod<std::int64_t>(gradient_steps_);
  if (params_.target_noise > 0) out.rng(target_noise_rng_);
  normalizer_.save(out);
  noise_->save(out);
  out.tag(kEndTag);
}

template <class T>
void DdpgAgentT<T>::load(ByteReader& in) {
  in.expect_tag(kTag);
  const auto scalar = in.pod<std::uint32_t>("scalar size");
  const auto obs = in.pod<std::int32_t>("observation size");
  const auto act = in.pod<std::int32_t>("action size");
  if (scalar != sizeof(T) || obs != obs_dim_ || act != act_dim_)
    throw IoError(std::string(kOwner) + ": checkpoint is for " + std::to_string(scalar * 8) +
                  "-bit networks with " + std::to_string(obs) + " observations and " +
                  std::to_string(act) + " actions; this agent has " +
                  std::to_string(sizeof(T) * 8) + "-bit, " + std::to_string(obs_dim_) + " and " +
                  std::to_string(act_dim_));
  load_net(in, actor_, "actor");
  load_net(in, critic_, "critic");
  load_net(in, actor_target_, "target actor");
  load_net(in, critic_target_, "target critic");
  load_adam(in, actor_opt_, "actor");
  load_adam(in, critic_opt_, "critic");
  if (params_.twin_critics) {
    load_net(in, critic2_, "second critic");
    load_net(in, critic2_target_, "second target critic");
    load_adam(in, critic2_opt_, "second critic");
  }
  gradient_steps_ = in.pod<std::int64_t>("gradient step count");
  if (params_.target_noise > 0) target_noise_rng_.restore(in.rng("target noise stream"));
  normalizer_.load(in);
  noise_->load(in);
  in.expect_tag(kEndTag);
}

template class DdpgAgentT<float>;
template class DdpgAgentT<double>;

}  // namespace auvplan::rl
