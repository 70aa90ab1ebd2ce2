#include "auvplan/rl/ddpg_params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "auvplan/rl/trainer.hpp"

namespace auvplan::rl {
namespace {

std::string joined(const Issues& issues) { return format_issues(issues); }

TEST(DdpgParams, DefaultsAreThePaperPresetAndValid) {
  const DdpgParams p;
  EXPECT_TRUE(validate(p).empty()) << joined(validate(p));
  // Table II: N = 128, N_p = 50, rho = 0.005, gamma = 0.99, gamma_1 = gamma_2 = 1e-3.
  EXPECT_EQ(p.batch_size, 128);
  EXPECT_EQ(p.update_every, 50);
  EXPECT_EQ(p.gradient_steps, 50);
  EXPECT_EQ(p.tau, 0.005);
  EXPECT_EQ(p.gamma, 0.99);
  EXPECT_EQ(p.critic_lr, 1e-3);
  EXPECT_EQ(p.actor_lr, 1e-3);
  EXPECT_EQ(p.noise.kind, NoiseKind::ornstein_uhlenbeck);
  const TrainerParams t;
  EXPECT_TRUE(validate(t).empty());
  EXPECT_EQ(t.max_episodes, 1500);      // T_m
  EXPECT_EQ(t.max_episode_steps, 800);  // k_m
}

TEST(DdpgParams, EveryBadFieldIsReportedWithItsPath) {
  DdpgParams p;
  p.actor_hidden = {};
  p.critic_hidden = {64, -3};
  p.hidden_activation = nn::Activation::linear;
  p.batch_size = 0;
  p.gamma = 1.2;
  p.tau = -0.1;
  p.actor_lr = 0;
  p.critic_lr = 2;
  p.max_grad_norm = -1;
  p.replay_capacity = 0;
  p.warmup_episodes = -1;
  p.warmup_steps = -5;
  p.update_every = 0;
  p.gradient_steps = 0;
  p.noise.sigma = -1;
  p.obs_clip = 0;
  p.obs_eps = -1;
  p.final_layer_init = 0;
  const std::string all = joined(validate(p));
  for (const char* s :
       {"ddpg.actor_hidden: must list at least one hidden layer width, got none",
        "ddpg.critic_hidden[1]: must be >= 1, got -3",
        "ddpg.hidden_activation: must be relu or tanh",
        "ddpg.batch_size: must be in [1, 65536], got 0", "ddpg.gamma: must be in [0, 1], got 1.2",
        "ddpg.tau: must be in [0, 1], got -0.1", "ddpg.actor_lr: must be in (0, 1], got 0",
        "ddpg.critic_lr: must be in (0, 1], got 2", "ddpg.max_grad_norm: must be >= 0, got -1",
        "ddpg.replay_capacity: must be in [1, 10000000], got 0",
        "ddpg.warmup_episodes: must be >= 0, got -1", "ddpg.warmup_steps: must be >= 0, got -5",
        "ddpg.update_every: must be >= 1, got 0", "ddpg.gradient_steps: must be >= 1, got 0",
        "ddpg.noise.sigma: must be >= 0, got -1", "ddpg.obs_clip: must be > 0, got 0",
        "ddpg.obs_eps: must be > 0, got -1", "ddpg.final_layer_init: must be in (0, 1], got 0"})
    EXPECT_NE(all.find(s), std::string::npos) << "missing '" << s << "' in:\n" << all;
  // 18 fields, and the noise's sigma_min now exceeds its sigma: 19 issues.
  EXPECT_EQ(validate(p).size(), 19u) << all;
  EXPECT_NE(joined(validate(p, "rl.ddpg")).find("rl.ddpg.batch_size"), std::string::npos);
}

TEST(DdpgParams, TrainerParamsPaths) {
  TrainerParams t;
  t.max_episodes = 0;
  t.max_episode_steps = -1;
  t.max_env_steps = -1;
  t.checkpoint_every_steps = -2;
  t.checkpoint_every_episodes = -3;
  const Issues issues = validate(t);
  EXPECT_EQ(issues.size(), 5u);
  EXPECT_NE(joined(issues).find("train.max_episodes: must be >= 1, got 0"), std::string::npos);
  EXPECT_NE(joined(issues).find("train.checkpoint_every_episodes: must be >= 0, got -3"),
            std::string::npos);
}

TEST(DdpgParams, WarmupActionStrings) {
  WarmupAction a = WarmupAction::policy;
  EXPECT_TRUE(parse_warmup_action("uniform", a));
  EXPECT_EQ(a, WarmupAction::uniform);
  EXPECT_EQ(to_string(a), "uniform");
  EXPECT_FALSE(parse_warmup_action("Uniform", a));
  EXPECT_EQ(a, WarmupAction::uniform);
  EXPECT_TRUE(parse_warmup_action(to_string(WarmupAction::policy), a));
  EXPECT_EQ(a, WarmupAction::policy);
  EXPECT_EQ(to_string(TrainStatus::non_finite), "non_finite");
}

}  // namespace
}  // namespace auvplan::rl
