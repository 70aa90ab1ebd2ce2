// Validation during training (train.eval_every_episodes): its episodes are its own, it
// leaves training untouched, and policy_best.auvpol is the policy that scored best.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "auvplan/core/rng.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/training_run.hpp"
#include "support/files.hpp"
#include "support/paper.hpp"

namespace auvplan::runs {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::kConfigs;

/// A run of a few short episodes with tiny networks and a validation after each.
io::RunConfig validated_config() {
  io::RunConfig c = io::load_config(kConfigs + "/paper.yaml");
  c.ddpg.actor_hidden = {16, 16};
  c.ddpg.critic_hidden = {16, 16};
  c.ddpg.batch_size = 16;
  c.ddpg.warmup_episodes = 1;
  c.ddpg.update_every = 5;
  c.ddpg.gradient_steps = 5;
  c.train.max_episodes = 6;
  c.train.checkpoint_every_episodes = 0;
  c.train.eval_every_episodes = 1;
  c.train.eval_episodes = 2;
  c.env.max_steps = 30;
  c.env.surface.sphere_n_lat = 4;
  c.env.surface.sphere_n_lon = 6;
  c.env.surface.column_n_theta = 6;
  c.env.surface.column_n_z = 2;
  c.env.surface.column_cap_rings = 0;
  return c;
}

using test::paper_scenario;

TEST(Validation, ItsEpisodesAreNeitherTrainingNorTestEpisodes) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    std::set<std::uint64_t> validation;
    for (int i = 0; i < 1000; ++i) validation.insert(validation_seed(seed, i));
    EXPECT_EQ(validation.size(), 1000u) << "validation episodes repeat";
    for (std::int64_t e = 0; e < 5000; ++e)
      ASSERT_EQ(validation.count(rl::training_episode_seed(seed, e)), 0u) << "training " << e;
    // Any test set the CLI or an experiment can ask for with small master seeds.
    for (std::uint64_t test_seed = 0; test_seed <= 1000; ++test_seed)
      for (int i = 0; i < 200; ++i)
        ASSERT_EQ(validation.count(evaluation_seed(test_seed, i)), 0u)
            << "test seed " << test_seed << " episode " << i;
  }
}

TEST(Validation, BestPolicyIsTheSnapshotWithTheBestLoggedScore) {
  const std::string dir = test::fresh_test_dir("validation") + "/run";
  const io::RunConfig c = validated_config();
  TrainingRun run(c, paper_scenario(), dir);
  const TrainOutcome out = run.run(false);
  ASSERT_EQ(out.result.status, rl::TrainStatus::budget_reached);
  ASSERT_TRUE(out.best.has_value());
  const Table log = io::read_csv(out.paths.log, true, true);
  const int success = log.column("val_success"), ret = log.column("val_return");
  ValidationScore best{-1.0, -INFINITY};
  for (const auto& r : log.rows) {
    ASSERT_FALSE(std::isnan(r[success]));
    EXPECT_GE(r[success], 0.0);
    EXPECT_LE(r[success], 1.0);
    const ValidationScore s{r[success], r[ret]};
    if (s.better_than(best)) best = s;
  }
  EXPECT_EQ(out.best->success, best.success);
  EXPECT_EQ(out.best->mean_return, best.mean_return);
  // Measured again on the validation episodes, the saved best policy scores exactly that.
  LoadedPolicy policy = load_policy(run_policy_path(dir, PolicyChoice::best));
  env::TrainingEnv env(c.vehicle, c.env, scenario_source(c, paper_scenario()));
  double total = 0.0;
  for (int i = 0; i < c.train.eval_episodes; ++i)
    total +=
        evaluate_episode(*policy.policy, env, validation_seed(c.seed, i)).metrics.episode_return;
  EXPECT_EQ(total / c.train.eval_episodes, best.mean_return);
}

