#include "auvplan/rl/discrete_params.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/core/validate.hpp"
#include "auvplan/nn/mlp_spec.hpp"

namespace auvplan::rl {

double epsilon_at(const EpsilonParams& p, std::int64_t env_steps) noexcept {
  const double left =
      std::max(0.0, 1.0 - static_cast<double>(env_steps) / static_cast<double>(p.decay_steps));
  return p.end + (p.start - p.end) * left;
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

void check_levels(const IssueSink& s, const std::vector<int>& levels) {
  if (levels.empty())
    s.add("action_levels", "must list the levels of each action dimension, got none");
  bool any_free = false;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (levels[i] < 1 || levels[i] > 9 || levels[i] % 2 == 0)
      s.add("action_levels[" + std::to_string(i) + "]",
            "must be odd and in [1, 9] (so that 0 is a level), got " + std::to_string(levels[i]));
    any_free = any_free || levels[i] > 1;
  }
  if (!levels.empty() && !any_free)
    s.add("action_levels", "every axis is held at 0 (all 1); give some axis 3 or more levels");
}

void check_rate(const IssueSink& s, const std::string& key, double v) {
  if (!(std::isfinite(v) && v > 0 && v <= 1))
    s.add(key, "must be in (0, 1], got " + IssueSink::num(v));
}

}  // namespace

Issues validate(const EpsilonParams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  s.in_range("start", p.start, 0.0, 1.0);
  s.in_range("end", p.end, 0.0, std::isfinite(p.start) ? std::clamp(p.start, 0.0, 1.0) : 1.0);
  at_least(s, "decay_steps", p.decay_steps, 1);
  return issues;
}

Issues validate(const DqnParams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  check_levels(s, p.action_levels);
  check_hidden_widths(s, "hidden", p.hidden);
  if (p.hidden_activation == nn::Activation::linear)
    s.add("hidden_activation", "must be relu or tanh, got linear (the network would be affine)");
  between(s, "batch_size", p.batch_size, 1, kMaxBatchSize);
  s.in_range("gamma", p.gamma, 0.0, 1.0);
  check_rate(s, "lr", p.lr);
  check_rate(s, "tau", p.tau);
  s.positive("huber_delta", p.huber_delta);
  s.positive("reward_scale", p.reward_scale);
  s.non_negative("max_grad_norm", p.max_grad_norm);
  between(s, "replay_capacity", p.replay_capacity, 1, kMaxReplayCapacity);
  at_least(s, "warmup_steps", p.warmup_steps, 0);
  at_least(s, "update_every", p.update_every, 1);
  at_least(s, "gradient_steps", p.gradient_steps, 1);
  append(issues, validate(p.epsilon, prefix + ".epsilon"));
  return issues;
}

Issues validate(const QLearningParams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  check_levels(s, p.action_levels);
  check_rate(s, "alpha", p.alpha);
  s.in_range("gamma", p.gamma, 0.0, 1.0);
  s.positive("reward_scale", p.reward_scale);
  s.finite("initial_q", p.initial_q);
  between(s, "max_states", p.max_states, 1, kMaxQStates);
  std::int64_t actions = 1;
  for (int l : p.action_levels) actions *= std::clamp(l, 1, 9);
  if (p.max_states >= 1 && p.max_states <= kMaxQStates && p.max_states * actions > kMaxQValues)
    s.add("max_states", "x " + std::to_string(actions) + " actions is " +
                            std::to_string(p.max_states * actions) + " values, more than 2^30 (" +
                            std::to_string(kMaxQValues) + "); lower it to at most " +
                            std::to_string(kMaxQValues / actions));
  if (p.bins.size() != p.low.size() || p.bins.size() != p.high.size())
    s.add("bins", "bins, low and high must have one entry per observation entry each; got " +
                      std::to_string(p.bins.size()) + ", " + std::to_string(p.low.size()) +
                      " and " + std::to_string(p.high.size()));
  double cells = 1.0;
  for (std::size_t i = 0; i < p.bins.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (p.bins[i] < 1) s.add("bins" + at, "must be >= 1, got " + std::to_string(p.bins[i]));
    cells *= std::max(1, p.bins[i]);
    if (i < p.low.size() && i < p.high.size() &&
        !(std::isfinite(p.low[i]) && std::isfinite(p.high[i]) && p.low[i] < p.high[i]))
      s.add("high" + at, "must be finite and > low" + at + " = " + IssueSink::num(p.low[i]) +
                             ", got " + IssueSink::num(p.high[i]));
  }
  // A cell is keyed by its mixed-radix index in 63 bits.
  if (cells > 9.2e18)
    s.add("bins",
          "the grid has " + IssueSink::num(cells) + " cells, more than 2^63; use fewer bins");
  append(issues, validate(p.epsilon, prefix + ".epsilon"));
  return issues;
}

Issues validate_for_actions(const std::vector<int>& levels, int action_size,
                            const std::string& prefix) {
  Issues issues;
  if (static_cast<int>(levels.size()) != action_size)
    issues.push_back({prefix + ".action_levels",
                      "has " + std::to_string(levels.size()) + " entries, the action has " +
                          std::to_string(action_size) + "; give one per action dimension"});
  return issues;
}

Issues validate_for_observation(const QLearningParams& p, int observation_size,
                                const std::string& prefix) {
  Issues issues;
  if (static_cast<int>(p.bins.size()) != observation_size)
    issues.push_back(
        {prefix + ".bins", "has " + std::to_string(p.bins.size()) +
                               " entries, the observation has " + std::to_string(observation_size) +
                               "; give bins, low and high one entry per observation entry"});
  return issues;
}

}  // namespace auvplan::rl
