#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/rl/ddpg_trainer.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "rl/ddpg_test_util.hpp"
#include "support/byte_stream.hpp"
#include "support/tolerance.hpp"

namespace auvplan::rl {
namespace {

using test::same_bits;
using test::small_params;

// Ignores its action. Odd-numbered resets (the 1st, 3rd, ...) terminate on their third
// step; the others never end by themselves (the trainer's max_episode_steps truncates).
// obs = [0.1 * step, parity]; reward = step. No state snapshots.
class ScriptedEnv final : public Env {
 public:
  int observation_size() const noexcept override { return 2; }
  int action_size() const noexcept override { return 1; }
  Eigen::VectorXd action_low() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd action_high() const override { return Eigen::VectorXd::Constant(1, 1.0); }
  std::vector<std::string> observation_names() const override { return {"time", "parity"}; }
  void reset(std::uint64_t, Eigen::Ref<Eigen::VectorXf> obs) override {
    ++resets_;
    step_ = 0;
    obs << 0.0f, static_cast<float>(resets_ % 2);
  }
  StepOutcome step(const Eigen::Ref<const Eigen::VectorXf>&,
                   Eigen::Ref<Eigen::VectorXf> next) noexcept override {
    ++step_;
    next << 0.1f * static_cast<float>(step_), static_cast<float>(resets_ % 2);
    StepOutcome o;
    o.reward = step_;
    o.terminated = resets_ % 2 == 1 && step_ == 3;
    return o;
  }
  int resets_ = 0;
  int step_ = 0;
};

DdpgParams pendulum_params(std::uint64_t seed = 3) {
  DdpgParams p = small_params(seed);
  p.batch_size = 16;
  p.noise.kind = NoiseKind::ornstein_uhlenbeck;
  p.noise.dt = 0.05;
  return p;
}

TrainerParams budget(std::int64_t steps) {
  TrainerParams t;
  t.max_episodes = 1000;
  t.max_env_steps = steps;
  return t;
}

TEST(Trainer, StoresDoneOnlyForTerminationAndReportsEpisodes) {
  ScriptedEnv env;
  DdpgParams p = small_params();
  p.warmup_steps = 1000;  // no updates: this test is about collection
  TrainerParams t;
  t.max_episodes = 4;
  t.max_episode_steps = 4;
  DdpgTrainer trainer(p, t, env);
  std::vector<EpisodeStats> stats;
  trainer.set_episode_callback([&](const EpisodeStats& s) { stats.push_back(s); });
  const TrainResult r = trainer.run();
  EXPECT_EQ(r.status, TrainStatus::budget_reached);
  EXPECT_EQ(r.episodes, 4);
  EXPECT_EQ(r.env_steps, 3 + 4 + 3 + 4);
  ASSERT_EQ(stats.size(), 4u);
  for (int e = 0; e < 4; ++e) {
    const bool terminates = e % 2 == 0;
    EXPECT_EQ(stats[e].episode, e);
    EXPECT_EQ(stats[e].terminated, terminates);
    EXPECT_EQ(stats[e].truncated, !terminates);
    EXPECT_EQ(stats[e].length, terminates ? 3 : 4);
    EXPECT_EQ(stats[e].episode_return, terminates ? 6.0 : 10.0);
    EXPECT_TRUE(std::isnan(stats[e].mean_critic_loss)) << "no updates, no loss";
  }
  EXPECT_EQ(stats[3].env_steps, 14);
  // done = terminated: 1 only on the third step of the terminating episodes.
  const Eigen::MatrixXf d = trainer.replay().dones();
  const std::vector<float> expected = {0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0};
  ASSERT_EQ(d.cols(), 14);
  for (int k = 0; k < 14; ++k)
    EXPECT_EQ(d(0, k), expected[static_cast<std::size_t>(k)]) << "transition " << k;
  // A truncated transition keeps the real next observation to bootstrap from.
  EXPECT_FLOAT_EQ(trainer.replay().next_observations()(0, 6), 0.4f);
}

TEST(Trainer, UpdateScheduleFollowsWarmupEpisodesUpdateEveryAndGradientSteps) {
  // Pendulum episodes are 200 steps. Episode 0 is warmup; in episode 1 the steps
  // 250, 300, 350, 400 each start a block of 3 gradient steps.
  Pendulum env;
  DdpgParams p = pendulum_params();
  p.warmup_episodes = 1;
  p.update_every = 50;
  p.gradient_steps = 3;
  DdpgTrainer trainer(p, budget(0), env);
  std::vector<EpisodeStats> stats;
  trainer.set_episode_callback([&](const EpisodeStats& s) { stats.push_back(s); });
  trainer.advance(400);
  EXPECT_EQ(trainer.env_steps(), 400);
  EXPECT_EQ(trainer.updates(), 12);
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].updates_in_episode, 0);
  EXPECT_EQ(stats[1].updates_in_episode, 12);
  EXPECT_TRUE(std::isfinite(stats[1].mean_critic_loss));
  trainer.advance(210);
  EXPECT_EQ(trainer.updates(), 24) << "steps 450..600 give 4 blocks; 601..610 none";
}