TEST(Validation, LeavesTrainingUntouched) {
  const std::string base = test::fresh_test_dir("validation");
  io::RunConfig without = validated_config();
  without.train.eval_every_episodes = 0;
  TrainingRun a(validated_config(), paper_scenario(), base + "/with");
  TrainingRun b(without, paper_scenario(), base + "/without");
  a.run(false);
  b.run(false);
  EXPECT_FALSE(fs::exists(base + "/without/policy_best.auvpol"));
  LoadedPolicy pa = load_policy(base + "/with/policy.auvpol");
  LoadedPolicy pb = load_policy(base + "/without/policy.auvpol");
  Eigen::VectorXf obs = Eigen::VectorXf::LinSpaced(pa.policy->observation_size(), -1.0f, 1.0f);
  Eigen::VectorXf ua(4), ub(4);
  pa.policy->act(obs, ua);
  pb.policy->act(obs, ub);
  EXPECT_EQ(ua, ub);
  const Table la = io::read_csv(base + "/with/train_log.csv", true, true);
  const Table lb = io::read_csv(base + "/without/train_log.csv", true, true);
  const int ret = la.column("return");
  for (std::size_t i = 0; i < la.rows.size(); ++i) EXPECT_EQ(la.rows[i][ret], lb.rows[i][ret]);
  EXPECT_TRUE(std::isnan(lb.rows.back()[lb.column("val_success")]));
}

TEST(Validation, AResumedRunKeepsTheSameBestPolicy) {
  const std::string base = test::fresh_test_dir("validation");
  TrainingRun straight(validated_config(), paper_scenario(), base + "/straight");
  straight.run(false);
  io::RunConfig shorter = validated_config();
  shorter.train.max_episodes = 3;
  TrainingRun first(shorter, paper_scenario(), base + "/resumed");
  first.run(false);
  TrainingRun second(validated_config(), paper_scenario(), base + "/resumed");
  const TrainOutcome out = second.run(true);
  ASSERT_TRUE(out.best.has_value());
  // The same policy; its embedded config may carry the smaller budget it was kept under.
  LoadedPolicy a = load_policy(base + "/resumed/policy_best.auvpol");
  LoadedPolicy b = load_policy(base + "/straight/policy_best.auvpol");
  EXPECT_EQ(run_config_hash(a.config, paper_scenario()),
            run_config_hash(b.config, paper_scenario()));
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXf obs(a.policy->observation_size()), ua(4), ub(4);
    for (Eigen::Index i = 0; i < obs.size(); ++i)
      obs(i) = static_cast<float>(4.0 * rng.uniform() - 2.0);
    a.policy->act(obs, ua);
    b.policy->act(obs, ub);
    EXPECT_TRUE(ua == ub) << "trial " << trial;
  }
}

TEST(Validation, ABestPolicyThatWasNeverKeptIsNamedAsSuch) {
  const std::string dir = test::fresh_test_dir("validation");
  try {
    run_policy_path(dir, PolicyChoice::best);
    FAIL() << "expected an error";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("policy_best.auvpol"));
    EXPECT_THAT(e.what(), HasSubstr("train.eval_every_episodes: 0"));
  }
  // A file is itself; a choice only applies to a run folder.
  const std::string file = kConfigs + "/paper.yaml";
  EXPECT_EQ(policy_path(file, std::nullopt), file);
  EXPECT_THROW(policy_path(file, PolicyChoice::best), ConfigError);
  EXPECT_THROW(policy_path(dir, std::nullopt), IoError);  // a folder without a final policy
  PolicyChoice choice = PolicyChoice::final;
  EXPECT_FALSE(parse_policy_choice("newest", choice));
  EXPECT_TRUE(parse_policy_choice("best", choice));
  EXPECT_EQ(choice, PolicyChoice::best);
}

TEST(Validation, ItsKeysAreChecked) {
  const std::string base = "seed: 1\nscenario: scenarios/paper_sim.yaml\n";
  for (const auto& [yaml, key] : std::vector<std::pair<std::string, std::string>>{
           {"train: {eval_every_episodes: -1}", "train.eval_every_episodes"},
           {"train: {eval_episodes: 0}", "train.eval_episodes"},
           {"train: {eval_episodes: 1001}", "train.eval_episodes"}}) {
    try {
      io::parse_config(base + yaml + "\n", kConfigs + "/bad.yaml");
      FAIL() << yaml;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(key)) << yaml;
      EXPECT_THAT(e.what(), HasSubstr("bad.yaml:3")) << yaml;
    }
  }
}

}  // namespace
}  // namespace auvplan::runs
