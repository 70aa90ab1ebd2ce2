#include "auvplan/rl/dqn_agent.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/rl/discrete_policy.hpp"

namespace auvplan::rl {

namespace {

constexpr const char* kOwner = "DQN agent";
constexpr std::uint64_t kInitStream = 0xD010, kSampleStream = 0xD011;

const DqnParams& checked(const DqnParams& p, int action_size) {
  Issues issues = validate(p);
  const Issues fit = validate_for_actions(p.action_levels, action_size, "dqn");
  issues.insert(issues.end(), fit.begin(), fit.end());
  if (!issues.empty()) throw ConfigError("invalid DQN configuration:\n" + format_issues(issues));
  return p;
}

nn::MlpSpec q_spec(const DqnParams& p, int obs, int actions) {
  nn::MlpSpec s;
  s.input = obs;
  s.hidden = p.hidden;
  s.output = actions;
  s.hidden_act = p.hidden_activation;
  s.output_act = nn::Activation::linear;
  // PyTorch's default for the last layer (fan-in uniform): Q starts near, not at, 0.
  s.final_layer_init = 1.0 / std::sqrt(static_cast<double>(p.hidden.back()));
  return s;
}

nn::AdamParams adam_params(const DqnParams& p) {
  nn::AdamParams a;
  a.lr = p.lr;
  a.max_grad_norm = p.max_grad_norm;
  return a;
}

}  // namespace

DqnAgent::DqnAgent(const DqnParams& params, int observation_size, const ActionMap& map)
    : params_(checked(params, map.size())),
      actions_(map, params.action_levels),
      q_(q_spec(params, observation_size, actions_.size()),
         Rng::derived(params.seed, kInitStream).next_u64()),
      target_(q_),
      adam_(adam_params(params), q_.num_parameters()),
      replay_(observation_size, 1, params.replay_capacity),
      sample_rng_(Rng::derived(params.seed, kSampleStream)),
      grad_(q_.zero_gradient()),
      dq_(actions_.size(), params.batch_size),
      y_(params.batch_size),
      values_(actions_.size()),
      stored_action_(1) {}

int DqnAgent::greedy(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept {
  q_.infer(obs, values_, ws_act_);
  return argmax(values_);
}

bool DqnAgent::learn(const Eigen::Ref<const Eigen::VectorXf>& obs, int action, double reward,
                     const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool terminated,
                     std::int64_t env_steps, LearnStats& stats) {
  stored_action_(0) = static_cast<float>(action);  // exact: M < 2^24
  replay_.add(obs, stored_action_, params_.reward_scale * reward, next_obs, terminated);
  if (warming_up(env_steps) || replay_.size() < params_.batch_size ||
      env_steps % params_.update_every != 0)
    return true;
  for (int g = 0; g < params_.gradient_steps; ++g) {
    replay_.sample(params_.batch_size, sample_rng_, batch_);
    const DqnUpdate u = update(batch_);
    if (!u.finite) return false;
    ++stats.updates;
    stats.loss_sum += u.loss;
    stats.q_sum += u.mean_q;
  }
  return true;
}

void DqnAgent::compute_targets(const Batch& b, const nn::Mlp& q) {
  const Eigen::Index B = b.size();
  target_.forward(b.next_obs, ws_target_);
  if (params_.double_q) q.forward(b.next_obs, ws_next_);
  const auto& qt = ws_target_.output();
  for (Eigen::Index j = 0; j < B; ++j) {
    Eigen::Index a = 0;
    if (params_.double_q)
      ws_next_.output().col(j).maxCoeff(&a);
    else
      qt.col(j).maxCoeff(&a);
    y_(j) = b.reward(0, j) + static_cast<float>(params_.gamma) * (1.0f - b.done(0, j)) * qt(a, j);
  }
}

double DqnAgent::td_loss(const Batch& b, const nn::Mlp& q_net, nn::Mlp::Grad* grad) {
  const Eigen::Index B = b.size();
  if (y_.size() != B) y_.resize(B);
  if (dq_.cols() != B) dq_.resize(actions_.size(), B);
  compute_targets(b, q_net);
  q_net.forward(b.obs, ws_);
  const auto& q = ws_.output();
  const float kappa = static_cast<float>(params_.huber_delta);
  const float inv_b = 1.0f / static_cast<float>(B);
  dq_.setZero();
  double loss = 0.0, qsum = 0.0;
  for (Eigen::Index j = 0; j < B; ++j) {
    const auto a = static_cast<Eigen::Index>(b.action(0, j));
    const float delta = q(a, j) - y_(j);
    const float mag = std::abs(delta);
    loss += mag <= kappa ? 0.5 * delta * delta : kappa * (mag - 0.5 * kappa);
    qsum += q(a, j);
    dq_(a, j) = std::clamp(delta, -kappa, kappa) * inv_b;
  }
  last_mean_q_ = qsum / static_cast<double>(B);
  if (grad != nullptr) q_net.backward(dq_, ws_, grad, nullptr);
  return loss / static_cast<double>(B);
}

DqnUpdate DqnAgent::update(const Batch& b) {
  DqnUpdate u;
  u.loss = td_loss(b, q_, &grad_);
  u.mean_q = last_mean_q_;
  adam_.step_and_soft_update(q_.mutable_parameters(), grad_, target_.mutable_parameters(),
                             params_.tau);
  u.finite = std::isfinite(u.loss) && q_.parameters().allFinite();
  return u;
}

void DqnAgent::save(ByteWriter& out) const {
  out.tag("DQNAGENT");
  q_.save(out);
  target_.save(out);
  out.pod<std::int64_t>(adam_.step_count());
  const auto& m = adam_.first_moment();
  const auto& v = adam_.second_moment();
  out.values(m);
  out.values(v);
  replay_.save(out);
  out.rng(sample_rng_);
}

void DqnAgent::load(ByteReader& in) {
  in.expect_tag("DQNAGENT");
  nn::Mlp q = nn::Mlp::load(in), target = nn::Mlp::load(in);
  if (!(q.spec() == q_.spec()) || !(target.spec() == q_.spec()))
    throw IoError(std::string(kOwner) +
                  ": the checkpoint's Q-network has another shape than the config's");
  const auto t = in.pod<std::int64_t>("Adam step count");
  if (t < 0) throw IoError(std::string(kOwner) + ": negative Adam step count; corrupt checkpoint");
  nn::Mlp::Grad m(q_.num_parameters()), v(q_.num_parameters());
  in.values(m, "Adam moments");
  in.values(v, "Adam moments");
  replay_.load(in);
  sample_rng_.restore(in.rng("replay sampling stream"));
  q_ = std::move(q);
  target_ = std::move(target);
  adam_.set_state(m, v, t);
}

std::unique_ptr<Policy> DqnAgent::make_policy() const {
  return std::make_unique<DqnPolicy>(q_, actions_);
}

std::unique_ptr<DiscreteAgent> make_dqn_agent(const DqnParams& params, int observation_size,
                                              const ActionMap& map) {
  return std::make_unique<DqnAgent>(params, observation_size, map);
}

}  // namespace auvplan::rl