TEST(Trainer, WarmupStepsAndBatchSizeGateTheFirstUpdate) {
  Pendulum env;
  DdpgParams p = pendulum_params();
  p.warmup_steps = 120;
  p.gradient_steps = 2;
  DdpgTrainer a(p, budget(0), env);
  a.advance(200);
  EXPECT_EQ(a.updates(), 2 * (200 - 120));  // after steps 121..200
  // The pool must hold a whole batch first: steps 150..200 with batch 150.
  p.warmup_steps = 0;
  p.gradient_steps = 1;
  p.batch_size = 150;
  Pendulum env2;
  DdpgTrainer b(p, budget(0), env2);
  b.advance(200);
  EXPECT_EQ(b.updates(), 51);
}

TEST(Trainer, UniformWarmupSpreadsActionsOverTheBox) {
  Pendulum env_u, env_p;
  DdpgParams p = pendulum_params();
  p.warmup_steps = 400;
  p.final_layer_init = 3e-3;
  p.noise.kind = NoiseKind::gaussian;
  p.noise.sigma = 0.1;
  p.warmup_action = WarmupAction::uniform;
  DdpgTrainer uniform(p, budget(0), env_u);
  uniform.advance(400);
  p.warmup_action = WarmupAction::policy;
  DdpgTrainer policy(p, budget(0), env_p);
  policy.advance(400);
  auto spread = [](const Eigen::Ref<const Eigen::MatrixXf>& a) {
    const double m = a.mean();
    return std::sqrt((a.array() - m).square().mean());
  };
  // U(-2, 2) has standard deviation 4 / sqrt(12) = 1.155.
  EXPECT_NEAR(spread(uniform.replay().actions()), 1.155, 0.1);
  EXPECT_LE(uniform.replay().actions().cwiseAbs().maxCoeff(), 2.0f);
  // The initial actor outputs ~0 and the noise has std 0.1 half-ranges = 0.2 N m.
  EXPECT_LT(spread(policy.replay().actions()), 0.4);
  EXPECT_EQ(uniform.updates(), 0);
}

