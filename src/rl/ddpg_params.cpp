#include "auvplan/rl/ddpg_params.hpp"

#include <cmath>

#include "auvplan/core/validate.hpp"
#include "auvplan/nn/mlp_spec.hpp"

namespace auvplan::rl {

std::string to_string(WarmupAction action) {
  switch (action) {
    case WarmupAction::policy:
      return "policy";
    case WarmupAction::uniform:
      return "uniform";
  }
  return "?";
}

bool parse_warmup_action(const std::string& text, WarmupAction& out) {
  for (WarmupAction a : {WarmupAction::policy, WarmupAction::uniform})
    if (text == to_string(a)) return out = a, true;
  return false;
}

namespace {

void at_least(const IssueSink& s, const std::string& key, std::int64_t v, std::int64_t lo) {
  if (v < lo) s.add(key, "must be >= " + std::to_string(lo) + ", got " + std::to_string(v));
}

void between(const IssueSink& s, const std::string& key, std::int64_t v, std::int64_t lo,
             std::int64_t hi) {
  if (v < lo || v > hi)
    s.add(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                   std::to_string(v));
}

}  // namespace

// Two adjacent hidden layers of w1 and w2 units hold w1 x w2 weights, each stored about
// seven times (network, target, gradient, two Adam moments, twin): 2^26 of them is ~1.9 GB.
constexpr std::int64_t kMaxLayerWeights = std::int64_t{1} << 26;

void check_hidden_widths(const IssueSink& s, const std::string& key,
                         const std::vector<int>& widths) {
  if (widths.empty()) s.add(key, "must list at least one hidden layer width, got none");
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    const std::int64_t w = std::int64_t{widths[i]} * widths[i + 1];
    if (w > kMaxLayerWeights)
      s.add(key + "[" + std::to_string(i + 1) + "]",
            "layers of " + std::to_string(widths[i]) + " and " + std::to_string(widths[i + 1]) +
                " units make " + std::to_string(w) + " weights, more than 2^26 (" +
                std::to_string(kMaxLayerWeights) + ")");
  }
  for (std::size_t i = 0; i < widths.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (widths[i] < 1)
      s.add(k, "must be >= 1, got " + std::to_string(widths[i]));
    else if (widths[i] > nn::kMaxLayerWidth)
      s.add(k, "must be <= " + std::to_string(nn::kMaxLayerWidth) + ", got " +
                   std::to_string(widths[i]));
  }
}

Issues validate(const DdpgParams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  check_hidden_widths(s, "actor_hidden", p.actor_hidden);
  check_hidden_widths(s, "critic_hidden", p.critic_hidden);
  if (p.hidden_activation == nn::Activation::linear)
    s.add("hidden_activation", "must be relu or tanh, got linear (the networks would be affine)");
  if (!(std::isfinite(p.final_layer_init) && p.final_layer_init > 0 && p.final_layer_init <= 1))
    s.add("final_layer_init", "must be in (0, 1], got " + IssueSink::num(p.final_layer_init));
  between(s, "batch_size", p.batch_size, 1, kMaxBatchSize);
  s.in_range("gamma", p.gamma, 0.0, 1.0);
  s.in_range("tau", p.tau, 0.0, 1.0);
  if (!(std::isfinite(p.actor_lr) && p.actor_lr > 0 && p.actor_lr <= 1))
    s.add("actor_lr", "must be in (0, 1], got " + IssueSink::num(p.actor_lr));
  if (!(std::isfinite(p.critic_lr) && p.critic_lr > 0 && p.critic_lr <= 1))
    s.add("critic_lr", "must be in (0, 1], got " + IssueSink::num(p.critic_lr));
  s.positive("reward_scale", p.reward_scale);
  s.non_negative("max_grad_norm", p.max_grad_norm);
  between(s, "replay_capacity", p.replay_capacity, 1, kMaxReplayCapacity);
  at_least(s, "warmup_episodes", p.warmup_episodes, 0);
  at_least(s, "warmup_steps", p.warmup_steps, 0);
  at_least(s, "update_every", p.update_every, 1);
  at_least(s, "gradient_steps", p.gradient_steps, 1);
  at_least(s, "policy_delay", p.policy_delay, 1);
  s.non_negative("target_noise", p.target_noise);
  s.positive("target_noise_clip", p.target_noise_clip);
  for (const Issue& issue : validate(p.noise, prefix.empty() ? "noise" : prefix + ".noise"))
    issues.push_back(issue);
  s.positive("obs_clip", p.obs_clip);
  s.positive("obs_eps", p.obs_eps);
  return issues;
}

}  // namespace auvplan::rl
