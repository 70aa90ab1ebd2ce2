// The Pendulum check: DDPG with its usual settings must swing up and balance Gym's
// Pendulum-v1 within 20,000 environment steps before it is trusted on the AUV.
// Published DDPG/TD3 curves sit near -150 after 10-20k steps; random policies score
// about -1200, a policy that never swings up about -700 to -900.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "auvplan/rl/ddpg_trainer.hpp"
#include "auvplan/rl/pendulum.hpp"

namespace auvplan::rl {
namespace {

// cleanrl's ddpg_continuous_action.py at the sizes of the fast C++ libraries:
// 64-64 ReLU networks, Adam 1e-3, batch 128, tau 0.005, gamma 0.99, Gaussian noise
// 0.1 half-ranges, uniform actions for the first 1000 steps, one update per step.
DdpgParams pendulum_ddpg(std::uint64_t seed) {
  DdpgParams p;
  p.actor_hidden = {64, 64};
  p.critic_hidden = {64, 64};
  p.batch_size = 128;
  p.gamma = 0.99;
  p.tau = 0.005;
  p.actor_lr = 1e-3;
  p.critic_lr = 1e-3;
  p.replay_capacity = 20'000;
  p.warmup_episodes = 0;
  p.warmup_steps = 1000;
  p.warmup_action = WarmupAction::uniform;
  p.update_every = 1;
  p.gradient_steps = 1;
  p.noise.kind = NoiseKind::gaussian;
  p.noise.sigma = 0.1;
  p.normalize_observations = false;
  p.seed = seed;
  return p;
}

TEST(DdpgPendulumLearning, ReachesMinus200Within20000Steps) {
  Pendulum env;
  TrainerParams t;
  t.max_env_steps = 20'000;
  DdpgTrainer trainer(pendulum_ddpg(1), t, env);
  std::vector<double> returns;
  trainer.set_episode_callback([&](const EpisodeStats& s) { returns.push_back(s.episode_return); });
  const auto t0 = std::chrono::steady_clock::now();
  const TrainResult r = trainer.run();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.status, TrainStatus::budget_reached) << r.message;
  EXPECT_EQ(r.env_steps, 20'000);
  EXPECT_EQ(r.updates, 19'000);

  // Ten evaluation episodes from seeds the training never used, no noise.
  DdpgPolicy policy = trainer.agent().policy();
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t k = 0; k < 10; ++k) seeds.push_back(1'000'000 + k);
  Pendulum eval_env;
  const EvalSummary eval = evaluate(policy, eval_env, seeds);
  std::printf("[ pendulum ] 20000 steps, %lld updates, %.2f s; last training returns:",
              static_cast<long long>(r.updates), seconds);
  for (std::size_t i = returns.size() > 10 ? returns.size() - 10 : 0; i < returns.size(); ++i)
    std::printf(" %.0f", returns[i]);
  std::printf(
      "\n[ pendulum ] evaluation over 10 episodes: mean %.1f, std %.1f, min %.1f, max %.1f\n",
      eval.mean_return, eval.std_return, eval.min_return, eval.max_return);
  EXPECT_GE(eval.mean_return, -200.0);
  EXPECT_LT(seconds, 40.0) << "the check must stay well under a minute";
}

}  // namespace
}  // namespace auvplan::rl
