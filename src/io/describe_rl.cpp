// YAML descriptions of the learning structs: the `ddpg` and `train` sections.

#include "io/describe.hpp"

namespace auvplan::io::detail {

void describe(Visitor& v, rl::NoiseParams& p) {
  using namespace rl;
  v.enumeration("kind", p.kind, {NoiseKind::ornstein_uhlenbeck, NoiseKind::gaussian},
                rl::to_string);
  v.num("theta", p.theta);
  v.num("sigma", p.sigma);
  v.num("mu", p.mu);
  v.num("dt", p.dt);
  v.enumeration("schedule", p.schedule,
                {NoiseSchedule::constant, NoiseSchedule::exponential, NoiseSchedule::linear},
                rl::to_string);
  v.num("sigma_min", p.sigma_min);
  v.num("decay", p.decay);
  v.integer("decay_episodes", p.decay_episodes);
}

void describe(Visitor& v, rl::ShapingParams& p) {
  v.num("scale", p.scale);
  v.integers("entries", p.entries);
}

void describe(Visitor& v, rl::DdpgParams& p) {
  using nn::Activation;
  v.integers("actor_hidden", p.actor_hidden);
  v.integers("critic_hidden", p.critic_hidden);
  // A hidden layer's activation; linear would collapse the network to one layer.
  v.enumeration("hidden_activation", p.hidden_activation, {Activation::relu, Activation::tanh},
                nn::to_string);
  v.num("final_layer_init", p.final_layer_init);
  v.boolean("twin_critics", p.twin_critics);
  v.integer("policy_delay", p.policy_delay);
  v.num("target_noise", p.target_noise);
  v.num("target_noise_clip", p.target_noise_clip);
  v.integer("batch_size", p.batch_size);
  v.num("gamma", p.gamma);
  v.num("tau", p.tau);
  v.num("actor_lr", p.actor_lr);
  v.num("critic_lr", p.critic_lr);
  v.num("reward_scale", p.reward_scale);
  v.num("max_grad_norm", p.max_grad_norm);
  v.i64("replay_capacity", p.replay_capacity);
  v.integer("warmup_episodes", p.warmup_episodes);
  v.i64("warmup_steps", p.warmup_steps);
  v.enumeration("warmup_action", p.warmup_action,
                {rl::WarmupAction::policy, rl::WarmupAction::uniform}, rl::to_string);
  v.integer("update_every", p.update_every);
  v.integer("gradient_steps", p.gradient_steps);
  v.section("noise", [&](Visitor& n) { describe(n, p.noise); });
  v.boolean("normalize_observations", p.normalize_observations);
  v.num("obs_clip", p.obs_clip);
  v.num("obs_eps", p.obs_eps);
  v.section("shaping", [&](Visitor& sv) { describe(sv, p.shaping); });
}

void describe(Visitor& v, rl::TrainerParams& p) {
  v.i64("max_episodes", p.max_episodes);
  // k_m is env.max_steps alone. Files written before kept a second episode limit here;
  // it is still read (and obeyed, so those runs resume exactly) but never written.
  if (v.reading() && v.has("max_episode_steps"))
    v.integer("max_episode_steps", p.max_episode_steps);
  v.i64("max_env_steps", p.max_env_steps);
  v.i64("checkpoint_every_steps", p.checkpoint_every_steps);
  v.i64("checkpoint_every_episodes", p.checkpoint_every_episodes);
  v.i64("eval_every_episodes", p.eval_every_episodes);
  v.integer("eval_episodes", p.eval_episodes);
}

void describe(Visitor& v, rl::EpsilonParams& p) {
  v.num("start", p.start);
  v.num("end", p.end);
  v.i64("decay_steps", p.decay_steps);
}

void describe(Visitor& v, rl::DqnParams& p) {
  using nn::Activation;
  v.integers("action_levels", p.action_levels);
  v.integers("hidden", p.hidden);
  v.enumeration("hidden_activation", p.hidden_activation, {Activation::relu, Activation::tanh},
                nn::to_string);
  v.integer("batch_size", p.batch_size);
  v.num("gamma", p.gamma);
  v.num("lr", p.lr);
  v.num("tau", p.tau);
  v.boolean("double_q", p.double_q);
  v.num("huber_delta", p.huber_delta);
  v.num("reward_scale", p.reward_scale);
  v.num("max_grad_norm", p.max_grad_norm);
  v.i64("replay_capacity", p.replay_capacity);
  v.i64("warmup_steps", p.warmup_steps);
  v.integer("update_every", p.update_every);
  v.integer("gradient_steps", p.gradient_steps);
  v.section("epsilon", [&](Visitor& e) { describe(e, p.epsilon); });
  v.section("shaping", [&](Visitor& sv) { describe(sv, p.shaping); });
}

void describe(Visitor& v, rl::QLearningParams& p) {
  v.integers("action_levels", p.action_levels);
  v.num("alpha", p.alpha);
  v.num("gamma", p.gamma);
  v.num("reward_scale", p.reward_scale);
  v.num("initial_q", p.initial_q);
  v.integers("bins", p.bins, Need::required);
  v.numbers("low", p.low, Need::required);
  v.numbers("high", p.high, Need::required);
  v.i64("max_states", p.max_states);
  v.section("epsilon", [&](Visitor& e) { describe(e, p.epsilon); });
  v.section("shaping", [&](Visitor& sv) { describe(sv, p.shaping); });
}

}  // namespace auvplan::io::detail