TEST(Trainer, ResumeFromACheckpointIsBitIdentical) {
  // Straight: 700 steps. Split: 333 steps (mid-episode 1), checkpoint, destroy, rebuild
  // from the same config, load, continue to 700.
  DdpgParams p = pendulum_params(21);
  p.warmup_steps = 100;
  p.warmup_action = WarmupAction::uniform;
  p.normalize_observations = true;
  const TrainerParams t = budget(700);

  Pendulum env_a;
  DdpgTrainer straight(p, t, env_a);
  std::vector<double> returns_a;
  straight.set_episode_callback(
      [&](const EpisodeStats& s) { returns_a.push_back(s.episode_return); });
  ASSERT_EQ(straight.run().status, TrainStatus::budget_reached);

  ::auvplan::test::ByteStream checkpoint;
  std::vector<double> returns_b;
  {
    Pendulum env_b;
    DdpgTrainer first(p, t, env_b);
    first.set_episode_callback(
        [&](const EpisodeStats& s) { returns_b.push_back(s.episode_return); });
    first.advance(333);
    ASSERT_TRUE(first.in_episode());
    first.save_checkpoint(checkpoint);
  }
  Pendulum env_c;
  DdpgTrainer resumed(p, t, env_c);
  resumed.set_episode_callback(
      [&](const EpisodeStats& s) { returns_b.push_back(s.episode_return); });
  resumed.load_checkpoint(checkpoint);
  EXPECT_EQ(resumed.env_steps(), 333);
  ASSERT_EQ(resumed.run().status, TrainStatus::budget_reached);

  EXPECT_EQ(resumed.env_steps(), 700);
  EXPECT_EQ(resumed.updates(), straight.updates());
  const DdpgAgent& x = straight.agent();
  const DdpgAgent& y = resumed.agent();
  EXPECT_TRUE(same_bits(x.actor().parameters(), y.actor().parameters()));
  EXPECT_TRUE(same_bits(x.critic().parameters(), y.critic().parameters()));
  EXPECT_TRUE(same_bits(x.actor_target().parameters(), y.actor_target().parameters()));
  EXPECT_TRUE(same_bits(x.critic_target().parameters(), y.critic_target().parameters()));
  EXPECT_TRUE(same_bits(x.actor_optimizer().first_moment(), y.actor_optimizer().first_moment()));
  EXPECT_TRUE(same_bits(x.normalizer().mean(), y.normalizer().mean()));
  EXPECT_TRUE(same_bits(straight.replay().observations(), resumed.replay().observations()));
  EXPECT_EQ(returns_a, returns_b);
  EXPECT_EQ(env_a.theta(), env_c.theta());
}

TEST(Trainer, CheckpointsFollowTheCadenceAndWaitForEpisodeEndsWithoutSnapshots) {
  Pendulum env;
  TrainerParams t = budget(400);
  t.checkpoint_every_steps = 150;
  DdpgTrainer trainer(pendulum_params(), t, env);
  std::vector<std::int64_t> at;
  trainer.set_checkpoint_callback([&](const Trainer& tr) { at.push_back(tr.env_steps()); });
  trainer.run();
  EXPECT_EQ(at, (std::vector<std::int64_t>{150, 300}));

  // The scripted env cannot snapshot: step-cadence checkpoints move to episode ends.
  ScriptedEnv scripted;
  TrainerParams t2;
  t2.max_episodes = 4;
  t2.max_episode_steps = 4;
  t2.checkpoint_every_steps = 5;
  DdpgTrainer deferred(small_params(), t2, scripted);
  std::vector<std::int64_t> at2;
  deferred.set_checkpoint_callback([&](const Trainer& tr) {
    EXPECT_FALSE(tr.in_episode());
    at2.push_back(tr.env_steps());
    ::auvplan::test::ByteStream ss;
    tr.save_checkpoint(ss);  // allowed at an episode end
  });
  deferred.run();
  // Step 5 falls inside episode 1 (steps 4-7): its checkpoint waits for step 7. Step
  // 10 ends episode 2, so that one is taken at once.
  EXPECT_EQ(at2, (std::vector<std::int64_t>{7, 10}));
  TrainerParams t3 = t2;
  t3.max_episodes = 10;
  DdpgTrainer mid(small_params(), t3, scripted);
  mid.advance(2);
  ::auvplan::test::ByteStream ss;
  EXPECT_THROW(mid.save_checkpoint(ss), IoError);
}

