// The value-based baselines through the same run folder, resume and evaluation as DDPG.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "auvplan/io/config.hpp"
#include "auvplan/rl/discrete_trainer.hpp"
#include "auvplan/rl/dqn_agent.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/training_run.hpp"
#include "support/byte_stream.hpp"
#include "support/files.hpp"
#include "support/paper.hpp"

namespace auvplan::runs {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::kConfigs;

std::string discrete_run_dir() { return test::fresh_test_dir("discrete_run"); }

/// The shipped baseline config with a small network, short warmup and a few short
/// episodes (bookkeeping, not learning, is under test here).
io::RunConfig small(const std::string& method) {
  io::RunConfig c = io::load_config(kConfigs + "/paper_" + method + ".yaml");
  c.dqn.hidden = {16, 16};
  c.dqn.batch_size = 16;
  c.dqn.warmup_steps = 30;
  c.dqn.update_every = 2;
  c.train.max_episodes = 4;
  c.env.max_steps = 40;
  c.train.checkpoint_every_episodes = 0;
  c.env.surface.sphere_n_lat = 4;
  c.env.surface.sphere_n_lon = 6;
  c.env.surface.column_n_theta = 6;
  c.env.surface.column_n_z = 2;
  c.env.surface.column_cap_rings = 0;
  return c;
}

using test::paper_scenario;

class DiscreteRun : public ::testing::TestWithParam<std::string> {};

TEST_P(DiscreteRun, InterruptedAndResumedEqualsUninterruptedBitForBit) {
  const std::string base = discrete_run_dir();
  TrainingRun straight(small(GetParam()), paper_scenario(), base + "/straight");
  const TrainOutcome done = straight.run(false);
  ASSERT_EQ(done.result.status, rl::TrainStatus::budget_reached);
  EXPECT_GT(done.result.updates, 0);
  std::atomic<bool> stop{false};
  {
    TrainingRun first(small(GetParam()), paper_scenario(), base + "/resumed");
    first.set_progress_callback([&](const TrainProgress& p) {
      if (p.stats.episode == 1) stop = true;  // stops at the first step of episode 2
    });
    ASSERT_EQ(first.run(false, &stop).result.status, rl::TrainStatus::stopped);
  }
  TrainingRun second(small(GetParam()), paper_scenario(), base + "/resumed");
  ASSERT_EQ(second.run(true).result.status, rl::TrainStatus::budget_reached);
  EXPECT_EQ(test::file_bytes(base + "/resumed/policy.auvpol"),
            test::file_bytes(base + "/straight/policy.auvpol"));
  EXPECT_EQ(test::file_bytes(base + "/resumed/checkpoint.ckpt").size(),
            test::file_bytes(base + "/straight/checkpoint.ckpt").size());
}

TEST_P(DiscreteRun, EvaluatesThroughTheCommonPathWithActionsFromTheDiscreteSet) {
  const std::string dir = discrete_run_dir() + "/run";
  TrainingRun(small(GetParam()), paper_scenario(), dir).run(false);
  LoadedPolicy policy = load_policy(dir + "/policy.auvpol");
  EXPECT_EQ(rl::to_string(policy.config.method), GetParam());
  const Evaluation ev = evaluate_policy(policy, fixed_source(*paper_scenario()), 2, 3, 2);
  ASSERT_EQ(ev.episodes.size(), 2u);
  const Table& log = ev.episodes[0].log;
  const int u = log.column("actor_u"), r = log.column("actor_r");
  ASSERT_GE(u, 0);
  for (std::size_t k = 1; k < log.rows.size(); ++k)
    for (int c = u; c <= r; ++c) {
      const double x = log.rows[k][static_cast<std::size_t>(c)];
      EXPECT_TRUE(x == -1.0 || x == 0.0 || x == 1.0) << "step " << k << ": " << x;
    }
  const Evaluation again = evaluate_policy(policy, fixed_source(*paper_scenario()), 2, 3, 2);
  EXPECT_EQ(again.episodes[1].log.rows, ev.episodes[1].log.rows);
}

TEST_P(DiscreteRun, ResumeRefusesAnotherMethodsCheckpoint) {
  const std::string dir = discrete_run_dir() + "/run";
  TrainingRun(small(GetParam()), paper_scenario(), dir).run(false);
  io::RunConfig ddpg = io::load_config(kConfigs + "/paper.yaml");
  ddpg.train = small(GetParam()).train;
  ddpg.env.surface = small(GetParam()).env.surface;
  TrainingRun other(ddpg, paper_scenario(), dir);
  EXPECT_THROW(other.run(true), IoError);
}

INSTANTIATE_TEST_SUITE_P(Methods, DiscreteRun, ::testing::Values("dqn", "qlearning"));

TEST(DiscreteTrainer, ACheckpointTakenMidEpisodeResumesExactly) {
  io::RunConfig c = small("dqn");
  c.train.max_episodes = 100;
  const env::ScenarioSource source = fixed_source(*paper_scenario());
  auto trainer_on = [&](env::TrainingEnv& env) {
    return rl::DiscreteTrainer(
        rl::make_dqn_agent(c.dqn, env.observation_size(),
                           rl::ActionMap(env.action_low(), env.action_high())),
        c.dqn.epsilon, 5, c.train, env);
  };
  env::TrainingEnv e1(c.vehicle, c.env, source), e2(c.vehicle, c.env, source),
      e3(c.vehicle, c.env, source);
  rl::DiscreteTrainer straight = trainer_on(e1);
  straight.advance(100);
  rl::DiscreteTrainer first = trainer_on(e2);
  first.advance(57);
  ASSERT_TRUE(first.in_episode()) << "the test wants a mid-episode checkpoint";
  ::auvplan::test::ByteStream state;
  first.save_checkpoint(state);
  rl::DiscreteTrainer second = trainer_on(e3);
  second.load_checkpoint(state);
  second.advance(43);
  EXPECT_EQ(second.env_steps(), straight.env_steps());
  EXPECT_EQ(second.episodes(), straight.episodes());
  EXPECT_EQ(second.updates(), straight.updates());
  const auto& a = dynamic_cast<const rl::DqnAgent&>(straight.agent());
  const auto& b = dynamic_cast<const rl::DqnAgent&>(second.agent());
  EXPECT_EQ(a.network().parameters(), b.network().parameters());
  EXPECT_EQ(a.target_network().parameters(), b.target_network().parameters());
}

TEST(DiscreteConfig, MethodSectionsAreCheckedWithFileLineAndKey) {
  const std::string base = "scenario: scenarios/paper_sim.yaml\nmethod: qlearning\n";
  try {
    io::parse_config(base + "qlearning:\n  bins: [2, 2]\n  low: [0, 0]\n  high: [1, 1]\n",
                     "q.yaml");
    FAIL() << "expected a refusal";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("qlearning.bins"));
    EXPECT_THAT(e.what(), HasSubstr("the observation has 11"));
  }
  EXPECT_THROW(io::parse_config(base, "q.yaml"), ConfigError) << "qlearning needs its section";
  EXPECT_THROW(io::parse_config("method: sarsa\n", "m.yaml"), ConfigError);
  try {
    io::parse_config("method: dqn\ndqn:\n  action_levels: [3, 4, 3, 3]\n", "d.yaml");
    FAIL() << "expected a refusal";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("d.yaml:3"));
    EXPECT_THAT(e.what(), HasSubstr("dqn.action_levels[1]"));
  }
  // The resolved config keeps the method and only its learner's section.
  const io::RunConfig c = io::load_config(kConfigs + "/paper_dqn.yaml");
  const std::string yaml = io::to_yaml(c);
  EXPECT_THAT(yaml, HasSubstr("method: dqn"));
  EXPECT_EQ(yaml.find("ddpg:"), std::string::npos);
  EXPECT_EQ(io::parse_config(yaml, "again").dqn.hidden, c.dqn.hidden);
}

}  // namespace
}  // namespace auvplan::runs