TEST(Trainer, StopFlagEndsTheRunAtAConsistentPoint) {
  Pendulum env;
  DdpgTrainer trainer(pendulum_params(), budget(0), env);
  std::atomic<bool> stop{false};
  trainer.set_episode_callback([&](const EpisodeStats& s) {
    if (s.episode == 1) stop = true;
  });
  const TrainResult r = trainer.run(&stop);
  EXPECT_EQ(r.status, TrainStatus::stopped);
  EXPECT_EQ(r.env_steps, 400);
  EXPECT_EQ(r.episodes, 2);
  EXPECT_NE(r.message.find("stopped on request"), std::string::npos) << r.message;
}

TEST(Trainer, NonFiniteUpdateStopsTrainingAndNoCheckpointFollows) {
  Pendulum env;
  TrainerParams t = budget(1000);
  t.checkpoint_every_steps = 10;
  DdpgTrainer trainer(pendulum_params(), t, env);
  int checkpoints = 0;
  trainer.set_checkpoint_callback([&](const Trainer&) { ++checkpoints; });
  trainer.advance(100);
  EXPECT_EQ(checkpoints, 10);
  trainer.agent().mutable_critic().mutable_parameters()[0] = std::numeric_limits<float>::infinity();
  const TrainResult r = trainer.run();
  EXPECT_EQ(r.status, TrainStatus::non_finite);
  EXPECT_EQ(r.env_steps, 101) << "the first update after the damage notices it";
  EXPECT_EQ(checkpoints, 10);
  EXPECT_NE(r.message.find("non-finite loss at gradient step"), std::string::npos) << r.message;

  // Damage during a warmup (no updates to notice it) is caught before the next checkpoint.
  Pendulum env2;
  DdpgParams p = pendulum_params();
  p.warmup_steps = 1000;
  DdpgTrainer warm(p, t, env2);
  checkpoints = 0;
  warm.set_checkpoint_callback([&](const Trainer&) { ++checkpoints; });
  warm.advance(15);
  warm.agent().mutable_actor_target().mutable_parameters()[5] =
      std::numeric_limits<float>::quiet_NaN();
  const TrainResult r2 = warm.run();
  EXPECT_EQ(r2.status, TrainStatus::non_finite);
  EXPECT_EQ(r2.env_steps, 20);
  EXPECT_EQ(checkpoints, 1);
  EXPECT_NE(r2.message.find("no checkpoint written"), std::string::npos) << r2.message;
}

TEST(Trainer, EvaluationIsDeterministicAndUsesThePolicy) {
  Pendulum env;
  DdpgTrainer trainer(pendulum_params(), budget(300), env);
  trainer.run();
  DdpgPolicy policy = trainer.agent().policy();
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
  const EvalSummary a = evaluate(policy, env, seeds);
  const EvalSummary b = evaluate(policy, env, seeds);
  ASSERT_EQ(a.episodes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.episodes[i].episode_return, b.episodes[i].episode_return);
    EXPECT_EQ(a.episodes[i].length, 200);
    EXPECT_TRUE(a.episodes[i].truncated);
  }
  double mean = 0;
  for (const EpisodeResult& e : a.episodes) mean += e.episode_return / 3.0;
  EXPECT_NEAR(a.mean_return, mean, auvplan::test::tol::kAccumulated);
  EXPECT_LE(a.min_return, a.mean_return);
  EXPECT_GE(a.max_return, a.mean_return);
  // The same episodes by hand with the agent's deterministic action.
  DdpgAgent& agent = trainer.agent();
  const PolicyFn fn = [&agent](const Eigen::Ref<const Eigen::VectorXf>& obs,
                               Eigen::Ref<Eigen::VectorXf> act) { agent.act(obs, false, act); };
  EXPECT_EQ(run_episode(env, fn, 2).episode_return, a.episodes[1].episode_return);
}

TEST(Trainer, RejectsBadConfigs) {
  Pendulum env;
  DdpgParams p = small_params();
  p.batch_size = 0;
  TrainerParams t;
  t.max_episodes = 0;
  try {
    DdpgTrainer trainer(p, t, env);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ddpg.batch_size: must be in [1, 65536], got 0"), std::string::npos)
        << what;
    EXPECT_NE(what.find("train.max_episodes: must be >= 1, got 0"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace auvplan::rl
